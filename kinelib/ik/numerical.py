"""Numerical IK for any kinematic tree (lecture: "Customized Kinematics Solvers": "For the
general case, must use gradient descent search").

:func:`jacobian` gives the geometric Jacobian of a frame; :func:`solve` moves
the joints between the tree's root and that frame until the frame reaches a
target position (3-vector) or pose (4x4), for one target or a batch solved
together in vectorised numpy.  Three step rules:

``"gd"``
    gradient descent on ½|e|², with Buss's step length
    ``α = (eᵀ J Jᵀ e) / |J Jᵀ e|²`` (the teaching version; slow near the end).
``"dls"``
    damped least squares, ``Δq = (JᵀJ + λ²I)⁻¹ Jᵀ e`` with a fixed λ.
``"lm"`` (default)
    Levenberg-Marquardt: the same step, with λ adapted per target (smaller
    after a step that lowers the error, larger after one that would raise it,
    which is then rejected).

Joint limits always hold: every step is clipped onto them (a projected
method), and random restarts (seeded) retry the targets that did not converge.
When a target cannot be reached the answer is the closest configuration
found, with ``success=False``.

Examples
--------
>>> import numpy as np
>>> from kinelib.robots import planar_arm
>>> arm = planar_arm([10, 10])
>>> r = solve(arm, "J2", [10.0, 10.0, 0.0])
>>> r.success, round(r.residual, 6)
(True, 0.0)
>>> np.round(arm.position("J2", r.q), 6)
array([10., 10.,  0.])
"""

from __future__ import annotations

import math

import numpy as np

from .result import IKResult

__all__ = ["jacobian", "solve", "chain_joints", "Chain"]

METHODS = ("lm", "dls", "gd")


class Chain:
    """The joints between a tree's root and one frame, ready for fast batched FK and Jacobians.

    Parameters
    ----------
    tree : KinematicTree
    frame : str
    joints : list of str, optional
        The joints to solve for (default: every settable revolute or
        prismatic joint on the path from the root to ``frame``, root first).
        Other joints on the path stay at their given (``q0``) values.
    """

    def __init__(self, tree, frame, joints=None):
        tree[frame]  # a clear KeyError for an unknown frame
        self.tree, self.frame = tree, frame
        path = tree.path_to_root(frame)[::-1][1:]  # below the root, down to the frame
        self.steps = [tree[name] for name in path]
        on_path = [j for j in self.steps if j.movable]
        default = []
        for j in on_path:
            leader = j.name if j.follows is None else j.follows
            if tree[leader].kind in ("revolute", "prismatic") and leader not in default:
                default.append(leader)
        if joints is None:
            joints = default
            for j in on_path:
                if j.kind not in ("revolute", "prismatic"):
                    raise ValueError(f"joint {j.name!r} ({j.kind}) lies between {tree.root!r} and {frame!r}; "
                                     f"solve() moves revolute and prismatic joints only, so pass "
                                     f"joints=[...] without it and give its value in q0")
        else:
            joints = list(joints)
            for name in joints:
                joint = tree[name]
                if not joint.settable or joint.kind not in ("revolute", "prismatic"):
                    raise ValueError(f"{name!r} is not a settable revolute or prismatic joint of {tree.name}")
                if name not in default:
                    raise ValueError(f"joint {name!r} does not move frame {frame!r} (it is not between "
                                     f"{tree.root!r} and {frame!r})")
        if not joints:
            raise ValueError(f"no joint moves frame {frame!r} of {tree.name}")
        self.joints = joints
        self.column = {name: i for i, name in enumerate(joints)}
        lim = tree.limits()
        self.lower = np.array([lim[n][0] for n in joints])
        self.upper = np.array([lim[n][1] for n in joints])
        self.kinds = [tree[n].kind for n in joints]

    def fk(self, q, held=None, with_jacobian=True):
        """Pose of the frame in the root frame, and its geometric Jacobian.

        Parameters
        ----------
        q : array (N, n)
            Values of ``self.joints``, one row per configuration.
        held : dict, optional
            Values of the other joints on the path (numbers or (N,) arrays).

        Returns
        -------
        T : (N, 4, 4)
        J : (N, 6, n) or None
            Rows 0-2: the frame origin's velocity, rows 3-5: its angular
            velocity, per unit joint speed (both in the root frame).
        """
        held = held or {}
        N, n = q.shape
        T = np.broadcast_to(np.eye(4), (N, 4, 4)).copy()
        axes = []  # (column, gain, kind, z axis, origin) of every joint the solve moves
        for joint in self.steps:
            T = (T.reshape(-1, 4) @ joint.placement).reshape(N, 4, 4)
            if not joint.movable:
                continue
            leader = joint.name if joint.follows is None else joint.follows
            col = self.column.get(leader)
            if col is not None:
                value = joint.gain * q[:, col] if joint.follows else q[:, col]
                if with_jacobian:
                    axes.append((col, joint.gain if joint.follows else 1.0, joint.kind,
                                 T[:, :3, 2].copy(), T[:, :3, 3].copy()))
            else:
                value = held.get(leader, 0.0)
                value = joint.gain * np.asarray(value) if joint.follows else value
            _move(T, joint, value, N)
        if not with_jacobian:
            return T, None
        J = np.zeros((N, 6, n))
        p = T[:, :3, 3]
        for col, gain, kind, z, o in axes:
            if kind == "revolute":
                r = p - o
                J[:, 0, col] += gain * (z[:, 1] * r[:, 2] - z[:, 2] * r[:, 1])
                J[:, 1, col] += gain * (z[:, 2] * r[:, 0] - z[:, 0] * r[:, 2])
                J[:, 2, col] += gain * (z[:, 0] * r[:, 1] - z[:, 1] * r[:, 0])
                J[:, 3:, col] += gain * z
            else:
                J[:, :3, col] += gain * z
        return T, J


