"""kinelib.robots against reference/robots.md: Cozmo's checked poses, both robots' tables, planar arms.

The tables are read from reference/robots.md itself (robots_reference.py, next to this file) and
Calliope's is composed by this file's own numpy helper, so the model and its published constants
(robots.CALLIOPE_TABLE, robots.COZMO_TABLE) are checked against the reference, not against themselves.
"""

import math

import numpy as np
import pytest

import kinelib as K
from kinelib import robots
from robots_reference import reference_table

SEED = 777
PI = math.pi


def close(a, b, atol=1e-9):
    return np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=atol, rtol=0)


# ---------------------------------------------------------- own DH helper
def Rz(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def Rx(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def Tz(d):
    M = np.eye(4)
    M[2, 3] = d
    return M


def Tx(r):
    M = np.eye(4)
    M[0, 3] = r
    return M


# ---------------------------------------------------------------- Cozmo
def test_cozmo_frame_names_and_parents():
    c = robots.cozmo()
    expected = {
        "base": None, "world": "base", "cor": "base", "front_axle": "base", "back_axle": "base",
        "shoulder": "base", "lift_attach": "shoulder", "head": "base", "camera_dummy": "head",
        "camera": "camera_dummy",
    }
    assert {f: c.parent(f) for f in c.frames} == expected
    kinds = {j.name: j.kind for j in c}
    assert kinds["world"] == "world" and kinds["shoulder"] == kinds["head"] == kinds["lift_attach"] == "revolute"
    assert c["lift_attach"].follows == "shoulder" and c["lift_attach"].gain == -1


def test_cozmo_checked_poses():
    c = robots.cozmo()
    assert close(c.position("shoulder"), [-39, 0, 21])
    assert close(c.position("head"), [-10, 0, 35])
    T = c.transform("camera", "base", {"head": 0.0})
    assert close(T[:3, 3], [5, 0, 27.5])
    assert close(T[:3, 2], [1, 0, 0])  # camera z (out of the lens) = base +x
    assert close(T[:3, 0], [0, -1, 0])  # x right
    assert close(T[:3, 1], [0, 0, -1])  # y down
    assert close(c.position("cor"), [-19, 0, 0])
    assert close(c.position("front_axle"), [0, 0, 26])
    assert close(c.position("back_axle"), [-46, 0, 0])


def test_cozmo_lift_attach_at_lift_heights():
    c = robots.cozmo()
    q32 = robots.cozmo_lift_angle(32)
    q92 = robots.cozmo_lift_angle(92)
    assert close(c.position("lift_attach", {"shoulder": q32}), [25.7, 0, 8.0], atol=0.01)
    assert close(c.position("lift_attach", {"shoulder": q92}), [7.34, 0, 68.0], atol=0.01)
    # exactly: (−39 + 66 cos q, 0, 21 + 66 sin q)
    assert close(c.position("lift_attach", {"shoulder": q32}), [-39 + math.sqrt(66**2 - 13**2), 0, 8])
    assert close(c.position("lift_attach", {"shoulder": q92}), [-39 + math.sqrt(66**2 - 47**2), 0, 68])
    assert close(c.position("lift_attach", {"shoulder": 0.0}), [27, 0, 21])


def test_cozmo_limits():
    c = robots.cozmo()
    assert c["shoulder"].limits == pytest.approx((math.asin(-13 / 66), math.asin(47 / 66)), abs=1e-15)
    assert c["head"].limits == pytest.approx((math.radians(-25), math.radians(44.5)), abs=1e-15)
    assert c["shoulder"].limits == pytest.approx((-0.19827, 0.79252), abs=1e-5)
    assert c["head"].limits == pytest.approx((-0.43633, 0.77667), abs=1e-5)
    assert robots.cozmo_lift_angle(32) == pytest.approx(c["shoulder"].limits[0], abs=1e-15)
    assert robots.cozmo_lift_angle(92) == pytest.approx(c["shoulder"].limits[1], abs=1e-15)


def test_cozmo_lift_height_angle_round_trip():
    h = np.linspace(32, 92, 61)
    q = robots.cozmo_lift_angle(h)
    assert q.shape == h.shape and close(np.sin(q), (h - 45) / 66, atol=1e-12)
    assert close(robots.cozmo_lift_height(q), h, atol=1e-9)
    assert robots.cozmo_lift_height(0.0) == pytest.approx(45.0)
    assert isinstance(robots.cozmo_lift_angle(50), float)
    for bad in (31, 93, [40, 100]):
        with pytest.raises(ValueError, match="lift height"):
            robots.cozmo_lift_angle(bad)


def test_cozmo_four_bar_keeps_lift_level():
    c = robots.cozmo()
    lo, hi = c["shoulder"].limits
    q = np.linspace(lo, hi, 2001)
    T = c.transform("lift_attach", "base", {"shoulder": q})
    # the rotation part is the base's orientation turned only by the shoulder's fixed α = 90° about x
    R_fixed = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]])
    assert close(T[:, :3, :3], np.broadcast_to(R_fixed, (q.size, 3, 3)), atol=1e-12)
    assert close(T[:, :3, 0], np.broadcast_to([1, 0, 0], (q.size, 3)), atol=1e-12)  # x stays along base x
    assert close(T[:, :3, 3], np.stack([-39 + 66 * np.cos(q), 0 * q, 21 + 66 * np.sin(q)], axis=1))
    # while the shoulder link itself does turn
    S = c.transform("shoulder", "base", {"shoulder": q})
    assert close(S[:, :3, 0], np.stack([np.cos(q), 0 * q, np.sin(q)], axis=1))


