"""Screws, twists and the product of exponentials (Lynch & Park, *Modern Robotics*, 2017, ch. 3.3 and 4).

The continuation of the SO(3) exponential of lecture 6 (orientation),
:func:`kinelib.orientation.matrix_from_rotation_vector`, to rigid motions:

- a **twist** is a 6-vector ``V = (ω, v)``: the angular part **first**, then the
  linear part, as Lynch & Park write it (§3.3.2; Featherstone and Pinocchio put
  v first: swap the halves to compare).  ``ω`` is in rad per unit of θ, ``v`` in
  kinelib's length unit, **millimetres**, per unit of θ.
- a **screw axis** ``S`` is a twist with ``|ω| = 1`` (a revolute joint or a screw)
  or ``ω = 0, |v| = 1`` (a prismatic joint); for a revolute joint whose axis ``ω̂``
  passes through the point ``q``, ``S = (ω̂, −ω̂ × q)`` (:func:`twist_from_axis`).
- ``[V]`` is its 4x4 matrix in se(3), ``[[ [ω]×, v ], [0, 0]]`` (:func:`se3_hat`,
  :func:`se3_vee` goes back); ``exp([S]θ)`` is a rigid transform
  (:func:`matrix_exp6`) and :func:`matrix_log6` is its inverse, returning the
  exponential coordinates ``Sθ`` as one 6-vector.
- the **adjoint** ``[Ad_T]`` (:func:`adjoint`) is the 6x6 matrix with
  ``[Ad_T V] = T [V] T⁻¹``: it moves a twist from one frame to another.
- **forward kinematics by the product of exponentials**: the space form
  ``T(θ) = e^[S₁]θ₁ ··· e^[Sₙ]θₙ · M`` (:func:`fk_space`, §4.1.1) with the screw
  axes in the base frame at the zero configuration, and the body form
  ``T(θ) = M · e^[B₁]θ₁ ··· e^[Bₙ]θₙ`` (:func:`fk_body`, §4.1.2) with
  ``Bᵢ = [Ad_M⁻¹] Sᵢ`` (:func:`body_from_space`).  :func:`screws_from_tree`
  and :func:`screws_from_dh` read ``M`` and the ``Sᵢ`` off a kinelib tree or a
  DH chain, so the course's robots run through both.
- the **space and body Jacobians** (:func:`jacobian_space`, :func:`jacobian_body`,
  §5.1): the joints' screw axes where the arm is now, as twists (ω, v) in the
  base frame and in the tool frame.

Three kinds of input, as in the rest of kinelib (:mod:`kinelib._backend`):
numbers give ``(4, 4)`` / ``(6,)`` / ``(6, 6)`` arrays, batches ``(N, 6)``
twists or ``(N,)`` joint values give stacks, and sympy expressions give
``sympy.Matrix`` results (the logarithm uses the regular case's formulas, 0 < θ < π,
for symbols).

Examples
--------
>>> import numpy as np
>>> S = twist_from_axis([0, 0, 1], [100, 0, 0])     # a revolute axis along z through (100, 0, 0)
>>> S
array([   0.,    0.,    1.,    0., -100.,    0.])
>>> T = matrix_exp6(S, np.pi / 2)                   # a quarter turn about it takes the origin to (100, -100, 0)
>>> np.round(T[:3, 3], 9) + 0.0
array([ 100., -100.,    0.])
>>> np.allclose(matrix_log6(T), S * np.pi / 2)
True
"""

from __future__ import annotations

import math

import numpy as np

from ._backend import as_float_array, check_scalar_or_batch, exact, is_symbolic
from .dh import dh_matrix
from .orientation import _skew_symbolic, _symbols_in, _vectors, check_rotation, matrix_from_axis_angle, \
    rotation_log, rotation_vector_from_matrix, skew

__all__ = [
    "twist_from_axis", "se3_hat", "se3_vee", "matrix_exp6", "matrix_log6", "adjoint",
    "fk_space", "fk_body", "body_from_space", "space_from_body", "jacobian_space", "jacobian_body",
    "screws_from_tree", "screws_from_dh",
]

#: Below this rotation angle (rad) the exponential and logarithm use their Taylor series (no 0/0).
_SMALL = 1e-3


def _sympy():
    import sympy

    return sympy


def _unbatch(a, batch):
    return a if batch else a[0]


# ----------------------------------------------------------------------------- twists and se(3)


