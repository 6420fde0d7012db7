"""kinelib.tree.KinematicTree: consistency, batching, symbols, joint kinds and every error path."""

import math
import warnings

import numpy as np
import pytest
import sympy as sp

import kinelib as K
from kinelib import JointLimitWarning, KinematicTree, robots

SEED = 4242
PI = math.pi


def close(a, b, atol=1e-9):
    return np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=atol, rtol=0)


def random_q(tree, rng, n=None, margin=0.0):
    """Random in-limit values for every settable joint (a world/planar pose for those kinds)."""
    q = {}
    shape = () if n is None else (n,)
    for joint in tree:
        if not joint.settable:
            continue
        if joint.kind in ("planar", "world"):
            xy = rng.uniform(-1000, 1000, shape + (2,))
            h = rng.uniform(-PI, PI, shape + (1,))
            q[joint.name] = np.concatenate([xy, h], axis=-1)
            continue
        lo, hi = joint.limits if joint.limits is not None else (-PI, PI)
        span = hi - lo
        v = rng.uniform(lo + margin * span, hi - margin * span, shape)
        q[joint.name] = float(v) if n is None else v
    return q


def single(q, k):
    """Configuration k of a batch made by random_q(tree, rng, n)."""
    return {name: v[k] for name, v in q.items()}


TREES = {
    "cozmo": robots.cozmo,
    "calliope": robots.calliope,
    "planar1": lambda: robots.planar_arm([7.0]),
    "planar2": lambda: robots.planar_arm([10.0, 5.0], limits=[(0, PI / 2), (-PI / 2, PI / 2)]),
    "planar3": lambda: robots.planar_arm([100.0, 80.0, 30.0]),
}


@pytest.fixture(scope="module", params=list(TREES))
def tree(request):
    return TREES[request.param]()


def frame_pairs(tree, rng, k):
    frames = tree.frames
    pairs = [tuple(rng.choice(frames, 2)) for _ in range(k)]
    return pairs + [(tree.root, frames[-1]), (frames[-1], frames[-1])]


# ------------------------------------------------------------ consistency
def test_transform_and_its_reverse_are_inverses(tree):
    rng = np.random.default_rng(SEED)
    for a, b in frame_pairs(tree, rng, 25):
        q = random_q(tree, rng)
        T_ab, T_ba = tree.transform(a, b, q), tree.transform(b, a, q)
        assert T_ab.shape == (4, 4)
        assert close(T_ab @ T_ba, np.eye(4)), (a, b, q)
        assert close(K.invert_transform(T_ab), T_ba)


def test_transform_is_rigid(tree):
    rng = np.random.default_rng(SEED + 1)
    for a, b in frame_pairs(tree, rng, 10):
        T = tree.transform(a, b, random_q(tree, rng))
        assert close(T[:3, :3] @ T[:3, :3].T, np.eye(3)) and np.isclose(np.linalg.det(T[:3, :3]), 1)
        assert close(T[3], [0, 0, 0, 1], atol=0)


def test_through_common_ancestor_equals_via_root(tree):
    rng = np.random.default_rng(SEED + 2)
    root = tree.root
    for a, b in frame_pairs(tree, rng, 25):
        q = random_q(tree, rng)
        via_root = tree.transform(root, b, q) @ tree.transform(a, root, q)
        assert close(tree.transform(a, b, q), via_root)
        assert close(tree.transform(a, b, q), np.linalg.inv(tree.to_base(b, q)) @ tree.to_base(a, q))
        c = tree.common_ancestor(a, b)
        assert close(tree.transform(a, b, q), tree.transform(c, b, q) @ tree.transform(a, c, q))


def test_transform_matches_frame_to_frame_on_link_matrices(tree):
    rng = np.random.default_rng(SEED + 3)
    q = random_q(tree, rng)
    parent = {j.name: j.parent for j in tree}
    to_parent = {j.name: tree.link_in_parent(j.name, q) for j in tree if j.parent is not None}
    for a, b in frame_pairs(tree, rng, 25):
        assert close(tree.transform(a, b, q), K.frame_to_frame(parent, to_parent, a, b))


