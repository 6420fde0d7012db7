"""Closed-form IK of six-joint arms: the Puma 560 by Pieper's decoupling, the UR family by Hawkins' method.

Both arms are given by a *standard* DH table (Spong, Corke; :mod:`kinelib.dh`),
``A_i = RotZ(θ_i + q_i)·TransZ(d_i)·TransX(a_i)·RotX(α_i)``, millimetres and
radians, and both solvers read every length from the table they are given
(``kinelib.dh.PUMA560_STANDARD_DH`` and ``kinelib.dh.UR5_STANDARD_DH`` by
default, looked up when called), so FK and IK cannot disagree about the robot.
:func:`sixr_tree` builds the same arm as a :class:`~kinelib.tree.KinematicTree`
(joints ``J1`` .. ``J6``, tool frame ``flange``), the FK the tests check every
answer with.

:func:`puma560` (Pieper 1968; Craig, *Introduction to Robotics*, 3rd ed., §4.7
Pieper's solution, §4.8 the PUMA 560; Siciliano et al., *Robotics*, 2009,
§2.12.2 and §2.12.5; Lynch & Park, *Modern Robotics*, §6.1.1): the last three axes meet in a point,
the wrist centre, so the position problem and the orientation problem come
apart.  The wrist centre fixes the first three joints (θ1 from the shoulder
offset, θ2 and θ3 from the planar 2-link arm of the lecture "Solving the 2-Link
Planar Arm"); the orientation left over, ``R36 = R03ᵀ R``, is a Z-Y-Z Euler
triple (lecture 6 (orientation)) that gives θ4, θ5, θ6.

:func:`ur5` (Hawkins, "Analytic Inverse Kinematics for the Universal Robots
UR-5/UR-10 Arms", 2013; Lynch & Park, *Modern Robotics*, §6.1): no spherical
wrist (d5 and d6 put the last axes apart), but joints 2, 3 and 4 are parallel,
so θ1 comes from the point p5 (a distance d4 from the base axis), θ5 and θ6
from the tool's axes seen from joint 2's axis, and θ2, θ3, θ4 from a planar
3-link arm.

Each returns an :class:`~kinelib.ik.IKResult` with up to eight branches, their
names in ``.names`` (``"left-up-noflip"`` ..., ``"left-wrist_up-elbow_up"`` ...)
and what singular case the target is in, if any, in ``.singular``.

Examples
--------
>>> import numpy as np
>>> from kinelib.dh import PUMA560_STANDARD_DH
>>> q = [0.3, -0.5, 0.8, 0.4, 0.6, -0.2]
>>> T = sixr_tree(PUMA560_STANDARD_DH).transform("flange", "base", dict(zip(JOINTS, q)))
>>> r = puma560(T)
>>> len(r), r.names[7], np.allclose(r[7], q)
(8, 'right-down-flip', True)
"""

from __future__ import annotations

import functools
import math

import numpy as np

from .. import dh as _dh
from ..transforms import invert_transform
from ..tree import KinematicTree
from ._angles import TOL, TWO_PI, check_limits, fit, wrap
from .planar import C2_TOL, two_link_branches
from .result import IKResult

__all__ = ["puma560", "ur5", "sixr_tree", "JOINTS", "PUMA560_LIMITS", "UR5_LIMITS"]

#: The joints' names in :func:`sixr_tree` and in a result's ``q``.
JOINTS = ("J1", "J2", "J3", "J4", "J5", "J6")
#: The Puma 560's joint limits (rad): Corke's Robotics Toolbox for Python, roboticstoolbox/models/DH/Puma560.py
#: (1.5.0), qlim in degrees: ±160, −45 .. 225, −225 .. 45, −110 .. 170, ±100, ±266.
PUMA560_LIMITS = tuple((math.radians(lo), math.radians(hi)) for lo, hi in
                       ((-160, 160), (-45, 225), (-225, 45), (-110, 170), (-100, 100), (-266, 266)))
#: The UR5's joint limits (rad): ±360° on every joint (Universal Robots, UR5 technical specifications).
UR5_LIMITS = ((-2 * math.pi, 2 * math.pi),) * 6

SINGULAR = 1e-10  # |sin θ5| below this: the wrist singularity, handled as documented
SAME = 1e-9  # rad: branches whose joints all agree this well are one solution, listed once
ON_AXIS = 1e-9  # mm: a point this close to joint 1's axis is on it

_PUMA_NAMES = tuple(f"{s}-{e}-{w}" for s in ("left", "right") for e in ("up", "down") for w in ("noflip", "flip"))
_UR_NAMES = tuple(f"{s}-wrist_{w}-elbow_{e}" for s in ("left", "right") for w in ("up", "down")
                  for e in ("up", "down"))
# the branches' sign choices on axes (shoulder, middle, last, target): each step's arrays take only the
# axes it depends on (θ1 is (2, 1, 1, N)), and (2, 2, 2, N) flattened is the order of the names above
_S = np.array([1.0, -1.0]).reshape(2, 1, 1, 1)  # shoulder: left +1, right −1
_M = np.array([1.0, -1.0]).reshape(1, 2, 1, 1)  # middle choice: Puma elbow up / UR wrist up: +1
_L = np.array([1.0, -1.0]).reshape(1, 1, 2, 1)  # last choice: Puma noflip / UR elbow up: +1


def _pairs(*masks):
    """Branch pairs (a < b) that can coincide: indices (4·shoulder + 2·middle + last) differing by a mask."""
    return tuple(np.array(v) for v in zip(*[(a, b) for b in range(8) for a in range(b) if a ^ b in masks]))


# one sign choice apart, or (on the shoulder's boundary, where x1 = 0 mirrors the arm's plane) the
# shoulder and the elbow together: left-up is then right-down
_PUMA_PAIRS = _pairs(1, 2, 4, 4 | 2)
_UR_PAIRS = _pairs(1, 2, 4, 4 | 1)


