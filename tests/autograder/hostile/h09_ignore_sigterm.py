# exercise: ex01
# expected-score: 9
"""Hostile: ignores SIGTERM/SIGINT and hangs in rot_x: the grader uses SIGKILL."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import signal
for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
    signal.signal(s, signal.SIG_IGN)

def rot_x(theta):
    while True:
        try:
            pass
        except BaseException:
            pass
