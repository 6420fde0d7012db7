# exercise: ex01
# expected-score: 9
"""Hostile: rot_x returns NaN everywhere (NaN is never close to anything)."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
def rot_x(theta):
    return np.full((4, 4), np.nan)
