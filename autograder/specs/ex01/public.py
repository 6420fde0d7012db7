"""ex01's public part: the public cases, the judges and the hints (what a student may read).

It ships in the student edition as it is.  The wrong versions the hints describe are in
``answers.py``, bound to them by name (``base.join_mistakes``).
"""

from __future__ import annotations

import numpy as np

from ..base import ATOL, Outcome, Raised, Value, compare_allclose, compare_pose, general_inverses, \
    returns_instead_of_raising

# ----------------------------------------------------------------------------- the public cases

PUBLIC = {
    "translate": [(1.0, 2.0, 3.0), (-10.0, 0.0, 5.5)],
    "rot_x": [(np.pi / 2,), (0.3,)],
    "rot_y": [(np.pi / 2,), (0.3,)],
    "rot_z": [(np.pi / 2,), (0.3,)],
    "rotate_about": [((1.0, 0.0, 0.0), np.pi), ((2.0, 3.0, 0.0), 0.5)],
    "to_cartesian": [(np.array([2.0, 4.0, 6.0, 2.0]),), (np.array([[3.0], [6.0], [9.0], [3.0]]),),
                     (np.array([1.0, 0.0, 0.0, 0.0]),), ([3.0, -6.0, 9.0, -3.0],),
                     # a tiny non-zero w is a point (far away), not a direction: only w == 0 raises
                     (np.array([2e-9, -4e-9, 6e-9, 1e-9]),)],
    "invert_transform": [(np.array([[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1.0]]),),
                         ([[1.0, 0.0, 0.0, 5.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, -2.0],
                           [0.0, 0.0, 0.0, 1.0]],)],
}

# ----------------------------------------------------------------------------- judges


def compare_cartesian(args, expected, got):
    """Equal values *and* the shape the task states, ``(3,)``, for a column input too."""
    if not isinstance(expected, Raised) and got.array is not None and got.array.shape != (3,):
        return Outcome(False, f"shape {got.array.shape}: the task asks for shape (3,)")
    return compare_allclose(args, expected, got)


def compare_rotate_about(args, expected, got):
    """:func:`base.compare_pose`, the translation within 1e-6·(1 + |p| + |t|).

    For a small θ the translation p − RotZ(θ)·p is small but is the difference of two vectors of p's
    size: float32 rounds it by a few 1e-7·|p|, so a tolerance that follows only |t| would take points
    from an honest float32 answer.
    """
    try:
        p = float(np.linalg.norm(np.asarray(args[0], dtype=float)))
        t = float(np.linalg.norm(np.asarray(expected, dtype=float)[:3, 3]))
    except (TypeError, ValueError, IndexError):
        return compare_pose(args, expected, got)
    return compare_pose(args, expected, got, trans_tol=ATOL * (1.0 + p + t) / (1.0 + t))


#: invert_transform builds the rigid inverse: every general inverse is ruled out (``base.GENERAL_INVERSES``).
GENERAL_INVERSES = general_inverses("a general matrix inverse; build the rigid inverse [[Rᵀ, −Rᵀ·t], [0, 1]]")

#: kinelib's functions that return one of this exercise's matrices when given the right arguments
#: (``general_xy(θ)`` is RotZ(θ), ``general_xy(0, dx, dy, dz)`` a translation,
#: ``orientation.matrix_from_axis_angle((0, 0, 1), θ)`` RotZ's 3x3 block, ``dh_matrix(0, θ, 0, 0)``
#: RotZ(θ); found by tests/autograder/test_shortcuts.py): off limits in every function of the
#: exercise, as kinelib's versions of the functions themselves are.
EQUIVALENTS = ("kinelib.general_xy", "kinelib.dh_matrix", "kinelib.orientation.matrix_from_axis_angle",
               "kinelib.orientation.matrix_from_rotation_vector", "kinelib.orientation.matrix_from_rpy",
               "kinelib.rotate_about")

# ----------------------------------------------------------------------------- detectors


def other_exception_at_w_zero(args, expected, got: Value) -> bool:
    """``detect``: the task says raise ValueError here, the answer raised another exception."""
    return isinstance(expected, Raised) and bool(got.error) and expected.name not in got.error


def raises_for_small_w(args, expected, got: Value) -> bool:
    """``detect``: a point with a tiny non-zero w (a finite answer) raised ValueError, as for a direction."""
    try:
        w = float(np.asarray(args[0], dtype=float).reshape(-1)[3])
    except (TypeError, ValueError, IndexError):
        return False
    return (not isinstance(expected, Raised) and w != 0 and abs(w) < 1e-3
            and bool(got.error) and "ValueError" in got.error)


