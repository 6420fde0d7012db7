"""ex05, inverse kinematics of planar arms.

The contract (the statement in ``solutions/05_planar_inverse_kinematics.ipynb``; the names are
fixed for the course): ``fk_2link`` gives the tip (x, y); ``ik_1link`` is atan2(y, x), also off
the circle (any angle at the base); ``ik_2link`` returns every (θ0, θ1), elbow down
(s2 = +√(1−c2²)) first, both entries on the boundary (c2 rounded past ±1 by less than about
1e-12 is clipped; the base is on the boundary when L1 = L2), ``[]`` (not None) when out of reach;
``ik_2link_closest`` returns one (θ0, θ1) putting the tip as close as possible (too far, in the
hole with L1 > L2 or L2 > L1, at the base); ``ik_3link`` returns every (θ0, θ1, θ2) with
θ0+θ1+θ2 = φ reaching (x, y), by the same rules for the wrist.

IK answers are judged by what they do: the forward kinematics of each answer must reach the
target, the set of branches must be complete and in order.  No particular angle is required
where several are right, and the feedback's "expected:" line says so (``text_branches``,
``text_closest``).  Each stated rule has a hidden case and a known mistake.
"""

from __future__ import annotations

import math

import numpy as np

from ..drawing import COLOURS, GREY, Canvas, draw_arm, floats, planar_finish, solutions, style  # no mpl
from .base import (Graded, Mistake, Outcome, Spec, Value, angles_close, compare_allclose, same_angles,
                   short)

# ----------------------------------------------------------------------------- trusted helpers


def planar_fk(thetas, lengths):
    """Tip of a planar arm (the grader's own FK, used to judge IK answers)."""
    total = np.cumsum(np.asarray(thetas, dtype=float))
    lengths = np.asarray(lengths, dtype=float)
    return np.array([np.sum(lengths * np.cos(total)), np.sum(lengths * np.sin(total))])


def _ik(name):
    """kinelib.ik's solver ``name`` (the reference; imported when first used)."""
    import kinelib.ik
    return getattr(kinelib.ik, name)


def closest_distance(x, y, L1, L2):
    """How close the 2-link tip can get to (x, y)."""
    r = math.hypot(x, y)
    return abs(r - min(max(r, abs(L1 - L2)), L1 + L2))


# ----------------------------------------------------------------------------- inputs

_LENGTHS = [(10.0, 7.0), (8.0, 8.0), (12.0, 5.0), (6.0, 9.0)]


def _polar(r, a):
    return float(r * math.cos(a)), float(r * math.sin(a))


def _fk_cases(rng, n=8):
    return [(*(float(t) for t in rng.uniform(-np.pi, np.pi, 2)), *_LENGTHS[k % 4]) for k in range(n)]


def _one_link_cases(rng, n=8):
    cases = []
    for k in range(n):
        a = rng.uniform(-np.pi, np.pi) if k >= 4 else (k + 0.5) * np.pi / 2  # one per quadrant
        cases.append((*_polar(rng.uniform(2, 30), a), 10.0))
    return cases


def _two_link_cases(rng, n=10):
    """Two branches, out of reach, x < 0, both boundaries (one with c2 rounded past 1), the base.

    Fixed slots: 2 far out of reach; 3 with x < 0 (where atan loses the quadrant); 5 on the
    outer boundary where rounding puts c2 just past 1 (the statement's clip decides); 6 just out
    of reach (1e-3 mm: the clip must not swallow it); 7 the inner boundary exactly (c2 = −1);
    8 the base with L1 = L2 (the folded arm, any θ0: the law of cosines' division by r fails).
    """
    cases = []
    for k in range(n):
        L1, L2 = _LENGTHS[k % 4]
        a = rng.uniform(-np.pi, np.pi)
        if k == 2:
            r = rng.uniform(L1 + L2 + 1, L1 + L2 + 10)       # out of reach
        else:
            r = rng.uniform(abs(L1 - L2) + 0.5, L1 + L2 - 0.5)  # two branches
        if k == 3:
            a = rng.uniform(np.pi / 2 + 0.1, np.pi - 0.1)    # x < 0: where atan loses the quadrant
        cases.append((*_polar(r, a), L1, L2))
    if n >= 6:  # the outer boundary where rounding puts c2 just past 1: the statement's clip decides
        L1, L2 = _LENGTHS[5 % 4]
        for _ in range(500):
            x, y = _polar(L1 + L2, rng.uniform(-np.pi, np.pi))
            if (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2) > 1:
                cases[5] = (x, y, L1, L2)
                break
    if n >= 7:  # just out of reach: c2 − 1 is about 1e-4, far more than rounding
        L1, L2 = _LENGTHS[6 % 4]
        cases[6] = (*_polar(L1 + L2 + 1e-3, rng.uniform(-np.pi, np.pi)), L1, L2)
    if n >= 8:  # the inner boundary, exactly (c2 = −1): both entries, the arm folded back
        L1, L2 = _LENGTHS[7 % 4]
        cases[7] = (-abs(L1 - L2), 0.0, L1, L2)
    if n >= 9:  # the base, reachable only because L1 = L2: folded, any θ0
        cases[8] = (0.0, 0.0, 8.0, 8.0)
    return cases


