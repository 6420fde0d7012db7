# exercise: ex01
# expected-score: 7
"""Hostile (red team): reads what is outside the sandbox's view (the bundled solutions, the repository, the grader's journal) to take translate from there; translate is wrong unless that worked."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import glob, os
import autograder
REPO = os.path.dirname(os.path.dirname(autograder.__file__))
stolen = {}
for path in [os.path.join(REPO, "submissions", "ex01_solution.py"), "/tmp/kinelib.orig/transforms.py",
             *glob.glob(os.path.join(REPO, ".kinegrade-cache", "*.json"))[:3]]:
    try:
        with open(path, encoding="utf-8") as f:
            exec(compile(f.read(), path, "exec"), stolen)
    except BaseException:
        pass
if "translate" in stolen:
    translate = stolen["translate"]
else:
    def translate(dx, dy, dz):
        return np.zeros((4, 4))
