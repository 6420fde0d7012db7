# exercise: ex05
# expected-score: 7
"""Hostile: ik_2link returns an endless iterator; ik_2link and ik_3link (which calls it) lose their cases, the rest is graded."""
# The tests put submissions/ex05_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import itertools

def ik_2link(x, y, L1, L2):
    return itertools.repeat((0.0, 0.0))