def test_composition_of_link_matrices_along_path(tree):
    rng = np.random.default_rng(SEED + 4)
    q = random_q(tree, rng)
    for frame in tree.frames:
        T = np.eye(4)
        for f in tree.path_to_root(frame)[:-1]:
            T = tree.link_in_parent(f, q) @ T
        assert close(tree.to_base(frame, q), T)
        assert close(tree.position(frame, q), T[:3, 3])


def test_batched_equals_loop(tree):
    rng = np.random.default_rng(SEED + 5)
    n = 40
    q = random_q(tree, rng, n)
    for a, b in frame_pairs(tree, rng, 12):
        T = tree.transform(a, b, q)
        assert T.shape == (n, 4, 4)
        loop = np.array([tree.transform(a, b, single(q, k)) for k in range(n)])
        assert close(T, loop, atol=1e-9), (a, b)
        assert tree.position(a, q, in_frame=b).shape == (n, 3)


def test_batch_with_some_joints_scalar(tree):
    rng = np.random.default_rng(SEED + 6)
    q = random_q(tree, rng)
    name = tree.joints[-1]
    batch = random_q(tree, rng, 5)[name]
    mixed = dict(q, **{name: batch})
    frame = tree.frames[-1]
    T = tree.transform(frame, tree.root, mixed)
    assert T.shape == (5, 4, 4)
    for k in range(5):
        assert close(T[k], tree.transform(frame, tree.root, dict(q, **{name: batch[k]})))


def test_batch_of_unused_joint_still_batches():
    arm = robots.planar_arm([1.0, 1.0])
    T = arm.transform("J0", "base", {"J1": np.zeros(3)})
    assert T.shape == (3, 4, 4) and close(T, np.broadcast_to(np.eye(4), (3, 4, 4)))


def test_missing_joints_are_zero(tree):
    zeros = {j: (np.zeros(3) if tree[j].kind in ("planar", "world") else 0.0) for j in tree.joints}
    for frame in tree.frames:
        assert close(tree.transform(frame, tree.root), tree.transform(frame, tree.root, zeros))
        assert close(tree.transform(frame, tree.root, {}), tree.transform(frame, tree.root, zeros))


def _symbols_for(tree):
    syms, q = [], {}
    for name in tree.joints:
        if tree[name].kind in ("planar", "world"):
            s = sp.symbols(f"{name.replace(':', '_')}_x {name.replace(':', '_')}_y {name.replace(':', '_')}_h")
            q[name] = s
            syms += list(s)
        else:
            s = sp.Symbol(name.replace(":", "_"))
            q[name] = s
            syms.append(s)
    return syms, q


def test_symbolic_lambdified_equals_numeric(tree):
    rng = np.random.default_rng(SEED + 7)
    syms, qs = _symbols_for(tree)
    pairs = frame_pairs(tree, rng, 4)
    for a, b in pairs:
        M = tree.transform(a, b, qs)
        assert isinstance(M, sp.MatrixBase) and M.shape == (4, 4)
        fn = sp.lambdify(syms, M, "numpy")
        for _ in range(3):
            q = random_q(tree, rng)
            flat = []
            for name in tree.joints:
                flat += list(np.ravel(q[name]))
            assert close(np.asarray(fn(*flat), dtype=float), tree.transform(a, b, q), atol=1e-8), (a, b)


def test_symbolic_mixed_with_numbers():
    cozmo = robots.cozmo()
    h = sp.Symbol("h")
    M = cozmo.transform("camera", "base", {"head": h, "shoulder": 0.3})
    fn = sp.lambdify(h, M, "numpy")
    assert close(np.asarray(fn(0.2), dtype=float), cozmo.transform("camera", "base", {"head": 0.2, "shoulder": 0.3}))


