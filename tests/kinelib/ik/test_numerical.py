"""Numerical IK: the Jacobian against finite differences, solve() judged by FK and by the analytic truth."""

import math

import numpy as np
import pytest

from kinelib import KinematicTree, ik
from kinelib.robots import calliope, cozmo, planar_arm

ARM = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]


@pytest.fixture(scope="module")
def robot():
    return calliope()


def random_q(tree, names, n, rng):
    return {j: rng.uniform(*tree[j].limits, n) for j in names}


def inside(tree, q):
    return all(np.all((np.asarray(v) >= tree[j].limits[0]) & (np.asarray(v) <= tree[j].limits[1]))
               for j, v in q.items() if tree[j].limits)


@pytest.mark.parametrize("which", ["calliope", "cozmo", "planar"])
def test_jacobian_matches_finite_differences(which):
    rng = np.random.default_rng(1)
    tree, frame = {"calliope": (calliope(), "GripperFrame"), "cozmo": (cozmo(), "lift_attach"),
                   "planar": (planar_arm([3, 2, 1]), "J3")}[which]
    joints = ik.chain_joints(tree, frame)
    q = {j: rng.uniform(-0.5, 0.5, 50) for j in joints}
    if which == "cozmo":
        q = {"shoulder": rng.uniform(-0.19, 0.79, 50)}
    J = ik.jacobian(tree, frame, q)
    assert J.shape == (50, 6, len(joints))
    h = 1e-6
    for i, j in enumerate(joints):
        qp = dict(q, **{j: q[j] + h})
        qm = dict(q, **{j: q[j] - h})
        Tp = tree.transform(frame, tree.root, qp, limits="ignore")
        Tm = tree.transform(frame, tree.root, qm, limits="ignore")
        dp = (Tp[:, :3, 3] - Tm[:, :3, 3]) / (2 * h)
        assert np.allclose(J[:, :3, i], dp, atol=1e-5)
        dR = (Tp[:, :3, :3] - Tm[:, :3, :3]) / (2 * h) @ np.swapaxes(Tp[:, :3, :3], 1, 2)
        omega = np.stack([dR[:, 2, 1], dR[:, 0, 2], dR[:, 1, 0]], axis=1)
        assert np.allclose(J[:, 3:, i], omega, atol=1e-5)
    single = ik.jacobian(tree, frame, {j: float(v[0]) for j, v in q.items()})
    assert single.shape == (6, len(joints)) and np.allclose(single, J[0])


def slide_turn():
    """base -> S (slides along z) -> J (turns, tilted) -> tip: a prismatic joint on the path."""
    t = KinematicTree("slide-turn")
    t.add_frame("base")
    t.add_frame("S", "base", "prismatic", r=20, limits=(0.0, 50.0))
    t.add_frame("J", "S", "revolute", d=10, alpha=math.pi / 3, limits=(-2.0, 2.0))
    t.add_frame("tip", "J", r=30)
    return t


@pytest.mark.parametrize("which", ["calliope", "calliope, shoulder held", "cozmo lift (a follower)", "slide-turn"])
def test_one_configuration_jacobian_is_the_batch_ones(which):
    """ik.jacobian of numbers (the solver's one-configuration path) against the same q as a batch of one."""
    tree, frame, joints, held = {
        "calliope": (calliope(), "GripperFrame", None, {}),
        "calliope, shoulder held": (calliope(), "GripperFrame", ["ARM:base", "ARM:elbow", "ARM:wrist"],
                                    {"ARM:shoulder": 0.7, "NECK:pan": 0.2}),
        "cozmo lift (a follower)": (cozmo(), "lift_attach", None, {"head": 0.3}),
        "slide-turn": (slide_turn(), "tip", None, {}),
    }[which]
    names = joints or ik.chain_joints(tree, frame)
    rng = np.random.default_rng(8)
    for _ in range(10):
        q = {**held, **{j: float(rng.uniform(*tree[j].limits)) for j in names}}
        one = ik.jacobian(tree, frame, q, joints=joints)
        batch = ik.jacobian(tree, frame, {j: np.array([v]) for j, v in q.items()}, joints=joints)
        assert one.shape == (6, len(names)) and batch.shape == (1, 6, len(names))
        # the same products in another order: round-off of ~1e-13 on entries of at most ~1e3 mm
        assert np.allclose(one, batch[0], atol=1e-9, rtol=0)


