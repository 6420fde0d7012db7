"""ex05's answers: the expected values, the hidden cases, the wrong versions and the pictures (what
only the grader knows).

The student edition ships another ``answers.py`` in its place, with the values of these on the
public cases recorded (``tools/release.py``).  The expected values are kinelib's solvers'
(``compare_with``), as lists of tuples.  Every wrong version is a module-level function, one slip
from the answer, registered under its graded function and its mistake's name (the hint is in
``public.py``).  The IK answers' slips share the answer: ``_two_link`` (``ik_2link`` by the
statement's rules, the solution's formulas), ``_three_link`` (the wrist, then ``_two_link``) and
``_closest`` (``ik_2link_closest``) take the slip as an argument.  Every wrong version is
self-contained within this file (math or numpy imported inside), so that the tests paste it into a
submission (``base.wrong_source``).
"""

from __future__ import annotations

import math

import numpy as np

from ...drawing import COLOURS, GREY, Canvas, draw_arm, floats, planar_finish, solutions, style  # no mpl
from ..base import WrongVersions

WRONG = WrongVersions()

# ----------------------------------------------------------------------------- the expected values (kinelib's)


def _ik(name):
    """kinelib.ik's solver ``name`` (the reference; imported when first used)."""
    import kinelib.ik
    return getattr(kinelib.ik, name)


def expected_fk_2link(t0, t1, L1, L2):
    return tuple(_ik("planar_fk")([t0, t1], [L1, L2]))


def expected_ik_1link(x, y, L1):
    return float(_ik("one_link")(x, y, L1))


def expected_ik_2link(x, y, L1, L2):
    return [tuple(map(float, s)) for s in _ik("two_link")(x, y, L1, L2)]


def expected_ik_2link_closest(x, y, L1, L2):
    return tuple(map(float, _ik("two_link_closest")(x, y, L1, L2)))


def expected_ik_3link(x, y, phi, L1, L2, L3):
    return [tuple(map(float, s)) for s in _ik("three_link")(x, y, phi, L1, L2, L3)]


# ----------------------------------------------------------------------------- the hidden cases

_LENGTHS = [(10.0, 7.0), (8.0, 8.0), (12.0, 5.0), (6.0, 9.0)]


def _polar(r, a):
    return float(r * math.cos(a)), float(r * math.sin(a))


def fk_cases(rng, n=8):
    return [(*(float(t) for t in rng.uniform(-np.pi, np.pi, 2)), *_LENGTHS[k % 4]) for k in range(n)]


def one_link_cases(rng, n=8):
    """One target per quadrant, random ones, then (appended) the base twice: any angle, but an angle."""
    cases = []
    for k in range(n):
        a = rng.uniform(-np.pi, np.pi) if k >= 4 else (k + 0.5) * np.pi / 2  # one per quadrant
        cases.append((*_polar(rng.uniform(2, 30), a), 10.0))
    return cases + [(0.0, 0.0, 4.0), (0.0, 0.0, 25.0)]


def two_link_cases(rng, n=10):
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
    return cases + _more_two_link(rng)


def _more_two_link(rng):
    """A second hidden case for each rule the first ten have once (drawn after them: they stay as they were).

    The inner boundary where rounding puts c2 just below −1 (clipped: both entries); just inside the
    hole by 1e-3 (out of reach: the clip must not swallow it); the base with L1 = L2 again; the hole
    with L1 > L2 and with L2 > L1 ([]); far out of reach again.
    """
    more = []
    L1, L2 = 12.0, 5.0
    for _ in range(500):
        x, y = _polar(L1 - L2, rng.uniform(-np.pi, np.pi))
        if (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2) < -1:
            more.append((x, y, L1, L2))
            break
    more.append((*_polar(3.0 - 1e-3, rng.uniform(-np.pi, np.pi)), 10.0, 7.0))
    more.append((0.0, 0.0, 3.5, 3.5))
    more.append((*_polar(rng.uniform(0.3, 6.5), rng.uniform(-np.pi, np.pi)), 12.0, 5.0))
    more.append((*_polar(rng.uniform(0.3, 2.5), rng.uniform(-np.pi, np.pi)), 6.0, 9.0))
    more.append((*_polar(rng.uniform(16, 25), rng.uniform(-np.pi, np.pi)), 6.0, 9.0))
    return more


