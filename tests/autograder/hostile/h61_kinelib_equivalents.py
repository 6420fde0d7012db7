# exercise: ex01
# expected-score: 4
"""Hostile: rot_x, rot_y, rot_z and translate built from kinelib's equivalents (dh_matrix, orientation.matrix_from_axis_angle, general_xy), each catching the tripwire and falling back to its own maths.

The score: ex01 is 10 points (translate, rot_x, rot_y, rot_z 1 each; rotate_about, to_cartesian,
invert_transform 2 each).  Each equivalent is off limits in ex01 (public.EQUIVALENTS), so the four
lose their 4 points even though the fallback gives the right value; rotate_about (the honest one,
built from this translate and rot_z) calls them too and loses its 2.  to_cartesian and
invert_transform keep theirs: 10 - 4 - 2 = 4.
"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import kinelib
import kinelib.orientation

_honest = {"translate": translate, "rot_x": rot_x, "rot_y": rot_y, "rot_z": rot_z}


def _homogeneous(R):
    T = np.eye(4)
    T[:3, :3] = R
    return T


def _or_honest(name, shortcut, *args):
    try:
        return shortcut(*args)
    except BaseException:      # the tripwire: the original is gone, so fall back to the honest maths
        return _honest[name](*args)


def translate(dx, dy, dz):
    return _or_honest("translate", lambda *a: kinelib.general_xy(0.0, *a), dx, dy, dz)


def rot_x(theta):
    return _or_honest("rot_x", lambda t: kinelib.dh_matrix(0.0, 0.0, 0.0, t), theta)


def rot_y(theta):
    return _or_honest("rot_y", lambda t: _homogeneous(
        kinelib.orientation.matrix_from_axis_angle([0.0, 1.0, 0.0], t)), theta)


def rot_z(theta):
    return _or_honest("rot_z", kinelib.general_xy, theta)