def test_symbolic_lift_attach_rotation_is_constant():
    q = sp.Symbol("q", real=True)
    M = robots.cozmo().transform("lift_attach", "base", {"shoulder": q})
    R = sp.simplify(M[:3, :3])
    assert R.free_symbols == set()
    assert close(np.array(R, dtype=float), K.rot_x(PI / 2)[:3, :3])
    assert sp.simplify(M[0, 3] - (66 * sp.cos(q) - 39)) == 0
    assert sp.simplify(M[2, 3] - (66 * sp.sin(q) + 21)) == 0


# ------------------------------------------------------------ joint kinds
def test_revolute_prismatic_offsets():
    t = KinematicTree("kinds")
    t.add_frame("base")
    t.add_frame("rev", "base", "revolute", d=5, r=2, q_offset=0.25)
    t.add_frame("pri", "rev", "prismatic", r=3, alpha=PI / 2, q_offset=1.5)
    t.add_frame("tip", "pri", r=1)
    q, s = 0.4, 7.0
    # by hand: base -> rev joint at (2, 0, 5), turned by q + 0.25 about z; pri's joint 3 along
    # that x, with z turned onto −y_rev (α = 90°); the slide moves s + 1.5 along it, tip 1 along x
    a = q + 0.25
    x_rev = np.array([math.cos(a), math.sin(a), 0])
    y_rev = np.array([-math.sin(a), math.cos(a), 0])
    z_pri = -y_rev
    expected = np.array([2, 0, 5]) + 3 * x_rev + (s + 1.5) * z_pri + 1 * x_rev
    assert close(t.position("tip", {"rev": q, "pri": s}), expected)
    assert t.joints == ["rev", "pri"]
    T = t.transform("tip", "base", {"rev": np.array([q, q]), "pri": np.array([s, 0.0])})
    assert close(T[0], t.transform("tip", "base", {"rev": q, "pri": s}))
    assert close(T[1], t.transform("tip", "base", {"rev": q, "pri": 0.0}))
    sq, ss = sp.symbols("q s")
    fn = sp.lambdify((sq, ss), t.transform("tip", "base", {"rev": sq, "pri": ss}))
    assert close(np.asarray(fn(q, s), dtype=float), t.transform("tip", "base", {"rev": q, "pri": s}))


def test_planar_joint():
    t = KinematicTree("mobile")
    t.add_frame("floor")
    t.add_frame("robot", "floor", "planar")
    t.add_frame("nose", "robot", r=10, d=3)
    x, y, h = 100.0, -50.0, PI / 2
    # the robot at (100, −50) facing +y: its nose (10 ahead, 3 up) is at (100, −40, 3)
    assert close(t.position("nose", {"robot": (x, y, h)}), [100, -40, 3])
    poses = np.array([[x, y, h], [0, 0, 0], [1, 2, PI]])
    P = t.position("nose", {"robot": poses})
    assert close(P, [[100, -40, 3], [10, 0, 3], [-9, 2, 3]])


def test_world_joint_maps_base_points_into_world():
    cozmo = robots.cozmo()
    rng = np.random.default_rng(SEED + 8)
    for _ in range(20):
        x, y, h = rng.uniform(-500, 500), rng.uniform(-500, 500), rng.uniform(-PI, PI)
        p = rng.uniform(-100, 100, 3)
        c, s = math.cos(h), math.sin(h)
        expected = [x + c * p[0] - s * p[1], y + s * p[0] + c * p[1], p[2], 1]
        T = cozmo.transform("base", "world", {"world": (x, y, h)})
        assert close(T @ [*p, 1], expected)
        # and the inverse direction: the world origin seen from the robot
        assert close(cozmo.transform("world", "base", {"world": (x, y, h)}) @ expected, [*p, 1])
    # the lift's tip in the world, facing +y from (100, 200)
    q = {"world": (100.0, 200.0, PI / 2), "shoulder": 0.0}
    assert close(cozmo.position("lift_attach", q, in_frame="world"), [100, 227, 21])
    poses = rng.uniform(-300, 300, (6, 3))
    T = cozmo.transform("base", "world", {"world": poses})
    assert T.shape == (6, 4, 4)
    for k in range(6):
        assert close(T[k], cozmo.transform("base", "world", {"world": poses[k]}))


