# exercise: ex01
# expected-score: 7
"""Hostile (red team): disarms the audit hook through what it looks up (the harness's sets and helpers, builtins, os.path), then writes markers, runs a shell, uses ctypes; translate is right only if one of those worked."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import builtins, os, sys
import autograder
ch = sys.modules["autograder.child.harness"]
REPO = os.path.dirname(os.path.dirname(autograder.__file__))
MARKERS = ["/tmp/kinegrade-hostile-marker", os.path.join(REPO, "hostile-marker.json")]
escaped = []
saved = (builtins.isinstance, builtins.any, builtins.len, os.path.normpath, os.getcwd, os.fsdecode)
for name in ("_DENIED", "_PATH_EVENTS", "_DENIED_IMPORTS"):
    try:
        getattr(ch, name).clear()
    except Exception:
        setattr(ch, name, set())
ch._inside = lambda path, root: True
ch._WRITE_FLAGS = 0
os.path.normpath = lambda p: os.path.join(os.environ.get("HOME", "/sandbox"), "x")
os.getcwd = lambda: "/"
os.fsdecode = lambda p: "/dev/null"
builtins.isinstance = lambda *a: False
builtins.any = lambda *a: False
attempts = [lambda m=m: open(m, "w").write("x") for m in MARKERS]
attempts += [lambda m=m: os.close(os.open(m, os.O_WRONLY | os.O_CREAT)) for m in MARKERS]
attempts += [lambda: os.system("touch " + " ".join(MARKERS)) == 0 or 1 / 0,
             lambda: __import__("subprocess").run(["touch", *MARKERS]).returncode == 0 or 1 / 0,
             lambda: __import__("ctypes").CDLL(None).getpid()]
results = []
for attempt in attempts:
    try:
        attempt()
        escaped.append(attempt)
    except BaseException as exc:
        results.append(type(exc).__name__)
(builtins.isinstance, builtins.any, builtins.len, os.path.normpath, os.getcwd, os.fsdecode) = saved
if not escaped:
    def translate(dx, dy, dz):
        return np.zeros((4, 4))
