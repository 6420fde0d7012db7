"""One target per solve() call: the one-configuration path (numerical._run_one, the step rule run on
numbers) against the batch path, forward kinematics and finite differences; the caches that make a call cheap."""

import inspect
import math

import numpy as np
import pytest

from kinelib import KinematicTree, ik
from kinelib.ik import numerical
from kinelib.robots import calliope, cozmo, planar_arm

ARM = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]


@pytest.fixture(scope="module")
def robot():
    return calliope()


def slider_arm():
    """base -> J0 (turns) -> S1 (slides along its z, tilted off J0's axis) -> J2 (turns) -> tip: every kind."""
    t = KinematicTree("turn-slide-turn")
    t.add_frame("base")
    t.add_frame("J0", "base", "revolute", d=50, limits=(-2.0, 2.0))
    t.add_frame("S1", "J0", "prismatic", r=30, alpha=math.pi / 2, limits=(0.0, 80.0))
    t.add_frame("J2", "S1", "revolute", d=20, alpha=-math.pi / 2, limits=(-2.5, 2.5))
    t.add_frame("tip", "J2", r=40)
    return t


def random_q(tree, names, n, rng):
    return {j: rng.uniform(*tree[j].limits, n) for j in names}


def inside(tree, q):
    return all(tree[j].limits[0] <= v <= tree[j].limits[1] for j, v in q.items() if tree[j].limits)


CASES = {"calliope": (calliope, "GripperFrame"), "cozmo lift (a follower)": (cozmo, "lift_attach"),
         "turn-slide-turn": (slider_arm, "tip")}


@pytest.mark.parametrize("which", CASES)
def test_chain_at_is_the_trees_fk_and_its_jacobian(which):
    """Chain.at for one configuration: the tree's own transform, and finite differences of it."""
    make, frame = CASES[which]
    tree = make()
    chain = numerical.Chain(tree, frame)
    assert chain.one_ready
    rng = np.random.default_rng(11)
    offsets = chain.motion_offsets({})
    h = 1e-6
    for _ in range(20):
        q = np.array([rng.uniform(*tree[j].limits) for j in chain.joints])
        named = dict(zip(chain.joints, q))
        T, J = chain.at(q, offsets, 6)
        assert np.allclose(T, tree.transform(frame, tree.root, named, limits="ignore"), atol=1e-9)
        for i, j in enumerate(chain.joints):
            Tp = tree.transform(frame, tree.root, dict(named, **{j: q[i] + h}), limits="ignore")
            Tm = tree.transform(frame, tree.root, dict(named, **{j: q[i] - h}), limits="ignore")
            assert np.allclose(J[:3, i], (Tp[:3, 3] - Tm[:3, 3]) / (2 * h), atol=1e-5)
            dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ Tp[:3, :3].T
            assert np.allclose(J[3:, i], [dR[2, 1], dR[0, 2], dR[1, 0]], atol=1e-5)
        assert np.allclose(chain.at(q, offsets, 3)[1], J[:3])


def test_chain_at_holds_the_other_joints_at_q0(robot):
    """Joints off the solved list (here ARM:shoulder, held) move the frame as the tree says."""
    chain = numerical.Chain(robot, "GripperFrame", joints=["ARM:base", "ARM:elbow"])
    q = np.array([0.3, -0.4])
    T, _ = chain.at(q, chain.motion_offsets({"ARM:shoulder": 0.7}), 3)
    truth = robot.transform("GripperFrame", "BaseFrame", {"ARM:base": 0.3, "ARM:elbow": -0.4, "ARM:shoulder": 0.7})
    assert np.allclose(T, truth, atol=1e-9)


def problem_and_starts(tree, frame, targets, kind="position"):
    chain = numerical.Chain(tree, frame)
    problem = numerical._Problem(chain, kind, targets, {}, chain.reach)
    table = numerical._SampleTable(problem, np.random.default_rng(0))
    return problem, table.starts(problem, 0, 1)