def twist_from_axis(axis, point=(0.0, 0.0, 0.0), pitch=0.0):
    """The screw axis ``S = (ω, v)`` of a joint: ``(ω̂, −ω̂ × q + h ω̂)``, or ``(0, v̂)`` for ``pitch=inf``.

    Lynch & Park §3.3.2.2: a revolute joint (pitch ``h = 0``) turning about the unit
    axis ``ω̂`` through the point ``q`` has ``v = −ω̂ × q`` (the velocity of the
    point at the base frame's origin, **not** ``ω̂ × q``); a screw of pitch h moves
    ``h`` mm along its axis per radian; a prismatic joint is the screw of infinite
    pitch, ``S = (0, v̂)``, and its point does not matter.

    Parameters
    ----------
    axis : 3 numbers (any non-zero length: normalised here), an (N, 3) array, or sympy
        expressions (taken as a unit vector, not normalised)
    point : 3 numbers or an (N, 3) array (mm), a point on the axis; default the origin
    pitch : float (mm/rad), or ``math.inf`` for a prismatic joint

    Returns
    -------
    (6,) or (N, 6) array, or a 6x1 sympy Matrix

    Examples
    --------
    >>> twist_from_axis([0, 1, 0], [0, 0, 89])            # the UR5's shoulder (Lynch & Park §4.1.3)
    array([  0.,   1.,   0., -89.,   0.,   0.])
    >>> twist_from_axis([0, 0, 2], pitch=math.inf)        # a prismatic joint sliding along z
    array([0., 0., 0., 0., 0., 1.])
    >>> twist_from_axis([0, 0, 0], [1, 2, 3])
    Traceback (most recent call last):
    ...
    ValueError: axis must not be the zero vector (a joint needs a direction)
    """
    if is_symbolic(pitch):
        raise TypeError("pitch must be a number (math.inf for a prismatic joint), not a sympy expression")
    pitch = float(pitch)
    if math.isnan(pitch) or pitch == -math.inf:
        raise ValueError(f"pitch must be a number or math.inf (prismatic), got {pitch!r}")
    if _symbols_in(axis) or _symbols_in(point):
        sp = _sympy()
        w, q = sp.Matrix(axis), sp.Matrix(point)
        if w.shape != (3, 1) or q.shape != (3, 1):
            raise ValueError("axis and point must have 3 entries each")
        if pitch == math.inf:
            return sp.zeros(3, 1).col_join(w)
        return w.col_join(-w.cross(q) + exact(pitch) * w)
    a, batch_a = _vectors("axis", axis, 3)
    p, batch_p = _vectors("point", point, 3)
    if batch_a and batch_p and len(a) != len(p):
        raise ValueError(f"axis and point batches disagree in length: {len(a)} vs {len(p)}")
    norm = np.linalg.norm(a, axis=-1, keepdims=True)
    if np.any(norm < 1e-12):
        raise ValueError("axis must not be the zero vector (a joint needs a direction)")
    w = a / norm
    if pitch == math.inf:
        S = np.concatenate([np.zeros_like(w), w], axis=-1)
        S = np.broadcast_to(S, (max(len(w), len(p)), 6)).copy()
    else:
        w, p = np.broadcast_arrays(w, p)
        S = np.concatenate([w, -np.cross(w, p) + pitch * w], axis=-1)
    return (S + 0.0) if (batch_a or batch_p) else S[0] + 0.0


def _twists(name, V):
    """``V`` as an (N, 6) float array and whether it was a batch, or a clear error."""
    try:
        a = as_float_array(V)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a twist, 6 numbers (ω, v) or an (N, 6) array, "
                        f"not {type(V).__name__}") from None
    if a.shape[-1:] != (6,) or a.ndim not in (1, 2):
        hint = " (a 4x4 se(3) matrix? pass se3_vee(...) of it)" if a.shape[-2:] == (4, 4) else ""
        raise ValueError(f"{name} must be a twist of shape (6,) or (N, 6), (ω, v), got {a.shape}{hint}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite (it holds NaN or inf)")
    return (a if a.ndim == 2 else a[None]), a.ndim == 2


def se3_hat(V):
    """``[V]``: the 4x4 matrix of the twist ``V = (ω, v)`` in se(3), ``[[ [ω]×, v ], [0 0 0 0]]``.

    Lynch & Park eq. (3.70) (their ``VecTose3``).

    Examples
    --------
    >>> se3_hat([0, 0, 1, 1, 2, 3])
    array([[ 0., -1.,  0.,  1.],
           [ 1.,  0.,  0.,  2.],
           [ 0.,  0.,  0.,  3.],
           [ 0.,  0.,  0.,  0.]])
    """
    if _symbols_in(V):
        sp = _sympy()
        v = sp.Matrix(V)
        if v.shape != (6, 1):
            raise ValueError(f"V must have 6 entries (ω, v), got {v.shape}")
        top = _skew_symbolic(v[:3, 0]).row_join(v[3:, 0])
        return top.col_join(sp.zeros(1, 4))
    a, batch = _twists("V", V)
    out = np.zeros((len(a), 4, 4))
    out[:, :3, :3] = skew(a[:, :3]) if batch else skew(a[0, :3])
    out[:, :3, 3] = a[:, 3:]
    return _unbatch(out + 0.0, batch)


