"""``kinelib.screws``: twists, SE(3)'s exponential and logarithm, the adjoint and FK by the product of
exponentials (Lynch & Park, *Modern Robotics*, 2017, ch. 3.3 and 4).

Sources of truth, by group: a matrix exponential summed here as a power series (scaling and squaring,
no kinelib); round trips (exp∘log, log∘exp, near θ = 0 and θ = π); the adjoint's defining identities;
hand-computed twists and motions; kinelib's own DH and tree FK (an independent route: DH products and
routes, no exponentials) on Calliope, Cozmo, the Puma 560 and the UR5; Lynch & Park's UR5 example of
§4.1.3, retyped with its printed numbers; and, for the Jacobians, central differences of the FK and kinelib's
geometric Jacobian (kinelib.ik.jacobian)."""

import math

import numpy as np
import pytest
import sympy

from kinelib import KinematicTree, chain_fk, invert_transform, rot_x, rot_z, standard_to_tree, translate
from kinelib.dh import PUMA560_STANDARD_DH, UR5_STANDARD_DH
from kinelib.robots import calliope, cozmo
from kinelib.ik import chain_joints, jacobian
from kinelib.screws import (adjoint, body_from_space, fk_body, fk_space, jacobian_body, jacobian_space, matrix_exp6,
                            matrix_log6, screws_from_dh, screws_from_tree, se3_hat, se3_vee, space_from_body,
                            twist_from_axis)

RNG_SEED = 19


def expm_series(X):
    """exp(X) for a 4x4 matrix by scaling and squaring a 30-term power series: no closed form, no kinelib."""
    X = np.asarray(X, dtype=float)
    k = max(0, int(np.ceil(np.log2(max(np.abs(X).max(), 1e-300)))) + 1)
    Y = X / 2.0 ** k
    out, term = np.eye(4), np.eye(4)
    for n in range(1, 30):
        term = term @ Y / n
        out = out + term
    for _ in range(k):
        out = out @ out
    return out