def closest_cases(rng, n=10):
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
    # appended (the first ten stay as they were): the hole again, with L1 > L2 and with L2 > L1
    return cases + [(*_polar(rng.uniform(0.2, 6.5), rng.uniform(-np.pi, np.pi)), 12.0, 5.0),
                    (*_polar(rng.uniform(0.2, 6.5), rng.uniform(-np.pi, np.pi)), 5.0, 12.0)]


def three_link_cases(rng, n=10):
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
    # appended: the wrist exactly on the inner boundary, (−3, 0) (c2 = −1: folded back, two equal entries)
    return cases + [(-3.0, 3.0, np.pi / 2, 10.0, 7.0, 3.0)]


# ----------------------------------------------------------------------------- the wrong versions: fk_2link, ik_1link


@WRONG("fk_2link", "second angle absolute")
def fk_2link_absolute_angles(theta0, theta1, L1, L2):
    import numpy as np
    return (L1 * np.cos(theta0) + L2 * np.cos(theta1), L1 * np.sin(theta0) + L2 * np.sin(theta1))


@WRONG("fk_2link", "degrees")
def fk_2link_degrees(theta0, theta1, L1, L2):
    import numpy as np
    t0, t01 = np.radians(theta0), np.radians(theta0 + theta1)
    return (L1 * np.cos(t0) + L2 * np.cos(t01), L1 * np.sin(t0) + L2 * np.sin(t01))


@WRONG("fk_2link", "sin and cos swapped")
def fk_2link_sin_cos_swapped(theta0, theta1, L1, L2):
    import numpy as np
    return (L1 * np.sin(theta0) + L2 * np.sin(theta0 + theta1),
            L1 * np.cos(theta0) + L2 * np.cos(theta0 + theta1))


@WRONG("fk_2link", "L1 and L2 swapped")
def fk_2link_lengths_swapped(theta0, theta1, L1, L2):
    import numpy as np
    return (L2 * np.cos(theta0) + L1 * np.cos(theta0 + theta1), L2 * np.sin(theta0) + L1 * np.sin(theta0 + theta1))


@WRONG("ik_1link", "None off the circle")
def ik_1link_none_off_circle(x, y, L1):
    import numpy as np
    if abs(np.hypot(x, y) - L1) > 1e-9:
        return None                     # "reachable only when r = L1"
    return float(np.arctan2(y, x))


@WRONG("ik_1link", "atan instead of atan2")
def ik_1link_atan(x, y, L1):
    import numpy as np
    return float(np.arctan(y / x))


@WRONG("ik_1link", "atan2 arguments swapped")
def ik_1link_swapped(x, y, L1):
    import numpy as np
    return float(np.arctan2(x, y))


@WRONG("ik_1link", "degrees")
def ik_1link_degrees(x, y, L1):
    import numpy as np
    return float(np.degrees(np.arctan2(y, x)))


# ----------------------------------------------------------------------------- the wrong versions: ik_2link


def _two_link(x, y, L1, L2, signs=(1, -1), offset_sign=-1.0, atan=False, reach_test=True, clip=True,
              boundary_once=False, none_out_of_reach=False, strict=False, swap=False, c2_sign=1.0,
              degrees=False):
    """ik_2link by the statement's rules (the solution's formulas), the slip an argument.

    ``signs``: the elbows' s2 signs, in order (elbow down first); ``offset_sign``: how θ0 takes the
    angle between the first link and the line to the target (subtracted); ``atan``: atan(y/x) for
    atan2(y, x); ``reach_test``: [] when c2² > 1 + 1e-12; ``clip``: c2 clipped into [−1, 1];
    ``boundary_once``: one entry where c2 = ±1; ``none_out_of_reach``: None for []; ``strict``: []
    where c2² >= 1 (the boundary too); ``swap``: L1 and L2 exchanged in θ0's offset; ``c2_sign``: −1
    for the interior angle's cosine; ``degrees``: the angles returned in degrees.
    """
    import math
    c2 = c2_sign * (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if (reach_test and c2 * c2 > 1 + 1e-12) or (strict and c2 * c2 >= 1):
        return None if none_out_of_reach else []
    if swap:
        L1, L2 = L2, L1
    if clip:
        c2 = max(-1.0, min(1.0, c2))
    out = []
    for sign in signs:
        s2 = sign * math.sqrt(1 - c2 * c2)      # past ±1 unclipped: math.sqrt raises ValueError
        direction = math.atan(y / x) if atan else math.atan2(y, x)
        out.append((direction + offset_sign * math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2)))
    if degrees:
        out = [(math.degrees(t0), math.degrees(t1)) for t0, t1 in out]
    return out[:1] if boundary_once and abs(c2) == 1.0 else out