def se3_vee(X):
    """The twist ``(ω, v)`` of a 4x4 se(3) matrix ``[[ [ω]×, v ], [0, 0]]``: the inverse of :func:`se3_hat`.

    Refuses a matrix that is not in se(3) (its 3x3 block not skew-symmetric, or its
    bottom row not zero): a rigid transform ``T`` is not a twist; its twist is
    :func:`matrix_log6` of it.

    Examples
    --------
    >>> se3_vee(se3_hat([1, 2, 3, 4, 5, 6]))
    array([1., 2., 3., 4., 5., 6.])
    >>> se3_vee(np.eye(4))
    Traceback (most recent call last):
    ...
    ValueError: X is not in se(3): its 3x3 block must be skew-symmetric and its bottom row zero (a transform T? its twist is matrix_log6(T))
    """
    if is_symbolic(X):
        M = _sympy().Matrix(X)
        if M.shape != (4, 4):
            raise ValueError(f"X must be 4x4, got {M.shape}")
        return _sympy().Matrix([M[2, 1], M[0, 2], M[1, 0], M[0, 3], M[1, 3], M[2, 3]])
    try:
        A = as_float_array(X)
    except (TypeError, ValueError):
        raise TypeError(f"X must be a 4x4 se(3) matrix, not {type(X).__name__}") from None
    if A.ndim not in (2, 3) or A.shape[-2:] != (4, 4):
        raise ValueError(f"X must have shape (4, 4) or (N, 4, 4), got {A.shape}")
    if not np.all(np.isfinite(A)):
        raise ValueError("X must be finite (it holds NaN or inf)")
    W = A[..., :3, :3]
    scale = max(1.0, float(np.max(np.abs(A))))
    if not (np.allclose(W, -np.swapaxes(W, -1, -2), atol=1e-9 * scale, rtol=0)
            and np.allclose(A[..., 3, :], 0.0, atol=1e-9 * scale, rtol=0)):
        raise ValueError("X is not in se(3): its 3x3 block must be skew-symmetric and its bottom row zero "
                         "(a transform T? its twist is matrix_log6(T))")
    w = np.stack([A[..., 2, 1] - A[..., 1, 2], A[..., 0, 2] - A[..., 2, 0], A[..., 1, 0] - A[..., 0, 1]], -1) / 2
    return np.concatenate([w, A[..., :3, 3]], axis=-1)


# ----------------------------------------------------------------------------- the exponential and the logarithm


def _sin_over(phi):
    """``sin φ / φ, (1 − cos φ)/φ², (φ − sin φ)/φ³`` for an array of angles φ >= 0, with series near 0."""
    small = phi < _SMALL
    f = np.where(small, 1.0, phi)
    s, c = np.sin(f), np.cos(f)
    p2 = phi * phi
    A = np.where(small, 1 - p2 / 6 + p2 * p2 / 120, s / f)
    B = np.where(small, 0.5 - p2 / 24 + p2 * p2 / 720, (1 - c) / (f * f))
    C = np.where(small, 1 / 6 - p2 / 120 + p2 * p2 / 5040, (f - s) / (f * f * f))
    return A, B, C


def matrix_exp6(V, theta=1.0):
    """``exp([V]θ)``: the rigid motion of turning ``θ`` about (and sliding along) the screw ``V``.

    Lynch & Park Proposition 3.25 (their ``MatrixExp6``).  With ``w = ωθ``,
    ``u = vθ``, ``φ = |w|`` and ``K = [w]×``::

        R = I + (sin φ / φ) K + ((1 − cos φ) / φ²) K²          (Rodrigues, lecture 6 (orientation))
        p = (I + ((1 − cos φ) / φ²) K + ((φ − sin φ) / φ³) K²) u

    which for a unit ω is the book's ``(Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v``;
    the three coefficients use their Taylor series for φ < 1e-3, so a tiny turn is
    exact too, and ``ω = 0`` is the pure translation ``p = vθ``.

    Parameters
    ----------
    V : a twist, 6 numbers (ω, v) or an (N, 6) array, or sympy expressions; a 4x4 se(3)
        matrix ``[V]`` (or an (N, 4, 4) stack) is read through :func:`se3_vee`
    theta : float, (N,) array or sympy expression; default 1 (then ``V`` is the
        exponential coordinates Sθ themselves, as :func:`matrix_log6` returns them)

    Returns
    -------
    (4, 4) or (N, 4, 4) array, or a sympy Matrix

    Examples
    --------
    >>> T = matrix_exp6([0, 0, 0, 1, 2, 3], 2.0)         # ω = 0: a translation by vθ
    >>> T[:3, 3]
    array([2., 4., 6.])
    >>> import sympy
    >>> t = sympy.Symbol("theta")
    >>> matrix_exp6([0, 0, 1, 0, -100, 0], t)[:2, 3].T    # the turn about z through (100, 0, 0)
    Matrix([[100 - 100*cos(theta), -100*sin(theta)]])
    """
    if is_symbolic(theta) or _symbols_in(V):
        return _exp6_symbolic(V, theta)
    if np.ndim(V) >= 2 and np.shape(V)[-2:] == (4, 4):
        V = se3_vee(V)
    a, batch = _twists("V", V)
    theta = check_scalar_or_batch("theta", theta)
    if batch and np.ndim(theta) and len(theta) != len(a):
        raise ValueError(f"V and theta batches disagree in length: {len(a)} vs {len(theta)}")
    t = np.asarray(theta, dtype=float)[..., None]
    w, u = np.broadcast_arrays(a[:, :3] * t, a[:, 3:] * t)
    out = _exp6(w, u)
    return out if (batch or np.ndim(theta)) else out[0]


