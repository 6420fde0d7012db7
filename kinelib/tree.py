"""Kinematic trees: joints, links and named frames (lecture: "Robots As Kinematic Chains or Trees").

A tree is a set of named frames.  Every frame but the root hangs off its
parent's *link* frame, placed there by four DH numbers
(``RotZ(θ)·TransZ(d)·TransX(r)·RotX(α)``, see :mod:`kinelib.dh`).  A movable
joint then moves its own link frame by its value ``q``:

=========  ==================================================================
kind       link frame = joint frame ·
=========  ==================================================================
fixed      I
revolute   RotZ(q + q_offset)
prismatic  TransZ(q + q_offset)
planar     Translate(x, y, 0) · RotZ(h)      for q = (x, y, h)
world      (Translate(x, y, 0) · RotZ(h))⁻¹  for q = (x, y, h): the robot's
           pose in the world, so the world frame hangs below the base frame
           as in cozmo-tools
=========  ==================================================================

A frame's name is its link frame, so it moves with its own joint value, as
Tekkotsu's and cozmo-tools' link frames do.  A joint may *follow* another
(``q = gain · q_leader``): Cozmo's ``lift_attach`` follows ``shoulder`` with
gain −1, which keeps the four-bar's lift level.

Joint values come as a dict ``{joint_name: value}``; a value is a number or
an ``(N,)`` array (``(3,)`` / ``(N, 3)`` for planar joints); missing joints are
0.  What happens outside the joint limits is the caller's choice:
``limits="raise"`` (the default) raises ``ValueError`` naming the joint,
``"clamp"`` clips to the limits with a :class:`JointLimitWarning`, ``"ignore"``
uses the value as given.

Examples
--------
>>> import numpy as np
>>> from kinelib import KinematicTree
>>> arm = KinematicTree("one-link")
>>> _ = arm.add_frame("base")
>>> _ = arm.add_frame("J0", "base", kind="revolute")
>>> _ = arm.add_frame("J1", "J0", r=10)
>>> np.round(arm.transform("J1", "base", {"J0": np.pi / 2}) @ [0, 0, 0, 1], 9)
array([ 0., 10.,  0.,  1.])
"""

from __future__ import annotations

import difflib
import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from ._backend import as_float_array, exact, is_symbolic
from .dh import dh_matrix
from .transforms import invert_transform, rot_z, translate

__all__ = ["Joint", "KinematicTree", "JointLimitWarning"]

KINDS = ("fixed", "revolute", "prismatic", "planar", "world")
LIMIT_POLICIES = ("raise", "clamp", "ignore")


class JointLimitWarning(UserWarning):
    """A joint value was clamped to its limits (``limits="clamp"``)."""


@dataclass(frozen=True)
class Joint:
    """One frame of a tree and the joint that moves it.

    Attributes
    ----------
    name, parent : str (parent is None for the root)
    kind : one of ``fixed, revolute, prismatic, planar, world``
    d, theta, r, alpha : float
        Where the joint sits in the parent's link frame (mm, rad).
    q_offset : float
        Added to q before it moves the link (Tekkotsu's ``qOffset``).
    limits : (float, float) or None
        ``(qmin, qmax)`` for q itself, before the offset.
    follows, gain : the leader joint's name and ``q = gain · q_leader``
    description : str
    """

    name: str
    parent: str | None
    kind: str = "fixed"
    d: float = 0.0
    theta: float = 0.0
    r: float = 0.0
    alpha: float = 0.0
    q_offset: float = 0.0
    limits: tuple[float, float] | None = None
    follows: str | None = None
    gain: float = 1.0
    description: str = ""
    placement: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "placement", dh_matrix(self.d, self.theta, self.r, self.alpha))

    @property
    def movable(self) -> bool:
        return self.kind != "fixed"

    @property
    def settable(self) -> bool:
        """True for joints whose value the caller sets (movable, not following another)."""
        return self.movable and self.follows is None


def _caller_stacklevel() -> int:
    """The ``stacklevel`` that makes a warning point at the first caller outside kinelib."""
    import sys

    frame, level = sys._getframe(1), 1
    while frame is not None and frame.f_globals.get("__name__", "").split(".")[0] == "kinelib":
        frame, level = frame.f_back, level + 1
    return level