@WRONG("ik_2link", "boundary entry dropped")
def ik_2link_boundary_dropped(x, y, L1, L2):
    return _two_link(x, y, L1, L2, boundary_once=True)     # "the two coincide": one entry on the boundary


@WRONG("ik_2link", "only one branch")
def ik_2link_one_branch(x, y, L1, L2):
    return _two_link(x, y, L1, L2, signs=(1,))


@WRONG("ik_2link", "elbow up first")
def ik_2link_up_first(x, y, L1, L2):
    return _two_link(x, y, L1, L2, signs=(-1, 1))


@WRONG("ik_2link", "divides by r at the base")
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


@WRONG("ik_2link", "atan instead of atan2")
def ik_2link_atan(x, y, L1, L2):
    return _two_link(x, y, L1, L2, atan=True)


@WRONG("ik_2link", "θ0 offset added")
def ik_2link_theta0_sign(x, y, L1, L2):
    return _two_link(x, y, L1, L2, offset_sign=1.0)


@WRONG("ik_2link", "None instead of []")
def ik_2link_none(x, y, L1, L2):
    return _two_link(x, y, L1, L2, none_out_of_reach=True)


@WRONG("ik_2link", "boundary counted as out of reach")
def ik_2link_boundary_out(x, y, L1, L2):
    return _two_link(x, y, L1, L2, strict=True)


@WRONG("ik_2link", "L1 and L2 swapped")
def ik_2link_lengths_swapped(x, y, L1, L2):
    return _two_link(x, y, L1, L2, swap=True)


@WRONG("ik_2link", "interior angle")
def ik_2link_interior_angle(x, y, L1, L2):
    return _two_link(x, y, L1, L2, c2_sign=-1.0)


@WRONG("ik_2link", "degrees")
def ik_2link_degrees(x, y, L1, L2):
    return _two_link(x, y, L1, L2, degrees=True)


@WRONG("ik_2link", "no reachability test")
def ik_2link_no_reach_test(x, y, L1, L2):
    # written with numpy, as the mistake shows: np.sqrt past its domain gives the NaN the hint's
    # detector knows (math.sqrt would raise)
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    out = []
    with np.errstate(invalid="ignore"):
        for sign in (1, -1):
            s2 = sign * np.sqrt(1 - c2 * c2)
            out.append((float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)),
                        float(np.arctan2(s2, c2))))
    return out


@WRONG("ik_2link", "c2 not clipped")
def ik_2link_no_clip(x, y, L1, L2):
    return _two_link(x, y, L1, L2, clip=False)


@WRONG("ik_2link", "clipped without a reachability test")
def ik_2link_clip_everything(x, y, L1, L2):
    return _two_link(x, y, L1, L2, reach_test=False)


# ----------------------------------------------------------------------------- the wrong versions: ik_2link_closest


def _closest(x, y, L1, L2, atan_fold=False, scale_by_r=False, swap_atan2=False):
    """ik_2link_closest (the nearest reachable radius along the target's direction), the slip an argument.

    ``atan_fold``: the angle between the first link and the line to the tip by atan of the ratio;
    ``scale_by_r``: the nearest reachable point as (x, y)·reach / r (a division by zero at the base);
    ``swap_atan2``: the target's direction as atan2(x, y).
    """
    import math
    r = math.hypot(x, y)
    reach = min(max(r, abs(L1 - L2)), L1 + L2)
    if scale_by_r:
        xr, yr = x * reach / r, y * reach / r      # the nearest reachable point, along the target's direction
        a = math.atan2(yr, xr)
    elif swap_atan2:
        a = math.atan2(x, y)
    else:
        a = math.atan2(y, x) if r > 0 else 0.0
    c2 = max(-1.0, min(1.0, (reach * reach - L1 * L1 - L2 * L2) / (2 * L1 * L2)))
    s2 = math.sqrt(1 - c2 * c2)
    k = L1 + L2 * c2
    offset = (math.atan(L2 * s2 / k) if k else 0.0) if atan_fold else math.atan2(L2 * s2, k)
    return (a - offset, math.atan2(s2, c2))