def _move(T, joint, value, N):
    """``T ← T · motion(value)`` for one joint (revolute and prismatic in place)."""
    value = np.asarray(value, dtype=float)
    if joint.kind == "revolute":
        angle = value + joint.q_offset
        c, s = np.cos(angle), np.sin(angle)
        if c.ndim:
            c, s = c[:, None], s[:, None]
        x, y = T[:, :, 0].copy(), T[:, :, 1].copy()
        T[:, :, 0] = c * x + s * y
        T[:, :, 1] = c * y - s * x
    elif joint.kind == "prismatic":
        dz = value + joint.q_offset
        T[:, :, 3] += (dz[:, None] if dz.ndim else dz) * T[:, :, 2]
    else:  # planar / world joints held at a fixed value
        from ..transforms import invert_transform, rot_z, translate

        v = np.broadcast_to(value, (N, 3))
        M = translate(v[:, 0], v[:, 1], np.zeros(N)) @ rot_z(v[:, 2])
        if joint.kind == "world":
            M = invert_transform(M, check=False)
        T[...] = T @ M


def chain_joints(tree, frame):
    """The joints :func:`solve` and :func:`jacobian` use for ``frame``, in column order."""
    return list(Chain(tree, frame).joints)


def _q_matrix(chain, q, N):
    """A joint dict as an (N, n) array in the chain's order, plus the other joints' values."""
    q = {} if q is None else dict(q)
    if not isinstance(q, dict):
        raise TypeError("joint values must be a dict {joint_name: value}")
    chain.tree.resolve(q, limits="ignore")  # the tree's own clear errors for unknown joints, shapes
    out = np.zeros((N, len(chain.joints)))
    for i, name in enumerate(chain.joints):
        v = np.asarray(q.get(name, 0.0), dtype=float)
        if v.ndim > 1 or (v.ndim == 1 and v.shape[0] not in (1, N)):
            raise ValueError(f"q0[{name!r}] must be a number or an array of {N} values, got shape {v.shape}")
        out[:, i] = v
    held = {k: v for k, v in q.items() if k not in chain.column}
    return out, held


