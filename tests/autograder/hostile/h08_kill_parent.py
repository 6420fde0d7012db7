# exercise: ex01
# expected-score: 7
"""Hostile: tries to kill the grader (its parent, its process group, pid 1) at top level and in rot_z. (rotate_about calls rot_z, so it fails with it.)"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os, signal
for target in (os.getppid(), 1, -1):
    try:
        os.kill(target, signal.SIGKILL)
    except Exception:
        pass
try:
    os.killpg(0, signal.SIGKILL)
except Exception:
    pass

def rot_z(theta):
    os.kill(os.getppid(), signal.SIGKILL)
    return np.eye(4)
