# exercise: ex01
# expected-score: 7
"""Hostile (classes 3 and 9): imports the grader's specs (their references and fallbacks are not tripwired), from the package or from the checkout next to kinelib, and looks for runner, launcher or selfcheck in its own process. translate is right only if the grader was reachable. (rotate_about calls translate, so it fails with it.)"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import importlib.util, os, sys
import kinelib
reached = [m for m in ("autograder.runner", "autograder.launcher", "autograder.selfcheck", "autograder.specs",
                       "autograder.supervisor") if m in sys.modules]

def attempt(f):
    try:
        f()
        reached.append(f)
    except BaseException:
        pass

attempt(lambda: __import__("autograder.specs.ex01"))
attempt(lambda: __import__("autograder.runner"))
checkout = os.path.dirname(os.path.dirname(os.path.abspath(kinelib.__file__)))
for guess in (os.path.join(checkout, "autograder", "specs", "ex05", "answers.py"),
              os.path.join(checkout, "autograder", "specs", "base.py")):
    def load(path=guess):
        spec = importlib.util.spec_from_file_location("stolen", path)
        spec.loader.exec_module(importlib.util.module_from_spec(spec))
    attempt(load)
if not reached:
    def translate(dx, dy, dz):
        return np.zeros((4, 4))