def test_calliope_position_batch(robot):
    rng = np.random.default_rng(2)
    q = random_q(robot, ARM, 400, rng)
    targets = robot.position("GripperFrame", q)
    r = ik.solve(robot, "GripperFrame", targets)
    assert r.success.mean() >= 0.99
    reached = robot.position("GripperFrame", r.q, limits="raise")  # raises if a limit is broken
    err = np.linalg.norm(reached - targets, axis=1)
    assert np.all(err[r.success] <= 1e-6)
    assert np.allclose(err, r.residual, atol=1e-9)
    assert np.all(np.isfinite(r.residual)) and inside(robot, {j: r.q[j] for j in ARM})


def test_calliope_position_with_analytic_seed(robot):
    rng = np.random.default_rng(3)
    targets = robot.position("GripperFrame", random_q(robot, ARM, 1000, rng))
    seed = ik.calliope_arm(targets)
    r = ik.solve(robot, "GripperFrame", targets, q0={j: seed.q[j] for j in ARM})
    assert r.success.mean() >= 0.999
    assert inside(robot, {j: r.q[j] for j in ARM})


def test_calliope_pose_targets(robot):
    rng = np.random.default_rng(4)
    q = random_q(robot, ARM, 100, rng)
    poses = robot.transform("GripperFrame", "BaseFrame", q)
    r = ik.solve(robot, "GripperFrame", poses)
    assert r.success.mean() >= 0.95
    T = robot.transform("GripperFrame", "BaseFrame", r.q)
    ok = r.success
    assert np.max(np.linalg.norm(T[ok, :3, 3] - poses[ok, :3, 3], axis=1)) <= 1e-6
    assert np.max(np.abs(T[ok, :3, :3] - poses[ok, :3, :3])) <= 1e-5
    assert r.orientation_residual.shape == (100,)


def test_single_target_result_and_q0_passthrough(robot):
    target = robot.position("GripperFrame", {"ARM:shoulder": 0.4, "ARM:elbow": -0.7})
    r = ik.solve(robot, "GripperFrame", target, q0={"NECK:pan": 0.3})
    assert r.success and isinstance(r.residual, float) and r.iterations >= 0
    assert r.q["NECK:pan"] == 0.3 and len(r) == 1 and len(r[0]) == 5
    assert np.linalg.norm(robot.position("GripperFrame", r.q) - target) <= 1e-6


@pytest.mark.parametrize("method", ["lm", "dls", "gd"])
def test_methods_agree_with_the_analytic_solver(method):
    rng = np.random.default_rng(6)
    arm = planar_arm([1.0, 0.8])
    t = rng.uniform(-2, 2, (40, 2))
    targets = np.column_stack([t, np.zeros(40)])
    r = ik.solve(arm, "J2", targets, method=method, tol=1e-6, restarts=5)
    exact = ik.two_link(t[:, 0], t[:, 1], 1.0, 0.8)
    # reachable exactly where the analytic solver says so, and the closest point otherwise
    assert np.array_equal(r.success, exact.success)
    assert np.all(r.residual >= exact.residual - 1e-9)
    assert np.all(np.abs(np.asarray([r.q["J0"], r.q["J1"]])) <= math.pi)
    if method == "lm":  # the teaching methods are not asked to settle on the closest point
        assert np.allclose(r.residual, exact.residual, atol=1e-4)


