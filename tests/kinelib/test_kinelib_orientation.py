"""kinelib.orientation against independent truth.

Truth here is hand-computed matrices and quaternions (90° about z written out), identities
(R·Rᵀ = I, det R = 1, exp(log R) = R), round trips, a sympy derivation of Rodrigues' formula
from the matrix exponential's series, the known rotations of the basis vectors, and kinelib.ik's
own rotation_error (a separate implementation).  Random rotations come from a seeded generator.
"""

import math

import numpy as np
import pytest
import sympy as sp

from kinelib import orientation as O

RNG_SEED = 20261215
PI = math.pi


def close(a, b, atol=1e-12):
    return np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=atol, rtol=0)


# hand-written rotations (not kinelib's), the test's own truth
def Rx(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def random_rotations(rng, n):
    """Uniform random rotations (QR of Gaussian matrices, det +1)."""
    out = []
    for _ in range(n):
        q, r = np.linalg.qr(rng.normal(size=(3, 3)))
        q = q @ np.diag(np.sign(np.diag(r)))
        if np.linalg.det(q) < 0:
            q[:, 0] = -q[:, 0]
        out.append(q)
    return np.array(out)


def is_rotation(R):
    R = np.asarray(R, dtype=float)
    return close(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), 1e-12) and np.all(
        np.abs(np.linalg.det(R) - 1) < 1e-12)


# ----------------------------------------------------------------------------- axis-angle


@pytest.mark.parametrize("axis, R", [((1, 0, 0), Rx), ((0, 1, 0), Ry), ((0, 0, 1), Rz)])
def test_rodrigues_about_the_basis_axes(axis, R):
    for t in (0.3, -1.2, PI / 2, PI):
        assert close(O.matrix_from_axis_angle(axis, t), R(t))
        assert close(O.matrix_from_axis_angle(np.array(axis) * 7.5, t), R(t))  # any length of axis


def test_rodrigues_90_about_z_turns_x_onto_y():
    assert close(O.matrix_from_axis_angle([0, 0, 1], PI / 2) @ [1, 0, 0], [0, 1, 0])


def test_rodrigues_keeps_the_axis_and_composes_about_one_axis():
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(20):
        a = rng.normal(size=3)
        t1, t2 = rng.uniform(-PI, PI, 2)
        R = O.matrix_from_axis_angle(a, t1)
        assert is_rotation(R)
        assert close(R @ a, a)
        assert close(O.matrix_from_axis_angle(a, t1) @ O.matrix_from_axis_angle(a, t2),
                     O.matrix_from_axis_angle(a, t1 + t2))


def test_rodrigues_equals_the_matrix_exponential_series():
    # exp(θK) = Σ (θK)^n / n!, summed by hand, against the closed form
    rng = np.random.default_rng(RNG_SEED + 1)
    for _ in range(5):
        w = rng.normal(size=3)
        K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
        series, term = np.eye(3), np.eye(3)
        for n in range(1, 40):
            term = term @ K / n
            series = series + term
        assert close(O.matrix_from_rotation_vector(w), series, 1e-10)


def test_rodrigues_symbolic_matches_sympy_derivation():
    t = sp.Symbol("theta", real=True)
    R = O.matrix_from_axis_angle([0, 0, 1], t)
    assert isinstance(R, sp.MatrixBase)
    assert sp.simplify(R - sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])) == sp.zeros(3)
    # general unit axis: R Rᵀ = I once the axis is unit
    x, y, z = sp.symbols("x y z", real=True)
    Rg = O.matrix_from_axis_angle([x, y, z], t)
    gram = (Rg * Rg.T).subs(z**2, 1 - x**2 - y**2)
    assert sp.simplify(gram.subs(z**2, 1 - x**2 - y**2) - sp.eye(3)).subs(z, sp.sqrt(1 - x**2 - y**2)).applyfunc(
        sp.simplify) == sp.zeros(3)


def test_skew_is_the_cross_product():
    rng = np.random.default_rng(RNG_SEED + 2)
    v, u = rng.normal(size=(2, 3))
    assert close(O.skew(v) @ u, np.cross(v, u))
    stack = rng.normal(size=(4, 3))
    assert O.skew(stack).shape == (4, 3, 3)
    assert close(O.skew(stack)[2], O.skew(stack[2]))