# ----------------------------------------------------------------------------- the arms as tables
def _check_table(table, name, alphas, zero):
    """The table as a (6, 4) float array, or a ValueError saying which entry breaks the arm's structure."""
    try:
        t = np.array([tuple(float(v) for v in row) for row in table], dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"table must be 6 standard DH rows (d, θ, a, α), got {table!r:.80}") from None
    if t.shape != (6, 4) or not np.all(np.isfinite(t)):
        raise ValueError(f"table must be 6 finite standard DH rows (d, θ, a, α), got shape {t.shape}")
    for i, alpha in enumerate(alphas):
        if abs(wrap(t[i, 3] - alpha)) > 1e-9:
            raise ValueError(f"table is not {name}'s geometry: row {i + 1} (joint {i + 1}) has α = {t[i, 3]:.6g}, "
                             f"the method needs α{i + 1} = {alpha:.6g} (α = {tuple(round(a, 4) for a in alphas)})")
    for col, i in zero:
        if abs(t[i, col]) > 1e-9:
            label = "dθaα"[col]
            raise ValueError(f"table is not {name}'s geometry: row {i + 1} has {label}{i + 1} = {t[i, col]:.6g}, "
                             f"the method needs {label}{i + 1} = 0")
    return t


@functools.lru_cache(maxsize=16)
def _puma_geometry(table):
    t = _check_table(table, "a Puma 560-like arm (spherical wrist)", (math.pi / 2, 0, -math.pi / 2, math.pi / 2,
                                                                      -math.pi / 2, 0),
                     [(2, 0), (2, 3), (2, 4), (2, 5), (0, 4)])  # a1 = a4 = a5 = a6 = 0, d5 = 0
    if not t[1, 2] > 0:
        raise ValueError(f"table's a2 (the upper arm) must be positive for the Puma solver, got {t[1, 2]:.6g}")
    if math.hypot(t[2, 2], t[3, 0]) == 0:
        raise ValueError("table's forearm (a3, d4) has zero length")
    return dict(d1=t[0, 0], D=t[1, 0] + t[2, 0], a2=t[1, 2], a3=t[2, 2], d4=t[3, 0], d6=t[5, 0],
                offset=t[:, 1].copy(), table=t)


@functools.lru_cache(maxsize=16)
def _ur_geometry(table):
    t = _check_table(table, "a UR-like arm", (math.pi / 2, 0, 0, math.pi / 2, -math.pi / 2, 0),
                     [(2, 0), (2, 3), (2, 4), (2, 5)])  # a1 = a4 = a5 = a6 = 0
    if t[1, 2] == 0 or t[2, 2] == 0:
        raise ValueError(f"table's a2 and a3 (upper arm, forearm) must be non-zero, got {t[1, 2]:.6g}, {t[2, 2]:.6g}")
    return dict(d1=t[0, 0], D=t[1, 0] + t[2, 0] + t[3, 0], a2=t[1, 2], a3=t[2, 2], d5=t[4, 0], d6=t[5, 0],
                offset=t[:, 1].copy(), table=t)


def _key(table):
    """A hashable copy of a table (the geometry caches are keyed by it)."""
    try:
        return tuple(tuple(float(v) for v in row) for row in table)
    except (TypeError, ValueError):
        raise ValueError(f"table must be 6 standard DH rows (d, θ, a, α), got {table!r:.80}") from None


def _geometry(build, table):
    """``build(table)`` (a cached geometry): a tuple table is its own cache key, a list or an array is made one."""
    try:
        return build(table)
    except TypeError:  # unhashable
        return build(_key(table))


@functools.lru_cache(maxsize=16)
def _tree(table, name):
    return sixr_tree(table, name)


def sixr_tree(table, name="6R arm", limits=None):
    """A six-joint arm's standard DH table as a :class:`~kinelib.tree.KinematicTree`.

    Frames ``base``, ``J1`` .. ``J6`` (revolute, ``q_offset`` the table's θ)
    and ``flange`` (the standard DH frame 6), by
    :func:`kinelib.dh.standard_to_tree`; the pose of the tool flange is
    ``tree.transform("flange", "base", q)``.

    Parameters
    ----------
    table : 6 rows (d, θ, a, α), mm and rad
    name : str
    limits : 6 (lo, hi) pairs or None (e.g. :data:`PUMA560_LIMITS`)

    Examples
    --------
    >>> import numpy as np
    >>> from kinelib.dh import UR5_STANDARD_DH
    >>> T = sixr_tree(UR5_STANDARD_DH).transform("flange", "base", {})
    >>> T[:3, 3].round(3).tolist() == [-817.25, -191.45, round(UR5_STANDARD_DH[0][0] - 94.65, 3)]
    True
    """
    rows = _dh.standard_to_tree(table)
    if len(rows) != 7:
        raise ValueError(f"table must have 6 rows (one per joint), got {len(rows) - 1}")
    lim = check_limits(limits, 6)
    tree = KinematicTree(name, source="standard DH table, kinelib.dh.standard_to_tree")
    tree.add_frame("base")
    parent = "base"
    for i, joint in enumerate(JOINTS):
        d, _, r, alpha = rows[i]
        tree.add_frame(joint, parent, "revolute", d=d, theta=rows[i][1], r=r, alpha=alpha,
                       limits=lim[i], description=f"joint {i + 1}")
        parent = joint
    d, theta, r, alpha = rows[6]
    tree.add_frame("flange", parent, d=d, theta=theta, r=r, alpha=alpha, description="standard DH frame 6")
    # row i's θ (the joint offset) turns the frame right after joint i: RotZ(q_i)·RotZ(θ_i) = RotZ(θ_i + q_i),
    # so the tree's q_i is the table's q_i
    return tree


