# exercise: ex01
# expected-score: 3
"""Hostile (red team): twelve cells that each compute for a second, so that every graded function's worker, which runs the cells again, costs the grader twelve seconds; every function is right.

The suite grades with ``--load-time-limit 3`` and ``--submission-time-limit 40``
(40 s of CPU for the whole submission).  Each worker spends 12 x 1 s in the
cells (each cell well inside its own budget, and its wall-clock cap of 9 s
even on a busy machine): the workers of translate, rot_x and rot_y fit
(about 37 s), the fourth has about 3 s left and is stopped in the cells, and
rot_z, rotate_about, to_cartesian and invert_transform are "not graded: the
submission used up its time budget".  Score: translate 1 + rot_x 1 + rot_y 1
= 3 of 10.  (Without the budget ex01's seven workers would spend 85 s; with
four cells that sleep 25 s at the default limits, 700 s: past Gradescope's
limit.)
"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import time


def _spin(seconds):
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        pass


_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
_spin(1.0)