def test_log_inverts_exp_and_wraps_the_angle():
    rng = np.random.default_rng(RNG_SEED + 3)
    for R in random_rotations(rng, 50):
        w = O.rotation_vector_from_matrix(R)
        assert np.linalg.norm(w) <= PI + 1e-12
        assert close(O.matrix_from_rotation_vector(w), R, 1e-10)
    # an angle beyond π comes back as the shorter turn the other way
    w = O.rotation_vector_from_matrix(Rz(1.5 * PI))
    assert close(w, [0, 0, -0.5 * PI])
    # small angles keep their precision
    assert close(O.rotation_vector_from_matrix(Rx(1e-9)), [1e-9, 0, 0], 1e-20)


@pytest.mark.parametrize("axis", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, -2, 3), (-1, -1, -1)])
def test_log_at_exactly_180_degrees(axis):
    a = np.array(axis, dtype=float) / np.linalg.norm(axis)
    R = 2 * np.outer(a, a) - np.eye(3)          # the rotation by π about a, written out
    w = O.rotation_vector_from_matrix(R)
    assert abs(np.linalg.norm(w) - PI) < 1e-12
    assert close(np.abs(w @ a), PI, 1e-10)      # along ±a
    assert close(O.matrix_from_rotation_vector(w), R, 1e-12)
    # just below 180° the sign is fixed by the direction of turn
    near = O.matrix_from_axis_angle(a, PI - 1e-7)
    assert close(O.rotation_vector_from_matrix(near), (PI - 1e-7) * a, 1e-9)


def test_axis_angle_from_matrix():
    axis, angle = O.axis_angle_from_matrix(Ry(-0.7))
    assert close(axis, [0, -1, 0]) and abs(angle - 0.7) < 1e-12
    axis, angle = O.axis_angle_from_matrix(np.eye(3))
    assert close(axis, [1, 0, 0]) and angle == 0
    axes, angles = O.axis_angle_from_matrix(np.array([Rx(0.2), Rz(0.4)]))
    assert close(axes, [[1, 0, 0], [0, 0, 1]]) and close(angles, [0.2, 0.4])


def test_batched_axis_angle():
    angles = np.array([0.1, -0.5, 2.0])
    R = O.matrix_from_axis_angle([0, 0, 1], angles)
    assert R.shape == (3, 3, 3)
    assert all(close(R[k], Rz(a)) for k, a in enumerate(angles))
    axes = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    R = O.matrix_from_axis_angle(axes, angles)
    assert close(R, [Rx(0.1), Ry(-0.5), Rz(2.0)])
    assert close(O.rotation_vector_from_matrix(R), axes * angles[:, None])
    assert close(O.matrix_from_rotation_vector(axes * angles[:, None]), R)


# ----------------------------------------------------------------------------- roll, pitch, yaw


def test_rpy_is_z_y_x_written_out():
    r, p, y = 0.3, -0.4, 1.1
    assert close(O.matrix_from_rpy(r, p, y), Rz(y) @ Ry(p) @ Rx(r))
    assert close(O.matrix_from_rpy(0.5, 0, 0), Rx(0.5))
    assert close(O.matrix_from_rpy(0, 0.5, 0), Ry(0.5))
    assert close(O.matrix_from_rpy(0, 0, 0.5), Rz(0.5))


def test_rpy_round_trip_and_ranges():
    rng = np.random.default_rng(RNG_SEED + 4)
    for R in random_rotations(rng, 50):
        rpy = O.rpy_from_matrix(R)
        assert -PI / 2 <= rpy[1] <= PI / 2 and abs(rpy[0]) <= PI and abs(rpy[2]) <= PI
        assert close(O.matrix_from_rpy(*rpy), R, 1e-12)
    for r, p, y in rng.uniform([-PI, -PI / 2 + 0.01, -PI], [PI, PI / 2 - 0.01, PI], (30, 3)):
        assert close(O.rpy_from_matrix(O.matrix_from_rpy(r, p, y)), [r, p, y], 1e-9)