def _suggest(name, choices):
    """" (did you mean ...?)" for the closest names, ignoring case (the lecture writes NECK:PAN)."""
    choices = list(choices)
    exact_case = [c for c in choices if c.lower() == str(name).lower()]
    by_lower = {c.lower(): c for c in choices}
    close = exact_case or [by_lower[c] for c in difflib.get_close_matches(str(name).lower(), list(by_lower), n=3)]
    return f" (did you mean {', '.join(map(repr, close))}?)" if close else ""


class KinematicTree:
    """A robot as a tree of named frames; see the module docstring.

    Parameters
    ----------
    name : str
        The robot's name, shown by :func:`kinelib.display.show_tree`.
    source : str
        Where its numbers come from.
    """

    def __init__(self, name: str = "robot", source: str = ""):
        self.name = name
        self.source = source
        self._joints: dict[str, Joint] = {}
        self._children: dict[str, list[str]] = {}
        self.root: str | None = None

    # ------------------------------------------------------------------ build
    def add_frame(self, name, parent=None, kind="fixed", *, d=0.0, theta=0.0, r=0.0, alpha=0.0,
                  q_offset=0.0, limits=None, follows=None, gain=1.0, description=""):
        """Add a frame (and the joint that places it) below ``parent``; returns the :class:`Joint`.

        The first frame added is the root and has ``parent=None``.  ``d, theta,
        r, alpha`` place the joint in the parent's link frame (mm, rad), then
        the joint's value moves its own link frame (see the module docstring).

        Examples
        --------
        >>> import numpy as np
        >>> pan_tilt = KinematicTree("pan/tilt")
        >>> _ = pan_tilt.add_frame("base")
        >>> _ = pan_tilt.add_frame("pan", "base", "revolute", d=100, limits=(-np.pi, np.pi))
        >>> _ = pan_tilt.add_frame("tilt", "pan", "revolute", alpha=np.pi / 2)
        >>> _ = pan_tilt.add_frame("camera", "tilt", r=20)
        >>> np.round(pan_tilt.position("camera", {"pan": np.pi / 2}), 9) + 0.0
        array([  0.,  20., 100.])
        """
        if not isinstance(name, str) or not name:
            raise ValueError(f"a frame name must be a non-empty string, got {name!r}")
        if name in self._joints:
            raise ValueError(f"frame {name!r} already exists in {self.name}")
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        if parent is None:
            if self.root is not None:
                raise ValueError(f"{self.name} already has a root ({self.root!r}); give {name!r} a parent")
            if kind != "fixed":
                raise ValueError("the root frame must be fixed")
        elif parent not in self._joints:
            raise KeyError(f"unknown parent frame {parent!r} for {name!r}{_suggest(parent, self._joints)}")
        if limits is not None:
            if kind not in ("revolute", "prismatic"):
                raise ValueError(f"limits apply to revolute and prismatic joints, not {kind} ({name!r})")
            lo, hi = (float(v) for v in limits)
            if not lo <= hi:
                raise ValueError(f"limits of {name!r} must satisfy min <= max, got {limits}")
            limits = (lo, hi)
        if follows is not None:
            leader = self._joints.get(follows)
            if leader is None or not leader.settable:
                raise ValueError(f"{name!r} can only follow an existing settable joint, not {follows!r}")
            if kind not in ("revolute", "prismatic") or leader.kind not in ("revolute", "prismatic"):
                raise ValueError(f"a following joint and its leader must be revolute or prismatic ({name!r})")
            if limits is not None:
                raise ValueError(f"{name!r} follows {follows!r}: its limits come from its leader's")
        joint = Joint(name, parent, kind, float(d), float(theta), float(r), float(alpha),
                      float(q_offset), limits, follows, float(gain), description)
        self._joints[name] = joint
        self._children[name] = []
        if parent is None:
            self.root = name
        else:
            self._children[parent].append(name)
        return joint

    # --------------------------------------------------------------- inspect
    def __getitem__(self, name) -> Joint:
        try:
            return self._joints[name]
        except KeyError:
            raise KeyError(f"unknown frame {name!r} in {self.name}{_suggest(name, self._joints)}") from None

    def __contains__(self, name) -> bool:
        return name in self._joints

    def __iter__(self):
        return iter(self._joints.values())

    def __len__(self):
        return len(self._joints)

    def __repr__(self):
        return f"<KinematicTree {self.name!r}: {len(self)} frames, joints {self.joints}>"

    @property
    def frames(self) -> list[str]:
        """Every frame name, parents before children."""
        return list(self._joints)

    @property
    def joints(self) -> list[str]:
        """The joints whose values a caller sets (movable, not following another)."""
        return [j.name for j in self if j.settable]

    def parent(self, name):
        return self[name].parent

    def children(self, name) -> list[str]:
        self[name]
        return list(self._children[name])

    def path_to_root(self, name) -> list[str]:
        """``[name, parent, ..., root]``."""
        path = [self[name].name]
        while self._joints[path[-1]].parent is not None:
            path.append(self._joints[path[-1]].parent)
        return path

    def common_ancestor(self, a, b) -> str:
        """The lowest frame above (or equal to) both ``a`` and ``b``."""
        above_b = set(self.path_to_root(b))
        return next(f for f in self.path_to_root(a) if f in above_b)

    def limits(self) -> dict:
        """``{joint: (qmin, qmax)}`` for every settable joint (±inf where unlimited)."""
        return {j.name: (j.limits or (-math.inf, math.inf)) for j in self if j.settable}

    # ----------------------------------------------------------- joint values
    def resolve(self, q=None, limits="raise"):
        """Check a joint assignment and complete it.

        Returns ``(values, n)``: a value for every movable joint (followers
        included, missing joints 0) and the batch size ``n`` (``None`` for a
        single configuration).  Raises naming the culprit for unknown joints,
        fixed frames, followers given directly, wrong shapes, disagreeing
        batch sizes and (with ``limits="raise"``) values outside the limits.
        """
        if limits not in LIMIT_POLICIES:
            raise ValueError(f"limits must be one of {LIMIT_POLICIES}, got {limits!r}")
        q = {} if q is None else q
        if not isinstance(q, dict):
            raise TypeError(f"joint values must be a dict {{joint_name: value}}, not {type(q).__name__}")
        n = None
        values = {}
        for name, value in q.items():
            joint = self._joints.get(name)
            if joint is None:
                raise KeyError(f"unknown joint {name!r} in {self.name}{_suggest(name, self.joints)}")
            if not joint.movable:
                raise ValueError(f"{name!r} is a fixed frame of {self.name}; it takes no joint value")
            if joint.follows is not None:
                raise ValueError(f"{name!r} follows {joint.follows!r} (q = {joint.gain:g}·q_{joint.follows}); "
                                 f"set {joint.follows!r} instead")
            if is_symbolic(value):
                values[name] = value
                continue
            value, rows = self._check_value(joint, value)
            if rows is not None:
                if n is not None and rows != n:
                    raise ValueError(f"joint {name!r} has a batch of {rows} values, others have {n}")
                n = rows
            values[name] = self._apply_limits(joint, value, limits)
        for joint in self:
            if joint.movable and joint.follows is None and joint.name not in values:
                values[joint.name] = np.zeros(3) if joint.kind in ("planar", "world") else 0.0
        for joint in self:
            if joint.follows is not None:
                leader = values[joint.follows]
                gain = joint.gain
                if is_symbolic(leader):
                    import sympy

                    gain = sympy.nsimplify(gain)  # -1, not -1.0, in symbolic answers
                values[joint.name] = gain * leader
        return values, n

    @staticmethod
    def _check_value(joint, value):
        if type(value) in (float, int) and joint.kind in ("revolute", "prismatic"):  # the common case, fast
            if not math.isfinite(value):
                raise ValueError(f"the value of joint {joint.name!r} must be finite, got {value!r}")
            return float(value), None
        try:
            arr = as_float_array(value)
        except (TypeError, ValueError):
            raise TypeError(f"the value of joint {joint.name!r} must be numeric, got {value!r}") from None
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"the value of joint {joint.name!r} must be finite, got {value!r}")
        if joint.kind in ("planar", "world"):
            if arr.shape == (3,):
                return arr, None
            if arr.ndim == 2 and arr.shape[1] == 3:
                return arr, arr.shape[0]
            raise ValueError(f"planar joint {joint.name!r} takes (x, y, heading) or an (N, 3) array, "
                             f"got shape {arr.shape}")
        if arr.ndim == 0:
            return float(arr), None
        if arr.ndim == 1:
            return arr, arr.shape[0]
        raise ValueError(f"joint {joint.name!r} takes a number or an (N,) array, got shape {arr.shape}")

    @staticmethod
    def _apply_limits(joint, value, policy):
        if joint.limits is None or policy == "ignore":
            return value
        lo, hi = joint.limits
        if type(value) is float and lo <= value <= hi:  # the common case, fast
            return value
        outside = (np.asarray(value) < lo) | (np.asarray(value) > hi)
        if not np.any(outside):
            return value
        if policy == "raise":
            bad = float(np.asarray(value)[outside].flat[0])
            where = f"[{lo:.6g}, {hi:.6g}]"
            hint = ""
            if joint.kind == "revolute":
                where += f" rad = [{math.degrees(lo):.4g}°, {math.degrees(hi):.4g}°]"
                if abs(bad) > math.tau and lo <= math.radians(bad) <= hi:
                    hint = f"; {bad:g} looks like degrees: joint values are radians (np.radians({bad:g}))"
            raise ValueError(f"joint {joint.name!r} = {bad:.6g} is outside its limits {where}{hint} "
                             f"(pass limits='clamp' to clip, or 'ignore')")
        count = int(np.count_nonzero(outside))
        first = float(np.asarray(value)[outside].flat[0])
        where = f"[{lo:.6g}, {hi:.6g}]" + (f" rad = [{math.degrees(lo):.4g}°, {math.degrees(hi):.4g}°]"
                                           if joint.kind == "revolute" else "")
        warnings.warn(f"joint {joint.name!r}: {count} of {np.size(value)} value(s) outside {where} "
                      f"(first: {first:.6g}) clamped to the limits", JointLimitWarning,
                      stacklevel=_caller_stacklevel())
        return np.clip(value, lo, hi) if np.ndim(value) else float(np.clip(value, lo, hi))

    # ------------------------------------------------------------ transforms
    def transform(self, from_frame, to_frame, q=None, limits="raise"):
        """The matrix taking coordinates in ``from_frame`` into ``to_frame``.

        Goes up from ``from_frame`` to the lowest common ancestor c and down
        to ``to_frame``: ``T = (T_to→c)⁻¹ · T_from→c``.  Returns a ``(4, 4)``
        array, an ``(N, 4, 4)`` stack when some joint value is an ``(N,)``
        array, or a sympy Matrix when some value is a sympy expression.

        Examples
        --------
        >>> import numpy as np
        >>> from kinelib.robots import cozmo
        >>> T = cozmo().transform("camera", "base", {"head": 0.0})
        >>> np.round(T @ [0, 0, 0, 1], 9) + 0.0
        array([ 5. ,  0. , 27.5,  1. ])
        """
        self[from_frame], self[to_frame]
        values, n = self.resolve(q, limits)
        c = self.common_ancestor(from_frame, to_frame)
        if any(is_symbolic(v) for v in values.values()):
            return self._symbolic(from_frame, to_frame, c, values)
        T_from = self._down(c, from_frame, values, n)
        if to_frame == c:
            return T_from
        return invert_transform(self._down(c, to_frame, values, n), check=False) @ T_from

    def to_base(self, frame, q=None, limits="raise"):
        """``transform(frame, root, q)``: the frame's pose in the base frame."""
        return self.transform(frame, self.root, q, limits)

    def position(self, frame, q=None, in_frame=None, limits="raise"):
        """The origin of ``frame`` in ``in_frame`` (the root by default): ``(3,)`` or ``(N, 3)``."""
        T = self.transform(frame, self.root if in_frame is None else in_frame, q, limits)
        return T[..., :3, 3]

    def link_in_parent(self, name, q=None, limits="raise"):
        """The matrix taking coordinates in frame ``name`` into its parent's link frame."""
        joint = self[name]
        if joint.parent is None:
            raise ValueError(f"{name!r} is the root; it has no parent")
        return self.transform(name, joint.parent, q, limits)

    def _down(self, ancestor, frame, values, n):
        """Frame → ancestor, built top-down with cheap column updates.

        ``T ← T · placement`` is one BLAS product for the whole batch; the
        joint motions only mix columns, so no (N, 4, 4) @ (N, 4, 4) product
        is ever formed.
        """
        path = self.path_to_root(frame)
        joints = [self._joints[name] for name in path[: path.index(ancestor)][::-1]]
        if n is not None:
            return _down_batch(joints, values, n)
        return _down_batch(joints, values, 1)[0] + 0.0  # + 0.0: no "-0." in what students print

    def _symbolic(self, from_frame, to_frame, c, values):
        import sympy

        def down(frame):
            path = self.path_to_root(frame)
            T = sympy.eye(4)
            for name in path[: path.index(c)][::-1]:
                joint = self._joints[name]
                T = T * dh_matrix(*(exact(v) for v in (joint.d, joint.theta, joint.r, joint.alpha)))
                if joint.movable and is_symbolic(values[name]):
                    T = T * sympy.Matrix(_motion(joint, values[name], exact(joint.q_offset)))
                elif joint.movable:  # a number among symbols: its matrix, entry by entry
                    T = T * sympy.Matrix(_motion(joint, values[name])).applyfunc(exact)
            return T

        T_from = down(from_frame)
        return T_from if to_frame == c else invert_transform(down(to_frame)) * T_from