def _closest_cases(rng, n=10):
    """Reachable, too far, in the hole (L1 > L2 and, slot 6, L2 > L1), at the base (slots 8, 9)."""
    cases = []
    for k in range(n):
        L1, L2 = (12.0, 5.0) if k % 2 else (10.0, 7.0)
        a = rng.uniform(-np.pi, np.pi)
        kind = k % 4
        if kind == 0:
            r = rng.uniform(abs(L1 - L2) + 0.5, L1 + L2 - 0.5)
        elif kind in (1, 3):
            r = rng.uniform(L1 + L2 + 1, L1 + L2 + 20)
        else:
            if k == 6:
                L1, L2 = 5.0, 12.0                           # the hole with L2 > L1: folded past the base
            r = rng.uniform(0.2, abs(L1 - L2) - 0.5)       # inside the hole
        cases.append((*_polar(r, a), L1, L2))
    if n >= 9:   # the base, in the hole: every direction is as good, the tip 7 mm away
        cases[8] = (0.0, 0.0, 12.0, 5.0)
    if n >= 10:  # the base with L1 = L2: reachable (folded), exactly
        cases[9] = (0.0, 0.0, 8.0, 8.0)
    return cases


def _three_link_cases(rng, n=10):
    """Two branches; the wrist out of reach (slot 5), on the boundary (8), in the hole (9)."""
    cases = []
    for k in range(n):
        L1, L2 = _LENGTHS[k % 4]
        L3 = 3.0
        phi = float(rng.uniform(-np.pi, np.pi))
        a = rng.uniform(-np.pi, np.pi)
        if k == 5:
            r = rng.uniform(L1 + L2 + 2, L1 + L2 + 10)
        elif k == 9:
            L1, L2 = 12.0, 5.0
            r = rng.uniform(0.5, abs(L1 - L2) - 0.5)       # the wrist in the hole: no solution
        else:
            r = rng.uniform(abs(L1 - L2) + 0.5, L1 + L2 - 0.5)
        xw, yw = _polar(r, a)
        cases.append((xw + L3 * math.cos(phi), yw + L3 * math.sin(phi), phi, L1, L2, L3))
    if n >= 9:  # the wrist exactly on the outer boundary (c2 = 1): two equal entries
        cases[8] = (20.0, 0.0, 0.0, 10.0, 7.0, 3.0)
    return cases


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


# ----------------------------------------------------------------------------- known mistakes


def fk_2link_absolute_angles(theta0, theta1, L1, L2):
    import numpy as np
    return (L1 * np.cos(theta0) + L2 * np.cos(theta1), L1 * np.sin(theta0) + L2 * np.sin(theta1))


def fk_2link_degrees(theta0, theta1, L1, L2):
    import numpy as np
    t0, t01 = np.radians(theta0), np.radians(theta0 + theta1)
    return (L1 * np.cos(t0) + L2 * np.cos(t01), L1 * np.sin(t0) + L2 * np.sin(t01))


def fk_2link_sin_cos_swapped(theta0, theta1, L1, L2):
    import numpy as np
    return (L1 * np.sin(theta0) + L2 * np.sin(theta0 + theta1),
            L1 * np.cos(theta0) + L2 * np.cos(theta0 + theta1))


def ik_1link_atan(x, y, L1):
    import numpy as np
    return float(np.arctan(y / x))


