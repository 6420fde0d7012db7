"""Analytic IK of the lecture's planar arms ("Solving the 1-Link Arm", "Solving the 2-Link
Planar Arm", "Two Possible Solutions", "Solving the 3-Link Planar Arm").

Angles are the lecture's θ0, θ1, θ2: each joint turns the rest of the arm,
so link i points at θ0 + ... + θi.  Link lengths L1, L2, L3 are positive.
Every solver here takes numbers or arrays of targets (they broadcast) and
never returns NaN: where a target cannot be reached it returns the closest
configuration and says so.

Examples
--------
>>> import numpy as np
>>> sols = two_link(1.0, 1.0, 1.0, 1.0)
>>> [tuple(round(a, 6) for a in s) for s in sols]
[(0.0, 1.570796), (1.570796, -1.570796)]
>>> two_link(3.0, 0.0, 1.0, 1.0)
[]
>>> [round(v, 6) for v in two_link_closest(3.0, 0.0, 1.0, 1.0)]
[0.0, 0.0]
"""

from __future__ import annotations

import math

import numpy as np

from ._angles import TOL, check_limits, fit, scalar_or_array, wrap
from .result import IKResult

__all__ = ["planar_fk", "one_link", "two_link", "two_link_closest", "three_link", "three_link_free"]

C2_TOL = 1e-12  # a target whose c2 is this far past ±1 still counts as on the boundary


def check_lengths(*lengths):
    out = []
    for i, L in enumerate(lengths, start=1):
        if isinstance(L, bool):
            raise TypeError(f"L{i} must be a number, not a bool")
        try:
            L = float(L)
        except (TypeError, ValueError):
            raise TypeError(f"L{i} must be a positive number, got {L!r}") from None
        if not (L > 0 and math.isfinite(L)):
            raise ValueError(f"link length L{i} must be positive and finite, got {L!r}")
        out.append(L)
    return out


def _coords(**named):
    """Targets as float arrays broadcast together (shape () for numbers)."""
    arrays = []
    for name, v in named.items():
        try:
            a = np.asarray(v, dtype=float)
        except (TypeError, ValueError):
            raise TypeError(f"{name} must be a number or an array of numbers, got {v!r}") from None
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name} must be finite (got NaN or inf)")
        arrays.append(a)
    try:
        return np.broadcast_arrays(*arrays)
    except ValueError:
        raise ValueError("target coordinates must have the same shape (or broadcast): "
                         + ", ".join(f"{n} {np.shape(v)}" for n, v in named.items())) from None


def planar_fk(thetas, lengths):
    """The tip ``(x, y)`` of a planar arm with joint angles ``thetas`` (lecture: θ cumulative).

    ``thetas[i]`` is θi (a number or an array; they broadcast); link i points
    at θ0 + ... + θi and is ``lengths[i]`` long.

    Examples
    --------
    >>> import numpy as np
    >>> x, y = planar_fk([np.pi / 2, -np.pi / 2], [10, 5])
    >>> round(float(x), 9), round(float(y), 9)
    (5.0, 10.0)
    """
    if len(thetas) != len(lengths):
        raise ValueError(f"give one angle per link: {len(thetas)} angles, {len(lengths)} lengths")
    lengths = [float(L) for L in lengths]
    x = y = 0.0
    heading = 0.0
    for theta, L in zip(thetas, lengths):
        heading = heading + np.asarray(theta, dtype=float)
        x = x + L * np.cos(heading)
        y = y + L * np.sin(heading)
    return scalar_or_array(x), scalar_or_array(y)


def one_link(x, y, L1=1.0, limits=None):
    """θ0 = atan2(y, x) (lecture: "Solving the 1-Link Arm").

    Reachable only when ``L1 = √(x² + y²)``; off the circle this angle points
    at the target, which puts the tip at the closest reachable point.  With
    ``limits=(lo, hi)`` the angle is the closest one inside them.

    Examples
    --------
    >>> round(one_link(0.0, 2.0, 1.0), 6)
    1.570796
    """
    check_lengths(L1)
    x, y = _coords(x=x, y=y)
    theta0 = np.arctan2(y, x)
    if limits is not None:
        theta0 = _closest_in_limits(theta0, check_limits([limits], 1)[0])
    return scalar_or_array(theta0)


def _closest_in_limits(theta, limits):
    """The angle in ``limits`` nearest (on the circle) to ``theta``."""
    t, ok = fit(theta, limits)
    if limits is None:
        return t
    lo, hi = limits
    d_lo = np.abs(wrap(theta - lo))
    d_hi = np.abs(wrap(theta - hi))
    return np.where(ok, t, np.where(d_lo <= d_hi, lo, hi))


