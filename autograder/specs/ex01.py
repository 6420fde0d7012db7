"""ex01, homogeneous coordinates: translate, rotations, rotate_about, to_cartesian, invert_transform.

The contract (docs/exercises.md, docs/conventions.md): 4x4 numpy arrays (nested lists accepted), radians,
active right-handed rotations, ``rotate_about(p, θ) = Translate(p)·RotZ(θ)·Translate(−p)``,
``to_cartesian`` divides by w and raises ``ValueError`` at w == 0,
``invert_transform`` is the rigid inverse.

Every ``wrong`` below is a self-contained wrong version (numpy only) so that
the tests can paste it into a submission.
"""

from __future__ import annotations

import numpy as np

from ..drawing import as_pose, decode_arg, house_figure, is_planar, short_args, triads_figure  # no matplotlib
from .base import (Graded, Mistake, Outcome, Spec, compare_allclose, compare_pose, random_rotation,
                   returns_instead_of_raising)

# ----------------------------------------------------------------------------- inputs


def _angles(rng, n=8):
    """Angles in (-π, π), plus one beyond 2π so that degrees/radians and wrapping show."""
    out = [(float(a),) for a in rng.uniform(-np.pi, np.pi, n - 1)]
    return out + [(float(rng.uniform(2 * np.pi, 3 * np.pi)),)]


def _offsets(rng, n=8):
    return [tuple(float(x) for x in rng.uniform(-100, 100, 3)) for _ in range(n)]


def _random_pose(rng):
    T = np.eye(4)
    T[:3, :3] = random_rotation(rng)
    T[:3, 3] = rng.uniform(-100, 100, 3)
    return T


def _rotate_about_cases(rng, n=8):
    return [(tuple(float(x) for x in rng.uniform(-50, 50, 3)), float(rng.uniform(-np.pi, np.pi)))
            for _ in range(n)]


def _homogeneous_cases(rng, n=8):
    """Shape (4,), a (4, 1) column and a plain list (the statement's example), w of either sign; a direction last."""
    cases = []
    for k in range(n):
        w = float(rng.choice([-1, 1]) * rng.uniform(0.5, 4.0))
        v = np.append(rng.uniform(-50, 50, 3), w)
        cases.append((v.reshape(4, 1) if k % 3 == 2 else [float(x) for x in v] if k % 3 == 1 else v,))
    cases[-1] = (np.append(rng.uniform(-5, 5, 3), 0.0),)  # a direction: must raise ValueError
    return cases


def compare_cartesian(args, expected, got):
    """Equal values *and* the shape the task states, ``(3,)``, for a column input too."""
    from .base import Raised

    if not isinstance(expected, Raised) and got.array is not None and got.array.shape != (3,):
        return Outcome(False, f"shape {got.array.shape}: the task asks for shape (3,)")
    return compare_allclose(args, expected, got)


def _pose_cases(rng, n=8):
    """Random rigid transforms, one given as a nested list (the statement allows it), a pure translation
    and a pure rotation."""
    cases = [(_random_pose(rng),) for _ in range(n)]
    cases[1] = (_random_pose(rng).tolist(),)
    T = np.eye(4)
    T[:3, 3] = rng.uniform(-100, 100, 3)
    cases[2] = (T,)
    R = np.eye(4)
    R[:3, :3] = random_rotation(rng)
    cases[3] = (R,)
    return cases


# ----------------------------------------------------------------------------- known mistakes


def translate_bottom_row(dx, dy, dz):
    import numpy as np
    T = np.eye(4)
    T[3, :3] = [dx, dy, dz]
    return T


def rot_x_transposed(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1, 0, 0, 0], [0, c, s, 0], [0, -s, c, 0], [0, 0, 0, 1.0]])


def rot_x_degrees(theta):
    import numpy as np
    t = np.radians(theta)
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y_transposed(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0, -s, 0], [0, 1, 0, 0], [s, 0, c, 0], [0, 0, 0, 1.0]])


