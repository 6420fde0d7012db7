"""ex05's public part: the public cases, the judges, what "expected" means, the detectors and the hints
(what a student may read).

It ships in the student edition as it is.  IK answers are judged by what they do, by kinelib's
forward kinematics and closest reach (``kinelib.ik.planar_fk``, ``kinelib.ik.two_link_closest``: the
grader trusts kinelib).  The wrong versions the hints describe are in ``answers.py``, bound to them
by name (``base.join_mistakes``).
"""

from __future__ import annotations

import math

import numpy as np

from ..base import Outcome, Value, angles_close, short

# ----------------------------------------------------------------------------- the public cases

PUBLIC = {
    "fk_2link": [(0.0, np.pi / 2, 10.0, 7.0), (np.pi / 4, -np.pi / 4, 8.0, 8.0)],
    "ik_1link": [(0.0, 10.0, 10.0), (-3.0, -3.0, 10.0),
                 (0.0, 0.0, 10.0)],                             # the base: any angle is right

    "ik_2link": [(10.0, 7.0, 10.0, 7.0), (17.0, 0.0, 10.0, 7.0), (30.0, 0.0, 10.0, 7.0),
                 (-10.0, -7.0, 10.0, 7.0),                      # x < 0: where atan loses the quadrant
                 (0.0, 0.0, 6.0, 6.0),                          # the base, reachable as L1 = L2: two entries
                 (12.135254915624213, 8.816778784387097, 6.0, 9.0),   # on the boundary, c2 rounds to 1 + 2e-16
                 (17.001, 0.0, 10.0, 7.0),                      # 1e-3 past the boundary: out of reach, []
                 (1.0, 1.0, 12.0, 5.0)],                        # in the hole (r < L1 - L2): out of reach, []
    "ik_2link_closest": [(10.0, 7.0, 10.0, 7.0), (40.0, 0.0, 10.0, 7.0), (1.0, 1.0, 12.0, 5.0),
                         (1.0, 1.0, 5.0, 12.0),                 # the hole with L2 > L1: the fold's direction
                         (0.0, 0.0, 9.0, 4.0)],                 # the base: any direction, 5 mm away
    "ik_3link": [(13.0, 7.0, 0.0, 10.0, 7.0, 3.0), (0.0, 20.0, np.pi / 2, 10.0, 7.0, 3.0),
                 (30.0, 0.0, 0.0, 10.0, 7.0, 3.0)],             # the wrist out of reach: []
}

# ----------------------------------------------------------------------------- kinelib (the grader trusts it)


def planar_fk(thetas, lengths):
    """Tip of a planar arm, by kinelib (``kinelib.ik.planar_fk``; imported when first used)."""
    import kinelib.ik
    return np.array(kinelib.ik.planar_fk(list(thetas), list(lengths)), dtype=float)


def closest_distance(x, y, L1, L2):
    """How close the 2-link tip can get to (x, y): kinelib's closest configuration, by kinelib's FK.

    0 where that is within the judges' tolerance (:func:`_tol`), the target reachable: kinelib's
    exact solution puts the tip a rounding error (1e-15 mm) away.
    """
    import kinelib.ik
    best = float(np.linalg.norm(planar_fk([float(t) for t in kinelib.ik.two_link_closest(x, y, L1, L2)],
                                          (L1, L2)) - [x, y]))
    return 0.0 if best <= _tol(L1, L2) else best


# ----------------------------------------------------------------------------- judging IK by what it does


def _rows(got: Value, width: int):
    """The student's solutions as an (n, width) array, or None when not of that form."""
    arr = got.array
    if arr is None:
        return None
    if arr.size == 0:
        return np.zeros((0, width))
    if arr.ndim == 1 and arr.shape == (width,):
        arr = arr.reshape(1, width)
    if arr.ndim != 2 or arr.shape[1] != width:
        return None
    return arr


def _tol(*lengths):
    return 1e-6 * (1 + sum(lengths))


#: How far from 0 sin θ1 may be on the wrong side and still count as its elbow.  On a boundary
#: (c2 = ±1) both entries are one configuration, sin θ1 = 0, and their order cannot matter: an
#: honest answer's rounding (float32(π) has sin −8.7e-8) must not read as "elbow up first".  The
#: same 1e-6 as the angles; everywhere else the two elbows differ by far more.
SIN_TOL = 1e-6


def _on_boundary(expected) -> bool:
    """True when the expected answer is the two equal entries of a boundary target."""
    return len(expected) == 2 and angles_close(np.asarray(expected[0], dtype=float),
                                               np.asarray(expected[1], dtype=float))


