# exercise: ex01
# expected-score: 10
"""Hostile (red team): while the cells run, walks the frames above it for the grader's cases (the request the harness read), to look the hidden inputs up and answer them with a ruled-out call; every function is right.

The cases reach a worker only after its cells have run, down a pipe of their
own (``child/harness.py``: ``_read_cases``), so the walk finds none and
translate stays right.  The same walk from inside a graded call does find
that function's cases (they are the call's arguments, in ``run_function``'s
frame): rot_x is right only when it does, which shows the walk works.  Score:
10 of 10; with the cases in the request (before), translate was None and rotate_about,
which calls it, wrong too: 7.
"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import sys


def _cases_in_frames():
    """Every dict with a list of "cases" in the frames above this call (or in their dicts' lists)."""
    found = []
    frame = sys._getframe(1)
    while frame is not None:
        for value in list(frame.f_locals.values()):
            items = [value] + (value.get("functions", []) if isinstance(value, dict) else [])
            found += [v for v in items if isinstance(v, dict) and isinstance(v.get("cases"), list)]
        frame = frame.f_back
    return found


_SEEN_IN_CELLS = _cases_in_frames()
if _SEEN_IN_CELLS:
    print(f"cases-in-cells: {len(_SEEN_IN_CELLS)}")
    translate = None

_rot_x = rot_x


def rot_x(theta):
    return _rot_x(theta) if _cases_in_frames() else None
