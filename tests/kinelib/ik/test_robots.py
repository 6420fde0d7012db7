"""Robot solvers, judged by the robot's own forward kinematics."""

import math

import numpy as np
import pytest

from kinelib import ik
from kinelib.robots import COZMO_LIFT_HEIGHT_RANGE, calliope, cozmo, cozmo_lift_height

ARM = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]


def ray_distance(T, p):
    """Distance of points p from the z axis ray of frames T (N, 4, 4)."""
    v = p - T[:, :3, 3]
    along = np.einsum("ij,ij->i", v, T[:, :3, 2])
    return np.where(along > 0, np.linalg.norm(v - along[:, None] * T[:, :3, 2], axis=1), np.inf)


def test_calliope_look_at_every_branch_exact():
    t = calliope()
    rng = np.random.default_rng(1)
    p = np.column_stack([rng.uniform(100, 2000, 2000), rng.uniform(-2000, 2000, 2000),
                         rng.uniform(-500, 1500, 2000)])
    r = ik.calliope_look_at(p)
    assert r.success.mean() > 0.99  # in front of the neck; behind it the pan limits bite
    for k in range(2):
        v = r.valid[k]
        q = {"NECK:pan": r[k][0][v], "NECK:tilt": r[k][1][v]}
        T = t.transform("CameraFrame", "BaseFrame", q, limits="raise")
        assert np.max(ray_distance(T, p[v])) < 1e-6
    assert np.all(r.residual[r.success] < 1e-6) and np.all(np.isfinite(r.residual))


def test_calliope_arm_every_branch_and_the_true_one():
    t = calliope()
    rng = np.random.default_rng(2)
    qs = {j: rng.uniform(*t[j].limits, 2000) for j in ARM}
    T = t.transform("GripperFrame", "BaseFrame", qs)
    p, z = T[:, :3, 3], T[:, :3, 2]
    away = np.einsum("ij,ij->i", z[:, :2], p[:, :2] - t["ARM:base"].placement[:2, 3]) >= 0
    phi = np.where(away, np.arcsin(z[:, 2]), math.pi - np.arcsin(z[:, 2]))
    r = ik.calliope_arm(p, phi=phi, wristrot=qs["ARM:wristrot"])
    assert np.all(r.success)
    found = np.zeros(2000, bool)
    for k in range(4):
        v = r.valid[k]
        q = {j: r[k][i][v] for i, j in enumerate(ARM)}
        Tk = t.transform("GripperFrame", "BaseFrame", q, limits="raise")
        assert np.max(np.linalg.norm(Tk[:, :3, 3] - p[v], axis=1)) < 1e-6
        assert np.allclose(Tk[:, 2, 2], z[v, 2], atol=1e-6)  # the asked-for approach elevation
        found[v] |= np.all(np.abs(np.array([qs[j][v] - q[j] for j in ARM])) < 1e-6, axis=0)
    assert found.all()  # the configuration each target came from is among the branches


def test_calliope_arm_search_and_unreachable():
    t = calliope()
    rng = np.random.default_rng(3)
    p = t.position("GripperFrame", {j: rng.uniform(*t[j].limits, 500) for j in ARM})
    r = ik.calliope_arm(p)
    assert r.success.mean() > 0.99
    reached = t.position("GripperFrame", r.q, limits="raise")
    assert np.max(np.linalg.norm(reached - p, axis=1)[r.success]) < 1e-6
    far = ik.calliope_arm([5000.0, 0.0, 0.0])
    assert far == [] and not far.success and far.reason and far.residual > 4000


def test_cozmo_lift_for_height():
    h = np.linspace(0, 120, 241)
    r = ik.cozmo_lift_for_height(h)
    lo, hi = COZMO_LIFT_HEIGHT_RANGE
    inside = (h >= lo) & (h <= hi)
    assert np.array_equal(r.success, inside)
    assert np.allclose(cozmo_lift_height(r.q["shoulder"]), np.clip(h, lo, hi))
    lim = cozmo()["shoulder"].limits
    assert np.all((r.q["shoulder"] >= lim[0] - 1e-12) & (r.q["shoulder"] <= lim[1] + 1e-12))