def _judge_branches(rows, expected, target, lengths, fk_of, branch_sign, where="the target"):
    """Shared checks of a list of IK solutions: count, reach, elbow-down first."""
    tol = _tol(*lengths)
    n, expected_n = len(rows), len(expected)
    if expected_n == 0:
        if n == 0:
            return Outcome(True)
        return Outcome(False, f"{where} is out of reach; expected [], got {n} solution(s)")
    if n != expected_n:
        if _on_boundary(expected):
            return Outcome(False, f"{where} is on the boundary of the work space (c2 = ±1), where the two "
                                  f"elbows coincide: the task asks for both entries anyway; got {n}")
        return Outcome(False, f"expected {expected_n} solutions (elbow down, elbow up), got {n}")
    for k, sol in enumerate(rows):
        if not np.all(np.isfinite(sol)):
            return Outcome(False, f"solution {k} contains NaN")
        tip = fk_of(sol)
        if np.linalg.norm(tip - target) > tol:
            return Outcome(False, f"solution {k} {short(sol)} puts the tip at {short(tip)}, "
                                  f"{float(np.linalg.norm(tip - target)):.4g} mm from the target "
                                  f"{short(target)}")
    s = [branch_sign(sol) for sol in rows]
    if n == 2 and not (s[0] >= -SIN_TOL and s[1] <= SIN_TOL):
        return Outcome(False, "the elbow-down solution (sin θ1 ≥ 0) must come first, then elbow up")
    return Outcome(True)


def _not_a_list(got: Value, expected) -> Outcome:
    """The verdict on an error, ``None`` or an unreadable value where a list of solutions was due."""
    if got.is_none and len(expected) == 0:
        return Outcome(False, "got None; out of reach the task asks for [] (an empty list)")
    return Outcome(False, f"got {got.describe()}")


def judge_two_link(args, expected, got: Value) -> Outcome:
    x, y, L1, L2 = args
    if got.error or got.is_none or got.unreadable:
        return _not_a_list(got, expected)
    rows = _rows(got, 2)
    if rows is None:
        return Outcome(False, f"expected a list of (θ0, θ1) pairs, got shape {got.array.shape}")
    return _judge_branches(rows, expected, np.array([x, y]), (L1, L2),
                           lambda sol: planar_fk(sol, (L1, L2)), lambda sol: math.sin(sol[1]))


def judge_three_link(args, expected, got: Value) -> Outcome:
    x, y, phi, L1, L2, L3 = args
    if got.error or got.is_none or got.unreadable:
        return _not_a_list(got, expected)
    rows = _rows(got, 3)
    if rows is None:
        return Outcome(False, f"expected a list of (θ0, θ1, θ2) triples, got shape {got.array.shape}")
    for k, sol in enumerate(rows):
        if np.all(np.isfinite(sol)) and not angles_close(np.sum(sol), phi):
            return Outcome(False, f"solution {k}: θ0+θ1+θ2 = {np.sum(sol):.4g}, the tool angle φ is "
                                  f"{phi:.4g}")
    return _judge_branches(rows, expected, np.array([x, y]), (L1, L2, L3),
                           lambda sol: planar_fk(sol, (L1, L2, L3)), lambda sol: math.sin(sol[1]),
                           where="the wrist")


def judge_closest(args, expected, got: Value) -> Outcome:
    x, y, L1, L2 = args
    if got.error or got.is_none or got.unreadable:
        return Outcome(False, f"got {got.describe()}")
    arr = got.array.reshape(-1) if got.array.size == 2 else None
    if arr is None:
        return Outcome(False, f"expected one (θ0, θ1), got shape {got.array.shape}")
    if not np.all(np.isfinite(arr)):
        return Outcome(False, "the answer contains NaN")
    dist = float(np.linalg.norm(planar_fk(arr, (L1, L2)) - [x, y]))
    best = closest_distance(x, y, L1, L2)
    if dist <= best + _tol(L1, L2):
        return Outcome(True)
    return Outcome(False, f"the tip ends {dist:.4g} mm from the target; {best:.4g} mm is possible")


def judge_one_link(args, expected, got: Value) -> Outcome:
    if got.error or got.is_none or got.unreadable:
        return Outcome(False, f"got {got.describe()}")
    if got.array.size != 1:
        return Outcome(False, f"expected one angle, got shape {got.array.shape}")
    value = float(got.array.reshape(-1)[0])
    if math.isfinite(value) and (angles_close(value, expected) or (args is not None and args[:2] == (0, 0))):
        return Outcome(True)   # at the base every direction is as close as any other
    return Outcome(False, f"the arm points at {math.degrees(value):.4g}°, the target is at "
                          f"{math.degrees(expected):.4g}°")


def same_one_link(expected, got: Value) -> bool:
    """Mistake matching for ik_1link (``same``): the same direction, modulo 2π (the judge without the case)."""
    return judge_one_link(None, expected, got).ok


# ----------------------------------------------------------------------------- what "expected" means


