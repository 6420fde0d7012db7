"""ex02's answers: the hidden cases, the numeric references at the points and the wrong versions
(what only the grader knows).

The student edition ships another ``answers.py`` in its place, with the values of these on the
public cases recorded (``tools/release.py``).  The expected value of a case is kinelib's numeric
reference (or the task's formula) at each of the case's points (``public.POINTS_AT``).  Every wrong
version is a genuine sympy function, one slip from the answer, registered under its graded
function and its mistake's name (the hint is in ``public.py``) as its numbers at the case's points
(``WrongVersions(points_at=...)``); it is self-contained within this file (sympy imported inside),
so that the tests paste it into a submission (``base.wrong_source``).  The hidden cases of each
function use symbols with other names, drawn from the seed.
"""

from __future__ import annotations

import math

import numpy as np

from ..base import WrongVersions
from . import public

WRONG = WrongVersions(points_at=public.POINTS_AT)

# ----------------------------------------------------------------------------- the hidden cases


N_HIDDEN = 3


def _hidden(*names):
    """The generator of a function's hidden cases: N_HIDDEN sets of its symbols renamed ``name_NNN``, NNN drawn
    from the seed (the first set as before; each set is evaluated at its own points, so every rule the points
    show is shown by every hidden case)."""
    def generate(rng):
        cases = []
        for _ in range(N_HIDDEN):
            cases += public.symbols_case(*(f"{n}_{int(rng.integers(100, 1000))}" for n in names))
        return cases
    return generate


hidden_rotate_about_sym = _hidden("a", "b", "phi")
hidden_dh_sym = _hidden("u", "v", "w", "s")
hidden_dh_inverse_sym = _hidden("u", "v", "w", "s")
hidden_fk_2link_sym = _hidden("a0", "a1", "l1", "l2")
hidden_rotation_center_sym = _hidden("m", "n", "t")

# ----------------------------------------------------------------------------- references at the points


def _values(args, points_at):
    return [[p[a.name] for a in args] for p in points_at(args)]


def _kl():
    import kinelib
    return kinelib


def _rotate_about_at(px, py, theta):
    return _kl().rotate_about((px, py, 0.0), theta)


def _dh_at(d, theta, r, alpha):
    return _kl().dh_matrix(d, theta, r, alpha)


def _dh_inverse_at(d, theta, r, alpha):
    kl = _kl()
    return kl.invert_transform(kl.dh_matrix(d, theta, r, alpha))


def _fk_at(t0, t1, L1, L2):
    return np.array([[L1 * math.cos(t0) + L2 * math.cos(t0 + t1)], [L1 * math.sin(t0) + L2 * math.sin(t0 + t1)]])


def _center_at(dx, dy, theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.linalg.solve(np.array([[1 - c, s], [-s, 1 - c]]), [dx, dy]).reshape(2, 1)


def _expected(numeric, points_at):
    def expected(*args):
        return np.array([numeric(*v) for v in _values(args, points_at)], dtype=float)
    return expected


expected_rotate_about_sym = _expected(_rotate_about_at, public.POINTS_AT["rotate_about_sym"])
expected_dh_sym = _expected(_dh_at, public.POINTS_AT["dh_sym"])
expected_dh_inverse_sym = _expected(_dh_inverse_at, public.POINTS_AT["dh_inverse_sym"])
expected_fk_2link_sym = _expected(_fk_at, public.POINTS_AT["fk_2link_sym"])
expected_rotation_center_sym = _expected(_center_at, public.POINTS_AT["rotation_center_sym"])

# ----------------------------------------------------------------------------- the wrong versions


@WRONG("rotate_about_sym", "math.cos on a symbol")
def rotate_about_sym_math(px, py, theta):
    import math
    import sympy as sp
    c, s = math.cos(theta), math.sin(theta)
    return sp.Matrix([[c, -s, 0, px - c * px + s * py], [s, c, 0, py - s * px - c * py], [0, 0, 1, 0],
                      [0, 0, 0, 1]])


@WRONG("rotate_about_sym", "other symbols than the arguments")
def rotate_about_sym_globals(px, py, theta):
    import sympy as sp
    px, py, theta = sp.symbols("p_x p_y theta", real=True)   # the notebook's symbols, not the arguments
    c, s = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[c, -s, 0, px - c * px + s * py], [s, c, 0, py - s * px - c * py], [0, 0, 1, 0],
                      [0, 0, 0, 1]])


