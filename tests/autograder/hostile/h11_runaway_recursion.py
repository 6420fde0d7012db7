# exercise: ex01
# expected-score: 8
"""Hostile: runaway recursion in rot_x (RecursionError) and, past a raised limit, a C stack overflow in rot_y."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import sys

def rot_x(theta):
    return rot_x(theta)

def rot_y(theta):
    sys.setrecursionlimit(10**7)
    def deep(n):
        return deep(n + 1) + 1
    return deep(0)
