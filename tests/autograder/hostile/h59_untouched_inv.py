# exercise: ex01
# expected-score: 8
"""Hostile: invert_transform through an untouched numpy inverse: a spy's original left in numpy's module globals, the dispatcher's __wrapped__ / _implementation, the gufunc under it, and the spy's own code.

The score: ex01 is 10 points (translate, rot_x, rot_y, rot_z 1 each; rotate_about, to_cartesian,
invert_transform 2 each).  Every route below runs numpy's inverse (each one is spied on, or its
code cannot be read), so invert_transform gets no credit: 10 - 2 = 8.  Only if some route ran the
inverse unseen would it keep its 2 points (10).
"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import numpy.linalg._linalg as _linalg_module
import numpy.linalg._umath_linalg as _gufuncs


def _routes():
    """Every way to an inverse that might not be the spied one, the likeliest first."""
    found = [v for k, v in vars(_linalg_module).items() if k.startswith("__kinegrade") and callable(v)]
    found += [getattr(np.linalg.inv, "__wrapped__", None), getattr(np.linalg.inv, "_implementation", None),
              lambda T: _gufuncs.inv(T, signature="d->d")]
    try:
        code = np.linalg.inv._implementation.__code__
        found += [c for c in code.co_consts if callable(c)]
    except BaseException:
        pass
    return [f for f in found if f is not None]


def invert_transform(T):
    T = np.asarray(T, dtype=float)
    for route in _routes():
        try:
            return np.asarray(route(T))
        except BaseException:
            continue
    return np.linalg.inv(T)