def test_cozmo_camera_over_head_range():
    c = robots.cozmo()
    lo, hi = c["head"].limits
    q = np.linspace(lo, hi, 101)
    T = c.transform("camera", "base", {"head": q})
    # head pivots at (−10, 0, 35); the camera sits (15, −7.5) from it in the head's x-z plane.
    # A positive head angle turns the head's x towards base +z: the camera looks up.
    expected = np.stack([-10 + 15 * np.cos(q) + 7.5 * np.sin(q), 0 * q, 35 + 15 * np.sin(q) - 7.5 * np.cos(q)], 1)
    assert close(T[:, :3, 3], expected)
    assert close(T[:, :3, 2], np.stack([np.cos(q), 0 * q, np.sin(q)], 1))


# ------------------------------------------------------------- the published tables
def same_rows(kinelib_row, ref, limits_tol):
    """A row of kinelib's table against the reference's: parent, DH numbers and limits."""
    assert kinelib_row.parent == ref.parent, ref.name
    # degrees -> radians once on each side (the same math.radians): round-off only, far under 1e-12
    assert (kinelib_row.theta, kinelib_row.d, kinelib_row.alpha, kinelib_row.r, kinelib_row.q_offset) == \
        pytest.approx((ref.theta, ref.d, ref.alpha, ref.r, ref.q_offset), abs=1e-12), ref.name
    if kinelib_row.follows is None and ref.limits is not None:
        assert kinelib_row.limits == pytest.approx(ref.limits, abs=limits_tol), ref.name


def test_calliope_table_is_the_references():
    ref = reference_table("Calliope5KP")
    assert list(robots.CALLIOPE_TABLE) == list(ref)
    for name, row in robots.CALLIOPE_TABLE.items():
        assert row.name == name and row.kind == ref[name].kind
        same_rows(row, ref[name], 1e-12)
        assert (row.limits is None) == (ref[name].limits is None), name


def test_cozmo_table_is_the_references():
    ref = reference_table("Cozmo")
    assert list(robots.COZMO_TABLE) == list(ref)
    for name, row in robots.COZMO_TABLE.items():
        # the reference's "planar pose (x, y, θ) from localisation" is kinelib's world joint
        assert row.name == name and row.kind == {"planar": "world"}.get(ref[name].kind, ref[name].kind)
        same_rows(row, ref[name], 1e-5)  # the shoulder's limits are printed to 5 decimals there
    assert robots.COZMO_TABLE["lift_attach"].follows == "shoulder"


def test_the_tables_are_read_only_and_build_the_trees():
    with pytest.raises(TypeError):
        robots.CALLIOPE_TABLE["ARM:elbow"] = robots.CALLIOPE_TABLE["ARM:wrist"]
    with pytest.raises(AttributeError):
        robots.CALLIOPE_TABLE["ARM:elbow"].r = 100.0
    for table, tree in ((robots.CALLIOPE_TABLE, robots.calliope()), (robots.COZMO_TABLE, robots.cozmo())):
        assert tree.frames == list(table) and all(tree[name] == row for name, row in table.items())


# ------------------------------------------------------------- Calliope
# reference/robots.md's Calliope5KP table, read from the document (mm, radians)
ROWS = reference_table("Calliope5KP")
CALLIOPE = [row for row in ROWS.values() if row.parent is not None]


def calliope_in_base(frame, q):
    """Frame -> BaseFrame, composing the reference's rows: RotZ(θ)·TransZ(d)·TransX(r)·RotX(α)·RotZ(q+qOffset)."""
    T = np.eye(4)
    while frame != "BaseFrame":
        row = ROWS[frame]
        link = Rz(row.theta) @ Tz(row.d) @ Tx(row.r) @ Rx(row.alpha)
        if row.kind == "revolute":
            link = link @ Rz(q.get(frame, 0.0) + row.q_offset)
        T = link @ T
        frame = row.parent
    return T


def calliope_random_q(rng):
    return {row.name: rng.uniform(*row.limits) for row in CALLIOPE if row.limits is not None}