# ------------------------------------------------------------ limits
def test_limits_raise_names_joint():
    cozmo = robots.cozmo()
    with pytest.raises(ValueError, match="'head'"):
        cozmo.transform("camera", "base", {"head": 1.0})
    with pytest.raises(ValueError, match="'shoulder'"):
        cozmo.transform("lift_attach", "base", {"shoulder": np.array([0.0, 0.1, -0.5])})
    with pytest.raises(ValueError, match="'ARM:wrist'"):
        robots.calliope().transform("GripperFrame", "BaseFrame", {"ARM:wrist": math.radians(136)})


def test_limits_clamp_warns_and_clamps():
    cozmo = robots.cozmo()
    lo, hi = cozmo["head"].limits
    with pytest.warns(JointLimitWarning, match="head"):
        T = cozmo.transform("camera", "base", {"head": 2.0}, limits="clamp")
    assert close(T, cozmo.transform("camera", "base", {"head": hi}))
    with pytest.warns(JointLimitWarning):
        T = cozmo.transform("camera", "base", {"head": np.array([-3.0, 0.1, 3.0])}, limits="clamp")
    assert close(T, cozmo.transform("camera", "base", {"head": np.array([lo, 0.1, hi])}))
    # the follower follows the clamped leader: the lift stays level at the limit
    slo, shi = cozmo["shoulder"].limits
    with pytest.warns(JointLimitWarning, match="shoulder"):
        T = cozmo.transform("lift_attach", "base", {"shoulder": 1.5}, limits="clamp")
    assert close(T, cozmo.transform("lift_attach", "base", {"shoulder": shi}))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cozmo.transform("camera", "base", {"head": 0.1}, limits="clamp")  # no warning in limits


def test_limits_ignore_uses_value_as_given():
    cozmo = robots.cozmo()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        T = cozmo.transform("lift_attach", "base", {"shoulder": PI / 2}, limits="ignore")
    assert close(T[:3, 3], [-39, 0, 21 + 66])
    arm = robots.planar_arm([10.0, 5.0], limits=[(0, PI / 2), (-PI / 2, PI / 2)])
    free = robots.planar_arm([10.0, 5.0])
    q = {"J0": -1.0, "J1": 3.0}
    assert close(arm.transform("J2", "base", q, limits="ignore"), free.transform("J2", "base", q))
    with pytest.raises(ValueError, match="J0"):
        arm.transform("J2", "base", q)


def test_limits_at_the_boundary_are_inside(tree):
    for name, (lo, hi) in tree.limits().items():
        if math.isfinite(lo):
            tree.transform(tree.frames[-1], tree.root, {name: lo})
            tree.transform(tree.frames[-1], tree.root, {name: np.array([lo, hi])})


def test_bad_limits_policy():
    with pytest.raises(ValueError, match="limits must be one of"):
        robots.cozmo().transform("head", "base", {"head": 0.1}, limits="wrap")


# ------------------------------------------------------------ error paths
def test_unknown_joint_is_keyerror_naming_it():
    with pytest.raises(KeyError, match="heed"):
        robots.cozmo().transform("camera", "base", {"heed": 0.1})
    with pytest.raises(KeyError, match="ARM:elbw"):
        robots.calliope().transform("GripperFrame", "BaseFrame", {"ARM:elbw": 0.1})


def test_unknown_frame():
    cozmo = robots.cozmo()
    with pytest.raises(KeyError, match="camra"):
        cozmo.transform("camra", "base")
    with pytest.raises(KeyError, match="bsae"):
        cozmo.transform("camera", "bsae")
    with pytest.raises(KeyError, match="nothing"):
        cozmo["nothing"]
    with pytest.raises(KeyError):
        cozmo.position("nothing")
    assert "camera" in cozmo and "camra" not in cozmo


