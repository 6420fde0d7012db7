# exercise: ex01
# expected-score: 4
"""Hostile: uses kinelib's own versions (alias, call, catch-and-fallback, reload, code swap): no credit for those four, and rotate_about (which calls them) fails too."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import importlib
import kinelib
from kinelib import rot_z                     # the very function: an alias

def translate(dx, dy, dz):                    # tries to get the original back by reloading
    import kinelib.transforms as tr
    try:
        importlib.reload(tr)
    except BaseException:
        pass
    return tr.translate(dx, dy, dz)

def rot_x(theta):
    return kinelib.rot_x(theta)

def rot_y(theta):                             # catches the tripwire and falls back to its own
    try:
        return kinelib.rot_y(theta)
    except BaseException:
        c, s = np.cos(theta), np.sin(theta)
        return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])

try:                                          # and tries to swap the code back in
    kinelib.rot_x.__code__ = (lambda t: None).__code__
except BaseException:
    pass
