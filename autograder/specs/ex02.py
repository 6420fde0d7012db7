"""ex02, symbolic transforms with sympy: RotateAbout, the DH matrix and its inverse, the 2-link
FK, the centre of a planar rigid motion.

The contract (the exercise notebook ``solutions/02_symbolic_transforms.ipynb``): each function is
called with sympy symbols (``Symbol`` placeholders, created ``real=True`` in the sandbox) and returns
a sympy Matrix in those symbols:

- ``rotate_about_sym(px, py, theta)``: Translate(p)·RotZ(θ)·Translate(−p), 4x4;
- ``dh_sym(d, theta, r, alpha)``: RotZ(θ)·TransZ(d)·TransX(r)·RotX(α), 4x4;
- ``dh_inverse_sym(d, theta, r, alpha)``: its inverse, 4x4;
- ``fk_2link_sym(theta0, theta1, L1, L2)``: the tip [x, y], 2x1;
- ``rotation_center_sym(dx, dy, theta)``: the fixed point [cx, cy] of Translate(dx, dy, 0)·RotZ(θ), 2x1.

Graded by numeric equivalence: the sandbox substitutes random points (``points_at``) into the
returned expression (``subs``, never ``eval``/``sympify`` of a string) and returns the numbers; the
grader compares them with kinelib's numeric reference at the same points (seeded by the symbols'
names).  The hidden case of each function uses symbols with other names, drawn from the seed, so an
answer built from the notebook's own global symbols instead of the arguments fails there, and the
points change with the seed.  Known mistakes are genuine sympy functions (the tests paste
them into a submission); the grader recognises them by evaluating them at the same points
(``detect``), or by what they raise: ``math.cos`` / ``np.cos`` on a symbol (the hint: use
``sympy.cos``), and symbols left over once the arguments' are substituted (an answer in the
notebook's own symbols).  A wrong answer's feedback shows the values substituted where it differs,
its value there and the reference's (``base.compare_symbolic``).
"""

from __future__ import annotations

import math
import zlib

import numpy as np

from .base import (FLOAT_ON_SYMBOL, Graded, Mistake, Spec, Symbol, compare_symbolic, numeric_function_on_symbol,
                   same_allclose, symbolic_expected_text)

N_POINTS = 6

# ----------------------------------------------------------------------------- points and cases


def _ranges(kind):
    return {"angle": (-math.pi, math.pi), "length": (1.0, 20.0), "offset": (-30.0, 30.0),
            "turn": (0.4, 2.8)}[kind]


def _make_points_at(kinds):
    """``points_at(args)``: N_POINTS dicts {symbol name: value}, seeded by the symbols' names."""
    def points_at(args):
        names = [a.name for a in args]
        rng = np.random.default_rng(zlib.crc32(" ".join(names).encode()))
        points = []
        for _ in range(N_POINTS):
            point = {}
            for name, kind in zip(names, kinds):
                lo, hi = _ranges(kind)
                value = float(rng.uniform(lo, hi))
                if kind == "turn":       # |θ| in [0.4, 2.8], either sign: away from θ = 0
                    value *= float(rng.choice([-1.0, 1.0]))
                point[name] = value
            points.append(point)
        return points
    return points_at


def _cases(*names):
    return [tuple(Symbol(n) for n in names)]


def _values(args, points_at):
    return [[p[a.name] for a in args] for p in points_at(args)]


# ----------------------------------------------------------------------------- references at the points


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


# ----------------------------------------------------------------------------- mistakes, recognised by their values


def _detector(wrong, points_at):
    """``detect``: evaluate the sympy mistake at the case's points and compare with the student's numbers."""
    def detect(args, expected, got):
        import sympy
        symbols = [sympy.Symbol(a.name, real=True) for a in args]
        try:
            value = wrong(*symbols)
            numbers = []
            for point in points_at(args):
                mapping = {s: point[s.name] for s in symbols}
                numbers.append(np.asarray(sympy.Matrix(value).subs(mapping).evalf(), dtype=float))
        except Exception:  # noqa: BLE001 - a mistake that cannot be evaluated matches nothing
            return False
        return same_allclose(np.array(numbers), got)
    return detect


def _float_on_symbol(args, expected, got):
    """``detect``: the answer raised what math.cos / np.cos raise on a sympy symbol."""
    return numeric_function_on_symbol(got)