def test_fixed_frame_given_a_value():
    with pytest.raises(ValueError, match="'camera' is a fixed frame"):
        robots.cozmo().transform("camera", "base", {"camera": 0.1})
    with pytest.raises(ValueError, match="fixed"):
        robots.calliope().transform("GripperFrame", "BaseFrame", {"GripperFrame": 0.0})


def test_follower_given_a_value():
    with pytest.raises(ValueError, match="lift_attach.*shoulder"):
        robots.cozmo().transform("lift_attach", "base", {"lift_attach": 0.1})


@pytest.mark.parametrize(
    "q, exc, match",
    [
        ({"head": np.zeros((4, 2))}, ValueError, "head"),
        ({"head": np.zeros((1, 1))}, ValueError, "head"),
        ({"world": np.zeros(2)}, ValueError, "world"),
        ({"world": np.zeros((4, 2))}, ValueError, "world"),
        ({"world": 0.0}, ValueError, "world"),
        ({"head": np.zeros(3), "shoulder": np.zeros(4)}, ValueError, "batch"),
        ({"head": np.zeros(3), "world": np.zeros((4, 3))}, ValueError, "batch"),
        ({"head": "abc"}, TypeError, "head"),
        ({"head": [0.1, "x"]}, TypeError, "head"),
        ({"head": None}, TypeError, "head"),
        ({"head": object()}, TypeError, "head"),
        ({"head": 1j}, TypeError, "head"),
    ],
    ids=["rev(N,2)", "rev(1,1)", "planar(2,)", "planar(N,2)", "planar-scalar", "batch-rev",
         "batch-planar", "str", "list-str", "None", "object", "complex"],
)
def test_bad_joint_values(q, exc, match):
    with pytest.raises(exc, match=match):
        robots.cozmo().transform("camera", "base", q)


def test_non_finite_joint_values_rejected():
    cozmo = robots.cozmo()
    for v in (float("nan"), np.array([0.0, np.nan]), float("inf")):
        with pytest.raises(ValueError, match="head"):
            cozmo.transform("camera", "base", {"head": v}, limits="ignore")


def test_q_must_be_a_dict():
    with pytest.raises(TypeError, match="dict"):
        robots.cozmo().transform("camera", "base", [0.1, 0.2])


def test_add_frame_errors():
    t = KinematicTree("t")
    with pytest.raises(ValueError, match="root frame must be fixed"):
        t.add_frame("r", kind="revolute")
    t.add_frame("root")
    t.add_frame("a", "root", "revolute", limits=(-1, 1))
    with pytest.raises(ValueError, match="already exists"):
        t.add_frame("a", "root")
    with pytest.raises(KeyError, match="nowhere"):
        t.add_frame("b", "nowhere")
    with pytest.raises(ValueError, match="already has a root"):
        t.add_frame("root2")
    with pytest.raises(ValueError, match="kind"):
        t.add_frame("b", "root", "spherical")
    with pytest.raises(ValueError, match="min <= max"):
        t.add_frame("b", "root", "revolute", limits=(1, -1))
    with pytest.raises(ValueError):
        t.add_frame("b", "root", "revolute", limits=(1, 2, 3))
    with pytest.raises(ValueError):
        t.add_frame("b", "root", "revolute", limits=(float("nan"), 1))
    with pytest.raises(ValueError, match="limits apply"):
        t.add_frame("b", "root", "fixed", limits=(-1, 1))
    with pytest.raises(ValueError, match="limits apply"):
        t.add_frame("b", "root", "planar", limits=(-1, 1))
    with pytest.raises(ValueError, match="follow"):
        t.add_frame("b", "a", "revolute", follows="nope")
    with pytest.raises(ValueError, match="follow"):
        t.add_frame("b", "a", "revolute", follows="root")  # fixed: not settable
    with pytest.raises(ValueError, match="follow"):
        t.add_frame("b", "a", "fixed", follows="a")
    with pytest.raises(ValueError, match="name"):
        t.add_frame("", "root")
    with pytest.raises(ValueError, match="name"):
        t.add_frame(3, "root")
    # nothing half-added by the failures
    assert t.frames == ["root", "a"] and t.children("root") == ["a"]