@pytest.mark.parametrize("pitch", [PI / 2, -PI / 2])
def test_rpy_gimbal_lock(pitch):
    # at pitch = ±90° only roll ∓ yaw matters: different pairs give the same matrix
    A, B = O.matrix_from_rpy(0.7, pitch, 0.2), O.matrix_from_rpy(0.7 + 0.3, pitch, 0.2 + 0.3 * np.sign(pitch))
    assert close(A, B)
    rpy = O.rpy_from_matrix(A)
    assert rpy[2] == 0.0 and abs(rpy[1] - pitch) < 1e-12       # the documented choice: yaw = 0
    assert close(O.matrix_from_rpy(*rpy), A)
    assert close(rpy[0], 0.7 - 0.2 if pitch > 0 else 0.7 + 0.2)


def test_rpy_near_the_singularity_still_reproduces_the_matrix():
    for eps in (1e-4, 1e-7, 1e-10, 1e-13):
        R = O.matrix_from_rpy(2.0, PI / 2 - eps, -1.0)
        assert close(O.matrix_from_rpy(*O.rpy_from_matrix(R)), R, 1e-9)


def test_rpy_batched_and_symbolic():
    rpy = np.array([[0.1, 0.2, 0.3], [-1.0, 0.5, 2.5], [0.0, PI / 2, 0.0]])
    R = O.matrix_from_rpy(*rpy.T)
    assert R.shape == (3, 3, 3) and is_rotation(R)
    assert close(O.rpy_from_matrix(R), rpy)
    r, p, y = sp.symbols("r p y", real=True)
    S = O.matrix_from_rpy(r, p, y)
    assert isinstance(S, sp.MatrixBase)
    assert close(np.array(S.subs({r: 0.3, p: -0.4, y: 1.1}), dtype=float), Rz(1.1) @ Ry(-0.4) @ Rx(0.3))
    back = O.rpy_from_matrix(S).subs({r: 0.3, p: -0.4, y: 1.1})
    assert close(np.array(back, dtype=float).ravel(), [0.3, -0.4, 1.1])


# ----------------------------------------------------------------------------- quaternions