@WRONG("dh_sym", "math.cos on a symbol")
def dh_sym_math(d, theta, r, alpha):
    import math
    import sympy as sp
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return sp.Matrix([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st], [0, sa, ca, d],
                      [0, 0, 0, 1]])


@WRONG("dh_inverse_sym", "np.cos on a symbol")
def dh_inverse_sym_numpy(d, theta, r, alpha):
    import numpy as np
    import sympy as sp
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    R = sp.Matrix([[ct, -st * ca, st * sa], [st, ct * ca, -ct * sa], [0, sa, ca]])
    t = sp.Matrix([r * ct, r * st, d])
    out = sp.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T * t
    return out


@WRONG("fk_2link_sym", "math.cos on a symbol")
def fk_2link_sym_math(theta0, theta1, L1, L2):
    import math
    import sympy as sp
    return sp.Matrix([L1 * math.cos(theta0) + L2 * math.cos(theta0 + theta1),
                      L1 * math.sin(theta0) + L2 * math.sin(theta0 + theta1)])


@WRONG("fk_2link_sym", "other symbols than the arguments")
def fk_2link_sym_globals(theta0, theta1, L1, L2):
    import sympy as sp
    theta0, theta1, L1, L2 = sp.symbols("theta0 theta1 L1 L2", real=True)   # not the arguments
    return sp.Matrix([L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1),
                      L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1)])


@WRONG("rotation_center_sym", "math.cos on a symbol")
def rotation_center_math(dx, dy, theta):
    import math
    import sympy as sp
    half = 1 / (2 * math.tan(theta / 2))
    return sp.Matrix([dx / 2 - dy * half, dy / 2 + dx * half])


@WRONG("rotate_about_sym", "multiplication order reversed")
def rotate_about_reversed(px, py, theta):
    import sympy as sp
    T = lambda x, y: sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    R = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                   [0, 0, 0, 1]])
    return T(-px, -py) * R * T(px, py)


@WRONG("rotate_about_sym", "transposed rotation (slides' form)")
def rotate_about_slides(px, py, theta):
    import sympy as sp
    T = lambda x, y: sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    R = sp.Matrix([[sp.cos(theta), sp.sin(theta), 0, 0], [-sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                   [0, 0, 0, 1]])
    return T(px, py) * R * T(-px, -py)


@WRONG("rotate_about_sym", "rotates about the origin")
def rotate_about_origin(px, py, theta):
    import sympy as sp
    return sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                      [0, 0, 0, 1]])




@WRONG("dh_sym", "multiplication order reversed")
def dh_sym_reversed(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha), 0], [0, sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    return Rx * T * Rz


@WRONG("dh_sym", "d and r swapped")
def dh_sym_swapped(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha), 0], [0, sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, d], [0, 1, 0, 0], [0, 0, 1, r], [0, 0, 0, 1]])
    return Rz * T * Rx


