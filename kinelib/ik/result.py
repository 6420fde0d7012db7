"""One result type for every IK solver: :class:`IKResult`.

An :class:`IKResult` *is* the list of branches (every joint-angle tuple that
solves the problem), so ``two_link(...)`` compares equal to a plain list of
tuples and to ``[]`` when the target is unreachable.  It also carries:

``q``
    a dict ``{joint_name: value}``: the first branch that solves the problem or,
    when none does, the closest approximation found (arrays for a batch);
``success``
    ``True`` when ``q`` reaches the target (a boolean array for a batch);
``residual``
    the tip's distance to the target in mm at ``q``;
``orientation_residual``
    the angle (rad) between the reached and the asked-for orientation when a
    pose was asked for, else ``None``;
``iterations``
    0 for analytic solvers, the number of steps taken for numerical ones;
``reason``
    ``None`` on success, else a sentence saying why it failed (an array of
    strings for a batch, ``""`` where a target succeeded);
``valid``
    for a batch only: a boolean array ``(n_branches, N)`` saying which branch
    solves which target (branches are then tuples of arrays, and invalid
    entries hold the closest configuration, never NaN);
``names``
    the six-joint solvers (:mod:`kinelib.ik.sixr`): the branches' names, in
    their order (``"left-up-noflip"``, ...; all of them for a batch);
``singular``
    the six-joint solvers: ``None`` (``""`` in a batch) or a sentence naming
    the singular case the target is in and how it was handled.
"""

from __future__ import annotations

import numpy as np

__all__ = ["IKResult"]


class IKResult(list):
    """The branches of an IK solution (a list of tuples) plus what the solver learnt.

    Examples
    --------
    >>> r = IKResult([(0.5, 1.0)], q={"J0": 0.5, "J1": 1.0}, success=True, residual=0.0)
    >>> r == [(0.5, 1.0)], r.success, len(r)
    (True, True, 1)
    >>> IKResult([], q={}, success=False, residual=3.0, reason="unreachable") == []
    True
    """

    def __init__(self, branches=(), *, q=None, success=False, residual=np.inf, iterations=0,
                 reason=None, orientation_residual=None, valid=None, joints=None, phi=None, clipped=None,
                 heading=None, distance=None, pose=None, names=None, singular=None):
        super().__init__(branches)
        self.q = {} if q is None else q
        self.success = success
        self.residual = residual
        self.orientation_residual = orientation_residual
        self.iterations = iterations
        self.reason = reason
        self.valid = valid
        self.joints = joints  # numerical solves: the order of the values in a branch
        self.phi = phi  # 3-link and Calliope arm solvers: the tool / approach angle used
        self.clipped = clipped  # cozmo_head_look_at: the angle was clipped onto the limits
        self.heading, self.distance, self.pose = heading, distance, pose  # cozmo_approach
        self.names, self.singular = names, singular  # six-joint arms: branch names, the singular case

    @classmethod
    def from_branches(cls, branches, valid, q, residual, why, *, single=None, joints=None, copy=True, **fields):
        """The way every solver makes its result: from all its branches and where each is exact.

        Parameters
        ----------
        branches : list of tuples of arrays, one array per joint, shaped like the targets
        valid : bool array (n_branches, *shape): which branch solves which target
        q : dict {joint: array of that shape}: the answer per target (first valid branch, or the closest);
            for one target a planar joint's value (x, y, heading) stays a (3,) array
        residual : array of that shape (mm)
        why : str or array of str: the reason where no branch is valid
        single : bool, optional
            One target given as a batch of one (the robot solvers): unpack index 0.
            Default: one target when ``valid`` has no target axis.
        joints : list of str, optional
            The joints' order in a branch (numerical solves), the same for every target.
        copy : bool, optional
            Default True: each branch's values are copied at the targets' shape.  False when they are
            already full-shaped arrays of the solver's own, none shared with another branch or with
            the input (the six-joint solvers' rows of one fresh array): kept as they are.
        fields : the other declared fields (``orientation_residual``, ``iterations``, ``phi``, ...),
            numbers or arrays shaped like the targets.

        Examples
        --------
        >>> import numpy as np
        >>> r = IKResult.from_branches([(np.array([0.5]),)], np.array([[True]]), {"J0": np.array([0.5])},
        ...                            np.zeros(1), "unreachable", single=True)
        >>> r, r.success, r.q, r.reason
        ([(0.5,)], True, {'J0': 0.5}, None)
        """
        valid = np.asarray(valid, dtype=bool)
        success = valid.any(axis=0)
        if single is None:
            single = success.ndim == 0
            pick = (lambda a: a)  # noqa: E731
        else:
            pick = (lambda a: np.asarray(a)[..., 0] if np.ndim(a) else a)  # noqa: E731
        if single:
            ok = bool(pick(success))
            kept = [tuple(float(pick(v)) for v in b) for b, good in zip(branches, valid) if bool(pick(good))]
            reason = None if ok else str(pick(np.asarray(why, dtype=object)) if np.ndim(why) else why)
            out = {k: _python(v if v is None or np.ndim(v) == 0 else pick(v)) for k, v in fields.items()}
            values = {n: _float_or_array(pick(v)) for n, v in q.items()}
            return cls(kept, q=values, success=ok,
                       residual=float(pick(residual)), reason=reason, joints=joints, **out)
        reason = np.full(success.shape, "", dtype=object)
        reason[~success] = np.broadcast_to(np.asarray(why, dtype=object), success.shape)[~success]
        if copy:
            branches = [tuple(np.broadcast_to(v, success.shape).copy() for v in b) for b in branches]
        return cls([tuple(b) for b in branches],
                   q=q, success=success, residual=np.asarray(residual, dtype=float), reason=reason,
                   valid=valid, joints=joints, **fields)

    @property
    def branches(self) -> list:
        """The branches as a plain list."""
        return list(self)

    @property
    def batch(self) -> bool:
        """True when the result holds a batch of targets."""
        return np.ndim(self.success) > 0

    def __repr__(self):
        # Print like the plain list of tuples it stands for (the ex05 contract).
        return list.__repr__(self)

    def summary(self) -> str:
        """A one-line human-readable account of the result."""
        if self.batch:
            ok = np.asarray(self.success)
            return (f"IKResult: {ok.sum()}/{ok.size} targets solved, "
                    f"max residual {np.max(self.residual):.3g} mm")
        state = "success" if self.success else f"failed ({self.reason})"
        return f"IKResult: {state}, {len(self)} branch(es), residual {self.residual:.3g} mm, q={self.q}"


def _python(v):
    """A 0-d numpy value as the Python number it holds; anything else as it is."""
    return v.item() if isinstance(v, (np.ndarray, np.generic)) and v.ndim == 0 else v


def _float_or_array(v):
    """One target's joint value: a float, or a float array for a planar joint's (x, y, heading)."""
    if type(v) is float:
        return v
    return float(v) if np.ndim(v) == 0 else np.array(v, dtype=float)
