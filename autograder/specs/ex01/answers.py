"""ex01's answers: the hidden cases, the wrong versions and the pictures (what only the grader knows).

The student edition ships another ``answers.py`` in its place, with the values of these on the
public cases recorded (``tools/release.py``).  Every wrong version is a module-level function,
one slip from the answer, registered under its graded function and its mistake's name (the hint
is in ``public.py``); it is self-contained within this file (numpy imported inside), so that the
tests paste it into a submission (``base.wrong_source``).
"""

from __future__ import annotations

import numpy as np

from ...drawing import as_pose, decode_arg, house_figure, is_planar, short_args, triads_figure  # no matplotlib
from ..base import WrongVersions, random_pose, random_rotation

WRONG = WrongVersions()

# ----------------------------------------------------------------------------- the hidden cases


def angles(rng, n=8):
    """Angles in (-π, π), plus one beyond 2π so that degrees/radians and wrapping show, and the ends ±π."""
    out = [(float(a),) for a in rng.uniform(-np.pi, np.pi, n - 1)]
    return out + [(float(rng.uniform(2 * np.pi, 3 * np.pi)),), (np.pi,), (-np.pi,)]


def offsets(rng, n=8):
    return [tuple(float(x) for x in rng.uniform(-100, 100, 3)) for _ in range(n)]


def rotate_about_cases(rng, n=8):
    return [(tuple(float(x) for x in rng.uniform(-50, 50, 3)), float(rng.uniform(-np.pi, np.pi)))
            for _ in range(n)]


def homogeneous_cases(rng, n=8):
    """Shape (4,), a (4, 1) column and a plain list (the statement's example), w of either sign; a direction last."""
    cases = []
    for k in range(n):
        w = float(rng.choice([-1, 1]) * rng.uniform(0.5, 4.0))
        v = np.append(rng.uniform(-50, 50, 3), w)
        cases.append((v.reshape(4, 1) if k % 3 == 2 else [float(x) for x in v] if k % 3 == 1 else v,))
    cases[-1] = (np.append(rng.uniform(-5, 5, 3), 0.0),)  # a direction: must raise ValueError
    # points with a tiny non-zero w (finite answers: only w == 0 raises), and a second direction, as a list
    for w in (1e-9, -3e-8):
        cases.append((np.append(rng.uniform(-5, 5, 3) * abs(w), w),))
    cases.append(([float(x) for x in rng.uniform(-5, 5, 3)] + [0.0],))
    return cases


def pose_cases(rng, n=8):
    """Random rigid transforms, one given as a nested list (the statement allows it), a pure translation
    and a pure rotation."""
    cases = [(random_pose(rng),) for _ in range(n)]
    cases[1] = (random_pose(rng).tolist(),)
    T = np.eye(4)
    T[:3, 3] = rng.uniform(-100, 100, 3)
    cases[2] = (T,)
    R = np.eye(4)
    R[:3, :3] = random_rotation(rng)
    cases[3] = (R,)
    cases.append((random_pose(rng).tolist(),))     # a second nested list
    return cases


# ----------------------------------------------------------------------------- the wrong versions


@WRONG("translate", "translation in the bottom row")
def translate_bottom_row(dx, dy, dz):
    import numpy as np
    T = np.eye(4)
    T[3, :3] = [dx, dy, dz]
    return T


@WRONG("translate", "translation negated")
def translate_negated(dx, dy, dz):
    import numpy as np
    T = np.eye(4)
    T[:3, 3] = [-dx, -dy, -dz]
    return T