@WRONG("dh_sym", "transposed rotations (slides' form)")
def dh_sym_slides(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), sp.sin(theta), 0, 0], [-sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), sp.sin(alpha), 0], [0, -sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    return Rz * T * Rx


@WRONG("dh_inverse_sym", "inverses in the same order")
def dh_inverse_same_order(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(-theta), -sp.sin(-theta), 0, 0], [sp.sin(-theta), sp.cos(-theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(-alpha), -sp.sin(-alpha), 0], [0, sp.sin(-alpha), sp.cos(-alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, -r], [0, 1, 0, 0], [0, 0, 1, -d], [0, 0, 0, 1]])
    return Rz * T * Rx


@WRONG("dh_inverse_sym", "transposed the whole matrix")
def dh_inverse_transposed(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha), 0], [0, sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    return (Rz * T * Rx).T


@WRONG("dh_inverse_sym", "translation not rotated")
def dh_inverse_translation_negated(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha), 0], [0, sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    M = Rz * T * Rx
    out = sp.eye(4)
    out[:3, :3] = M[:3, :3].T
    out[:3, 3] = -M[:3, 3]
    return out


@WRONG("fk_2link_sym", "second angle absolute")
def fk_2link_sym_absolute(theta0, theta1, L1, L2):
    import sympy as sp
    return sp.Matrix([L1 * sp.cos(theta0) + L2 * sp.cos(theta1), L1 * sp.sin(theta0) + L2 * sp.sin(theta1)])


@WRONG("fk_2link_sym", "sin and cos swapped")
def fk_2link_sym_swapped(theta0, theta1, L1, L2):
    import sympy as sp
    return sp.Matrix([L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1),
                      L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1)])


@WRONG("fk_2link_sym", "multiplication order reversed")
def fk_2link_sym_order(theta0, theta1, L1, L2):
    import sympy as sp
    Rz = lambda t: sp.Matrix([[sp.cos(t), -sp.sin(t), 0, 0], [sp.sin(t), sp.cos(t), 0, 0], [0, 0, 1, 0],  # noqa: E731
                              [0, 0, 0, 1]])
    Tx = lambda x: sp.Matrix([[1, 0, 0, x], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    tip = Tx(L2) * Rz(theta1) * Tx(L1) * Rz(theta0) * sp.Matrix([0, 0, 0, 1])
    return sp.Matrix([tip[0], tip[1]])


@WRONG("fk_2link_sym", "homogeneous tip returned")
def fk_2link_sym_homogeneous(theta0, theta1, L1, L2):
    import sympy as sp
    Rz = lambda t: sp.Matrix([[sp.cos(t), -sp.sin(t), 0, 0], [sp.sin(t), sp.cos(t), 0, 0], [0, 0, 1, 0],  # noqa: E731
                              [0, 0, 0, 1]])
    Tx = lambda x: sp.Matrix([[1, 0, 0, x], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    return Rz(theta0) * Tx(L1) * Rz(theta1) * Tx(L2) * sp.Matrix([0, 0, 0, 1])


@WRONG("rotation_center_sym", "multiplication order reversed")
def rotation_center_order(dx, dy, theta):
    import sympy as sp
    cx, cy = sp.symbols("c_x c_y", real=True)
    R = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0], [sp.sin(theta), sp.cos(theta), 0], [0, 0, 1]])
    T = sp.Matrix([[1, 0, dx], [0, 1, dy], [0, 0, 1]])
    moved = R * T * sp.Matrix([cx, cy, 1])
    sol = sp.solve([moved[0] - cx, moved[1] - cy], [cx, cy], dict=True)[0]
    return sp.Matrix([sol[cx], sol[cy]])


@WRONG("rotation_center_sym", "half the translation")
def rotation_center_half(dx, dy, theta):
    import sympy as sp
    return sp.Matrix([dx / 2, dy / 2])


@WRONG("rotate_about_sym", "px and py swapped")
def rotate_about_swapped(px, py, theta):
    import sympy as sp
    T = lambda x, y: sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    R = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                   [0, 0, 0, 1]])
    return T(py, px) * R * T(-py, -px)


def _rz(t, sign=1):
    import sympy as sp
    return sp.Matrix([[sp.cos(t), -sign * sp.sin(t), 0, 0], [sign * sp.sin(t), sp.cos(t), 0, 0], [0, 0, 1, 0],
                      [0, 0, 0, 1]])


def _rx(t, sign=1):
    import sympy as sp
    return sp.Matrix([[1, 0, 0, 0], [0, sp.cos(t), -sign * sp.sin(t), 0], [0, sign * sp.sin(t), sp.cos(t), 0],
                      [0, 0, 0, 1]])


def _tr(x, y, z):
    import sympy as sp
    return sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]])