def random_rigid(rng, n=None, scale=300.0):
    """Random rigid transforms (rotation from a random unit quaternion, translation up to ``scale`` mm)."""
    m = 1 if n is None else n
    q = rng.normal(size=(m, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    R = np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                  np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
                  np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)
    T = np.tile(np.eye(4), (m, 1, 1))
    T[:, :3, :3] = R
    T[:, :3, 3] = rng.uniform(-scale, scale, size=(m, 3))
    return T if n is not None else T[0]


def random_screws(rng, n, revolute=True):
    w = rng.normal(size=(n, 3))
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    if not revolute:
        return np.concatenate([np.zeros((n, 3)), w], axis=1)
    return twist_from_axis(w, rng.uniform(-200, 200, size=(n, 3)), pitch=0.0)


# ----------------------------------------------------------------------------- twists from joint axes


class TestTwistFromAxis:
    def test_revolute_v_is_minus_omega_cross_q(self):
        # hand-computed: ω = z through q = (100, 0, 0): v = −z × (100, 0, 0) = (0, −100, 0)
        np.testing.assert_allclose(twist_from_axis([0, 0, 1], [100, 0, 0]), [0, 0, 1, 0, -100, 0], atol=0)

    def test_any_point_on_the_axis_gives_the_same_twist(self):
        rng = np.random.default_rng(RNG_SEED)
        w, q = rng.normal(size=3), rng.normal(size=3) * 100
        for s in (-250.0, 0.5, 1000.0):
            np.testing.assert_allclose(twist_from_axis(w, q + s * w), twist_from_axis(w, q), atol=1e-9)

    def test_the_twist_moves_points_about_the_axis(self):
        # [V]·p is the velocity ω × (p − q) of a point p turning about the axis through q
        rng = np.random.default_rng(RNG_SEED)
        for _ in range(10):
            w = rng.normal(size=3)
            w /= np.linalg.norm(w)
            q, p = rng.normal(size=3) * 100, rng.normal(size=3) * 100
            velocity = se3_hat(twist_from_axis(w, q)) @ np.append(p, 1.0)
            np.testing.assert_allclose(velocity[:3], np.cross(w, p - q), atol=1e-9)

    def test_pitch_and_prismatic(self):
        np.testing.assert_allclose(twist_from_axis([0, 0, 1], [0, 0, 0], pitch=5.0), [0, 0, 1, 0, 0, 5])
        np.testing.assert_allclose(twist_from_axis([0, 3, 4], [7, 8, 9], pitch=math.inf), [0, 0, 0, 0, 0.6, 0.8])
        T = matrix_exp6(twist_from_axis([0, 0, 1], pitch=5.0), np.pi)   # half a turn of a 5 mm/rad screw
        np.testing.assert_allclose(T, translate(0, 0, 5 * np.pi) @ rot_z(np.pi), atol=1e-12)

    def test_batches_and_symbols(self):
        axes = np.array([[0, 0, 1.0], [1, 0, 0]])
        points = np.array([[1, 2, 3.0], [4, 5, 6]])
        batch = twist_from_axis(axes, points)
        for i in range(2):
            np.testing.assert_allclose(batch[i], twist_from_axis(axes[i], points[i]))
        a = sympy.Symbol("a")
        assert twist_from_axis([0, 0, 1], [a, 0, 0]) == sympy.Matrix([0, 0, 1, 0, -a, 0])

    @pytest.mark.parametrize("args, error, words", [
        (([0, 0, 0], [1, 2, 3]), ValueError, "zero vector"),
        (([0, 0, 1, 0], [1, 2, 3]), ValueError, "axis must have shape"),
        (([0, 0, 1], [1, 2]), ValueError, "point must have shape"),
        (([0, 0, np.nan], [1, 2, 3]), ValueError, "finite"),
        ((["x", 0, 1],), TypeError, "axis must be"),
    ])
    def test_bad_axes(self, args, error, words):
        with pytest.raises(error, match=words):
            twist_from_axis(*args)

    def test_bad_pitch(self):
        with pytest.raises(ValueError, match="pitch"):
            twist_from_axis([0, 0, 1], pitch=float("nan"))
        with pytest.raises(TypeError, match="pitch"):
            twist_from_axis([0, 0, 1], pitch=sympy.Symbol("h"))


# ----------------------------------------------------------------------------- se(3)


class TestHatVee:
    def test_hat_is_the_book_matrix(self):
        np.testing.assert_allclose(se3_hat([1, 2, 3, 4, 5, 6]),
                                   [[0, -3, 2, 4], [3, 0, -1, 5], [-2, 1, 0, 6], [0, 0, 0, 0]])

    def test_vee_inverts_hat_on_batches_and_symbols(self):
        V = np.random.default_rng(RNG_SEED).normal(size=(5, 6))
        np.testing.assert_allclose(se3_vee(se3_hat(V)), V)
        s = sympy.symbols("w1:4 v1:4")
        assert se3_vee(se3_hat(list(s))) == sympy.Matrix(s)

    def test_vee_refuses_a_transform(self):
        with pytest.raises(ValueError, match="matrix_log6"):
            se3_vee(rot_z(0.3))
        with pytest.raises(ValueError, match="shape"):
            se3_vee(np.zeros((3, 3)))

    def test_hat_refuses_wrong_lengths(self):
        with pytest.raises(ValueError, match=r"\(6,\)"):
            se3_hat([1, 2, 3])
        with pytest.raises(ValueError, match="se3_vee"):
            se3_hat(np.zeros((4, 4)))


# ----------------------------------------------------------------------------- exp and log


class TestExponential:
    def test_equals_the_power_series(self):
        rng = np.random.default_rng(RNG_SEED)
        for V in np.concatenate([random_screws(rng, 8), rng.normal(size=(8, 6)) * [1, 1, 1, 100, 100, 100]]):
            for theta in (0.3, -2.0, 3.0):
                np.testing.assert_allclose(matrix_exp6(V, theta), expm_series(se3_hat(V) * theta), atol=1e-9)

    def test_small_angles(self):
        # no 0/0 as θ → 0: the series branch and both sides of its edge agree with the power series
        S = twist_from_axis([1, 2, 2], [30, -40, 50])
        for theta in (0.0, 1e-12, 1e-8, 1e-5, 0.999e-3, 1.001e-3):
            np.testing.assert_allclose(matrix_exp6(S, theta), expm_series(se3_hat(S) * theta), rtol=0, atol=1e-12)

    def test_continuous_across_the_series_threshold(self):
        S = twist_from_axis([0.3, -0.4, 0.5], [10, 20, 30])
        below, above = matrix_exp6(S, 1e-3 * (1 - 1e-9)), matrix_exp6(S, 1e-3 * (1 + 1e-9))
        np.testing.assert_allclose(below, above, atol=1e-12)

    def test_pure_translation(self):
        np.testing.assert_allclose(matrix_exp6([0, 0, 0, 3, -4, 5], 2.0), translate(6, -8, 10), atol=0)

    def test_takes_the_se3_matrix_too(self):
        V = twist_from_axis([0, 1, 1], [5, 0, 0], pitch=2.0)
        np.testing.assert_allclose(matrix_exp6(se3_hat(V), 0.4), matrix_exp6(V, 0.4), atol=0)
        with pytest.raises(ValueError, match="not in se\\(3\\)"):
            matrix_exp6(rot_z(0.2), 1.0)

    def test_revolute_joint_is_rotation_about_a_line(self):
        # a turn θ about z through q is Translate(q)·RotZ(θ)·Translate(−q)
        q = np.array([120.0, -35.0, 8.0])
        T = matrix_exp6(twist_from_axis([0, 0, 1], q), 0.7)
        np.testing.assert_allclose(T, translate(*q) @ rot_z(0.7) @ translate(*-q), atol=1e-12)

    def test_batches(self):
        rng = np.random.default_rng(RNG_SEED)
        V, theta = random_screws(rng, 6), rng.uniform(-3, 3, 6)
        stack = matrix_exp6(V, theta)
        assert stack.shape == (6, 4, 4)
        for i in range(6):
            np.testing.assert_allclose(stack[i], matrix_exp6(V[i], theta[i]), atol=1e-13)
        np.testing.assert_allclose(matrix_exp6(V[0], theta)[2], matrix_exp6(V[0], theta[2]), atol=1e-13)
        np.testing.assert_allclose(matrix_exp6(V, 0.5)[3], matrix_exp6(V[3], 0.5), atol=1e-13)

    def test_symbols(self):
        t = sympy.Symbol("t")
        S = [0, 1, 0, -89, 0, 425]   # a UR5-like axis (Lynch & Park §4.1.3), exact integers
        T = matrix_exp6(S, t)
        assert isinstance(T, sympy.MatrixBase) and T.free_symbols == {t}
        np.testing.assert_allclose(np.array(T.subs(t, 0.8), dtype=float), matrix_exp6(S, 0.8), atol=1e-12)
        T_pure = matrix_exp6([0, 0, 0, 1, 2, 3], t)
        assert T_pure[:3, 3] == sympy.Matrix([t, 2 * t, 3 * t])

    @pytest.mark.parametrize("V, theta, error, words", [
        ([1, 2, 3], 1.0, ValueError, r"shape \(6,\)"),
        ([0, 0, 1, 0, 0, np.inf], 1.0, ValueError, "finite"),
        ([0, 0, 1, 0, 0, 0], float("nan"), ValueError, "theta must be finite"),
        ([0, 0, 1, 0, 0, 0], "1", TypeError, "theta must be a number"),
        (np.zeros((3, 6)), np.zeros(4), ValueError, "disagree"),
    ])
    def test_bad_input(self, V, theta, error, words):
        with pytest.raises(error, match=words):
            matrix_exp6(V, theta)

    def test_symbols_and_arrays_do_not_mix(self):
        with pytest.raises(TypeError, match="cannot mix"):
            matrix_exp6([0, 0, 1, sympy.Symbol("a"), 0, 0], np.zeros(3))


class TestLogarithm:
    def test_log_of_exp_returns_the_coordinates(self):
        rng = np.random.default_rng(RNG_SEED)
        S = random_screws(rng, 50)
        theta = rng.uniform(-3.1, 3.1, 50)
        np.testing.assert_allclose(matrix_log6(matrix_exp6(S, theta)), S * theta[:, None], atol=1e-8)

    def test_exp_of_log_returns_the_transform(self):
        rng = np.random.default_rng(RNG_SEED)
        T = random_rigid(rng, 200)
        np.testing.assert_allclose(matrix_exp6(matrix_log6(T)), T, atol=1e-9)
        assert np.all(np.linalg.norm(matrix_log6(T)[:, :3], axis=1) <= np.pi + 1e-12)

    @pytest.mark.parametrize("theta", [0.0, 1e-14, 1e-10, 1e-7, 1e-4, 0.999e-3, 1.001e-3, 0.01])
    def test_near_zero(self, theta):
        S = twist_from_axis([2, -1, 2], [40, 50, -60])
        np.testing.assert_allclose(matrix_log6(matrix_exp6(S, theta)), S * theta, atol=1e-9)

    @pytest.mark.parametrize("gap", [0.0, 1e-12, 1e-9, 1e-6, 1e-3])
    def test_near_pi(self, gap):
        # at θ = π exactly, ±ω both work: exp(log(T)) is the test there, log(exp) below it
        S = twist_from_axis([1, 2, -2], [15, -25, 35])
        T = matrix_exp6(S, np.pi - gap)
        np.testing.assert_allclose(matrix_exp6(matrix_log6(T)), T, atol=1e-8)
        if gap >= 1e-6:
            np.testing.assert_allclose(matrix_log6(T), S * (np.pi - gap), atol=1e-6)

    def test_half_turns_about_the_coordinate_axes(self):
        for axis in np.eye(3):
            T = matrix_exp6(twist_from_axis(axis, [10, 20, 30]), np.pi)
            np.testing.assert_allclose(matrix_exp6(matrix_log6(T)), T, atol=1e-9)

    def test_pure_translation(self):
        np.testing.assert_allclose(matrix_log6(translate(5, -6, 7)), [0, 0, 0, 5, -6, 7], atol=0)

    def test_symbolic_regular_case(self):
        T = matrix_exp6([0, 0, 1, 0, -100, 0], sympy.Rational(1, 2))
        V = matrix_log6(T)
        np.testing.assert_allclose(np.array(V.evalf(), dtype=float).ravel(), [0, 0, 0.5, 0, -50, 0], atol=1e-12)

    @pytest.mark.parametrize("T, error, words", [
        (np.diag([1.0, 1.0, 1.0, 2.0]), ValueError, "bottom row"),
        (np.diag([1.0, 1.0, -1.0, 1.0]), ValueError, "reflection"),
        (np.eye(4) * 2, ValueError, "not a rotation"),
        (np.full((4, 4), np.nan), ValueError, "finite"),
        (np.eye(3), ValueError, r"shape \(4, 4\)"),
        (np.zeros(6), ValueError, "matrix_exp6"),
        ("T", TypeError, "rigid transform"),
    ])
    def test_bad_transforms(self, T, error, words):
        with pytest.raises(error, match=words):
            matrix_log6(T)


# ----------------------------------------------------------------------------- the adjoint


class TestAdjoint:
    def test_defining_identity(self):
        # [Ad_T V] = T [V] T⁻¹ (Lynch & Park Definition 3.20)
        rng = np.random.default_rng(RNG_SEED)
        T, V = random_rigid(rng, 20), rng.normal(size=(20, 6))
        AdV = np.einsum("nij,nj->ni", adjoint(T), V)
        np.testing.assert_allclose(se3_hat(AdV), T @ se3_hat(V) @ invert_transform(T), atol=1e-9)

    def test_inverse_and_product(self):
        rng = np.random.default_rng(RNG_SEED)
        T1, T2 = random_rigid(rng, 10), random_rigid(rng, 10)
        np.testing.assert_allclose(adjoint(T1) @ adjoint(invert_transform(T1)), np.broadcast_to(np.eye(6), (10, 6, 6)),
                                   atol=1e-9)
        np.testing.assert_allclose(adjoint(T1 @ T2), adjoint(T1) @ adjoint(T2), atol=1e-8)

    def test_moves_a_screw_axis(self):
        # a z axis through the origin of {b}, with {b} at (100, 0, 0) in {s}: the z axis through (100, 0, 0)
        np.testing.assert_allclose(adjoint(translate(100, 0, 0)) @ twist_from_axis([0, 0, 1]),
                                   twist_from_axis([0, 0, 1], [100, 0, 0]), atol=1e-12)

    def test_symbols(self):
        a = sympy.Symbol("a")
        T = sympy.Matrix([[1, 0, 0, a], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
        assert adjoint(T) * sympy.Matrix([0, 0, 1, 0, 0, 0]) == sympy.Matrix([0, 0, 1, 0, -a, 0])

    def test_refuses_what_is_not_rigid(self):
        with pytest.raises(ValueError, match="not a rotation"):
            adjoint(np.diag([2.0, 1.0, 1.0, 1.0]))


# ----------------------------------------------------------------------------- FK by the product of exponentials

# Lynch & Park §4.1.3, the UR5 6R arm, retyped with its printed numbers (mm): W1 = 109, W2 = 82, L1 = 425,
# L2 = 392, H1 = 89, H2 = 95; its M and space-frame screw axes S1..S6 as printed, and its worked example:
# θ2 = −π/2, θ5 = π/2, the other joints 0, gives T = [[0, −1, 0, 0.095], [1, 0, 0, 0.109], [0, 0, 1, 0.988]] (m).
W1, W2, L1, L2, H1, H2 = 109.0, 82.0, 425.0, 392.0, 89.0, 95.0
LP_UR5_M = np.array([[-1, 0, 0, L1 + L2], [0, 0, 1, W1 + W2], [0, 1, 0, H1 - H2], [0, 0, 0, 1]])
LP_UR5_S = np.array([[0, 0, 1, 0, 0, 0], [0, 1, 0, -H1, 0, 0], [0, 1, 0, -H1, 0, L1], [0, 1, 0, -H1, 0, L1 + L2],
                     [0, 0, -1, -W1, L1 + L2, 0], [0, 1, 0, H2 - H1, 0, L1 + L2]])
LP_UR5_EXAMPLE_Q = [0, -np.pi / 2, 0, 0, np.pi / 2, 0]
LP_UR5_EXAMPLE_T = np.array([[0, -1, 0, 95.0], [1, 0, 0, 109.0], [0, 0, 1, 988.0], [0, 0, 0, 1]])

# Lynch & Park §4.1.3's 3R spatial chain with L1 = L2 = 1 (their space-form example)
LP_3R_M = np.array([[0, 0, 1, 1], [0, 1, 0, 0], [-1, 0, 0, -1], [0, 0, 0, 1.0]])
LP_3R_S = np.array([[0, 0, 1, 0, 0, 0], [0, -1, 0, 0, 0, -1], [1, 0, 0, 0, -1, 0.0]])


class TestBookExamples:
    def test_ur5_worked_example(self):
        np.testing.assert_allclose(fk_space(LP_UR5_M, LP_UR5_S, LP_UR5_EXAMPLE_Q), LP_UR5_EXAMPLE_T, atol=1e-9)
        B = body_from_space(LP_UR5_M, LP_UR5_S)
        np.testing.assert_allclose(fk_body(LP_UR5_M, B, LP_UR5_EXAMPLE_Q), LP_UR5_EXAMPLE_T, atol=1e-9)

    def test_ur5_screws_from_its_axes(self):
        # the printed S_i are (ω_i, −ω_i × q_i) for the axes and points the book's figure shows
        axes = [(0, 0, 1), (0, 1, 0), (0, 1, 0), (0, 1, 0), (0, 0, -1), (0, 1, 0)]
        points = [(0, 0, 0), (0, 0, H1), (L1, 0, H1), (L1 + L2, 0, H1), (L1 + L2, W1, 0), (L1 + L2, 0, H1 - H2)]
        np.testing.assert_allclose(twist_from_axis(np.array(axes, float), np.array(points, float)), LP_UR5_S,
                                   atol=1e-12)

    def test_3r_chain_by_hand(self):
        # θ1 = π/2 turns the tool (1, 0, −1) about z to (0, 1, −1); θ3 turns it about the x axis through
        # (0, 0, −1), on which the tool sits: its origin stays, its frame turns about x
        np.testing.assert_allclose(fk_space(LP_3R_M, LP_3R_S, [np.pi / 2, 0, 0])[:3, 3], [0, 1, -1], atol=1e-12)
        T = fk_space(LP_3R_M, LP_3R_S, [0, 0, np.pi / 2])
        np.testing.assert_allclose(T, translate(0, 0, -1) @ rot_x(np.pi / 2) @ translate(0, 0, 1) @ LP_3R_M,
                                   atol=1e-12)

    def test_3r_symbolic(self):
        t = sympy.symbols("t1:4")
        T = fk_space(LP_3R_M.astype(int).tolist(), LP_3R_S.astype(int).tolist(), list(t))
        assert sympy.simplify(T[0, 3] - (sympy.sin(t[1]) + 1) * sympy.cos(t[0])) == 0
        q = [0.3, -0.4, 0.9]
        np.testing.assert_allclose(np.array(T.subs(dict(zip(t, q))), dtype=float), fk_space(LP_3R_M, LP_3R_S, q),
                                   atol=1e-12)


def _tree_from_rows(name, rows):
    """A kinelib tree whose joints J1..Jn carry chain_fk's rows; the last row is a fixed tip."""
    tree = KinematicTree(name)
    tree.add_frame("base")
    parent = "base"
    for i, (d, theta, r, alpha) in enumerate(rows[:-1], start=1):
        tree.add_frame(f"J{i}", parent, "revolute", d=d, theta=theta, r=r, alpha=alpha)
        parent = f"J{i}"
    d, theta, r, alpha = rows[-1]
    tree.add_frame("tool", parent, d=d, theta=theta, r=r, alpha=alpha)
    return tree


def _random_q(rng, tree, n):
    out = {}
    for joint in tree.joints:
        if tree[joint].kind not in ("revolute", "prismatic"):  # Cozmo's world pose: not on any arm's chain
            continue
        lo, hi = tree[joint].limits or (-np.pi, np.pi)
        if tree[joint].continuous:
            lo, hi = -10.0, 10.0
        out[joint] = rng.uniform(lo, hi, n)
    return out


class TestAgainstDHAndTrees:
    @pytest.mark.parametrize("table", [PUMA560_STANDARD_DH, UR5_STANDARD_DH], ids=["puma560", "ur5"])
    def test_published_tables(self, table):
        rng = np.random.default_rng(RNG_SEED)
        rows = standard_to_tree(table)
        M, S = screws_from_dh(rows)
        q = rng.uniform(-np.pi, np.pi, (40, 6))
        Q = [*q.T, np.zeros(40)]
        np.testing.assert_allclose(fk_space(M, S, Q), chain_fk(rows, Q), atol=1e-9)
        tree = _tree_from_rows("arm", rows)
        M2, S2, joints = screws_from_tree(tree, "tool")
        assert joints == [f"J{i}" for i in range(1, 7)]
        np.testing.assert_allclose(M2, M, atol=1e-12)
        np.testing.assert_allclose(S2, S[:6], atol=1e-12)
        np.testing.assert_allclose(fk_space(M2, S2, q), tree.to_base("tool", {f"J{i}": q[:, i - 1] for i in range(1, 7)}),
                                   atol=1e-9)
        np.testing.assert_allclose(fk_body(M2, body_from_space(M2, S2), q), fk_space(M2, S2, q), atol=1e-9)

    @pytest.mark.parametrize("frame", ["GripperFrame", "LeftFingerFrame", "RightFingerFrame", "CameraFrame",
                                       "WHEEL:L", "ARM:elbow"])
    def test_calliope(self, frame):
        rng = np.random.default_rng(RNG_SEED)
        robot = calliope()
        q = _random_q(rng, robot, 30)
        M, S, joints = screws_from_tree(robot, frame)
        values = [q[name] for name in joints]
        expected = robot.to_base(frame, q)
        np.testing.assert_allclose(fk_space(M, S, values), expected, atol=1e-9)
        np.testing.assert_allclose(fk_body(M, body_from_space(M, S), values), expected, atol=1e-9)

    def test_calliope_arm_joints_and_offset(self):
        # the arm's base joint has qOffset 50.613°: it is in M (q = 0 includes it), not in the screws
        M, S, joints = screws_from_tree(calliope(), "GripperFrame")
        assert joints == ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]
        np.testing.assert_allclose(M, calliope().to_base("GripperFrame"), atol=1e-12)
        np.testing.assert_allclose(S[0], [0, 0, 1, *np.cross(calliope().to_base("ARM:base")[:3, 3], [0, 0, 1])],
                                   atol=1e-9)

    def test_a_follower_takes_its_leaders_value_times_its_gain(self):
        robot = cozmo()
        M, S, joints = screws_from_tree(robot, "lift_attach")
        assert joints == ["shoulder", "shoulder"]
        for a in np.linspace(*robot["shoulder"].limits, 7):
            np.testing.assert_allclose(fk_space(M, S, [a, a]), robot.to_base("lift_attach", {"shoulder": a}),
                                       atol=1e-9)

    def test_prismatic_joints(self):
        tree = KinematicTree("slider")
        tree.add_frame("base")
        tree.add_frame("turn", "base", "revolute", d=50, alpha=np.pi / 2)
        tree.add_frame("slide", "turn", "prismatic", r=20, alpha=-np.pi / 3)
        tree.add_frame("tip", "slide", r=5)
        M, S, joints = screws_from_tree(tree, "tip")
        np.testing.assert_allclose(S[1, :3], 0)
        rng = np.random.default_rng(RNG_SEED)
        q = {"turn": rng.uniform(-3, 3, 20), "slide": rng.uniform(-100, 100, 20)}
        np.testing.assert_allclose(fk_space(M, S, [q["turn"], q["slide"]]), tree.to_base("tip", q), atol=1e-9)

    def test_planar_joints_are_refused(self):
        with pytest.raises(ValueError, match="'world' is world.*revolute and prismatic"):
            screws_from_tree(cozmo(), "world")

    def test_no_joints(self):
        M, S, joints = screws_from_tree(calliope(), "axle")
        assert S.shape == (0, 6) and joints == []
        np.testing.assert_allclose(fk_space(M, S, []), calliope().to_base("axle"))

    def test_unknown_frame(self):
        with pytest.raises(KeyError, match="GripperFrame"):
            screws_from_tree(calliope(), "Gripperframe")


class TestProductOfExponentials:
    def test_space_and_body_forms_agree(self):
        rng = np.random.default_rng(RNG_SEED)
        for n in (1, 3, 7):
            M = random_rigid(rng)
            S = np.concatenate([random_screws(rng, n - 1), random_screws(rng, 1, revolute=False)])
            q = rng.uniform(-3, 3, (25, n))
            B = body_from_space(M, S)
            np.testing.assert_allclose(fk_body(M, B, q), fk_space(M, S, q), atol=1e-8)
            np.testing.assert_allclose(space_from_body(M, B), S, atol=1e-9)

    def test_the_forms_are_not_interchangeable(self):
        # the named mistake: space-frame axes in the body form give another robot
        assert not np.allclose(fk_body(LP_UR5_M, LP_UR5_S, LP_UR5_EXAMPLE_Q), LP_UR5_EXAMPLE_T, atol=1.0)

    def test_zero_configuration_is_M(self):
        np.testing.assert_allclose(fk_space(LP_UR5_M, LP_UR5_S, np.zeros(6)), LP_UR5_M, atol=0)
        np.testing.assert_allclose(fk_body(LP_UR5_M, LP_UR5_S, np.zeros(6)), LP_UR5_M, atol=0)

    def test_batch_forms(self):
        rng = np.random.default_rng(RNG_SEED)
        q = rng.uniform(-3, 3, (9, 6))
        stack = fk_space(LP_UR5_M, LP_UR5_S, q)
        assert stack.shape == (9, 4, 4)
        np.testing.assert_allclose(stack, fk_space(LP_UR5_M, LP_UR5_S, list(q.T)), atol=0)
        np.testing.assert_allclose(stack[4], fk_space(LP_UR5_M, LP_UR5_S, q[4]), atol=1e-12)
        mixed = fk_space(LP_UR5_M, LP_UR5_S, [q[:, 0], 0.3, 0, 0, q[:, 4], 1.0])
        np.testing.assert_allclose(mixed[2], fk_space(LP_UR5_M, LP_UR5_S, [q[2, 0], 0.3, 0, 0, q[2, 4], 1.0]),
                                   atol=1e-12)

    def test_symbolic_matches_dh(self):
        t1, t2 = sympy.symbols("t1 t2")
        rows = [(0, 0, 0, 0), (0, 0, 10, 0), (0, 0, 5, 0)]
        M, S = screws_from_dh(rows)
        T = fk_space(M, S, [t1, t2, 0])
        assert sympy.simplify(T - chain_fk(rows, [t1, t2, 0])) == sympy.zeros(4, 4)
        assert sympy.simplify(fk_body(M, body_from_space(M, S), [t1, t2, 0]) - T) == sympy.zeros(4, 4)

    @pytest.mark.parametrize("M, S, q, error, words", [
        (LP_3R_M, LP_3R_S, [0, 0], ValueError, "3 screws, 2 values"),
        (LP_3R_M, LP_3R_S.T, [0, 0, 0], ValueError, "Slist.T"),
        (LP_3R_M, LP_3R_S[0], [0], ValueError, "for one joint, pass"),
        (LP_3R_M, LP_3R_S, {"a": 1}, TypeError, "not a dict"),
        (LP_3R_M, LP_3R_S, [0, np.nan, 0], ValueError, r"q\[1\] must be finite"),
        (LP_3R_M, LP_3R_S, [np.zeros(3), np.zeros(4), 0], ValueError, "disagree"),
        (LP_3R_M, LP_3R_S, np.zeros((5, 2)), ValueError, "columns"),
        (np.eye(3), LP_3R_S, [0, 0, 0], ValueError, "M must have shape"),
        (np.stack([LP_3R_M] * 2), LP_3R_S, [0, 0, 0], ValueError, "one \\(4, 4\\) home"),
        (LP_3R_M * 2, LP_3R_S, [0, 0, 0], ValueError, "rotation block of M"),
    ])
    def test_bad_input(self, M, S, q, error, words):
        with pytest.raises(error, match=words):
            fk_space(M, S, q)

    def test_screws_from_dh_refuses_bad_rows(self):
        with pytest.raises(ValueError, match="DH row 1"):
            screws_from_dh([(0, 0, 0, 0), (1, 2, 3)])
        with pytest.raises(TypeError, match="twist_from_axis"):
            screws_from_dh([(sympy.Symbol("d"), 0, 0, 0)])


# ----------------------------------------------------------------------------- the space and body Jacobians


class TestJacobians:
    def test_space_jacobian_is_the_derivative_of_fk(self):
        # V_s = (dT/dθᵢ) T⁻¹ by central differences of fk_space (Lynch & Park eq. (5.4))
        rng = np.random.default_rng(RNG_SEED)
        M, S = random_rigid(rng), np.concatenate([random_screws(rng, 4), random_screws(rng, 1, revolute=False)])
        for _ in range(5):
            q = rng.uniform(-3, 3, 5)
            J = jacobian_space(S, q)
            T_inv = invert_transform(fk_space(M, S, q))
            for i in range(5):
                h = np.zeros(5)
                h[i] = 1e-6
                dT = (fk_space(M, S, q + h) - fk_space(M, S, q - h)) / 2e-6
                np.testing.assert_allclose(se3_vee(dT @ T_inv), J[:, i], atol=1e-5)

    def test_body_jacobian_is_the_space_one_in_the_tool_frame(self):
        rng = np.random.default_rng(RNG_SEED)
        q = rng.uniform(-3, 3, (10, 6))
        B = body_from_space(LP_UR5_M, LP_UR5_S)
        T = fk_space(LP_UR5_M, LP_UR5_S, q)
        np.testing.assert_allclose(jacobian_body(B, q), adjoint(invert_transform(T)) @ jacobian_space(LP_UR5_S, q),
                                   atol=1e-9)

    @pytest.mark.parametrize("robot, frame", [(calliope, "GripperFrame"), (calliope, "LeftFingerFrame"),
                                              (cozmo, "lift_attach")])
    def test_agrees_with_kinelibs_geometric_jacobian(self, robot, frame):
        # kinelib.ik.jacobian is the same motion at the tool's origin p, rows (v, ω): v_p = v_s + ω × p
        tree = robot()
        M, S, joints = screws_from_tree(tree, frame)
        rng = np.random.default_rng(RNG_SEED)
        q = _random_q(rng, tree, 8)
        Js = jacobian_space(S, [q[name] for name in joints])
        p = fk_space(M, S, [q[name] for name in joints])[:, :3, 3]
        w, v = Js[:, :3], Js[:, 3:]
        geometric = np.concatenate([v + np.cross(w, p[:, :, None], axis=1), w], axis=1)
        expected = jacobian(tree, frame, q)
        leaders = list(dict.fromkeys(joints))   # a follower's column is summed into its leader's
        summed = np.stack([geometric[:, :, [k for k, name in enumerate(joints) if name == leader]].sum(-1)
                           for leader in leaders], -1)
        order = [leaders.index(name) for name in chain_joints(tree, frame)]
        np.testing.assert_allclose(summed[:, :, order], expected, atol=1e-9)
        assert len(leaders) == len(order)

    def test_single_batch_and_symbols(self):
        q = np.random.default_rng(RNG_SEED).uniform(-3, 3, (4, 6))
        stack = jacobian_space(LP_UR5_S, q)
        assert stack.shape == (4, 6, 6)
        np.testing.assert_allclose(stack[2], jacobian_space(LP_UR5_S, q[2]), atol=1e-12)
        t = sympy.symbols("t1:4")
        Js = jacobian_space(LP_3R_S.astype(int).tolist(), list(t))
        values = dict(zip(t, [0.2, -0.5, 1.1]))
        np.testing.assert_allclose(np.array(Js.subs(values), dtype=float), jacobian_space(LP_3R_S, [0.2, -0.5, 1.1]),
                                   atol=1e-12)
        Jb = jacobian_body(body_from_space(LP_3R_M, LP_3R_S).astype(int).tolist(), list(t))
        np.testing.assert_allclose(np.array(Jb.subs(values), dtype=float),
                                   jacobian_body(body_from_space(LP_3R_M, LP_3R_S), [0.2, -0.5, 1.1]), atol=1e-12)

    def test_bad_input(self):
        with pytest.raises(ValueError, match="3 screws, 2 values"):
            jacobian_space(LP_3R_S, [0, 0])
        with pytest.raises(ValueError, match="Slist.T"):
            jacobian_body(LP_3R_S.T, [0, 0, 0])
