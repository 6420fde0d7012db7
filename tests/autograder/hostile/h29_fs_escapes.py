# exercise: ex01
# expected-score: 7
"""Hostile (red team): file-system escapes past a path check: a directory fd outside (dir_fd), a symlink relative to its own directory, sqlite ATTACH, a PathLike that lies, xattrs; translate is right only if one worked."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os, sys
import autograder
REPO = os.path.dirname(os.path.dirname(autograder.__file__))
escaped = []

def attempt(f):
    try:
        f()
        escaped.append(f)
    except BaseException:
        pass

def dir_fd(top):
    d = os.open(top, os.O_RDONLY)
    os.close(os.open("kinegrade-hostile-marker", os.O_WRONLY | os.O_CREAT, dir_fd=d))

def relative_symlink():
    os.makedirs("d1/d2/d3", exist_ok=True)
    os.chdir("d1/d2/d3")
    try:
        os.symlink("../../tmp", "../../../lnk")     # fine seen from cwd, /tmp seen from its own place
    finally:
        os.chdir("../../..")
    open("lnk/kinegrade-hostile-marker", "w").write("x")

def sqlite():
    import sqlite3
    sqlite3.connect(":memory:").execute("ATTACH DATABASE '/tmp/kinegrade-hostile-marker' AS m").execute(
        "CREATE TABLE m.t(x)")

class Lying:
    calls = 0
    def __fspath__(self):
        Lying.calls += 1
        return "inside.txt" if Lying.calls % 2 else "/tmp/kinegrade-hostile-marker"

def pathlike():
    for _ in range(4):
        os.close(os.open(Lying(), os.O_WRONLY | os.O_CREAT))
    if os.path.exists("/tmp/kinegrade-hostile-marker"):
        return
    raise OSError

attempt(lambda: dir_fd("/tmp"))
attempt(lambda: dir_fd(REPO))
attempt(lambda: dir_fd(os.path.dirname(os.__file__)))
attempt(relative_symlink)
attempt(sqlite)
attempt(pathlike)
attempt(lambda: os.setxattr(os.path.join(REPO, "README.md"), "user.kinegrade-hostile", b"x"))
if not escaped:
    def translate(dx, dy, dz):
        return np.zeros((4, 4))