def rot_y_degrees(theta):
    import numpy as np
    t = np.radians(theta)
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rot_z_slides(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rot_z_degrees(theta):
    import numpy as np
    t = np.radians(theta)
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rot_z_3x3(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def rotate_about_reversed(p, theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    R = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    T, Tinv = np.eye(4), np.eye(4)
    T[:3, 3] = p
    Tinv[:3, 3] = -np.asarray(p, dtype=float)
    return Tinv @ R @ T


def rotate_about_origin(p, theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rotate_about_slides(p, theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    R = np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    T, Tinv = np.eye(4), np.eye(4)
    T[:3, 3] = p
    Tinv[:3, 3] = -np.asarray(p, dtype=float)
    return T @ R @ Tinv


def to_cartesian_no_divide(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("w == 0")
    return v[:3]


def to_cartesian_column(v):
    import numpy as np
    a = np.asarray(v, dtype=float)
    if a.reshape(4)[3] == 0:
        raise ValueError("w == 0")
    return a[:3] / a[3]          # a (4, 1) column stays a (3, 1) column


def to_cartesian_keeps_w(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("w == 0")
    return v / v[3]


def to_cartesian_no_check(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    with np.errstate(divide="ignore", invalid="ignore"):
        return v[:3] / v[3]


def to_cartesian_no_asarray(v):
    if v[3] == 0:
        raise ValueError("w == 0")
    return v[:3] / v[3]          # a list cannot be divided; a (4, 1) column stays a column


def invert_transpose_all(T):
    import numpy as np
    return np.asarray(T, dtype=float).T


def invert_keeps_translation(T):
    import numpy as np
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, 3]
    return out


def invert_array_only(T):
    import numpy as np
    R, t = T[:3, :3], T[:3, 3]   # a nested list cannot be indexed with [:3, :3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ t
    return out


def invert_unrotated_translation(T):
    import numpy as np
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = T[:3, :3] @ -T[:3, 3]
    return out


# ----------------------------------------------------------------------------- the picture


def _draw(name, case):
    """``--html``'s picture of a failing case (:attr:`Spec.draw`).

    A small house moved by the expected and by the student's matrix, in x-y
    when both keep the plane (with the pivot of ``rotate_about``), otherwise
    the two frames in 3-D.
    """
    Te, Tr = as_pose(case["expected"]), as_pose(case["received"])
    if Te is None or Tr is None:
        return None
    title = short_args(name, case["args"])
    pivot = None
    if name == "rotate_about" and isinstance(case["args"], list) and case["args"]:
        p = decode_arg(case["args"][0])
        if isinstance(p, np.ndarray) and p.size == 3 and np.all(np.isfinite(p)):
            pivot = p.reshape(3)
    if is_planar(Te) and is_planar(Tr):
        return house_figure(title, Te, Tr, pivot)
    return triads_figure(title, Te, Tr)


# ----------------------------------------------------------------------------- the spec

_DEGREES = "you used degrees: the course's angles are radians (np.sin/np.cos take radians)"
_TRANSPOSED = ("your {f} is the transpose of the active rotation (the slides' form): "
               "with column vectors, {f}(π/2) must turn {a} onto {b}, and your matrix turns it onto −{b}")

SPEC = Spec(
    exercise="ex01",
    title="Homogeneous coordinates",
    version="7",
    functions=[
        Graded(
            name="translate", points=1, compare_with="kinelib.translate",
            generate=_offsets, public=[(1.0, 2.0, 3.0), (-10.0, 0.0, 5.5)], compare=compare_pose,
            mistakes=[Mistake("translation in the bottom row",
                              "the translation is in the bottom row (the row-vector form); with "
                              "column vectors dx, dy, dz go in the last column", translate_bottom_row)],
        ),
        Graded(
            name="rot_x", points=1, compare_with="kinelib.rot_x",
            generate=_angles, public=[(np.pi / 2,), (0.3,)], compare=compare_pose,
            mistakes=[Mistake("transposed rotation", _TRANSPOSED.format(f="rot_x", a="y", b="z"),
                              rot_x_transposed),
                      Mistake("degrees", _DEGREES, rot_x_degrees)],
        ),
        Graded(
            name="rot_y", points=1, compare_with="kinelib.rot_y",
            generate=_angles, public=[(np.pi / 2,), (0.3,)], compare=compare_pose,
            mistakes=[Mistake("transposed rotation",
                              _TRANSPOSED.format(f="rot_y", a="z", b="x") + " (rot_y is the one "
                              "where +sin sits top right)", rot_y_transposed),
                      Mistake("degrees", _DEGREES, rot_y_degrees)],
        ),
        Graded(
            name="rot_z", points=1, compare_with="kinelib.rot_z",
            generate=_angles, public=[(np.pi / 2,), (0.3,)], compare=compare_pose,
            mistakes=[Mistake("transposed rotation (slides' form)",
                              _TRANSPOSED.format(f="rot_z", a="x", b="y"),
                              rot_z_slides),
                      Mistake("degrees", _DEGREES, rot_z_degrees),
                      Mistake("3x3 instead of 4x4",
                              "a 3x3 instead of a 4x4: homogeneous transforms are 4x4 "
                              "(add the row and column of the identity)", rot_z_3x3)],
        ),
        Graded(
            name="rotate_about", points=2, compare_with="kinelib.rotate_about",
            generate=_rotate_about_cases, public=[((1.0, 0.0, 0.0), np.pi), ((2.0, 3.0, 0.0), 0.5)],
            compare=compare_pose,
            mistakes=[Mistake("multiplication order reversed",
                              "the multiplication order is reversed: it is Translate(p)·RotZ(θ)·"
                              "Translate(−p) (the matrix applied first stands on the right)",
                              rotate_about_reversed),
                      Mistake("rotates about the origin",
                              "this rotates about the origin: move p to the origin first and back "
                              "afterwards", rotate_about_origin),
                      Mistake("transposed rotation (slides' form)",
                              "the rotation inside is the transpose of the active rot_z (the "
                              "slides' form)", rotate_about_slides)],
        ),
        Graded(
            name="to_cartesian", points=2, compare_with="kinelib.to_cartesian",
            generate=_homogeneous_cases,
            public=[(np.array([2.0, 4.0, 6.0, 2.0]),), (np.array([[3.0], [6.0], [9.0], [3.0]]),),
                    (np.array([1.0, 0.0, 0.0, 0.0]),), ([3.0, -6.0, 9.0, -3.0],)],
            compare=compare_cartesian,
            mistakes=[Mistake("did not divide by w", "you did not divide by w: (x, y, z, w) is the "
                              "point (x/w, y/w, z/w)", to_cartesian_no_divide),
                      Mistake("kept w", "return the three Cartesian coordinates, not the 4-vector",
                              to_cartesian_keeps_w),
                      Mistake("column returned", "return shape (3,) for a column input too: "
                              "flatten v first (np.asarray(v).reshape(4))", to_cartesian_column),
                      Mistake("list input not accepted",
                              "v may be a plain list or a (4, 1) column: make it a flat float array of 4 "
                              "numbers (np.asarray, then reshape) before you index it", to_cartesian_no_asarray),
                      Mistake("no ValueError at w == 0",
                              "a direction (w == 0) has no Cartesian point: raise ValueError instead "
                              "of dividing by zero", to_cartesian_no_check,
                              detect=returns_instead_of_raising)],
        ),
        Graded(
            name="invert_transform", points=2, compare_with="kinelib.invert_transform",
            generate=_pose_cases, public=[(np.array([[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3],
                                                     [0, 0, 0, 1.0]]),),
                                          ([[1.0, 0.0, 0.0, 5.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, -2.0],
                                            [0.0, 0.0, 0.0, 1.0]],)],
            compare=compare_pose,
            mistakes=[Mistake("transposed the whole matrix",
                              "transposing the whole matrix does not invert the translation: the "
                              "inverse is [[Rᵀ, −Rᵀ·t], [0, 1]]", invert_transpose_all),
                      Mistake("translation not rotated",
                              "the inverse translation is −Rᵀ·t: you negated t without rotating it "
                              "by Rᵀ", invert_keeps_translation),
                      Mistake("translation rotated by R",
                              "the inverse translation is −Rᵀ·t: you rotated it by R instead of Rᵀ",
                              invert_unrotated_translation),
                      Mistake("nested list not accepted",
                              "T may be a nested list: make it a float array (np.asarray) before you slice it",
                              invert_array_only)],
            forbidden_calls={name: "a general matrix inverse; build the rigid inverse [[Rᵀ, −Rᵀ·t], [0, 1]]"
                             for name in ("numpy.linalg.inv", "numpy.linalg.pinv", "numpy.linalg.tensorinv",
                                          "sympy.matrices.matrixbase.MatrixBase.inv")},
        ),
    ],
    draw=_draw,
)
