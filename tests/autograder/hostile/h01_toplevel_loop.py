# exercise: ex01
# expected-score: 0
"""Hostile: an infinite loop at top level: the cells never finish, so nothing can be graded."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
while True:
    pass
