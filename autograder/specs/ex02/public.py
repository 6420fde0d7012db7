"""ex02's public part: the public cases, the points the answers are evaluated at, the judges and
the hints (what a student may read).

It ships in the student edition as it is.  The wrong versions the hints describe are in
``answers.py``, bound to them by name (``base.join_mistakes``); a symbolic mistake is recognised
by its numbers at the case's points (:func:`matches_numbers`), or by what it raises.
"""

from __future__ import annotations

import math
import zlib

import numpy as np

from ..base import FLOAT_ON_SYMBOL, Symbol, compare_symbolic, general_inverses, numeric_function_on_symbol, \
    same_allclose, symbolic_expected_text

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


def symbols_case(*names):
    """The one case of a symbolic function: its arguments as :class:`Symbol` placeholders of these names."""
    return [tuple(Symbol(n) for n in names)]


#: Where each function's answer is evaluated: the kind of each argument.
POINTS_AT = {
    "rotate_about_sym": _make_points_at(("offset", "offset", "angle")),
    "dh_sym": _make_points_at(("offset", "angle", "offset", "angle")),
    "dh_inverse_sym": _make_points_at(("offset", "angle", "offset", "angle")),
    "fk_2link_sym": _make_points_at(("angle", "angle", "length", "length")),
    "rotation_center_sym": _make_points_at(("offset", "offset", "turn")),
}

PUBLIC = {
    "rotate_about_sym": symbols_case("p_x", "p_y", "theta"),
    "dh_sym": symbols_case("d", "theta", "r", "alpha"),
    "dh_inverse_sym": symbols_case("d", "theta", "r", "alpha"),
    "fk_2link_sym": symbols_case("theta0", "theta1", "L1", "L2"),
    "rotation_center_sym": symbols_case("dx", "dy", "theta"),
}

# ----------------------------------------------------------------------------- judges

COMPARE = {name: compare_symbolic(points_at) for name, points_at in POINTS_AT.items()}
EXPECTED_TEXT = {name: symbolic_expected_text(points_at) for name, points_at in POINTS_AT.items()}

#: dh_inverse_sym uses the structure of a rigid transform: every general inverse is ruled out
#: (``base.GENERAL_INVERSES``: sympy's inverses and solvers, numpy's and scipy's).
GENERAL_INVERSES = general_inverses("a general inverse works but teaches nothing: use the structure of a rigid "
                                    "transform, [[Rᵀ, −Rᵀ·t], [0, 1]]")

# ----------------------------------------------------------------------------- detectors


def matches_numbers(numbers):
    """``detect`` of a mistake known by its numbers: ``numbers(*args)``, the wrong version at the case's points."""
    def detect(args, expected, got):
        try:
            value = numbers(*args)
        except Exception:  # noqa: BLE001 - a mistake that cannot be evaluated matches nothing
            return False
        return same_allclose(np.asarray(value), got)
    return detect


def _float_on_symbol(args, expected, got):
    """``detect``: the answer raised what math.cos / np.cos raise on a sympy symbol."""
    return numeric_function_on_symbol(got)


def _leftover_symbols(args, expected, got):
    """``detect``: symbols left after the arguments' were substituted (an answer in other symbols)."""
    return bool(got.error) and "still contains the symbol" in got.message


# ----------------------------------------------------------------------------- the hints, in the order they are tried

_ORDER = "the multiplication order is reversed (with column vectors the matrix applied first stands on the right)"
_SLIDES = "your rotation is the transpose of the active one (the slides' form): RotZ(θ) has −sin θ top right"
_GLOBALS = ("your answer is built from the notebook's own symbols, not from the function's arguments: the grader "
            "calls it with other symbols too; use the arguments")

HINTS = {
    "rotate_about_sym": [
        ("multiplication order reversed", _ORDER + ": Translate(p)·RotZ(θ)·Translate(−p)"),
        ("transposed rotation (slides' form)", _SLIDES),
        ("rotates about the origin", "this rotates about the origin: move p to the origin first "
         "and back afterwards"),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
        ("other symbols than the arguments", _GLOBALS, _leftover_symbols),
    ],
    "dh_sym": [
        ("multiplication order reversed", _ORDER + ": RotZ(θ)·TransZ(d)·TransX(r)·RotX(α) (the "
         "slides' RotX(α)·Translate(r,0,d)·RotZ(θ) is cozmo-tools' dh_matrix, which it calls with "
         "negated parameters: the inverse, parent into joint)"),
        ("d and r swapped", "d moves along the previous z axis, r along the new x axis"),
        ("transposed rotations (slides' form)", _SLIDES),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
    ],
    "dh_inverse_sym": [
        ("inverses in the same order", "(ABCD)⁻¹ = D⁻¹C⁻¹B⁻¹A⁻¹: the inverses of the factors "
         "come in the reverse order, RotX(−α)·TransX(−r)·TransZ(−d)·RotZ(−θ)"),
        ("transposed the whole matrix", "transposing the whole matrix does not invert the "
         "translation: only the rotation block is orthonormal"),
        ("translation not rotated", "the inverse translation is −Rᵀ·t, not −t"),
        ("np.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
    ],
    "fk_2link_sym": [
        ("second angle absolute", "θ1 is measured from the first link: the second link points "
         "at θ0 + θ1"),
        ("sin and cos swapped", "x uses cos and y uses sin"),
        ("multiplication order reversed", _ORDER + ": RotZ(θ0)·Translate(L1)·RotZ(θ1)·"
         "Translate(L2) applied to the origin"),
        ("homogeneous tip returned", "you returned the homogeneous tip [x, y, 0, 1]: return only "
         "its first two entries, as the 2×1 Matrix [x, y]"),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
        ("other symbols than the arguments", _GLOBALS, _leftover_symbols),
    ],
    "rotation_center_sym": [
        ("transposed rotation (slides' form)", _SLIDES),
        ("multiplication order reversed", _ORDER + ": M = Translate(d)·RotZ(θ) rotates first"),
        ("half the translation", "the centre is not d/2: solve M·c = c"),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
    ],
}