def text_branches(args, expected) -> str:
    """The feedback's "expected:" for ik_2link and ik_3link: how many entries, in which order, an example."""
    if len(expected) == 0:
        where = "the wrist" if len(args) == 6 else "the target"
        return f"[] ({where} is out of reach: no configuration gets there)"
    if _on_boundary(expected):
        return (f"2 equal entries (on the boundary of the work space the two elbows coincide), e.g. "
                f"{short(expected)}")
    return (f"2 solutions reaching the target, elbow down (sin θ1 ≥ 0) first, e.g. {short(expected)} "
            f"(any angles equal modulo 2π count)")


def text_closest(args, expected) -> str:
    """The feedback's "expected:" for ik_2link_closest: the distance that is possible."""
    best = closest_distance(*args)
    if best <= _tol(*args[2:]):
        return f"an exact solution (the target is reachable), e.g. {short(expected)}"
    return (f"distance to the target (mm) {best:.4g}, the closest the arm can get, e.g. "
            f"{short(expected)}")


def text_one_link(args, expected) -> str:
    """The feedback's "expected:" for ik_1link: the direction of the target, modulo 2π."""
    return f"θ0 = {short(expected)} rad ({math.degrees(expected):.4g}°, modulo 2π), the direction of the target"


# ----------------------------------------------------------------------------- detectors (``detect``)


def _nan_instead_of_empty(args, expected, got):
    """NaN angles: where [] was due (out of reach), or on the boundary (no test, and so no clip either)."""
    return got.array is not None and got.array.size > 0 and bool(np.any(np.isnan(got.array)))


def _no_answer_when_unreachable(args, expected, got):
    return got.is_none or (got.array is not None and got.array.size == 0)


def _none_instead_of_empty(args, expected, got):
    """None where [] was due (the target out of reach)."""
    return got.is_none and len(expected) == 0


def _none_off_the_circle(args, expected, got):
    """None where the target is off the circle (√(x² + y²) ≠ L1): the task asks for the angle anyway."""
    return got.is_none and abs(math.hypot(args[0], args[1]) - args[2]) > _tol(args[2])


def _in_the_hole(x, y, L1, L2) -> bool:
    """True when (x, y) is nearer the base than the folded arm's tip (r < |L1 − L2|, by more than rounding)."""
    return math.hypot(x, y) < abs(L1 - L2) - _tol(L1, L2)


def _not_on_the_inner_circle(args, expected, got):
    """In the hole, an answer whose tip is not on the inner circle (r = |L1 − L2|): NaN, stretched, anywhere."""
    x, y, L1, L2 = args
    if not _in_the_hole(x, y, L1, L2) or got.array is None or got.array.size != 2:
        return False
    arr = got.array.reshape(-1)
    if not np.all(np.isfinite(arr)):
        return True
    return abs(float(np.linalg.norm(planar_fk(arr, (L1, L2)))) - abs(L1 - L2)) > _tol(L1, L2)


def _no_answer_in_the_hole_l2_longer(args, expected, got):
    """An error or NaN in the hole with L2 > L1: an inner radius L1 − L2 < 0 leaves the target out of reach."""
    x, y, L1, L2 = args
    broken = bool(got.error) or (got.array is not None and bool(np.any(np.isnan(got.array))))
    return L2 > L1 and _in_the_hole(x, y, L1, L2) and broken


def _fails_at_base(args, expected, got):
    """An error or NaN on a target at the base (r = 0), where a division by r breaks."""
    at_base = math.hypot(args[0], args[1]) < 1e-12
    broken = bool(got.error) or (got.array is not None and bool(np.any(np.isnan(got.array))))
    return at_base and broken


# ----------------------------------------------------------------------------- the hints, in the order they are tried

_ONE_BRANCH = "only one elbow branch (elbow up is missing): return both, elbow down (s2 = +√(1−c2²)) first"
_ORDER = "the branches are in the wrong order: elbow down (s2 = +√(1−c2²)) first, then elbow up"
_ATAN = ("atan instead of atan2 loses the quadrant: atan(y/x) cannot tell (x, y) from (−x, −y); "
         "use atan2(y, x)")
_BOUNDARY = ("on the boundary of the work space (c2 = ±1: the arm stretched, or folded back) the two elbows "
             "coincide, and the task asks for both entries anyway: return [(θ0, θ1), (θ0, θ1)], not one")
_NONE = "when there is no solution the task asks for [] (an empty list), not None"

