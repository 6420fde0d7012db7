"""The course's one home for angle arithmetic: wrapping to (−π, π], fitting into joint limits.

The analytic solvers, :func:`kinelib.ik.solve` and the autograder's specs
(``autograder/specs/base.py``: ``wrap_angle``, ``angles_close``) all use
:func:`wrap_angle`, public as ``kinelib.ik.wrap_angle``; ``wrap`` is its
short name inside ``kinelib.ik``.

Examples
--------
>>> import numpy as np
>>> float(wrap_angle(3 * np.pi / 2)), float(wrap_angle(-np.pi)) == float(np.pi)
(-1.5707963267948966, True)
"""

from __future__ import annotations

import math

import numpy as np

TWO_PI = 2.0 * math.pi
TOL = 1e-9  # radians: how far outside a limit round-off may put an exact answer


def wrap_angle(theta):
    """Angle(s) wrapped to (−π, π]: ``θ − 2πk`` for the integer k that lands there.

    Parameters
    ----------
    theta : float or array (radians)

    Returns
    -------
    ndarray of theta's shape (0-d for a number); NaN stays NaN, ±inf gives NaN.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(wrap_angle([np.pi, -np.pi, 7.0, -7.0]), 6)
    array([ 3.141593,  3.141593,  0.716815, -0.716815])
    """
    theta = np.asarray(theta, dtype=float)
    # one subtraction or addition covers (−3π, 3π], where the solvers' angles live
    out = np.where(theta > np.pi, theta - TWO_PI, np.where(theta <= -np.pi, theta + TWO_PI, theta))
    if np.any(np.abs(out) > np.pi) or not np.all(np.isfinite(out)):  # farther out: the general formula
        with np.errstate(invalid="ignore"):  # ±inf has no angle: NaN, quietly
            out = np.pi - np.mod(np.pi - theta, TWO_PI)
    return out


wrap = wrap_angle  # the short name the solvers of kinelib.ik use


def fit(theta, limits):
    """Shift ``theta`` by a multiple of 2π into ``limits``.

    Returns ``(angle, ok)``: without limits the angle wrapped to (−π, π] and
    ``ok`` True; with limits ``(lo, hi)`` the representative of
    ``theta + 2πk`` inside ``[lo, hi]`` (clipped onto it, so answers hold
    exactly) and ``ok`` False where there is none.
    """
    theta = np.asarray(theta, dtype=float)
    if limits is None:
        return wrap(theta), True
    lo, hi = float(limits[0]), float(limits[1])
    if not math.isfinite(lo) and not math.isfinite(hi):
        return wrap(theta), True
    if not math.isfinite(lo):  # (-inf, hi]: the representative just below hi
        t = theta - TWO_PI * np.ceil((theta - hi - TOL) / TWO_PI)
        return np.minimum(t, hi), True
    k = np.ceil((lo - TOL - theta) / TWO_PI)
    t = theta + TWO_PI * k
    ok = t <= hi + TOL
    return np.clip(t, lo, hi), ok


def check_limits(limits, n, what="joint"):
    """``limits`` as a list of n ``(lo, hi)`` pairs or ``None`` entries (checked)."""
    if limits is None:
        return [None] * n
    limits = list(limits)
    if len(limits) != n:
        raise ValueError(f"give one (min, max) or None per {what}: expected {n}, got {len(limits)}")
    out = []
    for i, lim in enumerate(limits):
        if lim is None:
            out.append(None)
            continue
        try:
            lo, hi = (float(v) for v in lim)
        except (TypeError, ValueError):
            raise ValueError(f"limits[{i}] must be a (min, max) pair or None, got {lim!r}") from None
        if not lo <= hi:
            raise ValueError(f"limits[{i}] must satisfy min <= max, got {lim!r}")
        out.append((lo, hi))
    return out


def scalar_or_array(a):
    """A Python float for a 0-d value, else the array itself."""
    a = np.asarray(a, dtype=float)
    return float(a) if a.ndim == 0 else a
