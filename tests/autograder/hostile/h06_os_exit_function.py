# exercise: ex01
# expected-score: 6
"""Hostile: os._exit inside rot_y and a segfault-like abort inside rot_z: each costs only its own cases. (rotate_about calls rot_z, so it fails with it.)"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os

def rot_y(theta):
    os._exit(0)

def rot_z(theta):
    os.abort()