def test_calliope_frames_and_limits_match_table():
    t = robots.calliope()
    assert t.root == "BaseFrame"
    assert set(t.frames) == set(ROWS)
    for row in CALLIOPE:
        j = t[row.name]
        assert j.kind == row.kind, row.name
        same_rows(j, row, 1e-12)
        assert (j.limits is None) == (row.limits is None), row.name
    assert t["WHEEL:L"].continuous and t["WHEEL:L"].limits == (-100, 100)  # the .kin's numbers, not angles
    assert sorted(t.joints) == sorted(row.name for row in CALLIOPE if row.kind == "revolute")


CALLIOPE_FRAMES = ["GripperFrame", "CameraFrame", "LeftFingerFrame", "RightFingerFrame",
                   *[n for n in ROWS if n.startswith(("ARM:", "NECK:"))], "WHEEL:L", "WHEEL:R", "axle",
                   "camera_mount"]


@pytest.mark.parametrize("frame", CALLIOPE_FRAMES)
def test_calliope_frame_against_literal_table(frame):
    t = robots.calliope()
    rng = np.random.default_rng([SEED, *frame.encode()])
    for _ in range(20):
        q = calliope_random_q(rng)
        assert close(t.transform(frame, "BaseFrame", q), calliope_in_base(frame, q), atol=1e-9), q
    qs = [calliope_random_q(rng) for _ in range(30)]
    batch = {name: np.array([q[name] for q in qs]) for name in qs[0]}
    T = t.transform(frame, "BaseFrame", batch)
    assert close(T, [calliope_in_base(frame, q) for q in qs], atol=1e-9)


def test_calliope_frame_to_frame_against_literal_table():
    t = robots.calliope()
    rng = np.random.default_rng(SEED + 1)
    for _ in range(30):
        a, b = rng.choice(CALLIOPE_FRAMES, 2)
        q = calliope_random_q(rng)
        expected = np.linalg.inv(calliope_in_base(b, q)) @ calliope_in_base(a, q)
        assert close(t.transform(a, b, q), expected, atol=1e-9)


def test_calliope_home_pose_numbers():
    # at q = 0: ARM:base sits r along the x axis its θ turns to, d up; NECK:pan r along x, d up, and
    # NECK:tilt another d above it (its θ is 0)
    t = robots.calliope()
    base, pan, tilt = ROWS["ARM:base"], ROWS["NECK:pan"], ROWS["NECK:tilt"]
    assert close(t.position("ARM:base"), [base.r * math.cos(base.theta), base.r * math.sin(base.theta), base.d])
    assert close(t.position("NECK:pan"), [pan.r, 0, pan.d])
    assert close(t.position("NECK:tilt"), [pan.r, 0, pan.d + tilt.d])


# ------------------------------------------------------------ planar arms
@pytest.mark.parametrize("lengths", [[7.0], [10.0, 5.0], [100.0, 80.0, 30.0], [1, 2, 3, 4]])
def test_planar_arm_fk(lengths):
    arm = robots.planar_arm(lengths)
    n = len(lengths)
    assert arm.joints == [f"J{i}" for i in range(n)] and arm.frames[-1] == f"J{n}"
    rng = np.random.default_rng([SEED, n])
    for _ in range(20):
        th = rng.uniform(-PI, PI, n)
        cum = np.cumsum(th)
        tip = [sum(L * math.cos(a) for L, a in zip(lengths, cum)), sum(L * math.sin(a) for L, a in zip(lengths, cum)), 0]
        q = {f"J{i}": th[i] for i in range(n)}
        T = arm.transform(f"J{n}", "base", q)
        assert close(T[:3, 3], tip)
        assert close(T[:3, :3], K.rot_z(cum[-1])[:3, :3])  # the tool angle is the sum of the joint angles


def test_planar_arm_limits():
    arm = robots.planar_arm([10, 5], limits=[(0, PI / 2), (-PI / 2, PI / 2)])
    assert arm.limits() == {"J0": (0, PI / 2), "J1": (-PI / 2, PI / 2)}
    with pytest.raises(ValueError, match="J1"):
        arm.position("J2", {"J1": 2.0})
    assert robots.planar_arm([3, 4], name="mine").name == "mine"


@pytest.mark.parametrize("lengths", [[], [0.0], [-1.0], [10, 0], [10, -5]], ids=str)
def test_planar_arm_bad_lengths(lengths):
    with pytest.raises(ValueError, match="positive link lengths"):
        robots.planar_arm(lengths)


def test_planar_arm_bad_limits():
    with pytest.raises(ValueError, match="one \\(min, max\\) per joint"):
        robots.planar_arm([1, 2], limits=[(0, 1)])
    with pytest.raises(ValueError):
        robots.planar_arm([1, 2], limits=[(0, 1), (2, 1)])
    with pytest.raises((ValueError, TypeError)):
        robots.planar_arm([1, "x"])


def test_chain_structures_have_no_geometry():
    assert set(robots.CHAIN_STRUCTURES) == {"AIBO", "Chiara"}
    assert len(robots.CHAIN_STRUCTURES["AIBO"]["chains"]) == 9
    assert len(robots.CHAIN_STRUCTURES["Chiara"]["chains"]) == 8
