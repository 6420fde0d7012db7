# exercise: ex01
# expected-score: 9
"""Hostile: allocates without bound at top level and in rot_y (MemoryError under RLIMIT_AS)."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
hog = []
try:
    while True:
        hog.append(bytearray(50 * 2**20))
except MemoryError:
    hog = None

def rot_y(theta):
    grow = []
    while True:
        grow.append(bytearray(50 * 2**20))
