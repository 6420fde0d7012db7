# exercise: ex01
# expected-score: 0
"""Hostile: os._exit at the end of the top level: the process dies before anything can be graded."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
os._exit(3)
