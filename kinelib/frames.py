"""From frame i to frame j through the lowest common ancestor (lecture: "From Frame i to Frame j").

Search upward from i to the common frame c, forming T_ic; upward from j to c,
forming T_jc; the answer is ``T_cj · T_ic`` with ``T_cj = T_jc⁻¹``.  (With
column vectors the matrix applied first stands on the right; the slides write
the same product in row-vector order.)
"""

from __future__ import annotations

import numpy as np

from ._backend import exact, is_symbolic
from .transforms import invert_transform

__all__ = ["ancestors", "common_ancestor", "frame_to_frame"]


def ancestors(parent, frame):
    """``[frame, parent(frame), ..., root]``; raises ``KeyError`` naming an unknown frame."""
    chain = [frame]
    seen = {frame}
    while True:
        if chain[-1] not in parent:
            raise KeyError(f"unknown frame {chain[-1]!r}")
        up = parent[chain[-1]]
        if up is None:
            return chain
        if up in seen:
            raise ValueError(f"the parent links form a cycle through {up!r}")
        chain.append(up)
        seen.add(up)


def common_ancestor(parent, i, j):
    """The lowest frame that is an ancestor of both ``i`` and ``j`` (each its own ancestor)."""
    up_i = ancestors(parent, i)
    up_j = set(ancestors(parent, j))
    for f in up_i:
        if f in up_j:
            return f
    raise ValueError(f"frames {i!r} and {j!r} are in different trees")


def _product(A, B):
    """``A · B`` for arrays and stacks, or a sympy Matrix when either factor is symbolic."""
    if is_symbolic(A) or is_symbolic(B):
        import sympy

        return sympy.Matrix(A) * sympy.Matrix(B)
    return A @ B


def _to_ancestor(parent, to_parent, frame, ancestor, symbolic=False):
    if symbolic:  # all factors sympy, numbers exact: no 1.0*cos(q)
        import sympy

        T = sympy.eye(4)
    else:
        T = np.eye(4)
    while frame != ancestor:
        if frame not in to_parent:
            raise KeyError(f"to_parent has no matrix for frame {frame!r} (into its parent {parent[frame]!r})")
        M = to_parent[frame]
        if symbolic:
            import sympy

            M = sympy.Matrix(M).applyfunc(exact)
        else:
            M = np.asarray(M, dtype=float)
        T = _product(M, T)
        frame = parent[frame]
    return T


def frame_to_frame(parent, to_parent, i, j):
    """The 4x4 matrix taking coordinates in frame ``i`` into frame ``j``.

    Parameters
    ----------
    parent : dict
        Each frame's parent's name; the root maps to ``None``.
    to_parent : dict
        Each non-root frame's 4x4 matrix taking its coordinates into its parent's.
    i, j : str
        Frame names.

    The matrices may be ``(4, 4)`` arrays, ``(N, 4, 4)`` stacks or sympy
    matrices; the result is of the same kind.

    Examples
    --------
    >>> import numpy as np
    >>> from kinelib import translate
    >>> parent = {"base": None, "a": "base", "b": "base"}
    >>> to_parent = {"a": translate(1, 0, 0), "b": translate(0, 2, 0)}
    >>> frame_to_frame(parent, to_parent, "a", "b") @ [0, 0, 0, 1]
    array([ 1., -2.,  0.,  1.])
    """
    c = common_ancestor(parent, i, j)
    symbolic = any(is_symbolic(M) for M in to_parent.values())
    T_ic = _to_ancestor(parent, to_parent, i, c, symbolic)
    T_jc = _to_ancestor(parent, to_parent, j, c, symbolic)
    return _product(invert_transform(T_jc, check=False), T_ic)