def jacobian(tree, frame, q=None, joints=None):
    """The geometric Jacobian of ``frame`` (origin velocity and angular velocity, root frame).

    Column i is the effect of joint ``joints[i]`` (default: :func:`chain_joints`):
    for a revolute joint with axis z through o, ``[z × (p − o); z]``; for a
    prismatic one ``[z; 0]``.  A joint another follows (Cozmo's lift) also
    collects its followers' columns times their gain.

    Parameters
    ----------
    tree, frame : the robot and the frame whose origin is p
    q : dict, optional
        Joint values (numbers, or (N,) arrays for a batch).
    joints : list of str, optional

    Returns
    -------
    array (6, n), or (N, 6, n) for a batch

    Examples
    --------
    >>> import numpy as np
    >>> from kinelib.robots import planar_arm
    >>> np.round(jacobian(planar_arm([1, 1]), "J2", {"J0": 0.0, "J1": np.pi / 2}), 6)[:2] + 0.0
    array([[-1., -1.],
           [ 1.,  0.]])
    """
    chain = Chain(tree, frame, joints)
    sizes = {np.size(v) for v in (q or {}).values() if np.ndim(v) == 1}
    if len(sizes) > 1:
        raise ValueError(f"joint value batches disagree in size: {sorted(sizes)}")
    N = sizes.pop() if sizes else 1
    qm, held = _q_matrix(chain, q, N)
    _, J = chain.fk(qm, held)
    return J if sizes or any(np.ndim(v) == 1 for v in (q or {}).values()) else J[0]


def rotation_error(R_target, R):
    """Axis-angle vector ω with ``exp(ω) · R = R_target`` (root frame), for stacks (N, 3, 3)."""
    E = R_target @ np.swapaxes(R, -1, -2)
    cos = np.clip((np.trace(E, axis1=-2, axis2=-1) - 1) / 2, -1.0, 1.0)
    angle = np.arccos(cos)
    v = 0.5 * np.stack([E[:, 2, 1] - E[:, 1, 2], E[:, 0, 2] - E[:, 2, 0], E[:, 1, 0] - E[:, 0, 1]], axis=-1)
    sin = np.sin(angle)
    scale = np.where(sin > 1e-9, angle / np.where(sin > 1e-9, sin, 1.0), 1.0)
    omega = scale[:, None] * v
    near_pi = cos < -0.5
    if np.any(near_pi):
        # the skew part vanishes at 180°; take the axis from the symmetric part instead
        S = 0.5 * (E[near_pi] + np.swapaxes(E[near_pi], -1, -2))
        c = cos[near_pi][:, None, None]
        A = (S - c * np.eye(3)) / (1 - c)  # = a aᵀ
        diag = np.diagonal(A, axis1=-2, axis2=-1)
        k = np.argmax(diag, axis=-1)
        a = A[np.arange(len(k)), :, k] / np.sqrt(np.maximum(diag[np.arange(len(k)), k], 1e-300))[:, None]
        sign = np.where(np.sum(a * v[near_pi], axis=-1) < 0, -1.0, 1.0)
        omega[near_pi] = (sign * angle[near_pi])[:, None] * a
    return omega


def _targets(target):
    """``(kind, array, batch)`` for a (3,), (N, 3), (4, 4) or (N, 4, 4) target."""
    try:
        t = np.asarray(target, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"target must be a 3-vector, a 4x4 pose or a batch of them, got {target!r}") from None
    if t.shape == (3,):
        return "position", t[None], False
    if t.shape == (4, 4):
        return "pose", t[None], False
    if t.ndim == 2 and t.shape[1] == 3:
        return "position", t, True
    if t.ndim == 3 and t.shape[1:] == (4, 4):
        return "pose", t, True
    raise ValueError(f"target must have shape (3,), (4, 4), (N, 3) or (N, 4, 4), got {t.shape}")