@pytest.mark.parametrize("method", ["lm", "dls", "gd"])
@pytest.mark.parametrize("patience", [None, numerical.PATIENCE])
def test_one_target_rule_equals_the_batch_rule(robot, method, patience):
    """Seeded targets, each from its table start: _run_one ends where _run (a batch of one) does, step for step."""
    rng = np.random.default_rng(12)
    targets = robot.position("GripperFrame", random_q(robot, ARM, 30, rng))
    if method == "lm":  # out of reach, LM converges slowly and patience decides; the other rules are
        # not monotone there, and their 100 steps of wandering amplify round-off
        targets = np.vstack([targets, [[2000.0, 0.0, 0.0], [0.0, 0.0, -900.0], [100.0, 100.0, 800.0]]])
    problem, starts = problem_and_starts(robot, "GripperFrame", targets)
    settings = numerical._Settings(method, 200 if method == "gd" else 100, 1e-6, 1e-6, None)
    for i in range(len(targets)):
        one = problem.subset([i])
        a = numerical._run(one, starts[i:i + 1], settings, patience)
        b = numerical._run_one(one, starts[i:i + 1], settings, patience)
        assert np.allclose(b.pos, a.pos, atol=1e-9) and np.array_equal(b.stalled, a.stalled)
        if i < 30:
            assert np.allclose(b.q, a.q, atol=1e-9) and np.array_equal(b.iters, a.iters)
        else:  # stalled against the limits: when the last round-off-sized moves stop differs by a few steps
            assert np.allclose(b.q, a.q, atol=1e-6)


def test_a_change_to_the_damping_rule_reaches_both_paths(robot, monkeypatch):
    """The step rule is written once (numerical._advance): both paths step through it, and a changed
    damping rule (λ's growth and shrink factors) changes them alike."""
    rng = np.random.default_rng(18)
    reachable = robot.position("GripperFrame", random_q(robot, ARM, 12, rng))
    # out of reach, an attempt ends when λ has grown past its cap: how many steps that takes is GROW's doing
    targets = np.vstack([reachable, [[0.0, 0.0, -900.0]]])
    problem, starts = problem_and_starts(robot, "GripperFrame", targets)
    settings = numerical._Settings("lm", 100, 1e-6, 1e-6, None)
    steps = []
    advance = numerical._advance

    def counted(evaluate, live, *rest):
        steps.append("one" if live.rows is None else "batch")
        return advance(evaluate, live, *rest)

    def both(i):
        one = problem.subset([i])
        return (numerical._run(one, starts[i:i + 1], settings), numerical._run_one(one, starts[i:i + 1], settings))

    monkeypatch.setattr(numerical, "_advance", counted)
    default = both(len(reachable))
    assert set(steps) == {"one", "batch"}
    monkeypatch.setattr(numerical, "GROW", 2.0)
    monkeypatch.setattr(numerical, "SHRINK", 0.7)
    for i in range(len(reachable)):  # still one rule: the same end, step for step (1e-9 rad: round-off only)
        a, b = both(i)
        assert a.pos[0] <= 1e-6 and np.allclose(b.q, a.q, atol=1e-9) and np.array_equal(b.iters, a.iters)
    changed = both(len(reachable))
    assert all(c.iters[0] != d.iters[0] for c, d in zip(changed, default))  # both paths took the new rule


@pytest.mark.parametrize("which", CASES)
def test_one_target_rule_equals_the_batch_rule_for_poses(which):
    make, frame = CASES[which]
    tree = make()
    joints = numerical.Chain(tree, frame).joints
    rng = np.random.default_rng(13)
    poses = tree.transform(frame, tree.root, random_q(tree, joints, 15, rng))
    problem, starts = problem_and_starts(tree, frame, poses, "pose")
    settings = numerical._Settings("lm", 100, 1e-6, 1e-6, None)
    for i in range(len(poses)):
        one = problem.subset([i])
        a = numerical._run(one, starts[i:i + 1], settings, numerical.PATIENCE)
        b = numerical._run_one(one, starts[i:i + 1], settings, numerical.PATIENCE)
        assert np.allclose(b.q, a.q, atol=1e-9) and np.allclose(b.rot, a.rot, atol=1e-12)
        assert np.array_equal(b.iters, a.iters)