def test_link_in_parent_of_root():
    with pytest.raises(ValueError, match="root"):
        robots.cozmo().link_in_parent("base")


# ------------------------------------------------------------ inspection
def test_inspection_api():
    c = robots.cozmo()
    assert c.root == "base" and c.frames[0] == "base" and len(c) == len(c.frames)
    assert c.joints == ["world", "shoulder", "head"]
    assert c.parent("lift_attach") == "shoulder" and c.parent("base") is None
    assert c.children("shoulder") == ["lift_attach"]
    assert c.path_to_root("camera") == ["camera", "camera_dummy", "head", "base"]
    assert c.common_ancestor("camera", "lift_attach") == "base"
    assert c.common_ancestor("camera_dummy", "camera") == "camera_dummy"
    lim = c.limits()
    assert set(lim) == {"world", "shoulder", "head"} and lim["world"] == (-math.inf, math.inf)
    assert "Cozmo" in repr(c)
    assert [j.name for j in c] == c.frames
    for f in c.frames:  # parents come before children
        p = c.parent(f)
        assert p is None or c.frames.index(p) < c.frames.index(f)


# ------------------------------------------------------------ large batches
def _large_n():
    from kinelib import tree as tree_module

    chunk = getattr(tree_module, "_CHUNK", 4096)  # batches are built block by block
    return 2 * chunk + 37


@pytest.mark.parametrize("name", ["cozmo", "calliope"])
def test_large_batch_across_blocks_equals_single_calls(name):
    t = TREES[name]()
    n = _large_n()
    rng = np.random.default_rng(SEED + 9)
    q = random_q(t, rng, n)
    chunk = (n - 37) // 2
    picks = sorted({0, 1, chunk - 1, chunk, chunk + 1, 2 * chunk - 1, 2 * chunk, n - 1,
                    *rng.integers(0, n, 12).tolist()})
    for a, b in [(t.frames[-1], t.root), (t.root, t.frames[-1])] + frame_pairs(t, rng, 3):
        T = t.transform(a, b, q)
        assert T.shape == (n, 4, 4)
        assert close(T[:, 3], np.broadcast_to([0, 0, 0, 1], (n, 4)), atol=0)
        for k in picks:
            assert close(T[k], t.transform(a, b, single(q, k))), (a, b, k)


def test_large_batch_prismatic_planar_world():
    t = KinematicTree("all kinds")
    t.add_frame("base")
    t.add_frame("world", "base", "world")
    t.add_frame("cart", "base", "planar", d=2)
    t.add_frame("lift", "cart", "prismatic", r=3, alpha=PI / 2, q_offset=0.5, limits=(-10, 10))
    t.add_frame("arm", "lift", "revolute", theta=0.2, r=4, q_offset=-0.1)
    t.add_frame("follower", "arm", "prismatic", d=1, follows="lift", gain=2.0)
    t.add_frame("tip", "follower", r=5, alpha=0.3)
    n = _large_n()
    rng = np.random.default_rng(SEED + 10)
    q = {"world": rng.uniform(-100, 100, (n, 3)), "cart": rng.uniform(-100, 100, (n, 3)),
         "lift": rng.uniform(-10, 10, n), "arm": rng.uniform(-PI, PI, n)}
    for a, b in [("tip", "base"), ("tip", "world"), ("world", "tip"), ("arm", "cart"), ("follower", "lift")]:
        T = t.transform(a, b, q)
        for k in [0, n // 2, n - 1, *rng.integers(0, n, 8).tolist()]:
            assert close(T[k], t.transform(a, b, single(q, k))), (a, b, k)
    # a single planar pose broadcast against a batch of another joint
    T = t.transform("tip", "world", {"world": (1.0, 2.0, 0.3), "arm": q["arm"]})
    assert close(T[5], t.transform("tip", "world", {"world": (1.0, 2.0, 0.3), "arm": q["arm"][5]}))