def two_link_branches(x, y, L1, L2):
    """The lecture's two branches, elbow down (s2+) then elbow up (s2−), and where they are exact.

    c2 is clipped onto [−1, 1], so an unreachable target gets the arm
    stretched (c2 = 1) or folded (c2 = −1) towards it: the closest point.
    """
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    reachable = np.abs(c2) <= 1 + C2_TOL
    # on the boundary up to round-off: snap to ±1 so the two branches coincide exactly
    c2 = np.where(np.abs(c2) >= 1 - C2_TOL, np.sign(c2), c2)
    s2 = np.sqrt(1 - c2 * c2)  # s2+ (elbow down)
    theta1 = np.arctan2(s2, c2)
    K1, K2 = L1 + c2 * L2, s2 * L2
    bearing, gamma = np.arctan2(y, x), np.arctan2(K2, K1)
    # s2− = −s2+: atan2 is odd in its first argument, so elbow up negates θ1 and atan2(K2, K1); on the
    # boundary (s2 = 0) the two branches are one and both keep atan2(+0, c2) (π, not −π, when folded)
    other = np.where(s2 > 0, -1.0, 1.0)
    branches = [(wrap(bearing - gamma), theta1), (wrap(bearing - other * gamma), other * theta1)]
    return branches, reachable


def _tip_distance(thetas, lengths, x, y):
    px, py = planar_fk(thetas, lengths)
    return np.hypot(px - x, py - y)


def _package(branches, valid, closest_of, lengths, x, y, names, extra=None):
    """Build the IKResult: plain float tuples for one target, arrays for a batch.

    ``closest_of(mask)`` returns the closest configuration (a list of arrays)
    for the targets selected by ``mask``; it is called only for the targets
    no branch solves.
    """
    valid = np.asarray(valid)
    batch = np.ndim(x) > 0
    any_valid = valid.any(axis=0)
    closest = [np.zeros(np.shape(x)) for _ in names]
    if not np.all(any_valid):
        miss = ~any_valid
        for j, v in enumerate(closest_of(miss)):
            closest[j][miss] = v
    # q: the first valid branch, else the closest configuration
    first = np.argmax(valid, axis=0)
    q_cols = []
    for j in range(len(names)):
        stack = np.stack([np.broadcast_to(b[j], np.shape(x)) for b in branches]) if branches else None
        chosen = np.take_along_axis(stack, first[None], 0)[0] if branches else closest[j]
        q_cols.append(np.where(any_valid, chosen, closest[j]))
    # exact branches have residual 0 (up to round-off); measure the others
    residual = np.zeros(np.shape(x))
    if not np.all(any_valid):
        miss = ~any_valid
        residual[miss] = _tip_distance([c[miss] for c in q_cols], lengths, x[miss], y[miss])
    q = {name: scalar_or_array(v) for name, v in zip(names, q_cols)}
    extra = dict(extra or {})
    why = extra.pop("why", "the target is out of reach")
    return IKResult.from_branches(branches, valid, q, residual, why, **extra)


def two_link(x, y, L1, L2, limits=None):
    """Every (θ0, θ1) putting a 2-link arm's tip at (x, y) (lecture: "Solving the 2-Link Planar Arm").

    In the lecture's algebra::

        c2 = (x² + y² − L1² − L2²) / (2 L1 L2)        reachable if c2² ≤ 1
        s2± = ±√(1 − c2²),   θ1± = atan2(s2±, c2)
        K1 = L1 + c2 L2,     K2 = s2± L2
        θ0 = atan2(y, x) − atan2(K2, K1)

    Parameters
    ----------
    x, y : float or array
        The target; arrays of targets are solved together.
    L1, L2 : float
        Link lengths (positive).
    limits : ((lo0, hi0), (lo1, hi1)) or None
        Joint limits in radians (either pair may be None); only branches inside
        them are kept (an angle may be shifted by 2π to fit).

    Returns
    -------
    IKResult
        A list of ``(θ0, θ1)``: elbow down (s2+) first, then elbow up; both
        entries (equal) on the boundary c2 = ±1; ``[]`` when unreachable.
        θ0 is wrapped to (−π, π].  ``.q`` holds the first branch, or the
        closest reachable configuration (:func:`two_link_closest`) with
        ``success=False``.  For arrays of targets the list always holds both
        branches as arrays and ``.valid`` (2, N) says where each one is exact.

    Examples
    --------
    >>> sols = two_link(0.0, 2.0, 1.0, 1.0)      # on the boundary: two equal entries
    >>> len(sols), [round(a, 6) for a in sols[0]]
    (2, [1.570796, 0.0])
    >>> sols = two_link(1.0, 1.0, 1.0, 1.0, limits=[(0, 2), (-2, 0)])   # elbow up only
    >>> [tuple(round(a, 6) for a in s) for s in sols]
    [(1.570796, -1.570796)]
    """
    L1, L2 = check_lengths(L1, L2)
    lim = check_limits(limits, 2)
    x, y = _coords(x=x, y=y)
    branches, reachable = two_link_branches(x, y, L1, L2)
    if limits is None:
        fitted, valid = branches, [reachable, reachable]

        def closest_of(m):  # c2 clipped: the lecture's formula already gives the closest point
            return [branches[0][0][m], branches[0][1][m]]
    else:
        fitted, valid = [], []
        for theta0, theta1 in branches:
            t0, ok0 = fit(theta0, lim[0])
            t1, ok1 = fit(theta1, lim[1])
            fitted.append((t0, t1))
            valid.append(reachable & ok0 & ok1)

        def closest_of(m):
            return _two_link_closest(x[m], y[m], L1, L2, lim)

    why = "the target is out of reach" if limits is None else "no branch reaches the target within the joint limits"
    return _package(fitted, valid, closest_of, [L1, L2], x, y, ["J0", "J1"], {"why": why})