def _exp6(w, u):
    """``exp`` of the twists ``(w, u)`` (each (m, 3), θ already in), unchecked: an (m, 4, 4) stack."""
    phi = np.sqrt(np.einsum("ni,ni->n", w, w))
    A, B, C = _sin_over(phi)
    K = np.zeros((len(w), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -w[:, 2], w[:, 1], -w[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = w[:, 2], -w[:, 1], w[:, 0]
    K2 = K @ K
    out = np.zeros((len(w), 4, 4))
    out[:, :3, :3] = np.eye(3) + A[:, None, None] * K + B[:, None, None] * K2
    out[:, :3, 3] = u + np.einsum("nij,nj->ni", B[:, None, None] * K + C[:, None, None] * K2, u)
    out[:, 3, 3] = 1.0
    return out


def _exp6_symbolic(V, theta):
    sp = _sympy()
    v = sp.Matrix(V if isinstance(V, sp.MatrixBase) else list(np.ravel(np.asarray(V, dtype=object))))
    v = v.applyfunc(exact)
    if v.shape != (6, 1):
        raise ValueError(f"V must have 6 entries (ω, v), got {v.shape}")
    if np.ndim(theta) and not is_symbolic(theta):
        raise TypeError("cannot mix sympy symbols with numpy arrays in one call: "
                        "use symbols (one symbolic matrix) or arrays (a stack of matrices)")
    theta = exact(theta)
    w, u = v[:3, 0], v[3:, 0]
    n = sp.sqrt(w.dot(w))
    if n == 0:  # a pure translation
        return sp.eye(3).row_join(u * theta).col_join(sp.Matrix([[0, 0, 0, 1]]))
    K = _skew_symbolic(w / n)
    a = n * theta
    R = matrix_from_axis_angle(list(w / n), a)
    p = (sp.eye(3) * a + (1 - sp.cos(a)) * K + (a - sp.sin(a)) * K * K) * (u / n)
    return R.row_join(p).col_join(sp.Matrix([[0, 0, 0, 1]]))


def _rigid(T, name="T"):
    """``T`` as an (N, 4, 4) float stack of rigid transforms and whether it was a batch, or a clear error."""
    try:
        A = as_float_array(T)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a 4x4 rigid transform (array or nested list), not {type(T).__name__}") \
            from None
    if A.ndim not in (2, 3) or A.shape[-2:] != (4, 4):
        hint = " (a twist? matrix_exp6 makes its transform)" if A.shape[-1:] == (6,) else ""
        raise ValueError(f"{name} must have shape (4, 4) or (N, 4, 4), got {A.shape}{hint}")
    if not np.all(np.isfinite(A)):
        raise ValueError(f"{name} must be finite (it holds NaN or inf)")
    if A.ndim == 2:  # one matrix: the same checks, cheaper
        R = A[:3, :3]
        if (np.abs(R @ R.T - np.eye(3)).max() > 1e-6 or np.linalg.det(R) < 0
                or np.abs(A[3] - [0.0, 0.0, 0.0, 1.0]).max() > 1e-9):
            return _rigid(A[None], name)[0], False  # the stack's checks say what is wrong
        return A[None], False
    R = A[..., :3, :3]
    det = (R[..., 0, 0] * (R[..., 1, 1] * R[..., 2, 2] - R[..., 1, 2] * R[..., 2, 1])
           - R[..., 0, 1] * (R[..., 1, 0] * R[..., 2, 2] - R[..., 1, 2] * R[..., 2, 0])
           + R[..., 0, 2] * (R[..., 1, 0] * R[..., 2, 1] - R[..., 1, 1] * R[..., 2, 0]))
    if np.abs(R @ np.swapaxes(R, -1, -2) - np.eye(3)).max() > 1e-6 or np.any(det < 0):
        check_rotation(A, f"the rotation block of {name}")  # says what is wrong
    if np.abs(A[..., 3, :] - [0.0, 0.0, 0.0, 1.0]).max() > 1e-9:
        raise ValueError(f"{name} is not a rigid transform: its bottom row must be [0, 0, 0, 1]")
    return (A if A.ndim == 3 else A[None]), A.ndim == 3


def matrix_log6(T):
    """The exponential coordinates ``Sθ = (ωθ, vθ)`` of a rigid transform: ``matrix_exp6(matrix_log6(T)) == T``.

    Lynch & Park §3.3.3.2 (their ``MatrixLog6``, which returns ``[S]θ``; this returns
    the 6-vector, ``se3_hat`` of it is the book's matrix).  The rotation part is
    the logarithm of lecture 6 (orientation) (:func:`kinelib.orientation.rotation_log`, ``|ωθ| <= π``,
    accurate near 0 and near π); with ``w = ωθ``, ``φ = |w|``, ``K = [w]×``::

        vθ = (I − ½ K + ((1 − (φ/2) cot(φ/2)) / φ²) K²) p

    (the inverse of the exponential's p formula; its coefficient is 1/12 at φ = 0,
    by series, and 1/π² at φ = π, where nothing is singular).  For R = I the
    answer is ``(0, p)``, a pure translation.  At exactly θ = π both ±ω are right,
    as for rotations (kinelib returns the one :func:`~kinelib.orientation.rotation_log`
    returns).

    Parameters
    ----------
    T : (4, 4) or (N, 4, 4) rigid transform, or a sympy Matrix (regular case, 0 < θ < π)

    Returns
    -------
    (6,) or (N, 6) array, or a 6x1 sympy Matrix

    Examples
    --------
    >>> from kinelib import rot_x, translate
    >>> np.round(matrix_log6(translate(1, 2, 3) @ rot_x(0.0)), 12) + 0.0
    array([0., 0., 0., 1., 2., 3.])
    >>> matrix_log6(np.diag([1.0, 1.0, 1.0, 2.0]))
    Traceback (most recent call last):
    ...
    ValueError: T is not a rigid transform: its bottom row must be [0, 0, 0, 1]
    """
    if is_symbolic(T):
        sp = _sympy()
        M = sp.Matrix(T)
        if M.shape != (4, 4):
            raise ValueError(f"T must be 4x4, got {M.shape}")
        w = rotation_vector_from_matrix(M[:3, :3])
        phi = sp.sqrt(w.dot(w))
        K = _skew_symbolic(w)
        c = (1 - phi / 2 * sp.cot(phi / 2)) / phi ** 2
        return w.col_join((sp.eye(3) - K / 2 + c * K * K) * M[:3, 3])
    A, batch = _rigid(T)
    w = rotation_log(A[:, :3, :3])
    phi = np.linalg.norm(w, axis=-1)
    small = phi < _SMALL
    f = np.where(small, 1.0, phi)
    p2 = phi * phi
    c = np.where(small, 1 / 12 + p2 / 720 + p2 * p2 / 30240, (1 - f / 2 / np.tan(f / 2)) / (f * f))
    K = skew(w)
    G = np.eye(3) - 0.5 * K + c[:, None, None] * (K @ K)
    out = np.concatenate([w, np.einsum("nij,nj->ni", G, A[:, :3, 3])], axis=-1)
    return _unbatch(out + 0.0, batch)


# ----------------------------------------------------------------------------- the adjoint


def adjoint(T):
    """``[Ad_T]``, the 6x6 matrix ``[[R, 0], [[p]× R, R]]`` of ``T = (R, p)``, for twists ordered (ω, v).

    Lynch & Park Definition 3.20: ``[Ad_T V] = T [V] T⁻¹``, so ``Ad_T`` takes a twist
    written in frame {b} to the same twist written in {s} when ``T = T_sb``;
    ``Ad_T⁻¹ = [Ad_T]⁻¹`` and ``Ad_T1T2 = Ad_T1 Ad_T2``.

    Parameters
    ----------
    T : (4, 4) or (N, 4, 4) rigid transform, or a sympy Matrix

    Returns
    -------
    (6, 6) or (N, 6, 6) array, or a sympy Matrix

    Examples
    --------
    >>> from kinelib import translate
    >>> Ad = adjoint(translate(0, 0, 100))        # a turn about z seen from 100 mm below
    >>> Ad @ [1, 0, 0, 0, 0, 0]                   # ω along x through (0, 0, 100): v = −ω × q
    array([  1.,   0.,   0.,   0., 100.,   0.])
    """
    if is_symbolic(T):
        sp = _sympy()
        M = sp.Matrix(T)
        if M.shape != (4, 4):
            raise ValueError(f"T must be 4x4, got {M.shape}")
        R, p = M[:3, :3], M[:3, 3]
        return R.row_join(sp.zeros(3, 3)).col_join((_skew_symbolic(p) * R).row_join(R))
    A, batch = _rigid(T)
    R, p = A[:, :3, :3], A[:, :3, 3]
    out = np.zeros((len(A), 6, 6))
    out[:, :3, :3] = R
    out[:, 3:, 3:] = R
    out[:, 3:, :3] = skew(p) @ R if batch else skew(p[0]) @ R
    return _unbatch(out + 0.0, batch)


# ----------------------------------------------------------------------------- the product of exponentials


def _screw_list(screws, M):
    """``screws`` as a list of twists (sympy or an (n, 6) array), checked, and whether anything is symbolic."""
    symbolic = _symbols_in(screws) if not isinstance(screws, np.ndarray) or screws.dtype == object else False
    if symbolic or is_symbolic(M):
        sp = _sympy()
        rows = [sp.Matrix(list(s) if not isinstance(s, sp.MatrixBase) else s) for s in screws]
        for i, s in enumerate(rows):
            if s.shape != (6, 1):
                raise ValueError(f"screws[{i}] must be a twist of 6 entries (ω, v), got {s.shape}")
        return rows, True
    try:
        a = as_float_array(screws)
    except (TypeError, ValueError):
        raise TypeError(f"screws must be an (n, 6) array of twists (ω, v), not {type(screws).__name__}") from None
    if a.ndim == 1 and a.shape == (6,):
        raise ValueError("screws must be an (n, 6) array, one twist per joint: for one joint, pass [S]")
    if a.ndim != 2 or a.shape[1] != 6:
        hint = " (twists as columns, Lynch & Park's Slist? pass its transpose, Slist.T)" \
            if a.ndim == 2 and a.shape[0] == 6 else ""
        raise ValueError(f"screws must have shape (n, 6), one twist (ω, v) per row, got {a.shape}{hint}")
    if not np.all(np.isfinite(a)):
        raise ValueError("screws must be finite (they hold NaN or inf)")
    return a, False


def _joint_values(q, n):
    """``q`` as a list of n values (numbers, (N,) arrays or sympy), or a clear error."""
    if isinstance(q, dict):
        raise TypeError("q must be a sequence of joint values in the screws' order, not a dict "
                        "(screws_from_tree returns the joint names: [q[name] for name in joints])")
    if isinstance(q, np.ndarray) and q.ndim == 2 and not is_symbolic(*q.flat[:1]):
        if q.shape[1] != n:
            raise ValueError(f"q as an (N, n) array must have n = {n} columns (one per screw), got {q.shape}")
        return [q[:, i] for i in range(n)]
    values = list(q)
    if len(values) != n:
        raise ValueError(f"q must have one value per screw: {n} screws, {len(values)} values")
    return [v if is_symbolic(v) else check_scalar_or_batch(f"q[{i}]", v) for i, v in enumerate(values)]


def _poe(M, screws, q, body):
    S, symbolic = _screw_list(screws, M)
    values = _joint_values(q, len(S))
    symbolic = symbolic or is_symbolic(*values)
    if symbolic:
        sp = _sympy()
        Ms = sp.Matrix(M).applyfunc(exact)
        if Ms.shape != (4, 4):
            raise ValueError(f"M must be 4x4, got {Ms.shape}")
        factors = [_exp6_symbolic(list(sp.Matrix(s).applyfunc(exact)), v) for s, v in zip(S, values)]
        T = sp.eye(4)
        for F in factors:
            T = T * F
        return Ms * T if body else T * Ms
    A, batch = _rigid(M, "M")
    if batch:
        raise ValueError(f"M must be one (4, 4) home configuration, got a stack of {len(A)}")
    sizes = {len(v) for v in values if np.ndim(v)}
    if len(sizes) > 1:
        raise ValueError(f"joint value batches disagree in length: {sorted(sizes)}")
    n, N = len(S), (sizes.pop() if sizes else None)
    Q = np.empty((n, N or 1))
    for i, v in enumerate(values):
        Q[i] = v
    E = _exp6((S[:, None, :3] * Q[:, :, None]).reshape(-1, 3),
              (S[:, None, 3:] * Q[:, :, None]).reshape(-1, 3)).reshape(n, N or 1, 4, 4)
    if N is None:  # one configuration: 4x4 products
        E, T = E[:, 0], A[0]
    else:
        T = np.broadcast_to(A[0], (N, 4, 4))
    if body:
        for E_i in E:
            T = T @ E_i
    else:
        for E_i in E[::-1]:
            T = E_i @ T
    return T + 0.0


def fk_space(M, screws, q):
    """Forward kinematics in the space form: ``T(θ) = e^[S₁]θ₁ · e^[S₂]θ₂ ··· e^[Sₙ]θₙ · M``.

    Lynch & Park §4.1.1, eq. (4.14) (their ``FKinSpace``).  ``M`` is the tool's pose
    in the base frame at the zero configuration, ``Sᵢ`` joint i's screw axis in the
    base frame at the zero configuration (:func:`twist_from_axis`), θ the joint
    values (rad for revolute joints, mm for prismatic ones).

    Parameters
    ----------
    M : (4, 4) rigid transform (or a sympy Matrix)
    screws : (n, 6) array, one screw axis (ω, v) per row (the book's ``Slist`` is its
        transpose); or a list of sympy 6-vectors
    q : sequence of n joint values, each a number, an (N,) array or a sympy
        expression; or an (N, n) array

    Returns
    -------
    (4, 4) or (N, 4, 4) array, or a sympy Matrix

    Examples
    --------
    Lynch & Park's 3R spatial chain of §4.1.3 with L1 = L2 = 1 (their example of
    the space form); at θ = (0, 0, 0) it is M:

    >>> M = [[0, 0, 1, 1], [0, 1, 0, 0], [-1, 0, 0, -1], [0, 0, 0, 1]]
    >>> S = [[0, 0, 1, 0, 0, 0], [0, -1, 0, 0, 0, -1], [1, 0, 0, 0, -1, 0]]
    >>> np.allclose(fk_space(M, S, [0, 0, 0]), M)
    True
    >>> np.round(fk_space(M, S, [np.pi / 2, 0, 0])[:3, 3], 9) + 0.0   # joint 1 turns the tool about z
    array([ 0.,  1., -1.])
    """
    return _poe(M, screws, q, body=False)


def fk_body(M, screws, q):
    """Forward kinematics in the body form: ``T(θ) = M · e^[B₁]θ₁ · e^[B₂]θ₂ ··· e^[Bₙ]θₙ``.

    Lynch & Park §4.1.2, eq. (4.16) (their ``FKinBody``).  ``Bᵢ`` is joint i's screw
    axis in the **tool** frame at the zero configuration, ``Bᵢ = [Ad_M⁻¹] Sᵢ``
    (:func:`body_from_space`); given the space-form axes instead, this is not the
    same robot (the named mistake "space vs body form").

    Parameters
    ----------
    M, screws, q : as in :func:`fk_space`, with body-frame screw axes

    Examples
    --------
    >>> M = [[0, 0, 1, 1], [0, 1, 0, 0], [-1, 0, 0, -1], [0, 0, 0, 1]]
    >>> S = [[0, 0, 1, 0, 0, 0], [0, -1, 0, 0, 0, -1], [1, 0, 0, 0, -1, 0]]
    >>> q = [0.3, -0.7, 1.1]
    >>> np.allclose(fk_body(M, body_from_space(M, S), q), fk_space(M, S, q))
    True
    """
    return _poe(M, screws, q, body=True)


def body_from_space(M, screws):
    """The body-frame screw axes ``Bᵢ = [Ad_M⁻¹] Sᵢ`` of space-frame axes ``Sᵢ`` (Lynch & Park eq. (4.15)).

    Examples
    --------
    >>> from kinelib import translate
    >>> body_from_space(translate(100, 0, 0), [[0, 0, 1, 0, 0, 0]])    # z through the base, seen from the tool
    array([[  0.,   0.,   1.,   0., 100.,   0.]])
    """
    return _move_screws(M, screws, inverse=True)


def space_from_body(M, screws):
    """The space-frame screw axes ``Sᵢ = [Ad_M] Bᵢ`` of body-frame axes ``Bᵢ``: the inverse of :func:`body_from_space`.

    Examples
    --------
    >>> from kinelib import translate
    >>> space_from_body(translate(100, 0, 0), [[0, 0, 1, 0, 100, 0]])
    array([[0., 0., 1., 0., 0., 0.]])
    """
    return _move_screws(M, screws, inverse=False)


def _move_screws(M, screws, inverse):
    S, symbolic = _screw_list(screws, M)
    if symbolic:
        sp = _sympy()
        Ms = sp.Matrix(M)
        if inverse:
            R, p = Ms[:3, :3], Ms[:3, 3]
            Ms = R.T.row_join(-R.T * p).col_join(sp.Matrix([[0, 0, 0, 1]]))
        Ad = adjoint(Ms)
        return [Ad * s for s in S]
    A, batch = _rigid(M, "M")
    if batch:
        raise ValueError(f"M must be one (4, 4) home configuration, got a stack of {len(A)}")
    T = A[0]
    if inverse:
        R, p = T[:3, :3], T[:3, 3]
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R.T, -R.T @ p
    return S @ adjoint(T).T + 0.0


def _jacobian(screws, q, body):
    S, symbolic = _screw_list(screws, np.eye(4))
    values = _joint_values(q, len(S))
    n = len(S)
    sign = -1 if body else 1
    order = range(n - 1, -1, -1) if body else range(n)
    if symbolic or is_symbolic(*values):
        sp = _sympy()
        cols, T = [None] * n, sp.eye(4)
        for i in order:
            s_i = sp.Matrix(list(sp.Matrix(S[i]).applyfunc(exact)))
            cols[i] = adjoint(T) * s_i
            T = T * _exp6_symbolic(list(s_i), sign * values[i])
        return sp.Matrix.hstack(*cols) if cols else sp.zeros(6, 0)
    sizes = {len(v) for v in values if np.ndim(v)}
    if len(sizes) > 1:
        raise ValueError(f"joint value batches disagree in length: {sorted(sizes)}")
    N = sizes.pop() if sizes else None
    Q = np.empty((n, N or 1))
    for i, v in enumerate(values):
        Q[i] = sign * np.asarray(v, dtype=float)
    E = _exp6((S[:, None, :3] * Q[:, :, None]).reshape(-1, 3),
              (S[:, None, 3:] * Q[:, :, None]).reshape(-1, 3)).reshape(n, N or 1, 4, 4)
    J = np.zeros((N or 1, 6, n))
    T = np.broadcast_to(np.eye(4), (N or 1, 4, 4))
    for i in order:
        J[:, :, i] = np.einsum("nij,j->ni", _adjoint_stack(T), S[i])
        T = T @ E[i]
    return (J if N is not None else J[0]) + 0.0


def _adjoint_stack(T):
    """``[Ad_T]`` of an (N, 4, 4) stack of rigid transforms the code made itself (unchecked)."""
    R, p = T[:, :3, :3], T[:, :3, 3]
    out = np.zeros((len(T), 6, 6))
    out[:, :3, :3] = out[:, 3:, 3:] = R
    out[:, 3:, :3] = skew(p) @ R if len(T) > 1 else skew(p[0]) @ R
    return out


def jacobian_space(screws, q):
    """The space Jacobian ``J_s(θ)``: column i is joint i's screw axis where the arm is now, in the base frame.

    Lynch & Park §5.1.1, eq. (5.11) (their ``JacobianSpace``)::

        J_s1 = S₁,    J_si = [Ad_(e^[S₁]θ₁ ··· e^[Sᵢ₋₁]θᵢ₋₁)] Sᵢ

    so that the tool's spatial twist is ``V_s = J_s(θ) θ̇`` (ω, then the velocity of
    the body point at the base frame's origin).  kinelib's geometric Jacobian
    (:func:`kinelib.ik.jacobian`) is the same motion seen at the tool's origin p,
    rows (v, ω): ``v_p = v_s + ω × p``.

    Parameters
    ----------
    screws : (n, 6) array of space-frame screw axes (ω, v), or sympy 6-vectors
    q : n joint values (numbers, (N,) arrays or sympy expressions), or an (N, n) array

    Returns
    -------
    (6, n) or (N, 6, n) array, or a sympy Matrix

    Examples
    --------
    >>> S = [[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -10, 0]]      # a planar 2R arm, links 10 and 5
    >>> np.round(jacobian_space(S, [np.pi / 2, 0]), 9) + 0.0
    array([[ 0.,  0.],
           [ 0.,  0.],
           [ 1.,  1.],
           [ 0., 10.],
           [ 0.,  0.],
           [ 0.,  0.]])
    """
    return _jacobian(screws, q, body=False)


def jacobian_body(screws, q):
    """The body Jacobian ``J_b(θ)``: column i is joint i's screw axis where the arm is now, in the tool frame.

    Lynch & Park §5.1.2, eq. (5.18) (their ``JacobianBody``), from body-frame screw
    axes ``Bᵢ`` (:func:`body_from_space`)::

        J_bn = Bₙ,    J_bi = [Ad_(e^−[Bₙ]θₙ ··· e^−[Bᵢ₊₁]θᵢ₊₁)] Bᵢ

    so that the tool's body twist is ``V_b = J_b(θ) θ̇``; ``J_b = [Ad_T⁻¹] J_s``.

    Examples
    --------
    >>> M = [[1, 0, 0, 15], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    >>> B = body_from_space(M, [[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -10, 0]])
    >>> np.round(jacobian_body(B, [0, 0]), 9) + 0.0                   # at the tool: v = (0, 15) and (0, 5)
    array([[ 0.,  0.],
           [ 0.,  0.],
           [ 1.,  1.],
           [ 0.,  0.],
           [15.,  5.],
           [ 0.,  0.]])
    """
    return _jacobian(screws, q, body=True)


# ----------------------------------------------------------------------------- from kinelib's robots


def _joint_screw(joint, T0):
    """The space screw axis of a tree joint whose link frame is at ``T0`` (in the root frame) when q = 0."""
    z, o = T0[:3, 2], T0[:3, 3]
    if joint.kind == "revolute":
        return twist_from_axis(z, o)
    if joint.kind == "prismatic":
        return twist_from_axis(z, pitch=math.inf)
    raise ValueError(f"joint {joint.name!r} is {joint.kind}: a planar joint moves in 3 ways at once, "
                     f"not along one screw; screws_from_tree handles revolute and prismatic joints")


def screws_from_tree(tree, frame):
    """``(M, screws, joints)`` of the chain from a tree's root to ``frame``, for :func:`fk_space`.

    ``M`` is ``frame``'s pose in the root frame at q = 0 (the joints' ``q_offset``
    included); ``screws`` has one row per movable joint on the way, root first: its
    z axis through its origin at q = 0 (kinelib joints turn or slide along their
    frame's z), as :func:`twist_from_axis` makes it; ``joints`` names the joint
    value each row takes.  A joint that follows another (Cozmo's ``lift_attach``,
    ``q = gain · q_leader``) gets its screw times its gain and its leader's name,
    so that ``fk_space(M, screws, [q[name] for name in joints])`` is
    ``tree.to_base(frame, q)`` for every q.

    Parameters
    ----------
    tree : :class:`~kinelib.tree.KinematicTree`
    frame : str, a frame of the tree

    Returns
    -------
    M : (4, 4) array
    screws : (n, 6) array (mm)
    joints : list of n joint names (a leader may appear more than once)

    Examples
    --------
    >>> from kinelib.robots import planar_arm
    >>> M, S, joints = screws_from_tree(planar_arm([10, 5]), "J2")
    >>> joints, M[:3, 3]
    (['J0', 'J1'], array([15.,  0.,  0.]))
    >>> S
    array([[  0.,   0.,   1.,   0.,   0.,   0.],
           [  0.,   0.,   1.,   0., -10.,   0.]])
    """
    path = tree.path_to_root(frame)[::-1]  # root first
    screws, joints = [], []
    for name in path:
        joint = tree[name]
        if not joint.movable:
            continue
        S = _joint_screw(joint, tree.to_base(name, limits="ignore"))
        screws.append(S * joint.gain if joint.follows else S)
        joints.append(joint.follows or name)
    M = tree.to_base(frame, limits="ignore")
    return M, (np.array(screws) if screws else np.zeros((0, 6))) + 0.0, joints


def screws_from_dh(dh_rows):
    """``(M, screws)`` of a chain of revolute joints in :func:`kinelib.chain_fk`'s rows.

    Row i places joint i, then joint i turns about its own z, so
    ``fk_space(M, screws, q) == chain_fk(dh_rows, q)``; for a standard table
    converted by :func:`kinelib.standard_to_tree` the last row is the fixed tip,
    its joint value 0, as in ``chain_fk(rows, [*q, 0])``.

    Examples
    --------
    >>> from kinelib import chain_fk
    >>> rows = [(0, 0, 0, 0), (0, 0, 10, 0)]
    >>> M, S = screws_from_dh(rows)
    >>> np.allclose(fk_space(M, S, [0.4, -0.2]), chain_fk(rows, [0.4, -0.2]))
    True
    """
    rows = [tuple(row) for row in dh_rows]
    T, screws = np.eye(4), []
    for i, row in enumerate(rows):
        if len(row) != 4:
            raise ValueError(f"DH row {i} must be (d, theta, r, alpha), got {len(row)} numbers")
        if is_symbolic(*row):
            raise TypeError(f"DH row {i} holds a sympy expression: screws_from_dh reads numbers "
                            f"(build the screws with twist_from_axis for symbolic lengths)")
        T = T @ dh_matrix(*row)
        screws.append(twist_from_axis(T[:3, 2], T[:3, 3]))
    return T + 0.0, (np.array(screws) if screws else np.zeros((0, 6))) + 0.0