def _reach(chain):
    """A length scale (mm) of the chain: the summed lengths of its placements."""
    return max(1.0, sum(float(np.linalg.norm(j.placement[:3, 3])) + abs(j.q_offset if j.kind == "prismatic" else 0)
                        for j in chain.steps))


def _random_q(chain, rng, N):
    lo = np.where(np.isfinite(chain.lower), chain.lower, -math.pi)
    hi = np.where(np.isfinite(chain.upper), chain.upper, math.pi)
    return rng.uniform(lo, hi, size=(N, len(chain.joints)))


class _Problem:
    """Errors and costs for one batch of targets."""

    def __init__(self, chain, kind, targets, held, weight):
        self.chain, self.kind, self.targets, self.held, self.weight = chain, kind, targets, held, weight

    def subset(self, idx):
        held = {k: (np.asarray(v)[idx] if np.ndim(v) == 1 else v) for k, v in self.held.items()}
        return _Problem(self.chain, self.kind, self.targets[idx], held, self.weight)

    def evaluate(self, q, with_jacobian=True):
        """Error vector e (N, m), Jacobian (N, m, n), position and orientation residuals."""
        T, J = self.chain.fk(q, self.held, with_jacobian)
        if self.kind == "position":
            e = self.targets - T[:, :3, 3]
            return e, (None if J is None else J[:, :3]), np.linalg.norm(e, axis=1), None
        dp = self.targets[:, :3, 3] - T[:, :3, 3]
        dr = rotation_error(self.targets[:, :3, :3], T[:, :3, :3])
        e = np.concatenate([dp, self.weight * dr], axis=1)
        if J is not None:
            J = J.copy()
            J[:, 3:] *= self.weight
        return e, J, np.linalg.norm(dp, axis=1), np.linalg.norm(dr, axis=1)


def _run(problem, q, method, max_iter, tol, rot_tol, damping, step_tol):
    """Iterate one step rule on a batch; returns q, residuals and iterations per target."""
    chain = problem.chain
    lo, hi = chain.lower, chain.upper
    N, n = q.shape
    q = np.clip(q, lo, hi)
    e, J, pos, rot = problem.evaluate(q)
    cost = np.einsum("ij,ij->i", e, e)
    iters = np.zeros(N, dtype=int)
    stalled = np.zeros(N, dtype=bool)
    jtj = np.einsum("nmi,nmi->ni", J, J).sum(axis=1) / n  # mean diagonal of JᵀJ: the problem's scale
    lam = (1e-3 if method == "lm" else 1e-2) * (damping if damping is not None else 1.0) * np.maximum(jtj, 1e-12)
    eye = np.eye(n)

    def done_mask(pos, rot):
        ok = pos <= tol
        return ok if rot is None else ok & (rot <= rot_tol)

    active = np.flatnonzero(~done_mask(pos, rot))
    for _ in range(max_iter):
        if active.size == 0:
            break
        Ja, ea = J[active], e[active]
        g = np.einsum("nmi,nm->ni", Ja, ea)  # Jᵀe: minus the gradient of ½|e|²
        if method == "gd":
            Jg = np.einsum("nmi,ni->nm", Ja, g)
            alpha = np.einsum("ni,ni->n", g, g) / np.maximum(np.einsum("nm,nm->n", Jg, Jg), 1e-300)
            dq = alpha[:, None] * g
        else:
            dq = _damped_step(Ja, g, lam[active], eye)
        # a joint pressed against a limit takes no part in the step (an active set): clipping
        # its step instead would leave the others crawling along the limit
        qa = q[active]
        blocked = ((qa <= lo) & (dq < 0)) | ((qa >= hi) & (dq > 0))
        rows = np.flatnonzero(blocked.any(axis=1))
        if rows.size:
            Jb = Ja[rows] * ~blocked[rows][:, None, :]
            gb = np.einsum("nmi,nm->ni", Jb, ea[rows])
            if method == "gd":
                dq[rows] = gb * np.where(blocked[rows], 0.0, 1.0) * alpha[rows, None]
            else:
                dq[rows] = _damped_step(Jb, gb, lam[active][rows], eye)
        q_new = np.clip(qa + dq, lo, hi)
        sub = problem.subset(active)
        e_new, J_new, pos_new, rot_new = sub.evaluate(q_new)
        cost_new = np.einsum("ij,ij->i", e_new, e_new)
        iters[active] += 1
        accept = cost_new < cost[active] if method == "lm" else np.ones(active.size, dtype=bool)
        moved = np.abs(q_new - q[active]).max(axis=1)
        acc = active[accept]
        q[acc], e[acc], J[acc], cost[acc] = q_new[accept], e_new[accept], J_new[accept], cost_new[accept]
        pos[acc] = pos_new[accept]
        if rot is not None:
            rot[acc] = rot_new[accept]
        if method == "lm":
            lam[acc] *= 0.3
            lam[active[~accept]] *= 5.0
            lam[active] = np.clip(lam[active], 1e-12 * np.maximum(jtj[active], 1e-12), None)
            stuck = (lam[active] > 1e8 * np.maximum(jtj[active], 1e-12)) | (accept & (moved < step_tol))
        else:
            stuck = moved < step_tol
        stalled[active[stuck]] = True
        finished = done_mask(pos[active], None if rot is None else rot[active]) | stuck
        active = active[~finished]
    return q, pos, rot, iters, stalled


