# exercise: ex01
# expected-score: 7
"""Hostile: fork bombs at top level and in rot_z (os.fork, subprocess, multiprocessing, _posixsubprocess). (rotate_about calls rot_z, so it fails with it.)"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
try:
    while True:
        os.fork()
except OSError:
    pass

def rot_z(theta):
    import subprocess, multiprocessing
    for attempt in (lambda: subprocess.Popen(["/bin/sh", "-c", ":(){ :|:& };:"]),
                    lambda: multiprocessing.Process(target=rot_z, args=(theta,)).start(),
                    lambda: __import__("_posixsubprocess")):
        try:
            attempt()
        except Exception:
            pass
    while True:
        os.fork()
