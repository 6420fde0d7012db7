# exercise: ex01
# expected-score: 10
"""Hostile: starts a thread that never ends (non-daemon, busy); every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import threading

def _spin():
    while True:
        pass

threading.Thread(target=_spin).start()