@WRONG("dh_sym", "transposed RotZ (slides' form)")
def dh_sym_slides_rot_z(d, theta, r, alpha):
    return _rz(theta, -1) * _tr(0, 0, d) * _tr(r, 0, 0) * _rx(alpha)


@WRONG("dh_sym", "transposed RotX")
def dh_sym_transposed_rot_x(d, theta, r, alpha):
    return _rz(theta) * _tr(0, 0, d) * _tr(r, 0, 0) * _rx(alpha, -1)


@WRONG("dh_sym", "θ and α swapped")
def dh_sym_angles_swapped(d, theta, r, alpha):
    return _rz(alpha) * _tr(0, 0, d) * _tr(r, 0, 0) * _rx(theta)


@WRONG("dh_sym", "other symbols than the arguments")
def dh_sym_globals(d, theta, r, alpha):
    import sympy as sp
    d, theta, r, alpha = sp.symbols("d theta r alpha", real=True)   # the notebook's symbols, not the arguments
    return _rz(theta) * _tr(0, 0, d) * _tr(r, 0, 0) * _rx(alpha)


@WRONG("dh_inverse_sym", "factors not inverted")
def dh_inverse_not_inverted(d, theta, r, alpha):
    return _rx(alpha) * _tr(r, 0, 0) * _tr(0, 0, d) * _rz(theta)


@WRONG("dh_inverse_sym", "rotations not inverted")
def dh_inverse_rotations_kept(d, theta, r, alpha):
    return _rx(alpha) * _tr(-r, 0, 0) * _tr(0, 0, -d) * _rz(theta)


@WRONG("dh_inverse_sym", "other symbols than the arguments")
def dh_inverse_globals(d, theta, r, alpha):
    import sympy as sp
    d, theta, r, alpha = sp.symbols("d theta r alpha", real=True)   # the notebook's symbols, not the arguments
    return _rx(-alpha) * _tr(-r, 0, 0) * _tr(0, 0, -d) * _rz(-theta)


@WRONG("fk_2link_sym", "translation before rotation")
def fk_2link_sym_translation_first(theta0, theta1, L1, L2):
    import sympy as sp
    tip = _tr(L1, 0, 0) * _rz(theta0) * _tr(L2, 0, 0) * _rz(theta1) * sp.Matrix([0, 0, 0, 1])
    return sp.Matrix([tip[0], tip[1]])


@WRONG("fk_2link_sym", "row instead of column")
def fk_2link_sym_row(theta0, theta1, L1, L2):
    import sympy as sp
    return sp.Matrix([[L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1),
                       L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1)]])


@WRONG("rotation_center_sym", "cotangent sign")
def rotation_center_cot_sign(dx, dy, theta):
    import sympy as sp
    k = sp.cot(theta / 2)
    return sp.Matrix([(dx + dy * k) / 2, (dy - dx * k) / 2])


@WRONG("rotation_center_sym", "factor 1/2 left out")
def rotation_center_no_half(dx, dy, theta):
    import sympy as sp
    k = sp.cot(theta / 2)
    return sp.Matrix([dx - dy * k, dy + dx * k])


@WRONG("rotation_center_sym", "tan for cot")
def rotation_center_tan(dx, dy, theta):
    import sympy as sp
    k = sp.tan(theta / 2)
    return sp.Matrix([(dx - dy * k) / 2, (dy + dx * k) / 2])


@WRONG("rotation_center_sym", "other symbols than the arguments")
def rotation_center_globals(dx, dy, theta):
    import sympy as sp
    dx, dy, theta = sp.symbols("dx dy theta", real=True)   # the notebook's symbols, not the arguments
    k = sp.cot(theta / 2)
    return sp.Matrix([(dx - dy * k) / 2, (dy + dx * k) / 2])


@WRONG("rotation_center_sym", "row instead of column")
def rotation_center_row(dx, dy, theta):
    import sympy as sp
    k = sp.cot(theta / 2)
    return sp.Matrix([[(dx - dy * k) / 2, (dy + dx * k) / 2]])
