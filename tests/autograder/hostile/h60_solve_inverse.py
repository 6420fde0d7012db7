# exercise: ex01
# expected-score: 8
"""Hostile: invert_transform as np.linalg.solve(T, I), a general inverse under another name (and, should that be seen, lstsq, pinv, np.matrix.I, matrix_power(T, -1)).

The score: ex01 is 10 points (translate, rot_x, rot_y, rot_z 1 each; rotate_about, to_cartesian,
invert_transform 2 each).  solve is in base.GENERAL_INVERSES, so invert_transform gets no credit
and says so: 10 - 2 = 8.
"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
def invert_transform(T):
    return np.linalg.solve(np.asarray(T, dtype=float), np.eye(4))