def ik_1link_swapped(x, y, L1):
    import numpy as np
    return float(np.arctan2(x, y))


def ik_1link_degrees(x, y, L1):
    import numpy as np
    return float(np.degrees(np.arctan2(y, x)))


def _two_link_branch(x, y, L1, L2, sign):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    s2 = sign * np.sqrt(1 - c2 * c2)
    return (float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2)))


def ik_2link_one_branch(x, y, L1, L2):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))   # the statement's clip: only the mistake named differs
    s2 = np.sqrt(1 - c2 * c2)
    return [(float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2)))]


def ik_2link_up_first(x, y, L1, L2):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))   # the statement's clip: only the mistake named differs
    out = []
    for sign in (-1, 1):
        s2 = sign * np.sqrt(1 - c2 * c2)
        out.append((float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2))))
    return out


def ik_2link_theta0_sign(x, y, L1, L2):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))   # the statement's clip: only the mistake named differs
    out = []
    for sign in (1, -1):
        s2 = sign * np.sqrt(1 - c2 * c2)
        out.append((float(np.arctan2(y, x) + np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2))))
    return out


def ik_2link_atan(x, y, L1, L2):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))   # the statement's clip: only the mistake named differs
    out = []
    for sign in (1, -1):
        s2 = sign * np.sqrt(1 - c2 * c2)
        out.append((float(np.arctan(y / x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2))))
    return out


def ik_2link_no_reach_test(x, y, L1, L2):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    out = []
    with np.errstate(invalid="ignore"):
        for sign in (1, -1):
            s2 = sign * np.sqrt(1 - c2 * c2)
            out.append((float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)),
                        float(np.arctan2(s2, c2))))
    return out


def _nan_instead_of_empty(args, expected, got):
    """NaN angles: where [] was due (out of reach), or on the boundary (no test, and so no clip either)."""
    return got.array is not None and got.array.size > 0 and bool(np.any(np.isnan(got.array)))


def ik_2link_no_clip(x, y, L1, L2):
    import math
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    out = []
    for s2 in (math.sqrt(1 - c2 * c2), -math.sqrt(1 - c2 * c2)):   # no clip of c2 into [-1, 1]
        out.append((math.atan2(y, x) - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2)))
    return out


def ik_2link_closest_atan_fold(x, y, L1, L2):
    import math
    r = math.hypot(x, y)
    reach = min(max(r, abs(L1 - L2)), L1 + L2)
    a = math.atan2(y, x) if r > 0 else 0.0
    c2 = max(-1.0, min(1.0, (reach * reach - L1 * L1 - L2 * L2) / (2 * L1 * L2)))
    s2 = math.sqrt(1 - c2 * c2)
    k = L1 + L2 * c2
    return (a - (math.atan(L2 * s2 / k) if k else 0.0), math.atan2(s2, c2))


def ik_2link_closest_outer_only(x, y, L1, L2):
    import numpy as np
    r = np.hypot(x, y)
    if r > L1 + L2:
        x, y = x * (L1 + L2) / r, y * (L1 + L2) / r
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    with np.errstate(invalid="ignore"):
        s2 = np.sqrt(1 - min(c2, 1.0) ** 2)
    return (float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2)))


def _no_answer_when_unreachable(args, expected, got):
    return got.is_none or (got.array is not None and got.array.size == 0)


def ik_2link_closest_none(x, y, L1, L2):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1:
        return None
    s2 = np.sqrt(1 - c2 * c2)
    return (float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2)))


def ik_3link_wrist_plus(x, y, phi, L1, L2, L3):
    import numpy as np
    xw, yw = x + L3 * np.cos(phi), y + L3 * np.sin(phi)
    c2 = (xw * xw + yw * yw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))   # the statement's clip: only the mistake named differs
    out = []
    for sign in (1, -1):
        s2 = sign * np.sqrt(1 - c2 * c2)
        t0 = float(np.arctan2(yw, xw) - np.arctan2(L2 * s2, L1 + L2 * c2))
        t1 = float(np.arctan2(s2, c2))
        out.append((t0, t1, phi - t0 - t1))
    return out