def _leftover_symbols(args, expected, got):
    """``detect``: symbols left after the arguments' were substituted (an answer in other symbols)."""
    return bool(got.error) and "still contains the symbol" in got.message


def rotate_about_sym_math(px, py, theta):
    import math
    import sympy as sp
    c, s = math.cos(theta), math.sin(theta)
    return sp.Matrix([[c, -s, 0, px - c * px + s * py], [s, c, 0, py - s * px - c * py], [0, 0, 1, 0],
                      [0, 0, 0, 1]])


def rotate_about_sym_globals(px, py, theta):
    import sympy as sp
    px, py, theta = sp.symbols("p_x p_y theta", real=True)   # the notebook's symbols, not the arguments
    c, s = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[c, -s, 0, px - c * px + s * py], [s, c, 0, py - s * px - c * py], [0, 0, 1, 0],
                      [0, 0, 0, 1]])


def dh_sym_math(d, theta, r, alpha):
    import math
    import sympy as sp
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return sp.Matrix([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st], [0, sa, ca, d],
                      [0, 0, 0, 1]])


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


def fk_2link_sym_math(theta0, theta1, L1, L2):
    import math
    import sympy as sp
    return sp.Matrix([L1 * math.cos(theta0) + L2 * math.cos(theta0 + theta1),
                      L1 * math.sin(theta0) + L2 * math.sin(theta0 + theta1)])


def fk_2link_sym_globals(theta0, theta1, L1, L2):
    import sympy as sp
    theta0, theta1, L1, L2 = sp.symbols("theta0 theta1 L1 L2", real=True)   # not the arguments
    return sp.Matrix([L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1),
                      L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1)])


def rotation_center_math(dx, dy, theta):
    import math
    import sympy as sp
    half = 1 / (2 * math.tan(theta / 2))
    return sp.Matrix([dx / 2 - dy * half, dy / 2 + dx * half])


def rotate_about_reversed(px, py, theta):
    import sympy as sp
    T = lambda x, y: sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    R = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                   [0, 0, 0, 1]])
    return T(-px, -py) * R * T(px, py)


def rotate_about_slides(px, py, theta):
    import sympy as sp
    T = lambda x, y: sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    R = sp.Matrix([[sp.cos(theta), sp.sin(theta), 0, 0], [-sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                   [0, 0, 0, 1]])
    return T(px, py) * R * T(-px, -py)


def rotate_about_origin(px, py, theta):
    import sympy as sp
    return sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                      [0, 0, 0, 1]])


def _rz(t):
    import sympy as sp
    return sp.Matrix([[sp.cos(t), -sp.sin(t), 0, 0], [sp.sin(t), sp.cos(t), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def dh_sym_reversed(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha), 0], [0, sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    return Rx * T * Rz


def dh_sym_swapped(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha), 0], [0, sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, d], [0, 1, 0, 0], [0, 0, 1, r], [0, 0, 0, 1]])
    return Rz * T * Rx


def dh_sym_slides(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), sp.sin(theta), 0, 0], [-sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), sp.sin(alpha), 0], [0, -sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    return Rz * T * Rx


def dh_inverse_same_order(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(-theta), -sp.sin(-theta), 0, 0], [sp.sin(-theta), sp.cos(-theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(-alpha), -sp.sin(-alpha), 0], [0, sp.sin(-alpha), sp.cos(-alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, -r], [0, 1, 0, 0], [0, 0, 1, -d], [0, 0, 0, 1]])
    return Rz * T * Rx


def dh_inverse_transposed(d, theta, r, alpha):
    import sympy as sp
    Rz = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0, 0], [sp.sin(theta), sp.cos(theta), 0, 0], [0, 0, 1, 0],
                    [0, 0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha), 0], [0, sp.sin(alpha), sp.cos(alpha), 0],
                    [0, 0, 0, 1]])
    T = sp.Matrix([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    return (Rz * T * Rx).T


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


def fk_2link_sym_absolute(theta0, theta1, L1, L2):
    import sympy as sp
    return sp.Matrix([L1 * sp.cos(theta0) + L2 * sp.cos(theta1), L1 * sp.sin(theta0) + L2 * sp.sin(theta1)])


def fk_2link_sym_swapped(theta0, theta1, L1, L2):
    import sympy as sp
    return sp.Matrix([L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1),
                      L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1)])