def _motion(joint, value, q_offset=None):
    """The joint's own motion as a matrix (the symbolic and planar paths use it)."""
    q_offset = joint.q_offset if q_offset is None else q_offset
    if joint.kind == "revolute":
        return rot_z(value + q_offset)
    if joint.kind == "prismatic":
        return translate(0, 0, value + q_offset)
    if is_symbolic(value) and not isinstance(value, (tuple, list)):
        raise TypeError(f"planar joint {joint.name!r} takes (x, y, heading), got {value!r}")
    x, y, h = value
    M = translate(x, y, 0) @ rot_z(h)
    return invert_transform(M, check=False) if joint.kind == "world" else M


_CHUNK = 8192  # configurations per block: a block's columns stay in the CPU cache


def _down_batch(joints, values, n):
    """Batched :meth:`KinematicTree._down`, blockwise, in column layout.

    A block of m poses is kept as ``C[k, row, i]`` = entry (row, k) of pose i
    (rows 0..2; row 3 is always 0 0 0 1).  ``T · P`` for a constant P is then
    one small matrix product ``Pᵀ · C``, and a revolute joint only mixes the
    columns 0 and 1 with element-wise cos and sin (:func:`move_columns`).
    """
    out = np.zeros((n, 4, 4))
    out[:, 3, 3] = 1.0
    if not joints:
        out[:, :3, :3] = np.eye(3)
        return out
    shape = {"planar": (n, 3), "world": (n, 3)}
    full = {j.name: np.broadcast_to(np.asarray(values[j.name], dtype=float), shape.get(j.kind, (n,)))
            for j in joints if j.movable}
    for start in range(0, n, _CHUNK):
        stop = min(n, start + _CHUNK)
        m = stop - start
        C = np.repeat(joints[0].placement[:3, :].T[:, :, None], m, axis=2)
        for k, joint in enumerate(joints):
            if k:
                C = (joint.placement.T @ C.reshape(4, -1)).reshape(4, 3, m)
            if joint.movable:
                C = move_columns(C, joint, full[joint.name][start:stop])
        out[start:stop, :3, :] = C.transpose(2, 1, 0)
    return out


def move_columns(C, joint, value):
    """``T ← T · motion(value)`` for a block of poses in column layout ``C`` (4, 3, m).

    Revolute and prismatic joints update ``C`` in place; ``value`` is a number
    or an (m,) array ((m, 3) or (3,) for planar joints).  Returns ``C``.
    """
    if joint.kind == "revolute":
        angle = np.asarray(value, dtype=float) + joint.q_offset
        c, s = np.cos(angle), np.sin(angle)
        x = C[0] * c
        x += C[1] * s
        C[1] *= c
        C[1] -= C[0] * s  # the old x axis, before it is overwritten
        C[0] = x
    elif joint.kind == "prismatic":
        C[3] += (np.asarray(value, dtype=float) + joint.q_offset) * C[2]
    else:
        v = np.broadcast_to(np.asarray(value, dtype=float), (C.shape[2], 3))
        M = _motion(joint, (v[:, 0], v[:, 1], v[:, 2]))
        C = np.einsum("mjk,jrm->krm", M, C)
    return C