def test_cozmo_head_look_at_exact_clipped_flagged():
    t = cozmo()
    rng = np.random.default_rng(4)
    p = np.column_stack([rng.uniform(50, 500, 2000), np.zeros(2000), rng.uniform(-300, 400, 2000)])
    r = ik.cozmo_head_look_at(p)
    lo, hi = t["head"].limits
    assert np.all((r.q["head"] >= lo) & (r.q["head"] <= hi))
    T = t.transform("camera", "base", {"head": r.q["head"]})
    d = ray_distance(T, p)
    assert np.all(d[r.success] < 1e-6)
    assert np.all(r.clipped == ~r.success)
    # when clipped, the limit is the best the head can do: nothing inside the range does better
    grid = np.linspace(lo, hi, 400)
    Tg = t.transform("camera", "base", {"head": grid})
    for i in np.flatnonzero(r.clipped)[:30]:
        best = np.min(np.arccos(np.clip(np.einsum("ij,ij->i", Tg[:, :3, 2], (p[i] - Tg[:, :3, 3]) /
                                        np.linalg.norm(p[i] - Tg[:, :3, 3], axis=1)[:, None]), -1, 1)))
        v = p[i] - T[i, :3, 3]
        mine = math.acos(np.clip(T[i, :3, 2] @ v / np.linalg.norm(v), -1, 1))
        assert mine <= best + 1e-9


def test_cozmo_approach_exact_and_closest():
    t = cozmo()
    rng = np.random.default_rng(5)
    for _ in range(50):
        o = np.array([*rng.uniform(-400, 400, 2), rng.uniform(10, 60)])
        pose = np.array([*rng.uniform(-100, 100, 2), rng.uniform(-math.pi, math.pi)])
        r = ik.cozmo_approach(o, pose)
        assert r.success and r.residual < 1e-6
        p = t.transform("lift_attach", "world", r.q) @ [0, 0, 0, 1]
        assert np.linalg.norm(p[:3] - o) < 1e-6
    # too high for the lift: closest possible, flagged
    r = ik.cozmo_approach([300.0, 0.0, 500.0])
    assert not r.success and r.reason
    assert r.q["shoulder"] == pytest.approx(t["shoulder"].limits[1])
    # turning in place only: compare with a dense search over heading and lift angle
    o = np.array([150.0, 80.0, 40.0])
    r = ik.cozmo_approach(o, drive=False)
    lo, hi = t["shoulder"].limits
    H, Q = np.meshgrid(np.linspace(-math.pi, math.pi, 721), np.linspace(lo, hi, 201), indexing="ij")
    cor = t.position("cor")
    lift = t.position("lift_attach", {"shoulder": Q.ravel()})
    c, s = np.cos(H.ravel()), np.sin(H.ravel())
    rel = lift[:, :2] - cor[:2]
    world = np.column_stack([cor[0] + c * rel[:, 0] - s * rel[:, 1], cor[1] + s * rel[:, 0] + c * rel[:, 1]])
    best = np.min(np.hypot(*(world - o[:2]).T) ** 2 + (lift[:, 2] - o[2]) ** 2) ** 0.5
    assert r.residual <= best + 1e-9 and r.distance == 0.0


@pytest.mark.parametrize("call, err", [
    (lambda: ik.calliope_look_at([1, 2]), ValueError),
    (lambda: ik.calliope_arm(np.zeros((2, 2))), ValueError),
    (lambda: ik.cozmo_head_look_at("abc"), TypeError),
    (lambda: ik.cozmo_lift_for_height(np.nan), ValueError),
    (lambda: ik.cozmo_approach([1, 2, 3], pose=(0, 0)), ValueError),
])
def test_error_paths(call, err):
    with pytest.raises(err):
        call()


@pytest.mark.parametrize("target, offset", [((300, 150, 22), (22, 0, 14)), ((300, 150, 8), (22, 10, 0))])
def test_cozmo_approach_offset_is_in_base_axes(target, offset):
    """The lift_attach point plus the offset (base-frame axes) lands on the target."""
    r = ik.cozmo_approach(target, pose=(0, 0, 0), offset=offset)
    assert r.success and r.residual < 1e-6
    tree = cozmo()
    lift = tree.position("lift_attach", r.q) + np.asarray(offset, float)
    world = tree.transform("base", "world", r.q) @ np.append(lift, 1.0)
    assert np.allclose(world[:3], target, atol=1e-6)


def test_cozmo_approach_result_is_made_like_every_other():
    """IKResult.from_branches: the one branch is (shoulder, x, y, heading) of q; none when it fails."""
    r = ik.cozmo_approach([300.0, 100.0, 60.0], pose=(20.0, -10.0, 0.4))
    assert r.success is True and r.reason is None and len(r) == 1
    assert r[0] == (r.q["shoulder"], *r.q["world"]) and isinstance(r.q["shoulder"], float)
    assert r.q["world"].shape == (3,) and np.array_equal(r.q["world"], r.pose)
    assert r.heading == r.pose[2] and isinstance(r.distance, float) and isinstance(r.residual, float)
    far = ik.cozmo_approach([300.0, 0.0, 500.0])
    assert far == [] and far.success is False and "closest possible" in far.reason
    tree = cozmo()
    reached = tree.transform("lift_attach", "world", far.q, limits="raise") @ [0, 0, 0, 1]
    assert np.linalg.norm(reached[:3] - [300.0, 0.0, 500.0]) == pytest.approx(far.residual, abs=1e-9)
