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
    entries hold the closest configuration, never NaN).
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
                 reason=None, orientation_residual=None, valid=None, **extra):
        super().__init__(branches)
        self.q = {} if q is None else q
        self.success = success
        self.residual = residual
        self.orientation_residual = orientation_residual
        self.iterations = iterations
        self.reason = reason
        self.valid = valid
        for key, value in extra.items():
            setattr(self, key, value)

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