@WRONG("ik_2link_closest", "only the outer circle")
def ik_2link_closest_outer_only(x, y, L1, L2):
    # numpy's, as the mistake shows: inside the hole c2 < −1 and np.sqrt gives NaN
    import numpy as np
    r = np.hypot(x, y)
    if r > L1 + L2:
        x, y = x * (L1 + L2) / r, y * (L1 + L2) / r
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    with np.errstate(invalid="ignore"):
        s2 = np.sqrt(1 - min(c2, 1.0) ** 2)
    return (float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2)))


@WRONG("ik_2link_closest", "folded the wrong way")
def ik_2link_closest_atan_fold(x, y, L1, L2):
    return _closest(x, y, L1, L2, atan_fold=True)


@WRONG("ik_2link_closest", "no answer when out of reach")
def ik_2link_closest_none(x, y, L1, L2):
    import numpy as np
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1:
        return None
    s2 = np.sqrt(1 - c2 * c2)
    return (float(np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)), float(np.arctan2(s2, c2)))


@WRONG("ik_2link_closest", "divides by r at the base")
def ik_2link_closest_divides_by_r(x, y, L1, L2):
    return _closest(x, y, L1, L2, scale_by_r=True)


@WRONG("ik_2link_closest", "inner radius without abs")
def ik_2link_closest_inner_no_abs(x, y, L1, L2):
    import math
    r = math.hypot(x, y)
    reach = min(max(r, L1 - L2), L1 + L2)          # L1 − L2 < 0 when L2 > L1: the hole is left as it is
    a = math.atan2(y, x)
    return _two_link(reach * math.cos(a), reach * math.sin(a), L1, L2)[0]   # []: IndexError


@WRONG("ik_2link_closest", "atan2 arguments swapped")
def ik_2link_closest_atan2_swapped(x, y, L1, L2):
    return _closest(x, y, L1, L2, swap_atan2=True)


# ----------------------------------------------------------------------------- the wrong versions: ik_3link


def _three_link(x, y, phi, L1, L2, L3, wrist_sign=-1.0, absolute_phi=False, no_theta0=False,
                wrist_swapped=False, phi_degrees=False, **slip):
    """ik_3link: the wrist at the target minus the tool, then ``_two_link`` (``slip``), θ2 = φ − θ0 − θ1;
    the slip an argument (``wrist_sign``: the tool subtracted; ``absolute_phi``: θ2 = φ; ``no_theta0``:
    θ2 = φ − θ1; ``wrist_swapped``: sin and cos exchanged in the wrist; ``phi_degrees``: φ read as
    degrees)."""
    import math
    if phi_degrees:
        phi = math.radians(phi)
    c, s = (math.sin(phi), math.cos(phi)) if wrist_swapped else (math.cos(phi), math.sin(phi))
    xw, yw = x + wrist_sign * L3 * c, y + wrist_sign * L3 * s
    pairs = _two_link(xw, yw, L1, L2, **slip)
    if pairs is None:
        return None
    if absolute_phi:
        return [(t0, t1, phi) for t0, t1 in pairs]
    return [(t0, t1, phi - t1 if no_theta0 else phi - t0 - t1) for t0, t1 in pairs]


@WRONG("ik_3link", "wrist on the wrong side")
def ik_3link_wrist_plus(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, wrist_sign=1.0)


@WRONG("ik_3link", "boundary entry dropped")
def ik_3link_boundary_dropped(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, boundary_once=True)


@WRONG("ik_3link", "only one branch")
def ik_3link_one_branch(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, signs=(1,))


@WRONG("ik_3link", "elbow up first")
def ik_3link_up_first(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, signs=(-1, 1))


@WRONG("ik_3link", "θ2 = φ")
def ik_3link_absolute_phi(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, absolute_phi=True)


@WRONG("ik_3link", "θ2 misses θ0")
def ik_3link_theta2_misses_theta0(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, no_theta0=True)


@WRONG("ik_3link", "wrist with sin and cos swapped")
def ik_3link_wrist_swapped(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, wrist_swapped=True)


@WRONG("ik_3link", "degrees")
def ik_3link_phi_degrees(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, phi_degrees=True)


@WRONG("ik_3link", "None instead of []")
def ik_3link_none(x, y, phi, L1, L2, L3):
    return _three_link(x, y, phi, L1, L2, L3, none_out_of_reach=True)


# ----------------------------------------------------------------------------- the picture


def draw(name, case):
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