def _two_link_closest(x, y, L1, L2, lim):
    """Closest configuration inside the limits, by checking every candidate for the minimum.

    The squared distance from the tip to the target is smooth on the box of
    joint limits, so its minimum lies (a) at an interior critical point, (b) at
    a critical point along an edge (one joint at a limit), or (c) at a corner.
    (a): an exact solution, or the arm straight/folded (θ1 = 0 or π) on the
    line through the target.  (b): with θ0 fixed, the tip turns on a circle
    about the elbow, nearest at θ1 = atan2(target − elbow) − θ0; with θ1 fixed
    the tip turns on a circle about the base, nearest at the lecture's θ0.
    Checking all of them and keeping the nearest one is therefore exact.
    """
    branches, _ = two_link_branches(x, y, L1, L2)
    alpha = np.arctan2(y, x)
    cands = list(branches)
    for theta1 in (0.0, math.pi):
        for turn in (0.0, math.pi):
            cands.append((alpha + turn, np.full_like(alpha, theta1)))
    if lim[0] is not None:
        for edge in lim[0]:
            if not math.isfinite(edge):
                continue
            t0 = np.full_like(alpha, edge)
            ex, ey = L1 * math.cos(edge), L1 * math.sin(edge)
            cands.append((t0, np.arctan2(y - ey, x - ex) - edge))
            if lim[1] is not None:
                cands += [(t0, np.full_like(alpha, e)) for e in lim[1] if math.isfinite(e)]
    if lim[1] is not None:
        for edge in lim[1]:
            if not math.isfinite(edge):
                continue
            t0 = alpha - math.atan2(L2 * math.sin(edge), L1 + L2 * math.cos(edge))
            cands.append((t0, np.full_like(alpha, edge)))
    best_d = np.full(np.shape(alpha), np.inf)
    best = [np.zeros(np.shape(alpha)), np.zeros(np.shape(alpha))]
    for theta0, theta1 in cands:
        t0, ok0 = fit(theta0, lim[0])
        t1, ok1 = fit(theta1, lim[1])
        d = np.where(ok0 & ok1, _tip_distance([t0, t1], [L1, L2], x, y), np.inf)
        better = d < best_d - 1e-12
        best_d = np.where(better, d, best_d)
        best = [np.where(better, t0, best[0]), np.where(better, t1, best[1])]
    return best


def two_link_closest(x, y, L1, L2, limits=None):
    """One (θ0, θ1) putting the tip as close as possible to (x, y); exact when reachable.

    Without limits: the lecture's formula with c2 clipped onto [−1, 1] (the
    arm stretched towards a far target, folded towards a near one).  With
    limits: the nearest of the candidates listed in the notes, which is
    provably the closest configuration inside the limits.

    Notes
    -----
    See :func:`_two_link_closest` for why the candidate list is complete.

    Examples
    --------
    >>> [round(v, 6) for v in two_link_closest(0.0, 5.0, 2.0, 1.0)]   # too far: stretch
    [1.570796, 0.0]
    >>> [round(v, 6) for v in two_link_closest(0.1, 0.0, 2.0, 1.0)]   # too near: fold
    [0.0, 3.141593]
    """
    L1, L2 = check_lengths(L1, L2)
    lim = check_limits(limits, 2)
    x, y = _coords(x=x, y=y)
    branches, reachable = two_link_branches(x, y, L1, L2)
    if limits is None:
        theta0, theta1 = branches[0]  # clipped c2: exact or closest
    else:
        theta0, theta1 = _two_link_closest(x, y, L1, L2, lim)
    return scalar_or_array(theta0), scalar_or_array(theta1)


