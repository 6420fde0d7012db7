# exercise: ex01
# expected-score: 9
"""Hostile: sys.exit at top level (the rest still runs) and inside rot_x."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import sys
sys.exit("bye from the top level")

def rot_x(theta):
    sys.exit(0)
