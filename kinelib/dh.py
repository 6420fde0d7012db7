"""Denavit-Hartenberg matrices in the tree-friendly form (lecture: "Moving Along A Chain").

Tekkotsu (``Motion/KinematicJoint.cc``) and cozmo-tools (``cozmo_fsm/kine.py``)
place each joint in its parent's link frame by

    RotZ(θ) · TransZ(d) · TransX(r) · RotX(α)

(``reference/robots.md``): d along the previous z, θ about the previous z,
r along the new x, α about the new x.  The slides print the reversed product
``RotX(α)·Translate(r,0,d)·RotZ(θ)`` with their transposed rotations; written
out, both describe the same frame.
"""

from __future__ import annotations

import numpy as np

from ._backend import build, check_scalar_or_batch, exact, is_symbolic, matmul, trig
from .transforms import rot_z

__all__ = ["dh_matrix", "chain_fk"]


def dh_matrix(d, theta, r, alpha):
    """``RotZ(θ)·TransZ(d)·TransX(r)·RotX(α)``, written out as in ``reference/robots.md``.

    Examples
    --------
    >>> import numpy as np
    >>> from kinelib import rot_z, translate, rot_x
    >>> M = rot_z(0.3) @ translate(0, 0, 2) @ translate(5, 0, 0) @ rot_x(0.7)
    >>> np.allclose(dh_matrix(2, 0.3, 5, 0.7), M)
    True
    """
    d, theta, r, alpha = (
        check_scalar_or_batch(n, v) for n, v in zip(("d", "theta", "r", "alpha"), (d, theta, r, alpha))
    )
    ct, st = trig(theta)
    ca, sa = trig(alpha)
    return build(
        [
            [ct, -st * ca, st * sa, r * ct],
            [st, ct * ca, -ct * sa, r * st],
            [0, sa, ca, d],
            [0, 0, 0, 1],
        ],
        d, theta, r, alpha,
    )


def chain_fk(dh_rows, q):
    """The tip's link frame in the base frame of a chain of revolute joints.

    ``Π_i dh_matrix(*dh_rows[i]) · RotZ(q[i])``: each row places joint i in the
    previous link frame, then the joint variable turns its link frame.

    Parameters
    ----------
    dh_rows : sequence of (d, theta, r, alpha)
    q : sequence of joint angles, one per row (each a number, an (N,) array
        or a sympy symbol)

    Examples
    --------
    >>> import numpy as np
    >>> T = chain_fk([(0, 0, 0, 0), (0, 0, 10, 0)], [np.pi / 2, 0])
    >>> np.round(T[:3, 3], 9)
    array([ 0., 10.,  0.])
    """
    dh_rows = list(dh_rows)
    q = list(q)
    if len(dh_rows) != len(q):
        raise ValueError(f"chain_fk needs one joint value per DH row: {len(dh_rows)} rows, {len(q)} values")
    if not dh_rows:
        return np.eye(4)
    symbolic = is_symbolic(*q, *[v for row in dh_rows for v in row])
    factors = []
    for i, (row, qi) in enumerate(zip(dh_rows, q)):
        if len(row) != 4:
            raise ValueError(f"DH row {i} must be (d, theta, r, alpha), got {len(row)} numbers")
        if symbolic:  # exact numbers beside the symbols: 66*cos(q), not 66.0*cos(q)
            row, qi = [exact(v) for v in row], exact(qi)
        factors += [dh_matrix(*row), rot_z(qi)]
    return matmul(*factors)