@WRONG("rot_x", "rotation about the wrong axis")
def rot_x_about_z(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


@WRONG("rot_x", "3x3 instead of 4x4")
def rot_x_3x3(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


@WRONG("rot_y", "3x3 instead of 4x4")
def rot_y_3x3(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


@WRONG("rot_z", "cos and sin swapped")
def rot_z_cos_sin_swapped(theta):
    import numpy as np
    s, c = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


@WRONG("rotate_about", "only one translation")
def rotate_about_no_way_back(p, theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    R = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    Tinv = np.eye(4)
    Tinv[:3, 3] = -np.asarray(p, dtype=float)
    return R @ Tinv


@WRONG("to_cartesian", "wrong exception type")
def to_cartesian_zero_division(v):
    import numpy as np
    x, y, z, w = (float(a) for a in np.asarray(v, dtype=float).reshape(4))
    return np.array([x / w, y / w, z / w])      # ZeroDivisionError at w == 0


@WRONG("to_cartesian", "raises for a small non-zero w")
def to_cartesian_tolerance(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    if abs(v[3]) < 1e-6:
        raise ValueError("w is (nearly) zero")
    return v[:3] / v[3]


@WRONG("to_cartesian", "divided by |w|")
def to_cartesian_abs_w(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("w == 0")
    return v[:3] / abs(v[3])


@WRONG("invert_transform", "translation sign")
def invert_no_minus(T):
    import numpy as np
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = T[:3, :3].T @ T[:3, 3]
    return out


@WRONG("invert_transform", "rotation not transposed")
def invert_keeps_rotation(T):
    import numpy as np
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3]
    out[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return out


@WRONG("rot_x", "transposed rotation")
def rot_x_transposed(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1, 0, 0, 0], [0, c, s, 0], [0, -s, c, 0], [0, 0, 0, 1.0]])


@WRONG("rot_x", "degrees")
def rot_x_degrees(theta):
    import numpy as np
    t = np.radians(theta)
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


@WRONG("rot_y", "transposed rotation")
def rot_y_transposed(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0, -s, 0], [0, 1, 0, 0], [s, 0, c, 0], [0, 0, 0, 1.0]])


@WRONG("rot_y", "degrees")
def rot_y_degrees(theta):
    import numpy as np
    t = np.radians(theta)
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


@WRONG("rot_z", "transposed rotation (slides' form)")
def rot_z_slides(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


@WRONG("rot_z", "degrees")
def rot_z_degrees(theta):
    import numpy as np
    t = np.radians(theta)
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


@WRONG("rot_z", "3x3 instead of 4x4")
def rot_z_3x3(theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


@WRONG("rotate_about", "multiplication order reversed")
def rotate_about_reversed(p, theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    R = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    T, Tinv = np.eye(4), np.eye(4)
    T[:3, 3] = p
    Tinv[:3, 3] = -np.asarray(p, dtype=float)
    return Tinv @ R @ T


@WRONG("rotate_about", "rotates about the origin")
def rotate_about_origin(p, theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


@WRONG("rotate_about", "transposed rotation (slides' form)")
def rotate_about_slides(p, theta):
    import numpy as np
    c, s = np.cos(theta), np.sin(theta)
    R = np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    T, Tinv = np.eye(4), np.eye(4)
    T[:3, 3] = p
    Tinv[:3, 3] = -np.asarray(p, dtype=float)
    return T @ R @ Tinv


@WRONG("to_cartesian", "did not divide by w")
def to_cartesian_no_divide(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("w == 0")
    return v[:3]


@WRONG("to_cartesian", "column returned")
def to_cartesian_column(v):
    import numpy as np
    a = np.asarray(v, dtype=float)
    if a.reshape(4)[3] == 0:
        raise ValueError("w == 0")
    return a[:3] / a[3]          # a (4, 1) column stays a (3, 1) column


@WRONG("to_cartesian", "kept w")
def to_cartesian_keeps_w(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("w == 0")
    return v / v[3]


@WRONG("to_cartesian", "no ValueError at w == 0")
def to_cartesian_no_check(v):
    import numpy as np
    v = np.asarray(v, dtype=float).reshape(4)
    with np.errstate(divide="ignore", invalid="ignore"):
        return v[:3] / v[3]


@WRONG("to_cartesian", "list input not accepted")
def to_cartesian_no_asarray(v):
    if v[3] == 0:
        raise ValueError("w == 0")
    return v[:3] / v[3]          # a list cannot be divided; a (4, 1) column stays a column


@WRONG("invert_transform", "transposed the whole matrix")
def invert_transpose_all(T):
    import numpy as np
    return np.asarray(T, dtype=float).T


@WRONG("invert_transform", "translation not rotated")
def invert_keeps_translation(T):
    import numpy as np
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, 3]
    return out


@WRONG("invert_transform", "nested list not accepted")
def invert_array_only(T):
    import numpy as np
    R, t = T[:3, :3], T[:3, 3]   # a nested list cannot be indexed with [:3, :3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ t
    return out


@WRONG("invert_transform", "translation rotated by R")
def invert_unrotated_translation(T):
    import numpy as np
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = T[:3, :3] @ -T[:3, 3]
    return out


# ----------------------------------------------------------------------------- the picture


def draw(name, case):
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