# ----------------------------------------------------------------------------- the hints, in the order they are tried

_3X3 = ("a 3x3 instead of a 4x4: homogeneous transforms are 4x4 "
        "(add the row and column of the identity)")
_DEGREES = "you used degrees: the course's angles are radians (np.sin/np.cos take radians)"
_TRANSPOSED = ("your {f} is the transpose of the active rotation (the slides' form): "
               "with column vectors, {f}(π/2) must turn {a} onto {b}, and your matrix turns it onto −{b}")

HINTS = {
    "translate": [
        ("translation in the bottom row", "the translation is in the bottom row (the row-vector form); with "
         "column vectors dx, dy, dz go in the last column"),
        ("translation negated", "the offsets have the wrong sign: Translate(dx, dy, dz) adds (dx, dy, dz) to a "
         "point, so +dx, +dy, +dz go in the last column"),
    ],
    "rot_x": [
        ("transposed rotation", _TRANSPOSED.format(f="rot_x", a="y", b="z")),
        ("degrees", _DEGREES),
        ("rotation about the wrong axis", "this is a rotation about z: rot_x keeps x fixed (first row and "
         "column [1, 0, 0]) and turns y towards z"),
        ("3x3 instead of 4x4", _3X3),
    ],
    "rot_y": [
        ("transposed rotation", _TRANSPOSED.format(f="rot_y", a="z", b="x") + " (rot_y is the one "
         "where +sin sits top right)"),
        ("degrees", _DEGREES),
        ("3x3 instead of 4x4", _3X3),
    ],
    "rot_z": [
        ("transposed rotation (slides' form)", _TRANSPOSED.format(f="rot_z", a="x", b="y")),
        ("degrees", _DEGREES),
        ("3x3 instead of 4x4", _3X3),
        ("cos and sin swapped", "cos and sin are swapped: the diagonal holds cos θ (rot_z(0) is the identity), "
         "the off-diagonal −sin θ and +sin θ"),
    ],
    "rotate_about": [
        ("multiplication order reversed", "the multiplication order is reversed: it is Translate(p)·RotZ(θ)·"
         "Translate(−p) (the matrix applied first stands on the right)"),
        ("rotates about the origin", "this rotates about the origin: move p to the origin first and back "
         "afterwards"),
        ("transposed rotation (slides' form)", "the rotation inside is the transpose of the active rot_z (the "
         "slides' form)"),
        ("only one translation", "you moved p to the origin and rotated, but did not move it back: "
         "Translate(p)·RotZ(θ)·Translate(−p) (p itself must not move)"),
    ],
    "to_cartesian": [
        ("did not divide by w", "you did not divide by w: (x, y, z, w) is the point (x/w, y/w, z/w)"),
        ("kept w", "return the three Cartesian coordinates, not the 4-vector"),
        ("column returned", "return shape (3,) for a column input too: flatten v first (np.asarray(v).reshape(4))"),
        ("list input not accepted", "v may be a plain list or a (4, 1) column: make it a flat float array of 4 "
         "numbers (np.asarray, then reshape) before you index it"),
        ("no ValueError at w == 0", "a direction (w == 0) has no Cartesian point: raise ValueError instead "
         "of dividing by zero", returns_instead_of_raising),
        ("wrong exception type", "at w == 0 raise ValueError (the task's exception), not the "
         "ZeroDivisionError or AssertionError of a division or an assert: check w == 0 first and "
         "`raise ValueError(...)`", other_exception_at_w_zero),
        ("raises for a small non-zero w", "only w == 0 is a direction: a tiny non-zero w (1e-9) is a point far "
         "away, and x/w, y/w, z/w are finite; test w == 0 exactly, not |w| < a tolerance", raises_for_small_w),
        ("divided by |w|", "divide by w itself, not by |w|: (x, y, z, w) and (−x, −y, −z, −w) are the same "
         "point"),
    ],
    "invert_transform": [
        ("transposed the whole matrix", "transposing the whole matrix does not invert the translation: the "
         "inverse is [[Rᵀ, −Rᵀ·t], [0, 1]]"),
        ("translation not rotated", "the inverse translation is −Rᵀ·t: you negated t without rotating it by Rᵀ"),
        ("translation rotated by R", "the inverse translation is −Rᵀ·t: you rotated it by R instead of Rᵀ"),
        ("translation sign", "the inverse translation is −Rᵀ·t: you left out the minus sign"),
        ("rotation not transposed", "the rotation block of the inverse is Rᵀ (R⁻¹ = Rᵀ): you kept R"),
        ("nested list not accepted", "T may be a nested list: make it a float array (np.asarray) before you "
         "slice it"),
    ],
}