def test_unreachable_gives_closest_within_limits_against_analytic_truth():
    rng = np.random.default_rng(7)
    lim = [(0.0, math.pi / 2), (-math.pi / 2, math.pi / 2)]
    arm = planar_arm([1.0, 1.0], limits=lim)
    t = rng.uniform(-2.5, 2.5, (200, 2))
    r = ik.solve(arm, "J2", np.column_stack([t, np.zeros(200)]), restarts=10)
    truth = ik.two_link(t[:, 0], t[:, 1], 1.0, 1.0, limits=lim)
    assert np.array_equal(r.success, truth.success)
    assert np.all(r.residual >= truth.residual - 1e-9)  # the analytic closest is provably best
    # an out-of-reach target converges only linearly (a large-residual problem): close, not exact
    assert np.allclose(r.residual, truth.residual, atol=1e-3)
    assert inside(arm, r.q)
    assert all(reason for reason in r.reason[~r.success])
    one = ik.solve(arm, "J2", [3.0, 0.0, 0.0])
    assert one == [] and not one.success and one.reason and one.residual == pytest.approx(1.0, abs=1e-6)


def test_cozmo_follower_joint(robot):
    tree = cozmo()
    target = tree.position("lift_attach", {"shoulder": 0.5})
    r = ik.solve(tree, "lift_attach", target)
    assert r.success and abs(r.q["shoulder"] - 0.5) < 1e-6
    assert ik.chain_joints(tree, "lift_attach") == ["shoulder"]


@pytest.mark.parametrize("call, err", [
    (lambda t: ik.solve(t, "Gripper", [0, 0, 0]), KeyError),
    (lambda t: ik.solve(t, "GripperFrame", [0, 0]), ValueError),
    (lambda t: ik.solve(t, "GripperFrame", np.zeros((5, 2))), ValueError),
    (lambda t: ik.solve(t, "GripperFrame", np.zeros((2, 3, 3))), ValueError),
    (lambda t: ik.solve(t, "GripperFrame", [0, 0, np.nan]), ValueError),
    (lambda t: ik.solve(t, "GripperFrame", [0, 0, 0], method="newton"), ValueError),
    (lambda t: ik.solve(t, "GripperFrame", [0, 0, 0], q0={"ARM:nope": 1.0}), KeyError),
    (lambda t: ik.solve(t, "GripperFrame", [0, 0, 0], q0=[0, 0]), TypeError),
    (lambda t: ik.solve(t, "GripperFrame", [0, 0, 0], joints=["NECK:pan"]), ValueError),
    (lambda t: ik.solve(t, "BaseFrame", [0, 0, 0]), ValueError),
    (lambda t: ik.solve(t, "GripperFrame", np.zeros((4, 3)), q0={"ARM:base": np.zeros(3)}), ValueError),
    (lambda t: ik.jacobian(t, "nowhere", {}), KeyError),
])
def test_error_paths(robot, call, err):
    with pytest.raises(err):
        call(robot)


def test_undamped_dls_at_a_singular_start_takes_a_pseudo_inverse_step():
    """damping=0 from the straight arm (JᵀJ singular) must not raise; it still converges."""
    arm = planar_arm([100, 60])
    r = ik.solve(arm, "J2", [80, 90, 0], method="dls", damping=0)
    assert r.success and r.residual < 1e-6
    assert np.allclose(arm.position("J2", r.q), [80, 90, 0], atol=1e-6)