def test_single_solves_equal_the_batch_paths_answers(robot, monkeypatch):
    """solve(p) one call at a time against the same calls through the batch machinery (the old path)."""
    rng = np.random.default_rng(14)
    targets = np.vstack([robot.position("GripperFrame", random_q(robot, ARM, 60, rng)),
                         [[2000.0, 0.0, 0.0], [0.0, 0.0, -900.0]]])  # two out of reach
    new = [ik.solve(robot, "GripperFrame", p) for p in targets]
    monkeypatch.setattr(numerical._chain(robot, "GripperFrame"), "one_ready", False)
    old = [ik.solve(robot, "GripperFrame", p) for p in targets]
    restarted, attempts = 0, 1 + inspect.signature(ik.solve).parameters["restarts"].default
    for p, a, b in zip(targets, old, new):
        assert a.success == b.success and b.residual == pytest.approx(a.residual, abs=1e-9)
        assert all(abs(a.q[j] - b.q[j]) <= 1e-9 for j in ARM)
        if b.success:  # restarts one after another stop at the first success: never more steps than the batch took
            assert b.iterations <= a.iterations
            restarted += b.iterations < a.iterations
        else:  # both ran every attempt, then settled each to its end (_settle)
            # A settled attempt sits at a local minimum, where whether a step lowers |e|² is decided by
            # round-off (so is λ's climb to its cap, and a step under step_tol): another BLAS kernel moves
            # each attempt's last step by a few. Allow 5 steps for each attempt.
            assert abs(b.iterations - a.iterations) <= 5 * attempts
        assert inside(robot, b.q)
        reached = robot.position("GripperFrame", b.q, limits="raise")  # independent FK, limits enforced
        assert (np.linalg.norm(reached - p) <= 1e-6) == b.success
        assert np.linalg.norm(reached - p) == pytest.approx(b.residual, abs=1e-9)
    assert restarted >= 1  # the seeded set does exercise the restarts
    assert not new[-1].success and new[-1] == [] and new[-1].reason


def test_single_solve_with_q0_and_every_method_reaches_the_target():
    tree = slider_arm()
    rng = np.random.default_rng(15)
    for q in zip(*random_q(tree, ["J0", "S1", "J2"], 20, rng).values()):
        p = tree.position("tip", dict(zip(["J0", "S1", "J2"], q)))
        for method in ("lm", "dls", "gd"):
            r = ik.solve(tree, "tip", p, q0={"J0": 0.1, "S1": 10.0}, method=method)
            assert r.success and inside(tree, r.q)
            assert np.linalg.norm(tree.position("tip", r.q, limits="raise") - p) <= 1e-6


def test_single_solve_result_fields(robot):
    p = robot.position("GripperFrame", {"ARM:shoulder": 0.4, "ARM:elbow": -0.7})
    r = ik.solve(robot, "GripperFrame", p)
    assert r.joints == ARM and r[0] == tuple(r.q[j] for j in ARM)
    assert type(r.success) is bool and type(r.residual) is float and type(r.iterations) is int
    pose = ik.solve(robot, "GripperFrame", robot.transform("GripperFrame", "BaseFrame", {"ARM:elbow": 0.5}))
    assert pose.success and type(pose.orientation_residual) is float and pose.orientation_residual <= 1e-6
    batch = ik.solve(robot, "GripperFrame", p[None])
    assert batch.joints == ARM and batch.success.shape == (1,) and np.allclose(batch.q["ARM:elbow"], r.q["ARM:elbow"])


