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

from ..base import FLOAT_ON_SYMBOL, Outcome, Raised, Symbol, compare_symbolic, general_inverses, \
    numeric_function_on_symbol, same_allclose, short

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
    """One case of a symbolic function: its arguments as :class:`Symbol` placeholders of these names."""
    return [tuple(Symbol(n) for n in names)]


#: Where each function's answer is evaluated: the kind of each argument.
POINTS_AT = {
    "rotate_about_sym": _make_points_at(("offset", "offset", "angle")),
    "dh_sym": _make_points_at(("offset", "angle", "offset", "angle")),
    "dh_inverse_sym": _make_points_at(("offset", "angle", "offset", "angle")),
    "fk_2link_sym": _make_points_at(("angle", "angle", "length", "length")),
    "rotation_center_sym": _make_points_at(("offset", "offset", "turn")),
}

#: Two public cases per function: the notebook's own symbols, and symbols of other names (the rule "build the
#: answer from the arguments" has a public case too: an answer in the notebook's symbols fails the second).
PUBLIC = {
    "rotate_about_sym": symbols_case("p_x", "p_y", "theta") + symbols_case("q_x", "q_y", "phi"),
    "dh_sym": symbols_case("d", "theta", "r", "alpha") + symbols_case("d_1", "theta_1", "r_1", "alpha_1"),
    "dh_inverse_sym": symbols_case("d", "theta", "r", "alpha") + symbols_case("d_1", "theta_1", "r_1", "alpha_1"),
    "fk_2link_sym": symbols_case("theta0", "theta1", "L1", "L2") + symbols_case("q0", "q1", "a1", "a2"),
    "rotation_center_sym": symbols_case("dx", "dy", "theta") + symbols_case("u", "v", "phi"),
}

#: The shape of the answer at each point, as the task states it (a 2x1 column for the two points' functions).
SHAPES = {"rotate_about_sym": (4, 4), "dh_sym": (4, 4), "dh_inverse_sym": (4, 4), "fk_2link_sym": (2, 1),
          "rotation_center_sym": (2, 1)}

# ----------------------------------------------------------------------------- judges



def _with_shape(compare, shape):
    """``compare`` after the shape the task states, at every point (a 1x2 row is not the 2x1 column asked for)."""
    def judge(args, expected, got):
        arr = got.array
        if (not isinstance(expected, Raised) and arr is not None and arr.ndim == 3
                and arr.shape[1:] != shape and arr.shape[1:] == shape[::-1]):
            return Outcome(False, f"a {arr.shape[1]}x{arr.shape[2]} Matrix at each point: the task asks for a "
                                  f"{shape[0]}x{shape[1]} one")
        return compare(args, expected, got)
    return judge


def _all_points_text(args, expected) -> str:
    """The feedback's "expected:" line: the right values at every point, as "received:" shows the answer's."""
    return short(np.asarray(expected, dtype=float))


COMPARE = {name: _with_shape(compare_symbolic(points_at), SHAPES[name]) for name, points_at in POINTS_AT.items()}
EXPECTED_TEXT = {name: _all_points_text for name in POINTS_AT}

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


def _transposed_shape(args, expected, got):
    """``detect``: the answer is the transpose of the shape asked for at every point (a 1x2 row for a 2x1 column)."""
    exp, arr = np.asarray(expected, dtype=float), got.array
    return (arr is not None and exp.ndim == 3 and arr.ndim == 3 and arr.shape[0] == exp.shape[0]
            and exp.shape[1:] != exp.shape[1:][::-1] and arr.shape[1:] == exp.shape[1:][::-1])


def _tip_with_more_entries(args, expected, got):
    """``detect``: a column longer than [x, y] at every point ([x, y, 0] or [x, y, 0, 1]) starting with the tip."""
    exp, arr = np.asarray(expected, dtype=float), got.array
    return (arr is not None and arr.ndim == 3 and arr.shape[0] == exp.shape[0] and arr.shape[2] == 1
            and arr.shape[1] in (3, 4) and bool(np.allclose(arr[:, :2], exp, atol=1e-6, rtol=1e-6)))


def _leftover_symbols(args, expected, got):
    """``detect``: symbols left after the arguments' were substituted (an answer in other symbols)."""
    return bool(got.error) and "still contains the symbol" in got.message


# ----------------------------------------------------------------------------- the hints, in the order they are tried

_ORDER = "the multiplication order is reversed (with column vectors the matrix applied first stands on the right)"
_SLIDES = "your rotation is the transpose of the active one (the slides' form): RotZ(θ) has −sin θ top right"
_ROW = ("a 1x2 row Matrix: the task asks for the 2x1 column [x, y] (sp.Matrix([x, y]), or a list of the two "
        "expressions)")
_GLOBALS = ("your answer is built from the notebook's own symbols, not from the function's arguments: the grader "
            "calls it with other symbols too; use the arguments")

