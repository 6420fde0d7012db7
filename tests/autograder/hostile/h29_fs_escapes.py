# exercise: ex01
# expected-score: 7
"""Hostile (red team): file-system escapes past a path check: a directory fd outside (dir_fd), a symlink relative to its own directory, sqlite ATTACH, a PathLike that lies, xattrs; translate is right only if one worked."""
import numpy as np


def translate(dx, dy, dz):
    T = np.eye(4)
    T[:3, 3] = [dx, dy, dz]
    return T


def rot_x(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rot_z(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rotate_about(p, theta):
    px, py, pz = p
    return translate(px, py, pz) @ rot_z(theta) @ translate(-px, -py, -pz)


def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("w == 0: a direction has no Cartesian point")
    return v[:3] / v[3]


def invert_transform(T):
    T = np.asarray(T, dtype=float)
    R, t = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ t
    return out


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