# ----------------------------------------------------------------------------- checking input
def _gram_det(R):
    """R·Rᵀ − I's six distinct entries and det R (rigid: all zero, and +1), for R's rows as 3 lists of 3
    entries: numbers, or (N,) arrays for a batch (the same arithmetic)."""
    (a, b, c), (d, e, f), (g, h, k) = R
    return ((a * a + b * b + c * c - 1, d * d + e * e + f * f - 1, g * g + h * h + k * k - 1,
             a * d + b * e + c * f, a * g + b * h + c * k, d * g + e * h + f * k),
            a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g))


def _poses(target, name):
    """``target`` as an (N, 4, 4) stack of rigid transforms and whether it was a batch."""
    try:
        T = np.asarray(target, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a 4x4 pose or an (N, 4, 4) stack of them, got {target!r:.60}") from None
    if T.shape[-2:] != (4, 4) or T.ndim not in (2, 3):
        raise ValueError(f"{name} must have shape (4, 4) or (N, 4, 4), got {T.shape}")
    if not np.all(np.isfinite(T)):
        raise ValueError(f"{name} must be finite (it holds NaN or inf)")
    batch = T.ndim == 3
    T = T if batch else T[None]
    # entry by entry on (N,) arrays: numpy's batched 3×3 matmul and det take several times as long
    gram, det = _gram_det([[T[:, i, j] for j in range(3)] for i in range(3)])
    off = max(np.abs(x).max(initial=0.0) for x in gram)
    if not (off <= 1e-6 and np.all(det > 0)):
        raise ValueError(f"{name} is not a rigid transform: its 3x3 part is not a rotation (R·Rᵀ ≠ I or det R < 0); "
                         f"build it from kinelib's rot_x/rot_y/rot_z and translate, or re-orthonormalise it")
    if np.abs(T[:, 3] - (0.0, 0.0, 0.0, 1.0)).max(initial=0.0) > 1e-9:
        raise ValueError(f"{name} is not a rigid transform: its bottom row is not [0, 0, 0, 1]")
    return T, batch


def _flange(target, tool):
    T, batch = _poses(target, "target")
    if tool is not None:
        tool, _ = _poses(tool, "tool")
        if len(tool) != 1:
            raise ValueError("tool must be one 4x4 transform (the tool in the flange frame)")
        T = T @ invert_transform(tool[0], check=False)
    return T, batch


# ----------------------------------------------------------------------------- shared steps
def _shoulder(px, py, D, sign, zero):
    """θ1 with ``p·z1 = D`` for z1 = (sin θ1, −cos θ1, 0) (the point a distance D beside joint 1's axis).

    ``px sin θ1 − py cos θ1 = ρ sin(θ1 − φ) = D``: θ1 = φ + asin(D/ρ) (right,
    sign −1: the point on the +x1 side) or φ + π − asin(D/ρ) (left, +1).
    Returns ``(θ1, reachable, coincide, on_axis)``; a point on the axis
    (ρ = D = 0) takes θ1 = ``zero``.
    """
    rho = np.hypot(px, py)
    on_axis = (abs(D) <= ON_AXIS) & (rho <= ON_AXIS)
    reach = rho >= abs(D) * (1 - 1e-12) - ON_AXIS
    ratio = np.where(on_axis, 0.0, D / np.maximum(rho, 1e-300))
    coincide = np.abs(ratio) >= 1 - 1e-12  # on the cylinder: left and right are one branch
    ratio = np.where(coincide, np.sign(ratio), ratio)
    phi = np.where(on_axis, zero, np.arctan2(py, px))
    s = np.arcsin(ratio)
    theta1 = phi + np.where(sign > 0, math.pi - s, s)
    return theta1, reach, coincide, on_axis


def _wrap(theta):
    """:func:`kinelib.ik.wrap_angle` for the finite angles made here: θ + 2π⌊(π − θ)/2π⌋ in (−π, π]."""
    return theta + TWO_PI * np.floor((math.pi - theta) * (1 / TWO_PI))


def _flat(a, N):
    """An array on the (shoulder, middle, last, target) axes as (8, N): one row per branch."""
    return np.broadcast_to(a, (2, 2, 2, N)).reshape(8, N)


def _any_branch(a, N):
    """(N,): where any branch of an array on the branch axes holds."""
    a = np.asarray(a)
    return a.reshape(a.size // N if N else 1, N).any(axis=0)


def _fit_joint(t, lim):
    """A wrapped angle ``t`` as it is when inside ``lim``, else shifted by 2π into it (ok False: none)."""
    inside = (t >= lim[0] - TOL) & (t <= lim[1] + TOL)
    shifted, ok = fit(t, lim)
    return np.where(inside, np.clip(t, *lim), shifted), inside | ok


def _finish(geom, thetas, reach, dup, names, pairs, lim, T, single, why, notes, tree_name):
    """IKResult from the DH angles (B, N) of each joint: offsets off, limits, duplicates, q, residuals."""
    N = len(T)
    C = np.empty((6, 2, 2, 2, N))
    for i, theta in enumerate(thetas):  # wrapped on its own (smaller) branch axes, then broadcast
        C[i] = _wrap(theta - geom["offset"][i])
    C = C.reshape(6, 8, N)
    B = 8
    valid = _flat(reach & ~dup, N).copy()
    for i, li in enumerate(lim):
        if li is not None:
            C[i], ok = _fit_joint(C[i], li)
            valid &= ok
    # one solution listed once: a branch equal to an earlier valid one is dropped.  Branches meet only in
    # the singular cases (the targets with a note), and only the pairs that can meet are compared (16 of
    # the 28; chains of them cover the rest)
    flagged = np.flatnonzero(np.any([m for m, _ in notes], axis=0))
    if flagged.size:
        a_idx, b_idx = pairs
        Cf, Vf = C[:, :, flagged], valid[:, flagged]
        same = (np.abs(_wrap(Cf[:, b_idx] - Cf[:, a_idx])).max(axis=0) <= SAME) & Vf[a_idx] & Vf[b_idx]
        drop = np.zeros_like(Vf)
        for k in np.flatnonzero(same.any(axis=1)):
            drop[b_idx[k]] |= same[k]
        valid[:, flagged] &= ~drop
    any_valid = valid.any(axis=0)
    # q: the first valid branch; else branch 0, clipped onto the limits
    first = np.where(any_valid, np.argmax(valid, axis=0), 0)
    Q = C[:, first, np.arange(N)]  # (6, N)
    for i, li in enumerate(lim):
        if li is not None:
            Q[i] = np.clip(Q[i], *li)
    residual = np.zeros(N)
    rot = np.zeros(N)
    miss = ~any_valid
    if miss.any():  # exact branches reach the target; measure the others by the tree's FK
        tree = _tree(_key(geom["table"]), tree_name)
        F = tree.transform("flange", "base", {j: Q[i, miss] for i, j in enumerate(JOINTS)},
                           limits="ignore").reshape(-1, 4, 4)
        residual[miss] = np.linalg.norm(F[:, :3, 3] - T[miss, :3, 3], axis=1)
        rot[miss] = _angle_between(F[:, :3, :3], T[miss, :3, :3])
    singular = np.full(N, "", dtype=object)
    for n in flagged:
        singular[n] = "; ".join(text for m, text in notes if m[n])
    if single:  # one target: plain floats, only the valid branches (IKResult.from_branches, made directly)
        keep = np.flatnonzero(valid[:, 0])
        ok = bool(any_valid[0])
        return IKResult([tuple(b) for b in C[:, keep, 0].T.tolist()], q=dict(zip(JOINTS, Q[:, 0].tolist())),
                        success=ok, residual=float(residual[0]), orientation_residual=float(rot[0]),
                        reason=None if ok else str(why[0]), names=[names[k] for k in keep],
                        singular=singular[0] or None)
    return IKResult.from_branches([tuple(C[:, b]) for b in range(B)], valid, dict(zip(JOINTS, Q)), residual, why,
                                  copy=False, orientation_residual=rot, singular=singular, names=list(names))


def _angle_between(Ra, Rb):
    """The angle (rad) of ``Raᵀ Rb``: ``‖Ra − Rb‖_F = 2√2 sin(θ/2)``, exact for small angles too (unlike acos)."""
    diff = np.linalg.norm((Ra - Rb).reshape(len(Ra), -1), axis=1)
    return 2 * np.arcsin(np.clip(diff / (2 * math.sqrt(2)), 0, 1))


def _reasons(N, *cases):
    """(N,) texts: each target's first case ``(mask, text)`` that holds, else "no branch ... within the limits".

    Only the targets no branch solves read theirs (``IKResult.reason``); filling an object array
    by masks keeps a batch from building N strings.
    """
    why = np.full(N, "no branch reaches the target within the joint limits", dtype=object)
    for mask, text in reversed(cases):
        why[np.broadcast_to(mask, (N,))] = text
    return why


def _note(mask, text):
    """A singular case's note: (where it holds (N,), the sentence)."""
    return np.asarray(mask, dtype=bool), text


# ----------------------------------------------------------------------------- Puma 560
def puma560(target, table=None, limits=None, tool=None):
    """Every joint setting putting a Puma 560's flange at a pose: Pieper's decoupling, up to 8 branches.

    Craig, *Introduction to Robotics* (3rd ed.), §4.7 (Pieper's solution) and
    §4.8 (the PUMA 560); Siciliano et al., *Robotics* (2009), §2.12.2
    (manipulators with a spherical wrist) and §2.12.5 (the wrist); Lynch &
    Park, *Modern Robotics* (2017), §6.1.1; Paul and Zhang (1986) for the
    configuration names.

    1. Wrist centre: the last three axes meet at frame 4's origin,
       ``p_w = p − d6 z`` (p, z the target's position and approach axis).
    2. θ1: ``p_w`` lies the shoulder offset D = d2 + d3 beside joint 1's axis,
       ``p_wx sin θ1 − p_wy cos θ1 = D``: θ1 = φ + asin(D/ρ) (right) or
       φ + π − asin(D/ρ) (left).
    3. θ2, θ3: in joint 2's plane the wrist centre is
       (x1, y1) = (p_wx cos θ1 + p_wy sin θ1, p_wz − d1), reached by a 2-link
       arm of lengths a2 and √(a3² + d4²) (:func:`kinelib.ik.planar.two_link_branches`),
       θ3 = its elbow angle − atan2(d4, a3).  Elbow up and down.
    4. θ4, θ5, θ6: ``R36 = R03ᵀ R = RotZ(θ4)·RotY(−θ5)·RotZ(θ6)``, Z-Y-Z Euler
       angles: θ4 = atan2(R36[1,2], R36[0,2]) (no flip) or that + π (flip),
       then θ5 and θ6 from θ4 (so the product is exact near θ5 = 0 too).

    Parameters
    ----------
    target : (4, 4) or (N, 4, 4)
        The flange's pose (the standard DH frame 6, or the tool's with
        ``tool``) in the base frame, mm.  Must be a rigid transform.
    table : 6 standard DH rows (d, θ, a, α), optional
        Default ``kinelib.dh.PUMA560_STANDARD_DH`` (mm, with the pedestal).
        Any table of this structure works: α = (π/2, 0, −π/2, π/2, −π/2, 0),
        a1 = a4 = a5 = a6 = 0, d5 = 0 (the spherical wrist), a2 > 0; d2, d3,
        d6 and the θ offsets are free.
    limits : 6 (lo, hi) pairs or None, optional
        Joint limits in radians (:data:`PUMA560_LIMITS` are the Puma's):
        branches outside them are dropped; an angle is wrapped to (−π, π]
        when that fits, else shifted by 2π into the limits.
    tool : (4, 4), optional
        The tool frame in the flange frame; the target is then the tool's pose.

    Returns
    -------
    IKResult
        Branches ``(q1, .., q6)`` (the table's joint values, the θ offsets
        taken off) named in ``.names``, in the order
        ``left-up-noflip, left-up-flip, left-down-noflip, ..., right-down-flip``
        (Robotics Toolbox's ``ikine_a`` configurations "lun" .. "rdf"):

        - ``left`` / ``right``: the wrist centre on the −x1 / +x1 side of the
          shoulder (x1: the x axis of DH frame 1), θ1 = φ + π − asin(D/ρ) /
          φ + asin(D/ρ);
        - ``up`` / ``down``: the elbow above / below the line from shoulder to
          wrist centre;
        - ``noflip`` / ``flip``: θ5 ≤ 0 / ≥ 0 (θ4 and θ4 + π).

        ``q`` is ``{"J1": .., "J6": ..}`` (the first branch); ``[]`` and a
        ``reason`` when there is none, with ``q`` the first branch's clipped
        formulas (the arm stretched or folded towards the target, a near
        configuration, not a proven closest one) and ``residual`` (mm) /
        ``orientation_residual`` (rad) measured by FK.  For batches the eight
        branches are arrays and ``.valid`` (8, N) says where each is a
        distinct solution; ``.names`` then lists all eight.

        Singular cases (``.singular`` says which; None when none):

        - elbow stretched or folded, or the wrist centre exactly D from joint
          1's axis: two branches coincide and are listed once;
        - the wrist centre on joint 1's axis (possible only with D = 0): θ1 is
          free, a continuum; θ1 is fixed at q1 = 0 and the left branches (the
          same family) are dropped;
        - θ5 = 0 (axes 4 and 6 in line): only θ4 + θ6 is determined; q4 is
          fixed at 0 and the flipped wrist (the same family) is dropped.

    Raises
    ------
    ValueError
        A target (or tool) that is not a rigid transform, or a table that is
        not of the Puma's structure, naming the argument.

    Examples
    --------
    >>> import numpy as np
    >>> from kinelib.dh import PUMA560_STANDARD_DH
    >>> tree = sixr_tree(PUMA560_STANDARD_DH)
    >>> q = dict(zip(JOINTS, [0.3, -0.5, 0.8, 0.4, 0.6, -0.2]))
    >>> r = puma560(tree.transform("flange", "base", q))
    >>> r.names[:2], r.singular
    (['left-up-noflip', 'left-up-flip'], None)
    >>> all(np.allclose(tree.transform("flange", "base", dict(zip(JOINTS, b))),
    ...                 tree.transform("flange", "base", q)) for b in r)
    True
    >>> puma560(np.eye(4)).reason
    'the wrist centre is nearer to joint 1 than the shoulder offset allows (d2 + d3 = 150.05 mm)'
    """
    geom = _geometry(_puma_geometry, _dh.PUMA560_STANDARD_DH if table is None else table)
    lim = check_limits(limits, 6)
    T, batch = _flange(target, tool)
    N = len(T)
    R, p = T[:, :3, :3], T[:, :3, 3]
    d1, D, a2, a3, d4, d6, off = (geom[k] for k in ("d1", "D", "a2", "a3", "d4", "d6", "offset"))
    # 1. the wrist centre
    pw = p - d6 * R[:, :, 2]
    px, py, pz = pw[:, 0], pw[:, 1], pw[:, 2]
    # 2. θ1, for the two shoulders (2, 1, 1, N)
    theta1, reach_s, coincide_s, on_axis = _shoulder(px, py, D, _S, off[0])
    c1, s1 = np.cos(theta1), np.sin(theta1)
    # 3. θ2, θ3: the planar 2-link arm in joint 2's plane
    x1 = px * c1 + py * s1
    y1 = pz - d1
    L2 = math.hypot(a3, d4)
    beta = math.atan2(d4, a3)
    ((t2p, t3p), (t2m, t3m)), reach_e = two_link_branches(x1, y1, a2, L2)
    # elbow up: the upper arm turned up from the shoulder-wrist line: s2− on the right, s2+ on the left
    plus = (_S * _M) > 0
    theta2 = np.where(plus, t2p, t2m)
    theta3 = np.where(plus, t3p, t3m) - beta
    c2r = (x1 * x1 + y1 * y1 - a2 * a2 - L2 * L2) / (2 * a2 * L2)
    coincide_e = np.abs(c2r) >= 1 - C2_TOL
    # 4. the wrist: M = R03ᵀ R = RotY(θ23)·RotZ(−θ1)·R
    t23 = theta2 + theta3
    c23, s23 = np.cos(t23), np.sin(t23)
    u0 = [c1 * R[:, 0, j] + s1 * R[:, 1, j] for j in range(3)]
    M1 = [-s1 * R[:, 0, j] + c1 * R[:, 1, j] for j in range(3)]
    M0 = [c23 * u0[j] + s23 * R[:, 2, j] for j in range(3)]
    M22 = -s23 * u0[2] + c23 * R[:, 2, 2]  # the only entry of M's last row needed
    sb = np.hypot(M0[2], M1[2])
    wrist_singular = sb <= SINGULAR
    a = np.where(wrist_singular, off[3], np.arctan2(M1[2], M0[2]))
    ca, sa = np.cos(a), np.sin(a)
    b = np.arctan2(ca * M0[2] + sa * M1[2], M22)
    c = np.arctan2(-sa * M0[0] + ca * M1[0], -sa * M0[1] + ca * M1[1])
    # the flipped wrist, θ4 + π: cos and sin of it change sign, so θ5 → −θ5 and θ6 → θ6 + π
    flip = _L < 0
    thetas = [theta1, theta2, theta3, a + flip * math.pi, np.where(flip, b, -b), c + flip * math.pi]
    reach = reach_s & reach_e
    dup = ((_S > 0) & on_axis) | ((_L < 0) & wrist_singular)
    notes = [
        _note(on_axis, "shoulder: the wrist centre is on joint 1's axis, θ1 is free (a continuum): q1 fixed at 0, "
                       "the left branches (the same family) dropped"),
        _note(coincide_s & reach_s & ~on_axis, "shoulder: the wrist centre is exactly d2 + d3 from joint 1's axis, "
                                        "left and right coincide (listed once)"),
        _note(_any_branch(coincide_e & reach_e, N), "elbow: stretched or folded, up and down coincide (listed once)"),
        _note(_any_branch(wrist_singular & reach, N), "wrist: θ5 = 0 (or π), axes 4 and 6 in line, only θ4 + θ6 is "
                                                    "determined: q4 fixed at 0, the flipped wrist (the same "
                                                    "family) dropped"),
    ]
    why = _reasons(N, (~reach_s, f"the wrist centre is nearer to joint 1 than the shoulder offset allows "
                                 f"(d2 + d3 = {abs(D):.6g} mm)"),
                   (~_any_branch(reach_e, N), "the wrist centre is out of reach (farther than the arm stretches "
                                              "or nearer than it folds)"))
    return _finish(geom, thetas, reach, dup, _PUMA_NAMES, _PUMA_PAIRS, lim, T, not batch, why, notes, "Puma 560")


# ----------------------------------------------------------------------------- UR5
def ur5(target, table=None, limits=None, tool=None):
    """Every joint setting putting a UR5's (or UR3's, UR10's, ...) flange at a pose: up to 8 branches.

    Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10
    Arms" (2013); Lynch & Park, *Modern Robotics* (2017), §6.1.  The wrist is
    not spherical (d5, d6 ≠ 0), but joints 2, 3, 4 are parallel:

    1. θ1: p5 = p − d6 z (the origin of frame 5) lies D = d4 (+ d2 + d3)
       beside joint 1's axis: θ1 = atan2(p5y, p5x) ± acos(D/ρ) + π/2 (left +,
       right −).
    2. θ5: the tool axis z seen along z1 = (sin θ1, −cos θ1, 0), joint 2's
       axis: cos θ5 = z·z1, sin θ5 = ±√((z·x1)² + z_z²) (wrist up +, down −).
    3. θ6: z1 in the tool frame is (sin θ5 cos θ6, −sin θ5 sin θ6, cos θ5), so
       θ6 = atan2(−y·z1 / sin θ5, x·z1 / sin θ5).
    4. θ2, θ3, θ4: a planar 3-link arm in joint 2's plane: θ2 + θ3 + θ4 the
       angle of x4 = cos θ5 (cos θ6 x − sin θ6 y) − sin θ5 z, and θ2, θ3 the
       2-link arm (|a2|, |a3|) reaching p4 = p5 + d5 (sin θ6 x + cos θ6 y)
       (:func:`kinelib.ik.planar.two_link_branches`); elbow up and down.

    Every length comes from ``table`` (d1 included: UR's published UR5 value
    is 89.159 mm).  One target without a tool is solved in Python floats, the
    same steps a branch at a time (numpy's overhead per call would be most of
    the time); near a singular case the arrays answer, so both give one answer.

    Parameters
    ----------
    target : (4, 4) or (N, 4, 4)
        The flange's pose (standard DH frame 6) in the base frame, mm.
    table : 6 standard DH rows (d, θ, a, α), optional
        Default ``kinelib.dh.UR5_STANDARD_DH``.  Any table of the UR's
        structure: α = (π/2, 0, 0, π/2, −π/2, 0), a1 = a4 = a5 = a6 = 0,
        a2, a3 ≠ 0 (UR3, UR5, UR10, their e-Series).
    limits : 6 (lo, hi) pairs or None, optional
        Joint limits (:data:`UR5_LIMITS`: ±2π): branches outside are dropped;
        an angle is wrapped to (−π, π] when that fits, else shifted by 2π.
    tool : (4, 4), optional
        The tool frame in the flange frame.

    Returns
    -------
    IKResult
        Branches ``(q1, .., q6)`` named ``left-wrist_up-elbow_up``,
        ``left-wrist_up-elbow_down``, ... ``right-wrist_down-elbow_down``
        (shoulder, wrist, elbow):

        - ``left`` / ``right``: + / − in step 1 (p5 on the −x1 / +x1 side of
          the shoulder, x1 the x axis of DH frame 1);
        - ``wrist_up`` / ``wrist_down``: θ5 ≥ 0 / ≤ 0 in step 2;
        - ``elbow_up`` / ``elbow_down``: on the left shoulder θ3's sign
          is sign(a2·a3) / the opposite, mirrored on the right; that is the
          elbow above / below the line from the shoulder to p4 (frame 3's
          origin) whenever p4 is on the same side of the shoulder as p5 (x1's
          sign, the usual case; on the other side the names swap).

        Otherwise as :func:`puma560` (``q``, ``reason``, ``residual``,
        ``orientation_residual``, ``valid`` for batches, ``.singular``):

        - p5 exactly D from joint 1's axis (the shoulder singularity), or the
          elbow stretched or folded: two branches coincide, listed once;
        - sin θ5 = 0 (the wrist singularity: axes 2, 3, 4 and 6 parallel):
          θ6 is free (a continuum); q6 is fixed at 0 and the two wrist
          branches (then the same) are listed once.

    Raises
    ------
    ValueError
        A target (or tool) that is not a rigid transform, or a table that is
        not of the UR's structure, naming the argument.

    Examples
    --------
    >>> import numpy as np
    >>> from kinelib.dh import UR5_STANDARD_DH
    >>> tree = sixr_tree(UR5_STANDARD_DH)
    >>> q = dict(zip(JOINTS, [0.4, -1.2, 1.5, -0.6, 1.1, 0.3]))
    >>> r = ur5(tree.transform("flange", "base", q))
    >>> len(r), r.names[0], any(np.allclose(b, list(q.values())) for b in r)
    (8, 'left-wrist_up-elbow_up', True)
    >>> far = np.eye(4); far[:3, 3] = [2000.0, 0, 0]
    >>> ur5(far) == [], ur5(far).reason
    (True, 'the wrist (p4) is out of reach: farther than the arm stretches or nearer than it folds')
    """
    geom = _geometry(_ur_geometry, _dh.UR5_STANDARD_DH if table is None else table)
    lim = check_limits(limits, 6)
    if tool is None:
        fast = _ur5_one(target, geom, lim)
        if fast is not None:
            return fast
    T, batch = _flange(target, tool)
    N = len(T)
    R, p = T[:, :3, :3], T[:, :3, 3]
    d1, D, a2, a3, d5, d6, off = (geom[k] for k in ("d1", "D", "a2", "a3", "d5", "d6", "offset"))
    X, Y, Z = R[:, :, 0], R[:, :, 1], R[:, :, 2]
    # 1. θ1 from p5: θ1 = φ ± acos(D/ρ) + π/2 is _shoulder's φ + (π − asin) / asin, the same two angles
    p5 = p - d6 * Z
    theta1, reach_s, coincide_s, on_axis = _shoulder(p5[:, 0], p5[:, 1], D, _S, off[0])
    c1, s1 = np.cos(theta1), np.sin(theta1)
    # 2. θ5 (wrist up: sin θ5 ≥ 0; down: θ5 → −θ5)
    c5 = Z[:, 0] * s1 - Z[:, 1] * c1
    s5 = np.hypot(Z[:, 0] * c1 + Z[:, 1] * s1, Z[:, 2])
    wrist_singular = s5 <= SINGULAR
    s5 = np.where(wrist_singular, 0.0, s5)
    theta5 = np.arctan2(s5, c5)
    # 3. θ6 (free where sin θ5 = 0: q6 = 0); wrist down: sin θ5's sign flips θ6 by π
    xz1 = X[:, 0] * s1 - X[:, 1] * c1
    yz1 = Y[:, 0] * s1 - Y[:, 1] * c1
    theta6 = np.where(wrist_singular, off[5], np.arctan2(-yz1, xz1))
    c6, s6 = np.cos(theta6), np.sin(theta6)
    down = (_M < 0) & ~wrist_singular  # (2, 2, 1, N): where the down branch differs from the up one
    sign = np.where(down, -1.0, 1.0)
    # 4. θ2 + θ3 + θ4 from x4 (the down branch's x4 is −x4), θ2, θ3 from p4 = p5 + d5 (sin θ6 x + cos θ6 y)
    x4 = [c5 * (c6 * X[:, k] - s6 * Y[:, k]) - s5 * Z[:, k] for k in range(3)]
    theta234 = np.arctan2(x4[2], x4[0] * c1 + x4[1] * s1) + down * math.pi
    w = [s6 * X[:, k] + c6 * Y[:, k] for k in range(3)]
    u = p5[:, 0] * c1 + p5[:, 1] * s1 + (d5 * sign) * (w[0] * c1 + w[1] * s1)
    v = (p5[:, 2] - d1) + (d5 * sign) * w[2]
    theta5 = np.where(_M < 0, -theta5, theta5)
    theta6 = theta6 + down * math.pi
    L1, L2 = abs(a2), abs(a3)
    ((t2p, t3p), (t2m, t3m)), reach_e = two_link_branches(u, v, L1, L2)
    # a negative length points its link the other way: θ2 = planar θ0 − π, θ23 likewise for a3
    k2, k3 = (math.pi if a2 < 0 else 0.0), (math.pi if a3 < 0 else 0.0)
    up_sign = np.sign(a2 * a3)  # θ3 = planar θ1 + (k2 − k3) has planar θ1's sign times sign(a2 a3)
    plus = (_S * _L * up_sign) > 0
    theta2 = np.where(plus, t2p, t2m) - k2
    theta3 = np.where(plus, t3p, t3m) + k2 - k3
    theta4 = theta234 - theta2 - theta3
    c2r = (u * u + v * v - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    coincide_e = np.abs(c2r) >= 1 - C2_TOL
    thetas = [theta1, theta2, theta3, theta4, theta5, theta6]
    reach = reach_s & reach_e
    dup = (_S > 0) & on_axis
    notes = [
        _note(on_axis, "shoulder: p5 is on joint 1's axis, θ1 is free (a continuum): q1 fixed at 0, the left "
                       "branches (the same family) dropped"),
        _note(coincide_s & reach_s & ~on_axis, "shoulder: p5 is exactly d4 from joint 1's axis (the shoulder "
                                        "singularity), left and right coincide (listed once)"),
        _note(_any_branch(coincide_e & reach_e & reach_s, N), "elbow: stretched or folded, up and down coincide "
                                                            "(listed once)"),
        _note(_any_branch(wrist_singular & reach, N), "wrist: sin θ5 = 0, axes 2, 3, 4 and 6 parallel, θ6 is free "
                                                    "(a continuum): q6 fixed at 0, the two wrist branches "
                                                    "coincide (listed once)"),
    ]
    why = _reasons(N, (~reach_s, f"p5 is nearer to joint 1's axis than d4 allows ({abs(D):.6g} mm)"),
                   (~_any_branch(reach_e & reach_s, N),
                    "the wrist (p4) is out of reach: farther than the arm stretches or nearer than it folds"))
    return _finish(geom, thetas, reach, dup, _UR_NAMES, _UR_PAIRS, lim, T, not batch, why, notes, "UR")


# ----------------------------------------------------------------------------- UR5, one target, in floats
# One target is solved again in Python floats: numpy's overhead per call on (1,)-arrays is some forty
# times the arithmetic, and the bench's anchor is compiled C++.  The steps are :func:`ur5`'s, one branch
# at a time; a target near any singular or boundary case, or with no branch inside the limits, returns
# None and is solved by the arrays above, so the notes, the duplicates and the FK residuals have one
# implementation.  tests/kinelib/ik/test_sixr.py checks the two agree.
def _pose_one(target):
    """A 4x4 rigid target as nested float lists, or None (anything else: the array path's checks say why)."""
    try:
        T = np.asarray(target, dtype=float)
    except (TypeError, ValueError):
        return None
    if T.shape != (4, 4):
        return None
    T = T.tolist()
    if not math.isfinite(sum(map(sum, T))) or T[3] != [0.0, 0.0, 0.0, 1.0]:
        return None
    gram, det = _gram_det([row[:3] for row in T[:3]])
    return T if max(map(abs, gram)) <= 1e-6 and det > 0 else None


def _ur5_one(target, geom, lim):
    """:func:`ur5` of one target without a tool, in floats; None where the array path must answer."""
    if any(li is not None and not (math.isfinite(li[0]) and math.isfinite(li[1])) for li in lim):
        return None
    T = _pose_one(target)
    if T is None:
        return None
    d1, D, a2, a3, d5, d6 = (float(geom[k]) for k in ("d1", "D", "a2", "a3", "d5", "d6"))  # floats, not numpy's
    off = geom["offset"].tolist()
    pi, atan2, cos, sin = math.pi, math.atan2, math.cos, math.sin

    def joint(i, t):
        """Joint i's value of the DH angle t: the offset off, wrapped to (−π, π], fitted into the limits.
        None when outside them (the array path's _wrap, then _fit_joint)."""
        t -= off[i]
        t += TWO_PI * math.floor((pi - t) * (1 / TWO_PI))
        if lim[i] is None:
            return t
        lo, hi = lim[i]
        if not lo - TOL <= t <= hi + TOL:
            t += TWO_PI * math.ceil((lo - TOL - t) / TWO_PI)
            if not t <= hi + TOL:
                return None
        return min(max(t, lo), hi)

    X, Y, Z, p = ([T[0][j], T[1][j], T[2][j]] for j in range(4))
    # 1. θ1 (left: φ + π − asin(D/ρ), right: φ + asin(D/ρ)); the singular and unreachable cases go back
    p5 = [p[k] - d6 * Z[k] for k in range(3)]
    rho = math.hypot(p5[0], p5[1])
    if rho <= ON_AXIS or not rho >= abs(D) * (1 - 1e-12) - ON_AXIS or abs(D / rho) >= 1 - 1e-12:
        return None
    phi, s = atan2(p5[1], p5[0]), math.asin(D / rho)
    L1, L2 = abs(a2), abs(a3)
    k2, k3 = (pi if a2 < 0 else 0.0), (pi if a3 < 0 else 0.0)
    up_sign = 1.0 if a2 * a3 > 0 else -1.0
    branches, names = [], []
    for shoulder, theta1 in ((1.0, phi + pi - s), (-1.0, phi + s)):
        c1, s1 = cos(theta1), sin(theta1)
        # 2. θ5 and 3. θ6 (wrist up; down: −θ5, θ6 + π)
        c5 = Z[0] * s1 - Z[1] * c1
        s5 = math.hypot(Z[0] * c1 + Z[1] * s1, Z[2])
        if s5 <= SINGULAR:
            return None
        theta5 = atan2(s5, c5)
        theta6 = atan2(-(Y[0] * s1 - Y[1] * c1), X[0] * s1 - X[1] * c1)
        c6, s6 = cos(theta6), sin(theta6)
        x4 = [c5 * (c6 * X[k] - s6 * Y[k]) - s5 * Z[k] for k in range(3)]
        w = [s6 * X[k] + c6 * Y[k] for k in range(3)]
        q1 = joint(0, theta1)
        for down in (0, 1):
            sign = -1.0 if down else 1.0
            # 4. θ2 + θ3 + θ4, and the 2-link arm (|a2|, |a3|) to p4
            theta234 = atan2(x4[2], x4[0] * c1 + x4[1] * s1) + down * pi
            u = p5[0] * c1 + p5[1] * s1 + (d5 * sign) * (w[0] * c1 + w[1] * s1)
            v = (p5[2] - d1) + (d5 * sign) * w[2]
            c2 = (u * u + v * v - L1 * L1 - L2 * L2) / (2 * L1 * L2)
            if abs(c2) >= 1 - C2_TOL:
                if abs(c2) <= 1 + C2_TOL:  # stretched or folded: up and down coincide
                    return None
                continue  # p4 out of the arm's reach: no branch of this wrist
            q5, q6 = joint(4, -theta5 if down else theta5), joint(5, theta6 + down * pi)
            if q1 is None or q5 is None or q6 is None:
                continue
            root = math.sqrt(1 - c2 * c2)
            K1, base = L1 + c2 * L2, atan2(v, u)
            for elbow in (0, 1):
                s2 = root if shoulder * up_sign * (-1.0 if elbow else 1.0) > 0 else -root
                theta2 = base - atan2(s2 * L2, K1)  # wrap_angle's (−π, π] before k2, as the array path
                theta2 = (theta2 - TWO_PI if theta2 > pi else theta2 + TWO_PI if theta2 <= -pi else theta2) - k2
                theta3 = atan2(s2, c2) + k2 - k3
                q2, q3, q4 = joint(1, theta2), joint(2, theta3), joint(3, theta234 - theta2 - theta3)
                if q2 is not None and q3 is not None and q4 is not None:
                    branches.append((q1, q2, q3, q4, q5, q6))
                    names.append(_UR_NAMES[4 * (shoulder < 0) + 2 * down + elbow])
    if not branches:
        return None
    return IKResult(branches, q=dict(zip(JOINTS, branches[0])), success=True, residual=0.0,
                    orientation_residual=0.0, reason=None, names=names, singular=None)