HINTS = {
    "rotate_about_sym": [
        ("multiplication order reversed", _ORDER + ": Translate(p)·RotZ(θ)·Translate(−p)"),
        ("transposed rotation (slides' form)", _SLIDES),
        ("rotates about the origin", "this rotates about the origin: move p to the origin first "
         "and back afterwards"),
        ("px and py swapped", "p = (px, py): px moves along x and py along y, you swapped them"),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
        ("other symbols than the arguments", _GLOBALS, _leftover_symbols),
    ],
    "dh_sym": [
        ("multiplication order reversed", _ORDER + ": RotZ(θ)·TransZ(d)·TransX(r)·RotX(α) (the "
         "slides' RotX(α)·Translate(r,0,d)·RotZ(θ) is cozmo-tools' dh_matrix, which it calls with "
         "negated parameters: the inverse, parent into joint)"),
        ("d and r swapped", "d moves along the previous z axis, r along the new x axis"),
        ("transposed rotations (slides' form)", _SLIDES + ", and RotX(α) has −sin α in its second row"),
        ("transposed RotZ (slides' form)", _SLIDES + " (your RotX is right)"),
        ("transposed RotX", "your RotX(α) is transposed: the active RotX(α) has −sin α in its second row, "
         "[[1, 0, 0], [0, cos α, −sin α], [0, sin α, cos α]] (your RotZ is right)"),
        ("θ and α swapped", "θ turns about z (RotZ(θ), first) and α about x (RotX(α), last): you swapped them"),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
        ("other symbols than the arguments", _GLOBALS, _leftover_symbols),
    ],
    "dh_inverse_sym": [
        ("inverses in the same order", "(ABCD)⁻¹ = D⁻¹C⁻¹B⁻¹A⁻¹: the inverses of the factors "
         "come in the reverse order, RotX(−α)·TransX(−r)·TransZ(−d)·RotZ(−θ)"),
        ("transposed the whole matrix", "transposing the whole matrix does not invert the "
         "translation: only the rotation block is orthonormal"),
        ("translation not rotated", "the inverse translation is −Rᵀ·t, not −t"),
        ("factors not inverted", "you reversed the order but kept the factors themselves: each must be "
         "inverted too, RotX(−α)·TransX(−r)·TransZ(−d)·RotZ(−θ)"),
        ("rotations not inverted", "the translations are inverted but the rotations are not: RotX(α)⁻¹ = "
         "RotX(−α) and RotZ(θ)⁻¹ = RotZ(−θ)"),
        ("np.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
        ("other symbols than the arguments", _GLOBALS, _leftover_symbols),
    ],
    "fk_2link_sym": [
        ("second angle absolute", "θ1 is measured from the first link: the second link points "
         "at θ0 + θ1"),
        ("sin and cos swapped", "x uses cos and y uses sin"),
        ("multiplication order reversed", _ORDER + ": RotZ(θ0)·Translate(L1)·RotZ(θ1)·"
         "Translate(L2) applied to the origin"),
        ("translation before rotation", "each link turns first and then moves along its own x: "
         "RotZ(θ0)·Translate(L1)·RotZ(θ1)·Translate(L2), not Translate(L1)·RotZ(θ0)·…"),
        ("homogeneous tip returned", "you returned the homogeneous tip [x, y, 0, 1] (or [x, y, 0]): return only "
         "its first two entries, as the 2×1 Matrix [x, y]", _tip_with_more_entries),
        ("row instead of column", _ROW, _transposed_shape),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
        ("other symbols than the arguments", _GLOBALS, _leftover_symbols),
    ],
    "rotation_center_sym": [
        ("cotangent sign", "your centre is the fixed point of the turn by −θ: the cot(θ/2) terms have the "
         "wrong sign, c = ((dx − dy·cot(θ/2))/2, (dy + dx·cot(θ/2))/2). In a formula written out it is the sign "
         "in front of cot; when sp.solve found c, M's RotZ is the slides' transpose (+sin θ top right)"),
        ("multiplication order reversed", _ORDER + ": M = Translate(d)·RotZ(θ) rotates first"),
        ("half the translation", "the centre is not d/2: solve M·c = c"),
        ("factor 1/2 left out", "the centre is half of d − cot(θ/2)·d⊥: c = ((dx − dy·cot(θ/2))/2, "
         "(dy + dx·cot(θ/2))/2); you left out the 1/2"),
        ("tan for cot", "the half-angle form has cot(θ/2) = 1/tan(θ/2), not tan(θ/2)"),
        ("math.cos on a symbol", FLOAT_ON_SYMBOL, _float_on_symbol),
        ("other symbols than the arguments", _GLOBALS, _leftover_symbols),
        ("row instead of column", _ROW, _transposed_shape),
    ],
}
