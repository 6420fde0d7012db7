"""Analytic IK for the course's robots (lecture: "Customized Kinematics Solvers", "Calliope's
5-dof ARM", "An IK Solver for Cozmo").

Every geometric number is read from the robot's tree (:mod:`kinelib.robots`),
so these solvers and forward kinematics cannot disagree about the robot.
Positions are in mm in the robot's base frame (Cozmo's world frame for
:func:`cozmo_approach`); angles in radians.

Two small pieces of plane geometry do all the work:

- :func:`_offset_angles`: turn a joint so that a point a fixed distance from
  the rotation axis lands on a plane (the "shoulder offset" of a PUMA-like
  arm; here Calliope's arm plane and camera plane);
- :func:`_aim`: turn a joint so that a ray fixed to its link (a camera's
  optical axis, offset from the pivot) passes through a point.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from .. import robots as _robots
from ..transforms import invert_transform
from ._angles import fit, scalar_or_array, wrap
from .planar import two_link_branches
from .result import IKResult

__all__ = ["calliope_look_at", "calliope_arm", "cozmo_lift_for_height", "cozmo_head_look_at",
           "cozmo_approach"]


@functools.lru_cache(maxsize=None)
def _calliope():
    return _robots.calliope()


@functools.lru_cache(maxsize=None)
def _cozmo():
    return _robots.cozmo()


def _xyz(name, p):
    try:
        a = np.asarray(p, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a point (x, y, z) or an (N, 3) array, got {p!r}") from None
    if a.shape[-1:] != (3,) or a.ndim > 2:
        raise ValueError(f"{name} must have shape (3,) or (N, 3), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    return a


def _offset_angles(P, w, k):
    """The two angles ψ with ``(RotZ(ψ) w) · P = k`` for horizontal 2-vectors P (N, 2) and w.

    ``|P| cos(angle(w) + ψ − angle(P)) = k``, so ``ψ = angle(P) − angle(w) ± acos(k / |P|)``.
    Returns ``(plus, minus, exact)``; where ``|P| < |k|`` (no solution) the
    acos is clipped, which turns the plane as close to the point as it goes.
    """
    rho = np.hypot(P[:, 0], P[:, 1])
    ratio = k / np.maximum(rho, 1e-300)
    # 1e-9 mm of slack: a point on the axis with k = 0 (up to round-off) lies on every plane
    exact = np.abs(k) <= rho * (1 + 1e-12) + 1e-9
    base = np.arctan2(P[:, 1], P[:, 0]) - math.atan2(w[1], w[0])
    half = np.arccos(np.clip(ratio, -1, 1))
    return wrap(base + half), wrap(base - half), exact


def _aim(T, c, a):
    """Angle q turning a ray ``c + λ a`` (fixed to the link, 2-D) through the point T (N, 2).

    ``RotZ(−q) T`` must lie on the ray: the ray keeps its distance
    ``h = a × c`` from the pivot, so ``sin(angle(T) − q − angle(a)) = h / |T|``
    and ``q = angle(T) − angle(a) − asin(h / |T|)`` (the branch looking
    forward).  Returns ``(q, lam, exact)``: λ is the distance along the ray
    (positive: in front of the camera); ``exact`` is False for a point
    closer to the pivot than the ray passes, where the asin is clipped.
    """
    h = a[0] * c[1] - a[1] * c[0]
    rho = np.hypot(T[:, 0], T[:, 1])
    ratio = h / np.maximum(rho, 1e-300)
    exact = np.abs(ratio) <= 1 + 1e-12
    beta = np.arcsin(np.clip(ratio, -1, 1))
    q = wrap(np.arctan2(T[:, 1], T[:, 0]) - math.atan2(a[1], a[0]) - beta)
    lam = rho * np.cos(beta) - (a[0] * c[0] + a[1] * c[1])
    return q, lam, exact & (lam > 0)


def _apply(M, p):
    """Points p (N, 3) through the 4x4 M."""
    return p @ M[:3, :3].T + M[:3, 3]


def _rotz_inv(psi, p):
    """``RotZ(−ψ) p`` for angles (N,) and points (N, 3)."""
    c, s = np.cos(psi), np.sin(psi)
    return np.column_stack([c * p[:, 0] + s * p[:, 1], -s * p[:, 0] + c * p[:, 1], p[:, 2]])


def _single(target):
    return np.ndim(target) == 1


# ----------------------------------------------------------------- Calliope
def calliope_look_at(target, tree=None):
    """Pan and tilt pointing Calliope's camera (its z axis) exactly at a point.

    Lecture: "Inverse Kinematics", example ``lookAtPoint(x, y, z)``.  The
    pan turns the tilt plane (the plane the optical axis sweeps) onto the
    target, :func:`_offset_angles`; the tilt then turns the optical axis,
    which passes 52 mm from the tilt axis, through it, :func:`_aim`.  Two
    branches: facing the target, and panned round the other way with the
    head tilted back over the top.

    Parameters
    ----------
    target : (3,) or (N, 3)
        The point in BaseFrame (mm).
    tree : KinematicTree, optional
        A Calliope tree (default :func:`kinelib.robots.calliope`).

    Returns
    -------
    IKResult
        Branches ``(pan, tilt)`` inside the limits, facing branch first;
        ``q = {"NECK:pan": ..., "NECK:tilt": ...}``: the first of them or, when
        neither is inside the limits (a point behind the robot, near the tilt
        axis's height), the facing branch with each angle in (−π, π] clamped
        onto its limits;
        ``residual`` is the target's distance from the optical axis (mm) by
        forward kinematics.

    Examples
    --------
    >>> import numpy as np
    >>> r = calliope_look_at([1000.0, 200.0, 300.0])
    >>> r.success, len(r) >= 1, round(r.residual, 9)
    (True, True, 0.0)
    """
    tree = tree or _calliope()
    p = _xyz("target", target)
    single = _single(p)
    p = np.atleast_2d(p)
    pan, tilt = tree["NECK:pan"], tree["NECK:tilt"]
    cam = tree.transform("CameraFrame", "NECK:tilt", {})
    c, a = cam[:3, 3], cam[:3, 2]
    w, o = tilt.placement[:3, 2], tilt.placement[:3, 3]
    if abs(a[2]) > 1e-9 or abs(w[2]) > 1e-9:
        raise NotImplementedError("the look-at solver needs the optical axis perpendicular to the tilt axis")
    p_pan = _apply(invert_transform(pan.placement), p)
    k = float(o @ w + c[2])  # where the optical axis sits along the tilt axis
    psi_plus, psi_minus, reach = _offset_angles(p_pan[:, :2], w[:2], k)
    branches, valid = [], []
    # psi_minus faces the target (it is ahead of the panned x axis), psi_plus turns round and tilts
    # back over the top; the facing branch first, for every target alike
    for psi in (psi_minus, psi_plus):
        p_tilt = _apply(invert_transform(tilt.placement), _rotz_inv(psi, p_pan))
        q_t, lam, exact = _aim(p_tilt[:, :2], c[:2], a[:2])
        q_pan, ok_p = fit(psi - pan.q_offset, pan.limits)
        q_tilt, ok_t = fit(q_t - tilt.q_offset, tilt.limits)
        # out of the limits: the angle in (−π, π] clamped onto them (the nearer limit), not fit's shift
        q_pan = np.where(ok_p, q_pan, np.clip(wrap(psi - pan.q_offset), *pan.limits))
        q_tilt = np.where(ok_t, q_tilt, np.clip(wrap(q_t - tilt.q_offset), *tilt.limits))
        branches.append((q_pan, q_tilt))
        valid.append(reach & exact & ok_p & ok_t)
    valid = np.array(valid)

    def residual(qp, qt):
        T = tree.transform("CameraFrame", "BaseFrame", {"NECK:pan": qp, "NECK:tilt": qt}, limits="ignore")
        T = T.reshape(-1, 4, 4)
        v = p - T[:, :3, 3]
        along = np.einsum("ij,ij->i", v, T[:, :3, 2])
        off = np.linalg.norm(v - along[:, None] * T[:, :3, 2], axis=1)
        return np.where(along > 0, off, np.linalg.norm(v, axis=1))

    return _robot_result(branches, valid, ["NECK:pan", "NECK:tilt"], [pan.limits, tilt.limits], single,
                         residual, "the point cannot be looked at within the pan/tilt limits")


def _robot_result(branches, valid, names, limits, single, residual_of, why, extra=None):
    """IKResult for the robot solvers: first valid branch, else branch 0 clipped onto the limits."""
    valid = np.asarray(valid)
    any_valid = valid.any(axis=0)
    first = np.argmax(valid, axis=0)
    cols = []
    for j, lim in enumerate(limits):
        stack = np.stack([np.broadcast_to(b[j], first.shape) for b in branches])
        chosen = np.take_along_axis(stack, first[None], 0)[0]
        fallback = stack[0] if lim is None else np.clip(stack[0], *lim)
        cols.append(np.where(any_valid, chosen, fallback))
    return IKResult.from_branches(branches, valid, dict(zip(names, cols)), residual_of(*cols), why,
                                  single=single, **(extra or {}))


@functools.lru_cache(maxsize=8)
def _arm_geometry(tree):
    """Calliope's arm as the lecture describes it, read from the tree.

    ARM:base turns about a vertical axis; ARM:shoulder, elbow and wrist turn
    about parallel horizontal axes (a planar 3-link arm in a vertical plane);
    the gripper sits on ARM:wristrot's axis, so wristrot does not move it.
    """
    base, shoulder = tree["ARM:base"], tree["ARM:shoulder"]
    elbow, wrist = tree["ARM:elbow"], tree["ARM:wrist"]
    for j in (elbow, wrist):
        if abs(j.d) > 1e-9 or abs(j.theta) > 1e-9 or abs(j.alpha) > 1e-9:
            raise NotImplementedError("the analytic arm solver needs elbow and wrist parallel to the shoulder")
    g = tree.transform("GripperFrame", "ARM:wrist", {"ARM:wristrot": 0.0})
    g2 = tree.transform("GripperFrame", "ARM:wrist", {"ARM:wristrot": 1.0})
    if np.abs(g[:3, 3] - g2[:3, 3]).max() > 1e-9:
        raise NotImplementedError("the gripper must lie on the wristrot axis")
    return dict(base=base, shoulder=shoulder, elbow=elbow, wrist=wrist, L1=elbow.r, L2=wrist.r,
                tool=g[:3, 3].copy(), axis=g[:3, 2].copy(),
                w=shoulder.placement[:3, 2].copy(), o=shoulder.placement[:3, 3].copy())


def calliope_arm(target, phi=None, wristrot=0.0, tree=None, phi0=-math.pi / 2, step=math.radians(10)):
    """Every ARM joint setting putting Calliope's GripperFrame at a point with approach angle φ.

    Lecture: "Calliope's 5-dof ARM": ARM:base is the only joint in the
    horizontal plane; it turns the arm's vertical plane onto the target (the
    gripper sits 1.376 mm off that plane, so :func:`_offset_angles`); in
    that plane shoulder / elbow / wrist are the planar 3-link arm of
    "Solving the 3-Link Planar Arm", its tool the gripper point (175, −22.5)
    in the wrist's link frame and its tool angle the gripper axis; wristrot
    spins the gripper about its own axis and is passed through.

    Parameters
    ----------
    target : (3,) or (N, 3)
        GripperFrame's origin in BaseFrame (mm).
    phi : float or (N,), optional
        Approach angle: the gripper axis's elevation above the horizontal
        (−π/2 points straight down), its horizontal part pointing away from
        the ARM:base axis.  None: search it (the lecture's "pick an arbitrary
        starting value and search"), from ``phi0`` outwards in steps of
        ``step``, per target, for the first φ with a branch inside the limits.
    wristrot : float or (N,)
        ARM:wristrot's value (it does not move the gripper's origin).

    Returns
    -------
    IKResult
        Branches ``(base, shoulder, elbow, wrist, wristrot)``: the arm facing
        the target (elbow down, elbow up), then reaching back over itself
        (elbow down, elbow up), only those inside the limits; ``.phi`` the
        approach angle used.  ``residual`` by forward kinematics.

    Examples
    --------
    >>> r = calliope_arm([420.0, -70.0, -80.0], phi=-math.pi / 2)
    >>> r.success, len(r) >= 1, round(r.residual, 6)
    (True, True, 0.0)
    """
    tree = tree or _calliope()
    p = _xyz("target", target)
    single = _single(p)
    p = np.atleast_2d(p)
    N = len(p)
    names = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]
    if phi is None:
        return _calliope_arm_search(tree, p, single, wristrot, phi0, step, names)
    phi = np.broadcast_to(np.asarray(phi, dtype=float), (N,))
    branches, valid = _calliope_arm_branches(tree, p, phi, wristrot)
    G = _arm_geometry(tree)
    limits = [G[k].limits for k in ("base", "shoulder", "elbow", "wrist")] + [tree["ARM:wristrot"].limits]
    return _robot_result(branches, valid, names, limits, single, _gripper_residual(tree, p),
                         "no branch reaches the point with this approach angle within the joint limits",
                         {"phi": phi.copy()})


def _gripper_residual(tree, p):
    def residual(*cols):
        q = dict(zip(["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"], cols))
        return np.linalg.norm(tree.position("GripperFrame", q, limits="ignore").reshape(-1, 3) - p, axis=1)
    return residual


def _calliope_arm_branches(tree, p, phi, wristrot):
    """The four (base, shoulder, elbow, wrist, wristrot) branches for targets p and angles φ."""
    G = _arm_geometry(tree)
    base = G["base"]
    p_base = _apply(invert_transform(base.placement), p)
    k = float(G["o"] @ G["w"] + G["tool"][2])  # the gripper's distance along the shoulder axis
    S_inv = invert_transform(G["shoulder"].placement)
    tool_angle = math.atan2(G["axis"][1], G["axis"][0])  # gripper axis direction in the wrist link
    wr, ok_wr = fit(np.broadcast_to(np.asarray(wristrot, dtype=float), (len(p),)), tree["ARM:wristrot"].limits)
    branches, valid = [], []
    psis = _offset_angles(p_base[:, :2], G["w"][:2], k)
    for psi in psis[:2]:
        p_link = _rotz_inv(psi, p_base)
        u, v = _apply(S_inv, p_link)[:, :2].T  # the target in the arm's vertical plane
        facing = p_link[:, 0] >= 0
        phi_plane = np.where(facing, phi, math.pi - phi)  # the plane's x points away from the target
        heading = phi_plane - tool_angle  # θs + θe + θw
        c, s = np.cos(heading), np.sin(heading)
        xw = u - (c * G["tool"][0] - s * G["tool"][1])
        yw = v - (s * G["tool"][0] + c * G["tool"][1])
        elbows, reach = two_link_branches(xw, yw, G["L1"], G["L2"])
        q_base, ok_b = fit(psi - base.q_offset, base.limits)
        for theta_s, theta_e in elbows:
            q_s, ok_s = fit(theta_s - G["shoulder"].q_offset, G["shoulder"].limits)
            q_e, ok_e = fit(theta_e - G["elbow"].q_offset, G["elbow"].limits)
            q_w, ok_w = fit(heading - theta_s - theta_e - G["wrist"].q_offset, G["wrist"].limits)
            branches.append((q_base, q_s, q_e, q_w, wr))
            valid.append(psis[2] & reach & ok_b & ok_s & ok_e & ok_w & ok_wr)
    # facing the target first (the branch whose plane points at it)
    facing_first = np.sum(valid[0] | valid[1]) >= np.sum(valid[2] | valid[3])
    if not facing_first:
        branches, valid = branches[2:] + branches[:2], valid[2:] + valid[:2]
    return branches, np.array(valid)


def _calliope_arm_search(tree, p, single, wristrot, phi0, step, names):
    N = len(p)
    n = int(math.ceil(math.pi / step))
    k = np.arange(1, n + 1)
    phis = phi0 + np.concatenate([[0.0], np.ravel(np.column_stack([k, -k])) * step])
    K = len(phis)
    branches, valid = _calliope_arm_branches(tree, np.tile(p, (K, 1)), np.repeat(phis, N), wristrot)
    hit = valid.any(axis=0).reshape(K, N)
    first = np.where(hit.any(axis=0), np.argmax(hit, axis=0), 0)
    pick = first * N + np.arange(N)
    branches = [tuple(np.asarray(v)[pick] for v in b) for b in branches]
    valid = valid[:, pick]
    G = _arm_geometry(tree)
    limits = [G[k].limits for k in ("base", "shoulder", "elbow", "wrist")] + [tree["ARM:wristrot"].limits]
    return _robot_result(branches, valid, names, limits, single, _gripper_residual(tree, p),
                         "no approach angle on the search grid reaches the point within the joint limits",
                         {"phi": phis[first]})


# -------------------------------------------------------------------- Cozmo
def cozmo_lift_for_height(height):
    """Cozmo's shoulder angle for a lift height: ``asin((h − 45) / 66)``, the SDK's formula.

    Heights outside the lift's 32 .. 92 mm are clipped to the nearest
    reachable height and flagged (``success=False``), instead of raising as
    :func:`kinelib.robots.cozmo_lift_angle` does.  The SDK measures heights
    from a point 24 mm above cozmo-tools' shoulder frame (``reference/robots.md``,
    "Known inconsistency"); this function uses the SDK's numbers as they are.

    Examples
    --------
    >>> r = cozmo_lift_for_height(100.0)
    >>> r.success, round(r.q["shoulder"], 5), r.residual
    (False, 0.79252, 8.0)
    """
    try:
        h = np.asarray(height, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"height must be a number or an array, got {height!r}") from None
    if not np.all(np.isfinite(h)):
        raise ValueError("height must be finite")
    lo, hi = _robots.COZMO_LIFT_HEIGHT_RANGE
    reached = np.clip(h, lo, hi)
    q = _robots.cozmo_lift_angle(reached)
    residual = np.abs(_robots.cozmo_lift_height(q) - h)
    ok = (h >= lo) & (h <= hi)
    why = f"the lift reaches only {lo:g} .. {hi:g} mm; clipped to the nearest height"
    q = np.asarray(q, dtype=float)
    return IKResult.from_branches([(q,)], np.asarray(ok)[None], {"shoulder": q}, residual, why)


def cozmo_head_look_at(target, tree=None):
    """Cozmo's head angle pointing the camera at a point, exact with the camera's offset.

    The camera sits 15 mm ahead of and 7.5 mm below the head pivot, so
    ``atan2`` of the target is not the answer; :func:`_aim` turns the
    offset optical axis through the point.  Cozmo has no pan joint: for a
    point off to the side the head angle puts it on the image's middle row
    (the camera's y = 0).  The angle is clipped to the head's limits and
    flagged (``success=False``) when clipped.

    Parameters
    ----------
    target : (3,) or (N, 3)
        The point in Cozmo's base frame (mm).

    Returns
    -------
    IKResult
        ``q = {"head": angle}``, ``clipped``, and ``residual``: the point's
        distance from the camera's optical axis (mm; sideways offsets count).

    Examples
    --------
    >>> r = cozmo_head_look_at([200.0, 0.0, 50.0])
    >>> r.success, round(r.residual, 9)
    (True, 0.0)
    >>> cozmo_head_look_at([30.0, 0.0, 300.0]).reason
    'the head cannot tilt that far: clipped to its limits'
    """
    tree = tree or _cozmo()
    p = _xyz("target", target)
    single = _single(p)
    p = np.atleast_2d(p)
    head = tree["head"]
    cam = tree.transform("camera", "head", {})
    c, a = cam[:3, 3], cam[:3, 2]
    p_head = _apply(invert_transform(head.placement), p)  # dropping z projects onto the head's plane
    q, lam, exact = _aim(p_head[:, :2], c[:2], a[:2])
    q = q - head.q_offset
    lo, hi = head.limits
    clipped = (q < lo) | (q > hi)
    q = np.clip(q, lo, hi)
    T = tree.transform("camera", "base", {"head": q}, limits="ignore").reshape(-1, 4, 4)
    v = p - T[:, :3, 3]
    along = np.einsum("ij,ij->i", v, T[:, :3, 2])
    residual = np.where(along > 0, np.linalg.norm(v - along[:, None] * T[:, :3, 2], axis=1),
                        np.linalg.norm(v, axis=1))
    ok = ~clipped & exact
    # too close first: at (or near) the pivot no head angle puts the point on the optical axis
    why = np.where(~exact, "the point is too close to the head pivot (or behind the camera) to look at",
                   "the head cannot tilt that far: clipped to its limits")
    return IKResult.from_branches([(q,)], ok[None], {"head": q}, residual, why.astype(object), single=single,
                                  clipped=clipped)


def _lift_circle(tree):
    """The lift_attach origin as ``centre + R (cos q e1 + sin q e2)`` in the base frame."""
    s = tree.position("shoulder")
    p0 = tree.position("lift_attach", {"shoulder": 0.0}, limits="ignore")
    p1 = tree.position("lift_attach", {"shoulder": math.pi / 2}, limits="ignore")
    R = float(np.linalg.norm(p0 - s))
    return s, R, (p0 - s) / R, (p1 - s) / R


def cozmo_approach(target, pose=(0.0, 0.0, 0.0), offset=(0.0, 0.0, 0.0), drive=True, tree=None):
    """Heading, base position and lift angle putting Cozmo's lift at an object.

    Lecture: "An IK Solver for Cozmo": the wheels turn Cozmo about its
    centre of rotation (``cor``), "so it's as if his center of rotation is an
    additional joint".  The desired lift-to-object relation: the object at
    ``offset`` (forward, left, up, in the base frame's axes) from the
    lift_attach origin.

    - The lift angle sets the height: ``asin`` of the height difference,
      clipped to the lift's limits (then the nearest height).
    - ``drive=True``: turn about the cor, then drive straight a distance
      ``s``.  The cor moves to ``cor0 + s u(h)``, so the object must be at
      ``(s + a_x, a_y)`` from ``cor0`` in the robot's axes (``a``: the lift
      point plus offset, seen from the cor): ``h = angle(o − cor0) −
      atan2(a_y, s + a_x)`` with ``s + a_x = √(ρ² − a_y²)``.  With no exact
      solution (``ρ < |a_y|``) the offset is turned towards the object.
    - ``drive=False``: turn in place only.  The lift point then sweeps a
      circle about the cor, and a lift angle trades height for reach; the
      closest point on that arc is found exactly (dense search refined when
      the offset has a sideways part).

    Each part is the nearest reachable one, so the answer is the closest
    possible when there is no exact solution (``success=False``).

    Parameters
    ----------
    target : (3,)
        The object in the world frame (mm).
    pose : (x, y, heading)
        Cozmo's current pose in the world (the ``world`` joint's value).
    offset : (3,)
    drive : bool

    Returns
    -------
    IKResult
        ``q = {"shoulder": angle, "world": array([x, y, heading])}`` (the new
        pose); also ``heading``, ``distance`` (the straight drive, mm) and
        ``pose``.  ``residual`` by forward kinematics through the tree.

    Examples
    --------
    >>> r = cozmo_approach([300.0, 100.0, 60.0])
    >>> r.success, round(r.residual, 9)
    (True, 0.0)
    """
    tree = tree or _cozmo()
    o = _xyz("target", target)
    if o.ndim != 1:
        raise ValueError("cozmo_approach takes one object position (3,)")
    pose = np.asarray(pose, dtype=float)
    off = np.asarray(offset, dtype=float)
    if pose.shape != (3,) or off.shape != (3,):
        raise ValueError(f"pose must be (x, y, heading) and offset (dx, dy, dz); got {pose.shape}, {off.shape}")
    s, R, e1, e2 = _lift_circle(tree)
    lo, hi = tree["shoulder"].limits
    cor_b = tree.position("cor")[:2]
    x0, y0, h0 = pose
    c0, s0 = math.cos(h0), math.sin(h0)
    cor0 = np.array([x0 + c0 * cor_b[0] - s0 * cor_b[1], y0 + s0 * cor_b[0] + c0 * cor_b[1]])
    d = o[:2] - cor0
    rho = float(np.hypot(*d))

    def lift_point(q):  # lift_attach + offset in base coords, for angles q (M,)
        q = np.asarray(q, dtype=float)[..., None]
        return s + R * (np.cos(q) * e1 + np.sin(q) * e2) + off

    if drive or abs(off[1]) <= 1e-12:
        if drive:
            # height alone decides the lift angle: the drive absorbs the reach
            z = (o[2] - s[2] - off[2]) / (R * e2[2])
            q = float(np.clip(np.arcsin(np.clip(z, -1, 1)), lo, hi))
        else:
            # reach in the (ρ, z) half-plane: a circular arc; the closest point is at the clipped angle
            cx = float(s[0] - cor_b[0] + off[0])
            cz = float(s[2] + off[2])
            q = float(np.clip(math.atan2((o[2] - cz) / R, (rho - cx) / R) if R > 0 else 0.0, lo, hi))
    else:
        qs = np.linspace(lo, hi, 2001)
        q = _refine_turn_only(qs, lift_point, cor_b, rho, o[2], lo, hi)
    a = lift_point(q)[:2] - cor_b
    if drive:
        forward = math.sqrt(max(rho * rho - a[1] * a[1], 0.0))
        distance = forward - a[0]
        heading = math.atan2(d[1], d[0]) - math.atan2(a[1], forward)
    else:
        distance = 0.0
        heading = math.atan2(d[1], d[0]) - math.atan2(a[1], a[0])
    heading = float(wrap(heading))
    ch, sh = math.cos(heading), math.sin(heading)
    cor1 = cor0 + distance * np.array([ch, sh])
    base = cor1 - np.array([ch * cor_b[0] - sh * cor_b[1], sh * cor_b[0] + ch * cor_b[1]])
    new_pose = np.array([base[0], base[1], heading])
    q_all = {"shoulder": q, "world": new_pose}
    # the offset is in the base frame's axes (forward, left, up), not the lift_attach frame's
    lift_in_base = tree.position("lift_attach", q_all, limits="ignore") + off
    reached = tree.transform("base", "world", q_all, limits="ignore") @ np.append(lift_in_base, 1.0)
    residual = float(np.linalg.norm(reached[:3] - o))
    why = ("no exact solution (the lift's height range, or the offset, cannot match the object); "
           "this is the closest possible")
    return IKResult.from_branches([(q, *new_pose)], [residual <= 1e-6], q_all, residual, why,
                                  heading=heading, distance=float(distance), pose=new_pose)


def _refine_turn_only(qs, lift_point, cor_b, rho, z, lo, hi):
    """Lift angle minimising the turn-in-place error: dense samples, then golden-section refinement."""
    def err(q):
        p = lift_point(q)
        reach = np.hypot(p[..., 0] - cor_b[0], p[..., 1] - cor_b[1])
        return (reach - rho) ** 2 + (p[..., 2] - z) ** 2

    i = int(np.argmin(err(qs)))
    a, b = qs[max(i - 1, 0)], qs[min(i + 1, len(qs) - 1)]
    g = (math.sqrt(5) - 1) / 2
    for _ in range(60):
        c, d = b - g * (b - a), a + g * (b - a)
        if err(np.array(c)) < err(np.array(d)):
            b = d
        else:
            a = c
    return float(np.clip((a + b) / 2, lo, hi))