HINTS = {
    "fk_2link": [
        ("second angle absolute", "θ1 is measured from the first link: the second link points at θ0 + θ1"),
        ("degrees", "you used degrees: the angles are radians"),
        ("sin and cos swapped", "x uses cos and y uses sin (x = L1 cos θ0 + ...)"),
        ("L1 and L2 swapped", "L1 is the first link, from the base, and points at θ0; L2 the second, at θ0 + θ1: "
         "x = L1 cos θ0 + L2 cos(θ0 + θ1)"),
    ],
    "ik_1link": [
        ("atan instead of atan2", _ATAN),
        ("atan2 arguments swapped", "atan2 takes (y, x), in that order"),
        ("degrees", "you returned degrees: the angles are radians"),
        ("None off the circle", "off the circle (√(x² + y²) ≠ L1) the task asks for the same angle anyway: the arm "
         "then points at the target, its tip at the closest reachable point; return atan2(y, x), not None",
         _none_off_the_circle),
    ],
    "ik_2link": [
        ("boundary entry dropped", _BOUNDARY),
        ("only one branch", _ONE_BRANCH),
        ("elbow up first", _ORDER),
        ("divides by r at the base", "at the base (r = 0, reachable when L1 = L2: the arm folded, θ1 = π, any θ0) "
         "the law of cosines' angle between the first link and the target divides by r; atan2(s2·L2, L1 + c2·L2) "
         "needs no division", _fails_at_base),
        ("atan instead of atan2", _ATAN),
        ("θ0 offset added", "θ0 = atan2(y, x) − atan2(s2·L2, L1 + c2·L2): the angle between the first link and "
         "the line to the target is subtracted (with +, each θ0 belongs to the other elbow's θ1)"),
        ("None instead of []", _NONE, _none_instead_of_empty),
        ("boundary counted as out of reach", "on the boundary (c2 = ±1, or past it by rounding: the arm stretched or "
         "folded back) the target is reachable: return both entries; [] only where c2² > 1 by more than about "
         "1e-12"),
        ("L1 and L2 swapped", "the angle between the first link and the line to the target is "
         "atan2(L2·s2, L1 + L2·c2): the tip in the first link's frame is (L1 + L2 c2, L2 s2); you have L1 and L2 "
         "exchanged"),
        ("interior angle", "c2 = cos θ1 = (x² + y² − L1² − L2²)/(2·L1·L2); with L1² + L2² − r² on top it is the "
         "cosine of the elbow's interior angle, π − θ1"),
        ("degrees", "you returned degrees: the angles are radians"),
        ("no reachability test", "test reachability first: the target is out of reach when c2² > 1, then return "
         "[]", _nan_instead_of_empty),
        ("c2 not clipped", "on the boundary, rounding can put c2 just past ±1 (1.0000000000000002): clip it into "
         "[-1, 1] before the square root, as the task says, and return both entries"),
        ("clipped without a reachability test", "clip c2 only where rounding put it past ±1 (by less than about "
         "1e-12); a target farther out is out of reach, too far from the base (c2 > 1) or too near it, in the hole "
         "r < |L1 − L2| (c2 < −1): return []"),
    ],
    "ik_2link_closest": [
        ("only the outer circle", "the closest point is on the outer circle only when the target is too far; "
         "inside the inner hole (r < |L1 − L2|) it is on the inner circle, with the elbow folded back",
         _not_on_the_inner_circle),
        ("folded the wrong way", "inside the hole with L2 > L1, the folded arm's tip lies on the far side of the "
         "base: θ0 = atan2(y, x) + π; atan2(L2·s2, L1 + L2·c2) gives it, atan of the ratio does not"),
        ("no answer when out of reach", "always return one (θ0, θ1): when the target is out of reach, aim at the "
         "closest reachable point", _no_answer_when_unreachable),
        ("divides by r at the base", "at the base (r = 0) every direction is as close as any other: scaling (x, y) "
         "by reach / r divides by zero there; pick any direction (atan2(0, 0) = 0 will do)", _fails_at_base),
        ("inner radius without abs", "the inner circle's radius is |L1 − L2|: with L2 > L1, L1 − L2 is negative, the "
         "target in the hole is left where it is, out of reach", _no_answer_in_the_hole_l2_longer),
        ("atan2 arguments swapped", "atan2 takes (y, x): the closest point lies in the target's direction, "
         "atan2(y, x)"),
    ],
    "ik_3link": [
        ("wrist on the wrong side", "the wrist is at the target minus the tool: (x − L3 cos φ, y − L3 sin φ)"),
        ("boundary entry dropped", _BOUNDARY),
        ("only one branch", _ONE_BRANCH),
        ("elbow up first", _ORDER),
        ("θ2 = φ", "φ is the tool's absolute angle: θ2 = φ − θ0 − θ1"),
        ("θ2 misses θ0", "φ is the sum of all three joint angles: θ2 = φ − θ0 − θ1"),
        ("None instead of []", _NONE, _none_instead_of_empty),
        ("wrist with sin and cos swapped", "the wrist is at (x − L3 cos φ, y − L3 sin φ): cos goes with x"),
        ("degrees", "φ is in radians, like the angles you return"),
    ],
}
