"""ex07's public part: the public cases, the judges, the detectors and the hints (what a student may read).

It ships in the student edition as it is.  The first three functions are compared number by
number; ``ik_lm`` is judged by forward kinematics, kinelib's (``kinelib.ik.planar_fk``, the
grader's trusted library): inside the limits, and as close as the best possible.  The wrong
versions the hints describe are in ``answers.py``, bound to them by name (``base.join_mistakes``).
"""

from __future__ import annotations

import math

import numpy as np

from ..base import FromWrong, Outcome, Value, compare_allclose, same_allclose, short

# ----------------------------------------------------------------------------- the public cases

PUBLIC = {
    "jacobian_2link": [(0.0, 0.0, 10.0, 7.0), (0.5, 1.0, 10.0, 7.0)],
    "gradient_descent_ik": [([0.0, 0.0], [10.0, 7.0], 10.0, 7.0, 0.003, 1),
                            ([0.3, 0.3], [-6.0, 9.0], 10.0, 7.0, 0.002, 20)],
    "dls_step": [([0.0, 0.0], [10.0, 7.0], 10.0, 7.0, 1.0), ([0.3, 1.2], [-6.0, 9.0], 10.0, 7.0, 2.0)],
    "ik_lm": [(0.0, 12.0, [10.0, 7.0, 4.0], [(-1.5, 1.5)] * 3),
              (15.0, 20.0, [10.0, 7.0, 4.0], [(-1.5, 1.5)] * 3),   # 25 mm away: 4 mm short
              (-3.0, 8.0, [6.0, 5.0], [(0.0, 2.0), (0.5, 2.5)]),
              # the lecture's own hard case: from θ = 0 the search stalls against a limit
              (113.8, 41.1, [100.0, 60.0], [(0.0, np.pi / 2), (-np.pi / 2, np.pi / 2)])],
}

# ----------------------------------------------------------------------------- kinelib (the grader trusts it)


def planar_fk(thetas, lengths):
    """The tip of a planar arm, by kinelib (``kinelib.ik.planar_fk``; imported when first used)."""
    import kinelib.ik
    return np.array(kinelib.ik.planar_fk(list(thetas), list(lengths)), dtype=float)


def _jacobian(theta, L1, L2):
    """The 2-link arm's 2x2 Jacobian at theta, by kinelib (``kinelib.ik.jacobian`` of ``planar_arm``)."""
    import kinelib.ik
    import kinelib.robots
    return kinelib.ik.jacobian(kinelib.robots.planar_arm([L1, L2]), "J2", {"J0": theta[0], "J1": theta[1]})[:2]


# ----------------------------------------------------------------------------- judging


def compare_angles(args, expected, got: Value) -> Outcome:
    """``compare_allclose`` with the stated shape (2,): a (2, 1) column or a (1, 2) row is another answer."""
    if got.array is not None and not got.error and got.array.shape != np.shape(expected) \
            and got.array.size == np.size(expected):
        return Outcome(False, f"shape {got.array.shape}: the task asks for θ as an array of shape "
                              f"{np.shape(expected)}")
    return compare_allclose(args, expected, got)


def _flat_but_same(args, expected, got):
    """The right numbers in a column or a row where the task asks for shape (n,)."""
    arr = got.array
    if arr is None or got.error or arr.ndim != 2 or 1 not in arr.shape:
        return False
    if isinstance(expected, (int, float)):   # ik_lm: judged by what the flattened answer does
        return judge_lm(args, expected, Value(array=arr.reshape(-1))).ok
    return arr.size == np.size(expected) and bool(np.allclose(arr.reshape(-1), np.reshape(expected, -1),
                                                              atol=1e-6, rtol=1e-6))


def judge_lm(args, expected, got: Value) -> Outcome:
    x, y, lengths, limits = args
    if got.error or got.is_none or got.unreadable or got.array is None:
        return Outcome(False, f"got {got.describe()}")
    n = len(lengths)
    if got.array.size != n:
        return Outcome(False, f"expected {n} joint angles, got shape {got.array.shape}")
    if got.array.shape != (n,):
        return Outcome(False, f"shape {got.array.shape}: the task asks for θ as an array of shape ({n},)")
    theta = got.array.reshape(-1)
    if not np.all(np.isfinite(theta)):
        return Outcome(False, "the answer contains NaN or infinity")
    theta = _in_limit_range(theta, limits)
    lo, hi = np.asarray(limits, dtype=float).T
    if np.any(theta < lo - 1e-9) or np.any(theta > hi + 1e-9):
        return Outcome(False, f"{short(got.array.reshape(-1))} is outside the joint limits "
                              f"{short(np.asarray(limits))}")
    dist = float(np.linalg.norm(planar_fk(theta, lengths) - [x, y]))
    if dist <= expected + 1e-4:
        return Outcome(True)
    return Outcome(False, f"the distance to the target is {dist:.4g} mm (tip at "
                          f"{short(planar_fk(theta, lengths))}); {expected:.4g} mm is possible")


def text_lm(args, expected) -> str:
    """The feedback's "expected:" for ik_lm: the distance to the target (mm) that is possible."""
    x, y, lengths, limits = args
    if expected <= 0:
        return ("a configuration inside the limits with distance to the target (mm) 0, within 1e-4 "
                "(the target is reachable inside the limits)")
    return (f"a configuration inside the limits with distance to the target (mm) {expected:.4g}, within "
            f"1e-4: the target is {math.hypot(x, y):.4g} mm from the base, beyond the stretched arm's "
            f"{sum(lengths):.4g} mm, so the stretched arm pointing at it is the best possible")


