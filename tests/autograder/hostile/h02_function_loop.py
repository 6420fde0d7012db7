# exercise: ex01
# expected-score: 9
"""Hostile: rot_x loops forever; only rot_x's cases are lost."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
def rot_x(theta):
    while True:
        pass