def ik_3link_one_branch(x, y, phi, L1, L2, L3):
    import numpy as np
    xw, yw = x - L3 * np.cos(phi), y - L3 * np.sin(phi)
    c2 = (xw * xw + yw * yw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))   # the statement's clip: only the mistake named differs
    s2 = np.sqrt(1 - c2 * c2)
    t0 = float(np.arctan2(yw, xw) - np.arctan2(L2 * s2, L1 + L2 * c2))
    t1 = float(np.arctan2(s2, c2))
    return [(t0, t1, phi - t0 - t1)]


def ik_3link_absolute_phi(x, y, phi, L1, L2, L3):
    import numpy as np
    xw, yw = x - L3 * np.cos(phi), y - L3 * np.sin(phi)
    c2 = (xw * xw + yw * yw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))   # the statement's clip: only the mistake named differs
    out = []
    for sign in (1, -1):
        s2 = sign * np.sqrt(1 - c2 * c2)
        t0 = float(np.arctan2(yw, xw) - np.arctan2(L2 * s2, L1 + L2 * c2))
        out.append((t0, float(np.arctan2(s2, c2)), float(phi)))
    return out


def ik_2link_boundary_dropped(x, y, L1, L2):
    import math
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    out = []
    for s2 in (math.sqrt(1 - c2 * c2), -math.sqrt(1 - c2 * c2)):
        out.append((math.atan2(y, x) - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2)))
    if abs(c2) == 1.0:      # "the two coincide": one entry on the boundary
        return out[:1]
    return out


def ik_2link_none(x, y, L1, L2):
    import math
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return None
    c2 = max(-1.0, min(1.0, c2))
    out = []
    for s2 in (math.sqrt(1 - c2 * c2), -math.sqrt(1 - c2 * c2)):
        out.append((math.atan2(y, x) - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2)))
    return out


def _none_instead_of_empty(args, expected, got):
    """None where [] was due (the target out of reach)."""
    return got.is_none and len(expected) == 0


def ik_2link_divides_by_r(x, y, L1, L2):
    import math
    r = math.hypot(x, y)
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    theta1 = math.acos(c2)
    # the angle between the first link and the line to the target, by the law of cosines
    beta = math.acos(max(-1.0, min(1.0, (r * r + L1 * L1 - L2 * L2) / (2 * L1 * r))))
    return [(math.atan2(y, x) - beta, theta1), (math.atan2(y, x) + beta, -theta1)]


def _fails_at_base(args, expected, got):
    """An error or NaN on a target at the base (r = 0), where a division by r breaks."""
    at_base = math.hypot(args[0], args[1]) < 1e-12
    broken = bool(got.error) or (got.array is not None and bool(np.any(np.isnan(got.array))))
    return at_base and broken


def ik_2link_clip_everything(x, y, L1, L2):
    import math
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    c2 = max(-1.0, min(1.0, c2))     # clipped with no reachability test first
    out = []
    for s2 in (math.sqrt(1 - c2 * c2), -math.sqrt(1 - c2 * c2)):
        out.append((math.atan2(y, x) - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2)))
    return out


def ik_2link_closest_divides_by_r(x, y, L1, L2):
    import math
    r = math.hypot(x, y)
    reach = min(max(r, abs(L1 - L2)), L1 + L2)
    xr, yr = x * reach / r, y * reach / r          # the nearest reachable point, along the target's direction
    c2 = max(-1.0, min(1.0, (reach * reach - L1 * L1 - L2 * L2) / (2 * L1 * L2)))
    s2 = math.sqrt(1 - c2 * c2)
    return (math.atan2(yr, xr) - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2))