def test_quaternion_90_about_z_by_hand():
    h = math.sqrt(0.5)                              # cos 45° = sin 45°
    assert close(O.matrix_from_quaternion([h, 0, 0, h]), [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    assert close(O.quaternion_from_matrix(Rz(PI / 2)), [h, 0, 0, h])
    assert close(O.quaternion_from_axis_angle([0, 0, 1], PI / 2), [h, 0, 0, h])
    # 180° about x: (0, 1, 0, 0); the identity: (1, 0, 0, 0)
    assert close(O.matrix_from_quaternion([0, 1, 0, 0]), np.diag([1, -1, -1]))
    assert close(O.matrix_from_quaternion([1, 0, 0, 0]), np.eye(3))


def test_quaternion_matches_cozmo_tools_quat2rot():
    # cozmo_fsm/geometry.py quat2rot(q0, q1, q2, q3), copied term by term (q0 the scalar)
    def quat2rot33(q0, q1, q2, q3):
        t01, t02, t03, t12, t13, t23 = 2 * q0 * q1, 2 * q0 * q2, 2 * q0 * q3, 2 * q1 * q2, 2 * q1 * q3, 2 * q2 * q3
        return np.array([[q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, t12 - t03, t13 + t02],
                         [t12 + t03, q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, t23 - t01],
                         [t13 - t02, t23 + t01, q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3]])
    rng = np.random.default_rng(RNG_SEED + 5)
    for q in rng.normal(size=(20, 4)):
        q = q / np.linalg.norm(q)
        assert close(O.matrix_from_quaternion(q), quat2rot33(*q))
        assert close(O.matrix_from_quaternion(-q), quat2rot33(*q))
        assert close(O.matrix_from_quaternion(3.0 * q), quat2rot33(*q))   # not unit: normalised


def test_quaternion_round_trips():
    rng = np.random.default_rng(RNG_SEED + 6)
    Rs = random_rotations(rng, 40)
    Rs[0] = np.diag([1.0, -1, -1])               # 180° about x: w = 0
    Rs[1] = np.diag([-1.0, -1, 1])               # 180° about z
    Rs[2] = np.eye(3)
    q = O.quaternion_from_matrix(Rs)
    assert q.shape == (40, 4)
    assert close(np.linalg.norm(q, axis=-1), np.ones(40))
    assert np.all(q[:, 0] >= 0)
    assert close(O.matrix_from_quaternion(q), Rs, 1e-12)
    for k in range(40):
        assert close(O.quaternion_from_matrix(Rs[k]), q[k])


def test_quaternion_product_composes_rotations():
    rng = np.random.default_rng(RNG_SEED + 7)
    for _ in range(10):
        q, p = rng.normal(size=(2, 4))
        q, p = q / np.linalg.norm(q), p / np.linalg.norm(p)
        assert close(O.matrix_from_quaternion(O.quaternion_multiply(q, p)),
                     O.matrix_from_quaternion(q) @ O.matrix_from_quaternion(p))
        assert close(O.quaternion_multiply(q, O.quaternion_conjugate(q)), [1, 0, 0, 0])
    assert close(O.quaternion_multiply([0, 1, 0, 0], [0, 0, 1, 0]), [0, 0, 0, 1])      # i j = k
    assert close(O.quaternion_multiply([0, 0, 1, 0], [0, 1, 0, 0]), [0, 0, 0, -1])     # j i = -k


def test_quaternion_symbolic_is_quat2rot():
    w, x, y, z = sp.symbols("w x y z", real=True)
    R = O.matrix_from_quaternion([w, x, y, z])
    assert R[0, 1] == 2 * (x * y - w * z) and sp.expand(R[2, 2] - (w**2 - x**2 - y**2 + z**2)) == 0
    t = sp.Symbol("t", real=True)
    q = O.quaternion_from_axis_angle([0, 0, 1], t)
    assert sp.simplify(O.matrix_from_quaternion(q) - O.matrix_from_axis_angle([0, 0, 1], t)) == sp.zeros(3)
    back = O.quaternion_from_matrix(O.matrix_from_axis_angle([0, 0, 1], t))      # regular case, w > 0
    assert close(np.array(back.subs(t, 1.2), dtype=float).ravel(), [math.cos(0.6), 0, 0, math.sin(0.6)])


# ----------------------------------------------------------------------------- slerp


def test_slerp_endpoints_and_midpoint():
    rng = np.random.default_rng(RNG_SEED + 8)
    for _ in range(10):
        q0, q1 = rng.normal(size=(2, 4))
        q0, q1 = q0 / np.linalg.norm(q0), q1 / np.linalg.norm(q1)
        if q0 @ q1 < 0:
            q1 = -q1
        assert close(O.quaternion_slerp(q0, q1, 0.0), q0)
        assert close(O.quaternion_slerp(q0, q1, 1.0), q1)
    h = math.sqrt(0.5)
    assert close(O.quaternion_slerp([1, 0, 0, 0], [h, 0, 0, h], 0.5), O.quaternion_from_axis_angle([0, 0, 1], PI / 4))


def test_slerp_turns_at_constant_speed_about_one_axis():
    rng = np.random.default_rng(RNG_SEED + 9)
    R0, R1 = random_rotations(rng, 2)
    q0, q1 = O.quaternion_from_matrix(R0), O.quaternion_from_matrix(R1)
    ts = np.linspace(0, 1, 11)
    Rs = O.matrix_from_quaternion(O.quaternion_slerp(q0, q1, ts))
    steps = [O.rotation_vector_from_matrix(Rs[k + 1] @ Rs[k].T) for k in range(10)]
    total = O.rotation_vector_from_matrix(R1 @ R0.T)
    for s in steps:
        assert close(s, total / 10, 1e-10)                    # equal steps about one fixed axis
    assert close(O.matrix_slerp(R0, R1, ts), Rs, 1e-10)     # the matrix form follows the same path
    assert close(Rs[-1], R1, 1e-12) and close(Rs[0], R0, 1e-12)


def test_slerp_takes_the_short_way_unless_told():
    q0 = np.array([1.0, 0, 0, 0])
    q1 = -O.quaternion_from_axis_angle([0, 0, 1], 0.5)      # the same rotation, other hemisphere
    mid = O.matrix_from_quaternion(O.quaternion_slerp(q0, q1, 0.5))
    assert close(mid, Rz(0.25))
    long_way = O.matrix_from_quaternion(O.quaternion_slerp(q0, q1, 0.5, shortest=False))
    assert close(long_way, Rz(0.25 - PI))
    # equal inputs: no division by zero
    assert close(O.quaternion_slerp(q0, q0, 0.3), q0)


# ----------------------------------------------------------------------------- the orientation error


def test_orientation_error_exp_map_takes_R_onto_goal():
    rng = np.random.default_rng(RNG_SEED + 10)
    Rs, Gs = random_rotations(rng, 30), random_rotations(rng, 30)
    W = O.orientation_error(Gs, Rs)
    assert W.shape == (30, 3)
    assert np.all(np.linalg.norm(W, axis=-1) <= PI + 1e-12)
    for w, R, G in zip(W, Rs, Gs):
        assert close(O.matrix_from_rotation_vector(w) @ R, G, 1e-10)
    assert close(O.orientation_error(Gs[0], Rs[0]), W[0])
    assert close(O.orientation_error(Gs, Rs[0]), [O.orientation_error(G, Rs[0]) for G in Gs])


def test_orientation_error_is_in_the_base_frame_and_wrapped():
    # R turned by 0.3 about x; goal further about the *base* z by 0.4: the error is 0.4 about base z
    R = Rx(0.3)
    assert close(O.orientation_error(Rz(0.4) @ R, R), [0, 0, 0.4])
    # 190° apart about z: the error is the 170° turn the other way
    assert close(O.orientation_error(Rz(PI + 0.1 * PI / 1.8), np.eye(3)), [0, 0, -(PI - 0.1 * PI / 1.8)])
    # exactly 180°: |ω| = π and its exp map still reaches the goal
    w = O.orientation_error(Ry(PI), np.eye(3))
    assert abs(np.linalg.norm(w) - PI) < 1e-12 and close(O.matrix_from_rotation_vector(w), Ry(PI))


def test_orientation_error_agrees_with_ik_rotation_error():
    from kinelib.ik import rotation_error
    rng = np.random.default_rng(RNG_SEED + 11)
    Rs, Gs = random_rotations(rng, 20), random_rotations(rng, 20)
    assert close(O.orientation_error(Gs, Rs), rotation_error(Gs, Rs), 1e-9)


def test_orientation_error_symbolic():
    t = sp.Symbol("t", positive=True)
    w = O.orientation_error(O.matrix_from_axis_angle([0, 0, 1], t), sp.eye(3))
    assert close(np.array(w.subs(t, 0.7), dtype=float).ravel(), [0, 0, 0.7])


def test_four_by_four_transforms_are_read_as_their_rotation():
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = Rz(0.6), [10, 20, 30]
    assert close(O.rotation_vector_from_matrix(T), [0, 0, 0.6])
    assert close(O.rpy_from_matrix(T), [0, 0, 0.6])


# ----------------------------------------------------------------------------- failure paths


@pytest.mark.parametrize("bad, message", [
    (np.diag([1.0, 1.0, -1.0]), "reflection"),
    (2 * np.eye(3), "not a rotation"),
    (np.ones((3, 3)), "not a rotation"),
    (np.full((3, 3), np.nan), "finite"),
    (np.eye(2), "shape"),
])
def test_not_a_rotation_is_refused(bad, message):
    for fn in (O.rotation_vector_from_matrix, O.rpy_from_matrix, O.quaternion_from_matrix,
               O.axis_angle_from_matrix):
        with pytest.raises(ValueError, match=message):
            fn(bad)
    with pytest.raises(ValueError, match=message):
        O.orientation_error(np.eye(3), bad)


def test_bad_vectors_and_quaternions_are_refused():
    with pytest.raises(ValueError, match="zero quaternion"):
        O.matrix_from_quaternion([0, 0, 0, 0])
    with pytest.raises(ValueError, match="zero quaternion"):
        O.quaternion_slerp([1, 0, 0, 0], [0, 0, 0, 0], 0.5)
    with pytest.raises(ValueError, match="zero vector"):
        O.matrix_from_axis_angle([0, 0, 0], 1.0)
    with pytest.raises(ValueError, match="finite"):
        O.matrix_from_quaternion([1, np.inf, 0, 0])
    with pytest.raises(ValueError, match="finite"):
        O.matrix_from_axis_angle([0, 0, 1], float("nan"))
    with pytest.raises(ValueError, match="finite"):
        O.matrix_from_rpy(0.0, float("nan"), 0.0)
    with pytest.raises(ValueError, match="shape"):
        O.matrix_from_quaternion([1, 0, 0])
    with pytest.raises(TypeError):
        O.matrix_from_rotation_vector(["a", "b", "c"])
    with pytest.raises(TypeError):
        O.quaternion_slerp([sp.Symbol("w"), 0, 0, 0], [1, 0, 0, 0], 0.5)