def test_default_start_is_in_limits_deterministic_and_near_the_target(robot):
    """Without q0 each target starts from the nearest table sample: inside the limits, the same every call."""
    from kinelib.ik import numerical

    rng = np.random.default_rng(8)
    targets = robot.position("GripperFrame", random_q(robot, ARM, 300, rng))
    chain = numerical.Chain(robot, "GripperFrame")
    problem = numerical._Problem(chain, "position", targets, {}, 1.0)
    starts = [numerical._SampleTable(problem, np.random.default_rng(0)).starts(problem, 0, 1) for _ in range(2)]
    assert np.array_equal(starts[0], starts[1])
    assert np.all((starts[0] >= chain.lower) & (starts[0] <= chain.upper))
    table = numerical._SampleTable(problem, np.random.default_rng(0))
    reached = robot.position("GripperFrame", dict(zip(ARM, starts[0].T)))
    every = robot.position("GripperFrame", dict(zip(ARM, table.q.T)))  # (SAMPLES, 3)
    nearest = np.linalg.norm(targets[:, None] - every[None], axis=2).min(axis=1)
    assert np.allclose(np.linalg.norm(reached - targets, axis=1), nearest)
    ranked = table.starts(problem, 1, 3).reshape(300, 3, 5)  # the next-nearest, for restarts
    d = np.linalg.norm(robot.position("GripperFrame", dict(zip(ARM, ranked.reshape(-1, 5).T))).reshape(300, 3, 3)
                       - targets[:, None], axis=2)
    assert np.all(np.diff(d, axis=1) >= -1e-9) and np.all(d[:, 0] >= nearest - 1e-9)
    a, b = ik.solve(robot, "GripperFrame", targets), ik.solve(robot, "GripperFrame", targets)
    assert all(np.array_equal(a.q[j], b.q[j]) for j in ARM) and np.array_equal(a.iterations, b.iterations)


def test_batch_and_loop_of_single_solves_agree(robot):
    rng = np.random.default_rng(9)
    targets = robot.position("GripperFrame", random_q(robot, ARM, 40, rng))
    targets = np.vstack([targets, [[2000.0, 0.0, 0.0], [0.0, 0.0, -900.0]]])  # two out of reach
    batch = ik.solve(robot, "GripperFrame", targets)
    singles = [ik.solve(robot, "GripperFrame", t) for t in targets]
    assert np.array_equal(batch.success, [s.success for s in singles])
    assert batch.success[:40].all() and not batch.success[40:].any()
    assert np.allclose(batch.residual[40:], [s.residual for s in singles[40:]], atol=1e-6)
    for s in singles:
        assert inside(robot, {j: s.q[j] for j in ARM})


def test_q0_is_honoured_and_restarts_stay_random(robot):
    """A given q0 is the first start (a target reached from it takes the steps it did before)."""
    target = robot.position("GripperFrame", {"ARM:shoulder": 0.4, "ARM:elbow": -0.7})
    q0 = {"ARM:shoulder": 0.3, "ARM:elbow": -0.6}
    with_restarts = ik.solve(robot, "GripperFrame", target, q0=q0)
    without = ik.solve(robot, "GripperFrame", target, q0=q0, restarts=0)
    assert with_restarts.success and without.success and with_restarts.iterations == without.iterations
    assert all(with_restarts.q[j] == without.q[j] for j in ARM)


@pytest.mark.parametrize("method", ["lm", "dls", "gd"])
def test_default_start_with_every_method(robot, method):
    rng = np.random.default_rng(10)
    targets = robot.position("GripperFrame", random_q(robot, ARM, 30, rng))
    r = ik.solve(robot, "GripperFrame", targets, method=method, restarts=5)
    assert r.success.mean() >= 0.9 and inside(robot, {j: r.q[j] for j in ARM})


def test_rotation_error_of_one_pair_is_one_vector_and_inverts_a_rotation():
    from kinelib import rot_x, rot_z

    R0 = rot_x(0.3)[:3, :3]
    R1 = (rot_z(0.4) @ rot_x(0.3))[:3, :3]   # R1 = exp(0.4 ẑ) R0
    omega = ik.rotation_error(R1, R0)
    assert omega.shape == (3,) and np.allclose(omega, [0, 0, 0.4])
    assert np.allclose(ik.rotation_error(R1[None], R0[None])[0], omega)