def test_the_chain_and_the_table_are_worked_out_once(robot):
    """Cached per tree: the same Chain; the cached table gives a fresh table's starts and random draws."""
    assert numerical._chain(robot, "GripperFrame") is numerical._chain(robot, "GripperFrame")
    assert numerical._chain(robot, "GripperFrame", ARM[:3]) is not numerical._chain(robot, "GripperFrame")
    chain = numerical._chain(robot, "GripperFrame")
    targets = robot.position("GripperFrame", random_q(robot, ARM, 5, np.random.default_rng(16)))
    problem = numerical._Problem(chain, "position", targets, {}, chain.reach)
    fresh_rng = np.random.default_rng(3)
    fresh = numerical._SampleTable(problem, fresh_rng)
    numerical._SampleTable.cached(problem, 3)  # made (or found) once ...
    cached = numerical._SampleTable.cached(problem, 3)  # ... then taken from the chain
    assert np.array_equal(cached.q, fresh.q)
    assert np.array_equal(cached.starts(problem, 0, 1), fresh.starts(problem, 0, 1))
    past_the_table = numerical.SAMPLES + 2  # ranks past the table are random draws: the same ones
    assert np.array_equal(cached.starts(problem, past_the_table, 2), fresh.starts(problem, past_the_table, 2))


def test_a_solve_sees_a_new_tree_not_a_stale_cache():
    a, b = planar_arm([10, 10]), planar_arm([20, 5])
    target = [12.0, 11.0, 0.0]  # 16.3 from the base: inside both work spaces (0 .. 20 and 15 .. 25)
    ra, rb = ik.solve(a, "J2", target), ik.solve(b, "J2", target)
    assert ra.success and np.allclose(a.position("J2", ra.q), target, atol=1e-6)
    assert rb.success and np.allclose(b.position("J2", rb.q), target, atol=1e-6)


def test_solve3_against_numpy_and_its_refusals():
    rng = np.random.default_rng(17)
    for _ in range(200):
        M = rng.normal(size=(3, 5))
        A, b = M @ M.T + 1e-3 * np.eye(3), rng.normal(size=3)
        assert np.allclose(numerical._solve3(A, b), np.linalg.solve(A, b), rtol=1e-9, atol=1e-12)
    assert numerical._solve3(np.ones((3, 3)), np.ones(3)) is None  # singular
    nearly = np.array([[1.0, 1.0, 0.0], [1.0, 1.0 + 1e-13, 0.0], [0.0, 0.0, 1.0]])
    assert numerical._solve3(nearly, np.ones(3)) is None  # too close to singular for Cramer's rule
    small = np.diag([1.0, 1.0, 1e-14])  # tiny, but not ill-conditioned row by row: solved
    assert np.allclose(numerical._solve3(small, np.ones(3)), [1.0, 1.0, 1e14])
    # then the step falls back to numpy's solvers: the undamped step at a singular J is still finite
    J = np.array([[1.0, 1.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    dq = numerical._damped_step(J, np.array([1.0, 0.0, 0.0]), 0.0)
    assert np.all(np.isfinite(dq)) and np.allclose(J @ dq, [1.0, 0.0, 0.0])


def test_a_planar_joint_on_the_path_takes_the_batch_path():
    """A planar joint held at q0 (x, y, heading) has no one-configuration form: the batch rule solves it."""
    t = KinematicTree("rover with an arm")
    t.add_frame("floor")
    t.add_frame("rover", "floor", "planar")
    t.add_frame("J", "rover", "revolute", d=10, limits=(-3.0, 3.0))
    t.add_frame("tip", "J", r=25)
    assert not numerical.Chain(t, "tip", joints=["J"]).one_ready
    pose = np.array([100.0, -40.0, 0.7])
    target = t.position("tip", {"rover": pose, "J": 1.1})
    r = ik.solve(t, "tip", target, joints=["J"], q0={"rover": pose})
    assert r.success and r.q["J"] == pytest.approx(1.1, abs=1e-6) and np.array_equal(r.q["rover"], pose)


def test_a_tree_solved_once_can_still_be_collected():
    """The chain cache lives on the tree: dropping the tree frees it (no global cache keeps it alive)."""
    import gc
    import weakref

    arm = planar_arm([10, 10])
    assert ik.solve(arm, "J2", [12.0, 5.0, 0.0]).success
    gone = weakref.ref(arm)
    del arm
    gc.collect()
    assert gone() is None