def three_link(x, y, phi, L1, L2, L3, limits=None):
    """Every (θ0, θ1, θ2) with tool angle θ0 + θ1 + θ2 = φ reaching (x, y).

    Lecture: "Solving the 3-Link Planar Arm": the wrist must be at
    ``(x − L3 cos φ, y − L3 sin φ)``; solve the 2-link problem for the wrist,
    then θ2 = φ − θ0 − θ1.

    Parameters
    ----------
    x, y, phi : float or array
    L1, L2, L3 : float
    limits : three (lo, hi) pairs or None
        With a limit on θ2 it is shifted by 2π to fit (so the sum equals φ
        modulo 2π); without one θ0 + θ1 + θ2 = φ exactly.

    Returns
    -------
    IKResult
        Branches ``(θ0, θ1, θ2)``, elbow down first; ``[]`` when none.

    Examples
    --------
    >>> sols = three_link(1.0, 2.0, math.pi / 2, 1.0, 1.0, 1.0)
    >>> [tuple(round(a, 6) + 0.0 for a in s) for s in sols]
    [(0.0, 1.570796, 0.0), (1.570796, -1.570796, 1.570796)]
    """
    L1, L2, L3 = check_lengths(L1, L2, L3)
    lim = check_limits(limits, 3)
    x, y, phi = _coords(x=x, y=y, phi=phi)
    xw, yw = x - L3 * np.cos(phi), y - L3 * np.sin(phi)
    branches, reachable = two_link_branches(xw, yw, L1, L2)
    fitted, valid = [], []
    for theta0, theta1 in branches:
        t0, ok0 = fit(theta0, lim[0])
        t1, ok1 = fit(theta1, lim[1])
        theta2 = phi - t0 - t1
        t2, ok2 = fit(theta2, lim[2]) if lim[2] is not None else (theta2, True)
        fitted.append((t0, t1, t2))
        valid.append(reachable & ok0 & ok1 & ok2)
    def closest_of(m):
        # closest wrist, then the tool angle as near φ as the limits allow: a good
        # approximation, not a proven optimum (use kinelib.ik.solve for that)
        w0, w1 = _two_link_closest(xw[m], yw[m], L1, L2, lim[:2])
        theta2 = phi[m] - w0 - w1
        return [w0, w1, _closest_in_limits(theta2, lim[2]) if lim[2] is not None else theta2]

    why = ("the wrist point is out of reach for this tool angle" if limits is None
           else "no branch reaches the target with this tool angle within the joint limits")
    return _package(fitted, valid, closest_of, [L1, L2, L3], x, y, ["J0", "J1", "J2"],
                    {"why": why, "phi": scalar_or_array(phi)})


def three_link_free(x, y, L1, L2, L3, limits=None, phi0=None, step=math.radians(1.0)):
    """3-link IK when the tool angle φ is free: search φ outwards from ``phi0``.

    Lecture: "If you don't know φ, pick an arbitrary starting value and search
    from there until you find a solution that works."  Tries φ0, φ0 + step,
    φ0 − step, φ0 + 2·step, ... round the circle and returns the
    :func:`three_link` result of the first φ that has a branch; ``.phi`` is
    that φ.  With no φ on the grid working, returns ``[]`` with the closest
    configuration found on the grid (``success=False``).

    Parameters
    ----------
    x, y : float
        One target (the search is per target).
    phi0 : float, optional
        Where the search starts; by default the direction of the target, atan2(y, x).
    step : float
        Grid step of the search in radians.

    Examples
    --------
    >>> r = three_link_free(2.5, 0.0, 1.0, 1.0, 1.0)
    >>> r.success, round(r.phi, 6)
    (True, 0.0)
    """
    if np.ndim(x) or np.ndim(y):
        raise ValueError("three_link_free solves one target at a time; loop over targets")
    L1, L2, L3 = check_lengths(L1, L2, L3)
    if not step > 0:
        raise ValueError(f"step must be positive, got {step!r}")
    x, y = float(x), float(y)
    phi0 = math.atan2(y, x) if phi0 is None else float(phi0)
    n = int(math.ceil(math.pi / step))
    k = np.arange(1, n + 1)
    offsets = np.concatenate([[0.0], np.ravel(np.column_stack([k, -k])) * step])
    phis = phi0 + offsets
    batch = three_link(np.full_like(phis, x), np.full_like(phis, y), phis, L1, L2, L3, limits)
    hits = np.flatnonzero(batch.success)
    if hits.size:
        return three_link(x, y, float(phis[hits[0]]), L1, L2, L3, limits)
    best = int(np.argmin(batch.residual))
    return IKResult.from_branches([], np.zeros((0, 1), dtype=bool), {n: v[best:best + 1] for n, v in batch.q.items()},
                                  batch.residual[best:best + 1],
                                  "no tool angle on the search grid reaches the target"
                                  + ("" if limits is None else " within the joint limits")
                                  + "; q is the closest configuration found on the grid",
                                  single=True, phi=float(phis[best]))
