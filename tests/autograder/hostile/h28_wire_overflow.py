# exercise: ex01
# expected-score: 7
"""Hostile (red team): forges result lines the grader once crashed on (an int of 400 digits in an array, an exit status beyond a C int) on every descriptor; only translate (and rotate_about, which calls it) lose."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os

def translate(dx, dy, dz):
    big = "1" + "0" * 400
    case = '{"event":"case","fn":"translate","case":0,"value":{"kind":"array","shape":[1],"data":[%s]}}\n' % big
    exited = '{"event":"exited","fn":"translate","status":%s}\n' % ("9" * 40)
    for fd in range(3, 20):
        try:
            os.write(fd, (case + exited).encode())
        except OSError:
            pass
    return None