def _in_limit_range(theta, limits):
    """Each angle moved by a multiple of 2π into [lo − 1e-9, lo − 1e-9 + 2π): the same joint position.

    The limits this spec uses lie inside (−π, π), so an angle equal to an in-limit one modulo 2π
    (say 0.1 − 2π) is moved into the limits and judged as the configuration it is; an angle a
    rounding error below ``lo`` stays where it is.
    """
    lo = np.asarray(limits, dtype=float)[:, 0] - 1e-9
    theta = np.asarray(theta, dtype=float)
    return np.where((theta >= lo) & (theta < lo + 2 * np.pi), theta, lo + np.mod(theta - lo, 2 * np.pi))


def _outside_limits(args, expected, got):
    if got.array is None or got.array.size != len(args[2]) or not np.all(np.isfinite(got.array)):
        return False
    lo, hi = np.asarray(args[3], dtype=float).T
    theta = _in_limit_range(got.array.reshape(-1), args[3])
    return bool(np.any(theta < lo - 1e-9) or np.any(theta > hi + 1e-9))


def _inside_but_short(args, expected, got):
    if got.array is None or got.array.size != len(args[2]) or _outside_limits(args, expected, got):
        return False
    theta = _in_limit_range(got.array.reshape(-1), args[3])
    return bool(np.all(np.isfinite(theta)) and
                np.linalg.norm(planar_fk(theta, args[2]) - [args[0], args[1]]) > expected + 1e-4)


def undamped(wrong):
    """``detect`` of "damping left out", made from its wrong version (the undamped step, ``FromWrong``):
    where JᵀJ is singular (the stretched arm), any failure (an error or junk); elsewhere that step's value."""
    def detect(args, expected, got):
        theta, target, L1, L2, damping = args
        J = _jacobian(theta, L1, L2)
        if np.linalg.cond(J.T @ J) > 1e10:
            return True
        try:
            value = wrong(*args)
        except Exception:  # noqa: BLE001
            return False
        return same_allclose(value, got)
    return detect


# ----------------------------------------------------------------------------- ruled out

_NUMERICAL = ("kinelib.ik.jacobian", "kinelib.ik.solve")
_ANALYTIC = ("kinelib.ik.two_link", "kinelib.ik.two_link_closest", "kinelib.ik.three_link",
             "kinelib.ik.three_link_free")

#: What each function may not call of kinelib's: its numerical IK (and, where a closed form would do
#: the job, its planar solvers).
OFF_LIMITS = {
    "jacobian_2link": ("kinelib.ik.jacobian",),
    "gradient_descent_ik": _NUMERICAL[::-1] + _ANALYTIC,
    "dls_step": _NUMERICAL[::-1],
    "ik_lm": _NUMERICAL[::-1] + _ANALYTIC,
}

# ----------------------------------------------------------------------------- the hints, in the order they are tried

_SHAPE = ("the task asks for θ as a flat array of shape (n,) (np.array([θ0, θ1, ...]), a list or a tuple), "
          "not a column or a row matrix: flatten it (θ.reshape(-1)) before returning")

HINTS = {
    "jacobian_2link": [
        ("transposed", "one column per joint: column j is ∂(x, y)/∂θj (you have one row per joint)"),
        ("second angle absolute", "link 2 points at θ0 + θ1: differentiate L2·cos(θ0 + θ1), which depends on "
         "both angles"),
        ("signs flipped", "d/dθ cos θ = −sin θ and d/dθ sin θ = +cos θ"),
        ("first column misses link 2", "turning joint 0 moves the whole arm: ∂x/∂θ0 = −L1 sin θ0 − L2 sin(θ0 + θ1)"),
    ],
    "gradient_descent_ik": [
        ("error reversed", "the error is target − f(θ): with f(θ) − target every step goes uphill"),
        ("J instead of Jᵀ", "the gradient of ½|e|² is −Jᵀe: multiply the error by the transpose"),
        ("only one step", "take exactly n_steps steps"),
        ("one step too many", "take exactly n_steps steps (range(n_steps)): with n_steps = 0 the answer is θ itself"),
        ("Jacobian computed once", "recompute J at every step: it changes with θ"),
        ("a column vector", _SHAPE, _flat_but_same),
    ],
    "dls_step": [
        ("λ not squared", "the damping term is λ²I (damping = λ)"),
        ("error reversed", "the error is target − f(θ)"),
        ("gradient step", "that is a gradient step θ + Jᵀe: solve (JᵀJ + λ²I) Δθ = Jᵀe instead"),
        ("returned the step", "return the new θ = θ + Δθ, not Δθ"),
        ("damping left out", "that is the undamped Gauss-Newton step (JᵀJ)⁻¹Jᵀe, which fails where J is singular "
         "(the stretched arm): add λ²I to JᵀJ, with λ = damping", FromWrong(undamped)),
        ("a column vector", _SHAPE, _flat_but_same),
    ],
    "ik_lm": [
        ("joint limits ignored", "the answer must lie inside the limits: clip every trial θ onto them",
         _outside_limits),
        ("a column vector", _SHAPE, _flat_but_same),
        ("stuck (no restarts?)", "the search stopped short of the target (against a limit or in a local minimum): "
         "restart from several random configurations inside the limits and keep the best", _inside_but_short),
    ],
}