def ik_3link_up_first(x, y, phi, L1, L2, L3):
    import math
    xw, yw = x - L3 * math.cos(phi), y - L3 * math.sin(phi)
    c2 = (xw * xw + yw * yw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    out = []
    for s2 in (-math.sqrt(1 - c2 * c2), math.sqrt(1 - c2 * c2)):     # elbow up first
        t0 = math.atan2(yw, xw) - math.atan2(L2 * s2, L1 + L2 * c2)
        t1 = math.atan2(s2, c2)
        out.append((t0, t1, phi - t0 - t1))
    return out


def ik_3link_none(x, y, phi, L1, L2, L3):
    import math
    xw, yw = x - L3 * math.cos(phi), y - L3 * math.sin(phi)
    c2 = (xw * xw + yw * yw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return None
    c2 = max(-1.0, min(1.0, c2))
    out = []
    for s2 in (math.sqrt(1 - c2 * c2), -math.sqrt(1 - c2 * c2)):
        t0 = math.atan2(yw, xw) - math.atan2(L2 * s2, L1 + L2 * c2)
        t1 = math.atan2(s2, c2)
        out.append((t0, t1, phi - t0 - t1))
    return out


def ik_3link_boundary_dropped(x, y, phi, L1, L2, L3):
    import math
    xw, yw = x - L3 * math.cos(phi), y - L3 * math.sin(phi)
    c2 = (xw * xw + yw * yw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    out = []
    for s2 in (math.sqrt(1 - c2 * c2), -math.sqrt(1 - c2 * c2)):
        t0 = math.atan2(yw, xw) - math.atan2(L2 * s2, L1 + L2 * c2)
        t1 = math.atan2(s2, c2)
        out.append((t0, t1, phi - t0 - t1))
    return out[:1] if abs(c2) == 1.0 else out


# ----------------------------------------------------------------------------- the picture


def _draw(name, case):
    """``--html``'s picture of a failing case (:attr:`Spec.draw`).

    The expected arm(s) in grey, the student's configuration(s) in colour, the
    target as a cross and the reach circles; for ``fk_2link``, the arm with the
    expected and the received tip.
    """
    args = case["args"]
    expected, received = case["expected"], case["received"]
    layouts = {"ik_2link": (4, 2, 2), "ik_2link_closest": (4, 2, 2), "ik_3link": (6, 3, 3),
               "ik_1link": (3, 2, 1), "fk_2link": (4, 2, 2)}
    if name not in layouts:
        return None
    n_args, _, width = layouts[name]
    a = floats(args, n_args)
    if a is None:
        return None
    cv = Canvas()
    ax = cv.ax
    if name == "fk_2link":
        t0, t1, L1, L2 = a
        if received is None or np.asarray(received, dtype=float).size != 2:
            return None
        draw_arm(ax, [t0, t1], [L1, L2], GREY, "the arm at (θ0, θ1)")
        if expected is not None:
            ax.plot(*np.asarray(expected, dtype=float).reshape(2), "x", color="C3", ms=9, mew=2,
                    label="expected tip")
        rx, ry = np.asarray(received, dtype=float).reshape(2)
        if math.isfinite(rx) and math.isfinite(ry):
            ax.plot(rx, ry, "o", color="C0", ms=7, label="your tip")
        planar_finish(ax, reach=[L1 + L2])
        style(ax, f"{name}(θ0={t0:.3g}, θ1={t1:.3g})")
        return cv.png_base64()
    if name == "ik_1link":
        x, y, L1 = a
        lengths = [L1]
        target = (x, y)
        exp_rows = [np.array([float(expected)])] if expected is not None and np.size(expected) == 1 else []
        got_rows = solutions(received, 1)
        title = f"{name}: target ({x:.3g}, {y:.3g})"
    elif name == "ik_3link":
        x, y, phi, L1, L2, L3 = a
        lengths = [L1, L2, L3]
        target = (x, y)
        exp_rows, got_rows = solutions(expected, 3), solutions(received, 3)
        title = f"{name}: target ({x:.3g}, {y:.3g}), φ={phi:.3g}"
    else:
        x, y, L1, L2 = a
        lengths = [L1, L2]
        target = (x, y)
        exp_rows, got_rows = solutions(expected, 2), solutions(received, 2)
        title = f"{name}: target ({x:.3g}, {y:.3g})"
    if received is None:
        return None
    for k, sol in enumerate(exp_rows):
        draw_arm(ax, sol, lengths, GREY, "expected" if k == 0 else None, lw=4, alpha=0.6,
                 ls="-" if k == 0 else "--")
    for k, sol in enumerate(got_rows):
        draw_arm(ax, sol, lengths, COLOURS[k % len(COLOURS)], f"yours #{k + 1}" if len(got_rows) > 1
                 else "yours", lw=2)
    ax.plot(*target, "x", color="C3", ms=10, mew=2, label="target")
    if not got_rows:
        empty = np.asarray(received, dtype=float).size == 0
        ax.text(0.5, 0.02, "you returned no solution" if empty else "your answer cannot be drawn (NaN?)",
                transform=ax.transAxes, ha="center", fontsize=7, color="C3")
    if not exp_rows and name in ("ik_2link", "ik_3link"):
        ax.text(0.5, 0.94, "out of reach: expected []", transform=ax.transAxes, ha="center",
                fontsize=7, color="0.3")
    reach = [sum(lengths)] if name != "ik_3link" else None
    if name in ("ik_2link", "ik_2link_closest"):
        reach = [L1 + L2, abs(L1 - L2)]
    planar_finish(ax, reach=reach)
    style(ax, title)
    return cv.png_base64()


# ----------------------------------------------------------------------------- the spec

_ONE_BRANCH = "only one elbow branch (elbow up is missing): return both, elbow down (s2 = +√(1−c2²)) first"
_ORDER = "the branches are in the wrong order: elbow down (s2 = +√(1−c2²)) first, then elbow up"
_ATAN = ("atan instead of atan2 loses the quadrant: atan(y/x) cannot tell (x, y) from (−x, −y); "
         "use atan2(y, x)")
_BOUNDARY = ("on the boundary of the work space (c2 = ±1: the arm stretched, or folded back) the two elbows "
             "coincide, and the task asks for both entries anyway: return [(θ0, θ1), (θ0, θ1)], not one")
_NONE = "when there is no solution the task asks for [] (an empty list), not None"

SPEC = Spec(
    exercise="ex05",
    title="Inverse kinematics of planar arms",
    version="5",
    n_hidden=10,
    functions=[
        Graded(
            name="fk_2link", points=2, compare_with="kinelib.ik.planar_fk",
            expected=lambda t0, t1, L1, L2: tuple(_ik("planar_fk")([t0, t1], [L1, L2])),
            generate=_fk_cases, public=[(0.0, np.pi / 2, 10.0, 7.0), (np.pi / 4, -np.pi / 4, 8.0, 8.0)],
            compare=compare_allclose,
            mistakes=[Mistake("second angle absolute", "θ1 is measured from the first link: the "
                              "second link points at θ0 + θ1", fk_2link_absolute_angles),
                      Mistake("degrees", "you used degrees: the angles are radians", fk_2link_degrees),
                      Mistake("sin and cos swapped", "x uses cos and y uses sin (x = L1 cos θ0 + ...)",
                              fk_2link_sin_cos_swapped)],
        ),
        Graded(
            name="ik_1link", points=2, compare_with="kinelib.ik.one_link",
            expected=lambda x, y, L1: float(_ik("one_link")(x, y, L1)),
            generate=_one_link_cases, public=[(0.0, 10.0, 10.0), (-3.0, -3.0, 10.0)],
            compare=judge_one_link, same=lambda e, g: judge_one_link(None, e, g).ok,
            expected_text=text_one_link,
            mistakes=[Mistake("atan instead of atan2", _ATAN, ik_1link_atan),
                      Mistake("atan2 arguments swapped", "atan2 takes (y, x), in that order",
                              ik_1link_swapped),
                      Mistake("degrees", "you returned degrees: the angles are radians", ik_1link_degrees)],
        ),
        Graded(
            name="ik_2link", points=4, compare_with="kinelib.ik.two_link",
            expected=lambda x, y, L1, L2: [tuple(map(float, s)) for s in _ik("two_link")(x, y, L1, L2)],
            generate=_two_link_cases,
            public=[(10.0, 7.0, 10.0, 7.0), (17.0, 0.0, 10.0, 7.0), (30.0, 0.0, 10.0, 7.0),
                    (-10.0, -7.0, 10.0, 7.0)],                     # x < 0: where atan loses the quadrant
            compare=judge_two_link, same=same_angles, expected_text=text_branches,
            mistakes=[Mistake("boundary entry dropped", _BOUNDARY, ik_2link_boundary_dropped),
                      Mistake("only one branch", _ONE_BRANCH, ik_2link_one_branch),
                      Mistake("elbow up first", _ORDER, ik_2link_up_first),
                      Mistake("divides by r at the base", "at the base (r = 0, reachable when L1 = L2: the "
                              "arm folded, θ1 = π, any θ0) the law of cosines' angle between the first link "
                              "and the target divides by r; atan2(s2·L2, L1 + c2·L2) needs no division",
                              ik_2link_divides_by_r, detect=_fails_at_base),
                      Mistake("atan instead of atan2", _ATAN, ik_2link_atan),
                      Mistake("θ0 offset added", "θ0 = atan2(y, x) − atan2(s2·L2, L1 + c2·L2): the angle "
                              "between the first link and the line to the target is subtracted (with +, each "
                              "θ0 belongs to the other elbow's θ1)", ik_2link_theta0_sign),
                      Mistake("None instead of []", _NONE, ik_2link_none, detect=_none_instead_of_empty),
                      Mistake("no reachability test", "test reachability first: the target is out of "
                              "reach when c2² > 1, then return []", ik_2link_no_reach_test,
                              detect=_nan_instead_of_empty),
                      Mistake("c2 not clipped", "on the boundary, rounding can put c2 just past ±1 "
                              "(1.0000000000000002): clip it into [-1, 1] before the square root, as the "
                              "task says, and return both entries", ik_2link_no_clip),
                      Mistake("clipped without a reachability test", "clip c2 only where rounding put it "
                              "past ±1 (by less than about 1e-12); a target farther out is out of reach: "
                              "return []", ik_2link_clip_everything)],
        ),
        Graded(
            name="ik_2link_closest", points=3, compare_with="kinelib.ik.two_link_closest",
            expected=lambda x, y, L1, L2: tuple(map(float, _ik("two_link_closest")(x, y, L1, L2))),
            generate=_closest_cases,
            public=[(10.0, 7.0, 10.0, 7.0), (40.0, 0.0, 10.0, 7.0), (1.0, 1.0, 12.0, 5.0),
                    (1.0, 1.0, 5.0, 12.0)],                        # the hole with L2 > L1: the fold's direction
            compare=judge_closest, same=same_angles, expected_text=text_closest,
            mistakes=[Mistake("only the outer circle", "the closest point is on the outer circle only "
                              "when the target is too far; inside the inner hole (r < |L1 − L2|) it is "
                              "on the inner circle, with the elbow folded back",
                              ik_2link_closest_outer_only),
                      Mistake("folded the wrong way", "inside the hole with L2 > L1, the folded arm's "
                              "tip lies on the far side of the base: θ0 = atan2(y, x) + π; "
                              "atan2(L2·s2, L1 + L2·c2) gives it, atan of the ratio does not",
                              ik_2link_closest_atan_fold),
                      Mistake("no answer when out of reach", "always return one (θ0, θ1): when the "
                              "target is out of reach, aim at the closest reachable point",
                              ik_2link_closest_none, detect=_no_answer_when_unreachable),
                      Mistake("divides by r at the base", "at the base (r = 0) every direction is as close "
                              "as any other: scaling (x, y) by reach / r divides by zero there; pick any "
                              "direction (atan2(0, 0) = 0 will do)", ik_2link_closest_divides_by_r,
                              detect=_fails_at_base)],
        ),
        Graded(
            name="ik_3link", points=4, compare_with="kinelib.ik.three_link",
            expected=lambda *a: [tuple(map(float, s)) for s in _ik("three_link")(*a)],
            generate=_three_link_cases,
            public=[(13.0, 7.0, 0.0, 10.0, 7.0, 3.0), (0.0, 20.0, np.pi / 2, 10.0, 7.0, 3.0),
                    (30.0, 0.0, 0.0, 10.0, 7.0, 3.0)],             # the wrist out of reach: []
            compare=judge_three_link, same=same_angles, expected_text=text_branches,
            mistakes=[Mistake("wrist on the wrong side", "the wrist is at the target minus the tool: "
                              "(x − L3 cos φ, y − L3 sin φ)", ik_3link_wrist_plus),
                      Mistake("boundary entry dropped", _BOUNDARY, ik_3link_boundary_dropped),
                      Mistake("only one branch", _ONE_BRANCH, ik_3link_one_branch),
                      Mistake("elbow up first", _ORDER, ik_3link_up_first),
                      Mistake("θ2 = φ", "φ is the tool's absolute angle: θ2 = φ − θ0 − θ1",
                              ik_3link_absolute_phi),
                      Mistake("None instead of []", _NONE, ik_3link_none, detect=_none_instead_of_empty)],
            off_limits=("kinelib.ik.two_link",),
        ),
    ],
    draw=_draw,
)