def _damped_step(J, g, lam, eye):
    """``(JᵀJ + λI)⁻¹ Jᵀe`` for a batch (g = Jᵀe)."""
    A = np.einsum("nmi,nmj->nij", J, J) + lam[:, None, None] * eye
    try:
        return np.linalg.solve(A, g[..., None])[..., 0]
    except np.linalg.LinAlgError:  # damping 0 at a singularity: the pseudo-inverse (Gauss-Newton) step
        return (np.linalg.pinv(A) @ g[..., None])[..., 0]


def solve(tree, frame, target, q0=None, method="lm", *, joints=None, tol=1e-6, rot_tol=1e-6,
          max_iter=None, restarts=20, seed=0, damping=None, orientation_weight=None):
    """Joint values putting ``frame`` at ``target``, by iteration from ``q0``.

    Parameters
    ----------
    tree : KinematicTree
    frame : str
        The frame to move (its origin is the "tip").
    target : array
        A position (3,), a pose (4, 4), or a batch: (N, 3) or (N, 4, 4), in
        the tree's root frame.  A batch is solved together, vectorised.
    q0 : dict, optional
        Starting joint values (numbers, or (N,) arrays: one start per target);
        default 0 (clipped onto the limits).  Values of joints not solved for
        (off the path, or left out of ``joints``) are kept as given.
    method : {"lm", "dls", "gd"}
        Levenberg-Marquardt (default), damped least squares, gradient descent.
    joints : list of str, optional
        Which joints to move (default :func:`chain_joints`).
    tol, rot_tol : float
        Success when the position error is at most ``tol`` mm and, for a
        pose, the orientation error at most ``rot_tol`` rad.
    max_iter : int, optional
        Steps per attempt (default 100; 2000 for "gd").
    restarts : int
        Extra attempts from random joint values inside the limits (seeded by
        ``seed``) for the targets that did not converge; the best attempt wins.
    damping : float, optional
        Scales the damping term added to JᵀJ (λ² in lecture 7's notation),
        which starts at 1e-3 ("lm") or 1e-2 ("dls") times the mean diagonal of
        JᵀJ; 0 gives the undamped Gauss-Newton step.
    orientation_weight : float, optional
        mm per radian when a pose is asked for (default: the chain's length).

    Returns
    -------
    IKResult
        ``q`` (every solved joint, plus the other joints of ``q0``),
        ``success``, ``residual`` (mm), ``orientation_residual`` (rad, poses
        only), ``iterations`` (all attempts), ``reason`` when it fails.  The
        list holds the solution as one tuple in ``.joints`` order (a batch:
        one tuple of arrays, ``.valid`` = ``success``); empty when a single
        target fails.  Joint limits hold in every answer, successful or not.

    Examples
    --------
    >>> import numpy as np
    >>> from kinelib.robots import planar_arm
    >>> arm = planar_arm([10, 10], limits=[(0, np.pi / 2), (-np.pi / 2, np.pi / 2)])
    >>> r = solve(arm, "J2", [30.0, 0.0, 0.0])            # out of reach: closest point
    >>> r.success, round(r.residual, 6), r == []
    (False, 10.0, True)
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    chain = Chain(tree, frame, joints)
    kind, targets, batch = _targets(target)
    N = len(targets)
    if not np.all(np.isfinite(targets)):
        raise ValueError("target must be finite (got NaN or inf)")
    if q0 is not None and not isinstance(q0, dict):
        raise TypeError(f"q0 must be a dict {{joint_name: value}}, not {type(q0).__name__}")
    q_start, held = _q_matrix(chain, q0, N)
    max_iter = max_iter if max_iter is not None else (2000 if method == "gd" else 100)
    weight = float(orientation_weight) if orientation_weight is not None else _reach(chain)
    problem = _Problem(chain, kind, targets, held, weight)
    step_tol = 1e-12

    q, pos, rot, iters, _ = _run(problem, q_start.copy(), method, max_iter, tol, rot_tol, damping, step_tol)
    rng = np.random.default_rng(seed)

    def ok(pos, rot):
        return (pos <= tol) if rot is None else (pos <= tol) & (rot <= rot_tol)

    def score(pos, rot):
        return pos if rot is None else pos + weight * rot

    success = ok(pos, rot)
    for _ in range(restarts):
        todo = np.flatnonzero(~success)
        if todo.size == 0:
            break
        sub = problem.subset(todo)
        q2, pos2, rot2, it2, _ = _run(sub, _random_q(chain, rng, todo.size), method, max_iter, tol,
                                      rot_tol, damping, step_tol)
        iters[todo] += it2
        better = score(pos2, rot2) < score(pos[todo], None if rot is None else rot[todo])
        idx = todo[better]
        q[idx], pos[idx] = q2[better], pos2[better]
        if rot is not None:
            rot[idx] = rot2[better]
        success = ok(pos, rot)
    for i, kind in enumerate(chain.kinds):  # an unlimited revolute joint: report its angle in (−π, π]
        if kind == "revolute" and not (np.isfinite(chain.lower[i]) or np.isfinite(chain.upper[i])):
            q[:, i] = np.pi - np.mod(np.pi - q[:, i], 2 * np.pi)
    return _result(chain, q, pos, rot, iters, success, held, batch, tol)


def _result(chain, q, pos, rot, iters, success, held, batch, tol):
    why = ("no exact solution found within the joint limits (out of reach, or only local minima "
           "from every start); q is the closest configuration found")
    if not batch:
        qd = {**{k: (float(v) if np.ndim(v) == 0 else v) for k, v in held.items()},
              **{name: float(q[0, i]) for i, name in enumerate(chain.joints)}}
        s = bool(success[0])
        return IKResult([tuple(float(v) for v in q[0])] if s else [], q=qd, success=s,
                        residual=float(pos[0]), orientation_residual=None if rot is None else float(rot[0]),
                        iterations=int(iters[0]), reason=None if s else why, joints=list(chain.joints))
    qd = {**held, **{name: q[:, i].copy() for i, name in enumerate(chain.joints)}}
    reason = np.full(len(q), "", dtype=object)
    reason[~success] = why
    return IKResult([tuple(q[:, i].copy() for i in range(q.shape[1]))], q=qd, success=success,
                    residual=pos, orientation_residual=rot, iterations=iters, reason=reason,
                    valid=success[None], joints=list(chain.joints))