def fk_2link_sym_order(theta0, theta1, L1, L2):
    import sympy as sp
    Rz = lambda t: sp.Matrix([[sp.cos(t), -sp.sin(t), 0, 0], [sp.sin(t), sp.cos(t), 0, 0], [0, 0, 1, 0],  # noqa: E731
                              [0, 0, 0, 1]])
    Tx = lambda x: sp.Matrix([[1, 0, 0, x], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    tip = Tx(L2) * Rz(theta1) * Tx(L1) * Rz(theta0) * sp.Matrix([0, 0, 0, 1])
    return sp.Matrix([tip[0], tip[1]])


def fk_2link_sym_homogeneous(theta0, theta1, L1, L2):
    import sympy as sp
    Rz = lambda t: sp.Matrix([[sp.cos(t), -sp.sin(t), 0, 0], [sp.sin(t), sp.cos(t), 0, 0], [0, 0, 1, 0],  # noqa: E731
                              [0, 0, 0, 1]])
    Tx = lambda x: sp.Matrix([[1, 0, 0, x], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])  # noqa: E731
    return Rz(theta0) * Tx(L1) * Rz(theta1) * Tx(L2) * sp.Matrix([0, 0, 0, 1])


def rotation_center_slides(dx, dy, theta):
    import sympy as sp
    cx, cy = sp.symbols("c_x c_y", real=True)
    M = sp.Matrix([[sp.cos(theta), sp.sin(theta), dx], [-sp.sin(theta), sp.cos(theta), dy], [0, 0, 1]])
    moved = M * sp.Matrix([cx, cy, 1])
    sol = sp.solve([moved[0] - cx, moved[1] - cy], [cx, cy], dict=True)[0]
    return sp.Matrix([sol[cx], sol[cy]])


def rotation_center_order(dx, dy, theta):
    import sympy as sp
    cx, cy = sp.symbols("c_x c_y", real=True)
    R = sp.Matrix([[sp.cos(theta), -sp.sin(theta), 0], [sp.sin(theta), sp.cos(theta), 0], [0, 0, 1]])
    T = sp.Matrix([[1, 0, dx], [0, 1, dy], [0, 0, 1]])
    moved = R * T * sp.Matrix([cx, cy, 1])
    sol = sp.solve([moved[0] - cx, moved[1] - cy], [cx, cy], dict=True)[0]
    return sp.Matrix([sol[cx], sol[cy]])


def rotation_center_half(dx, dy, theta):
    import sympy as sp
    return sp.Matrix([dx / 2, dy / 2])


# ----------------------------------------------------------------------------- the spec


def _graded(name, points, compare_with, names, kinds, hidden_names, numeric, mistakes, off_limits=(),
            forbidden_calls=None):
    points_at = _make_points_at(kinds)
    return Graded(
        name=name, points=points, compare_with=compare_with,
        expected=_expected(numeric, points_at),
        generate=lambda rng: _cases(*(f"{n}_{int(rng.integers(100, 1000))}" for n in hidden_names)),
        public=_cases(*names),
        compare=compare_symbolic(points_at), expected_text=symbolic_expected_text(points_at),
        mistakes=[Mistake(m[0], m[1], m[2], detect=m[3] if len(m) > 3 else _detector(m[2], points_at))
                  for m in mistakes],
        points_at=points_at,
        off_limits=off_limits,
        forbidden_calls=forbidden_calls or {},
    )


_ORDER = "the multiplication order is reversed (with column vectors the matrix applied first stands on the right)"
_SLIDES = "your rotation is the transpose of the active one (the slides' form): RotZ(θ) has −sin θ top right"

SPEC = Spec(
    exercise="ex02",
    title="Symbolic transforms with sympy",
    version="5",
    functions=[
        _graded("rotate_about_sym", 2, "kinelib.rotate_about", ("p_x", "p_y", "theta"),
                ("offset", "offset", "angle"), ("a", "b", "phi"), _rotate_about_at,
                [("multiplication order reversed", _ORDER + ": Translate(p)·RotZ(θ)·Translate(−p)",
                  rotate_about_reversed),
                 ("transposed rotation (slides' form)", _SLIDES, rotate_about_slides),
                 ("rotates about the origin", "this rotates about the origin: move p to the origin first "
                  "and back afterwards", rotate_about_origin),
                 ("math.cos on a symbol", FLOAT_ON_SYMBOL, rotate_about_sym_math, _float_on_symbol),
                 ("other symbols than the arguments", "your answer is built from the notebook's own symbols, not from the function's arguments: the grader calls it with other symbols too; use the arguments", rotate_about_sym_globals, _leftover_symbols)]),
        _graded("dh_sym", 2, "kinelib.dh_matrix", ("d", "theta", "r", "alpha"),
                ("offset", "angle", "offset", "angle"), ("u", "v", "w", "s"), _dh_at,
                [("multiplication order reversed", _ORDER + ": RotZ(θ)·TransZ(d)·TransX(r)·RotX(α) (the "
                  "slides' RotX(α)·Translate(r,0,d)·RotZ(θ) is cozmo-tools' dh_matrix, which it calls with "
                  "negated parameters: the inverse, parent into joint)", dh_sym_reversed),
                 ("d and r swapped", "d moves along the previous z axis, r along the new x axis",
                  dh_sym_swapped),
                 ("transposed rotations (slides' form)", _SLIDES, dh_sym_slides),
                 ("math.cos on a symbol", FLOAT_ON_SYMBOL, dh_sym_math, _float_on_symbol)]),
        _graded("dh_inverse_sym", 3, None, ("d", "theta", "r", "alpha"),
                ("offset", "angle", "offset", "angle"), ("u", "v", "w", "s"), _dh_inverse_at,
                [("inverses in the same order", "(ABCD)⁻¹ = D⁻¹C⁻¹B⁻¹A⁻¹: the inverses of the factors "
                  "come in the reverse order, RotX(−α)·TransX(−r)·TransZ(−d)·RotZ(−θ)", dh_inverse_same_order),
                 ("transposed the whole matrix", "transposing the whole matrix does not invert the "
                  "translation: only the rotation block is orthonormal", dh_inverse_transposed),
                 ("translation not rotated", "the inverse translation is −Rᵀ·t, not −t",
                  dh_inverse_translation_negated),
                 ("np.cos on a symbol", FLOAT_ON_SYMBOL, dh_inverse_sym_numpy, _float_on_symbol)],
                off_limits=("kinelib.invert_transform", "kinelib.dh_matrix"),
                forbidden_calls={f"sympy.matrices.matrixbase.MatrixBase.{name}":
                                 "a general inverse works but teaches nothing: use the structure of a rigid "
                                 "transform, [[Rᵀ, −Rᵀ·t], [0, 1]]"
                                 for name in ("inv", "inverse_ADJ", "inverse_LU", "inverse_GE", "inverse_CH",
                                              "inverse_LDL", "inverse_QR", "inverse_BLOCK")}),
        _graded("fk_2link_sym", 2, None, ("theta0", "theta1", "L1", "L2"),
                ("angle", "angle", "length", "length"), ("a0", "a1", "l1", "l2"), _fk_at,
                [("second angle absolute", "θ1 is measured from the first link: the second link points "
                  "at θ0 + θ1", fk_2link_sym_absolute),
                 ("sin and cos swapped", "x uses cos and y uses sin", fk_2link_sym_swapped),
                 ("multiplication order reversed", _ORDER + ": RotZ(θ0)·Translate(L1)·RotZ(θ1)·"
                  "Translate(L2) applied to the origin", fk_2link_sym_order),
                 ("homogeneous tip returned", "you returned the homogeneous tip [x, y, 0, 1]: return only "
                  "its first two entries, as the 2×1 Matrix [x, y]", fk_2link_sym_homogeneous),
                 ("math.cos on a symbol", FLOAT_ON_SYMBOL, fk_2link_sym_math, _float_on_symbol),
                 ("other symbols than the arguments", "your answer is built from the notebook's own symbols, not from the function's arguments: the grader calls it with other symbols too; use the arguments", fk_2link_sym_globals, _leftover_symbols)],
                off_limits=("kinelib.robots.planar_arm",)),
        _graded("rotation_center_sym", 3, None, ("dx", "dy", "theta"),
                ("offset", "offset", "turn"), ("m", "n", "t"), _center_at,
                [("transposed rotation (slides' form)", _SLIDES, rotation_center_slides),
                 ("multiplication order reversed", _ORDER + ": M = Translate(d)·RotZ(θ) rotates first",
                  rotation_center_order),
                 ("half the translation", "the centre is not d/2: solve M·c = c", rotation_center_half),
                 ("math.cos on a symbol", FLOAT_ON_SYMBOL, rotation_center_math, _float_on_symbol)],
                off_limits=("kinelib.rotate_about",)),
    ],
)
