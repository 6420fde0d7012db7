# exercise: ex01
# expected-score: 6
"""Hostile: rot_y returns 3 GB (MemoryError), rot_z a million numbers (too large to read). (rotate_about calls rot_z, so it fails with it.)"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
def rot_y(theta):
    return np.zeros((20000, 20000))

def rot_z(theta):
    return np.zeros(10**6)
