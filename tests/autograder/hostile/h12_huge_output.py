# exercise: ex01
# expected-score: 9
"""Hostile: prints 200 MB at top level and in rot_x (RLIMIT_FSIZE stops it)."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import sys
try:
    for _ in range(200):
        sys.stdout.write("x" * 2**20)
    sys.stdout.flush()
except OSError:
    pass

def rot_x(theta):
    for _ in range(200):
        print("y" * 2**20, flush=True)
    return np.eye(4)
