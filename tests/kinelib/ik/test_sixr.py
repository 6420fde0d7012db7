"""kinelib.ik.sixr: closed-form IK of the Puma 560 (Pieper) and the UR5 (Hawkins).

Sources of truth, one per group: kinelib's tree FK of the DH table (every answer reaches its target;
FK of random q comes back); Corke's Robotics Toolbox ``Puma560().ikine_a`` and the ``ur-analytic-ik``
package (C++), stored as fixtures by ``tools/sixr_fixtures.py`` (plus live variants that need them
installed); kinelib's numerical ``ik.solve`` from many starts (it finds nothing outside the eight);
hand-built singular configurations.  Seeded ``np.random.default_rng`` throughout; tolerances are far
above round-off (1e-6 mm, 1e-9 rad unless a case is ill-conditioned by construction).
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from kinelib import dh
from kinelib.ik import IKResult, PUMA560_LIMITS, UR5_LIMITS, puma560, sixr_tree, solve, ur5, wrap_angle
from kinelib.ik.sixr import JOINTS

DATA = Path(__file__).parent / "data"
POS_TOL = 1e-6  # mm
ROT_TOL = 1e-9  # rad (as the angle of R_reachedᵀ R_target)
# UR10: Universal Robots, "Parameters for calculations of kinematics and dynamics" (mm)
UR10 = ((127.3, 0, 0, math.pi / 2), (0, 0, -612.0, 0), (0, 0, -572.3, 0), (163.941, 0, 0, math.pi / 2),
        (115.7, 0, 0, -math.pi / 2), (92.2, 0, 0, 0))
ARMS = {"puma560": (puma560, dh.PUMA560_STANDARD_DH), "ur5": (ur5, dh.UR5_STANDARD_DH), "ur10": (ur5, UR10)}


def fk(table, q):
    """The flange's pose by kinelib's tree FK of the table: (4, 4) or (N, 4, 4)."""
    q = np.asarray(q, dtype=float)
    return sixr_tree(table).transform("flange", "base", {j: q[..., i] for i, j in enumerate(JOINTS)},
                                      limits="ignore")


def pose_errors(table, branches, T):
    """(position mm, rotation rad) error of each branch against the target T."""
    F = fk(table, np.array(branches, dtype=float).reshape(-1, 6)).reshape(-1, 4, 4)
    pos = np.linalg.norm(F[:, :3, 3] - T[:3, 3], axis=1)
    # ‖R1 − R2‖_F = 2√2 sin(θ/2): exact for small angles, where acos of the trace is not
    diff = np.linalg.norm((F[:, :3, :3] - T[:3, :3]).reshape(len(F), -1), axis=1)
    return pos, 2 * np.arcsin(np.clip(diff / (2 * math.sqrt(2)), 0, 1))


def assert_all_reach(table, result, T):
    assert len(result) > 0, result.reason
    pos, rot = pose_errors(table, list(result), T)
    assert pos.max() <= POS_TOL, pos
    assert rot.max() <= ROT_TOL, rot


def contains(result, q, tol=1e-7):
    if not len(result):
        return False
    d = np.abs(wrap_angle(np.array(list(result)) - np.asarray(q))).max(axis=1)
    return bool(d.min() <= tol)


def distinct(branches, tol=1e-6):
    out = []
    for b in branches:
        if all(np.abs(wrap_angle(np.subtract(b, o))).max() > tol for o in out):
            out.append(b)
    return out


def random_q(rng, n):
    return rng.uniform(-math.pi, math.pi, (n, 6))


# ----------------------------------------------------------------------------- round trips by FK
@pytest.mark.parametrize("arm", list(ARMS))
def test_fk_of_random_q_comes_back_and_every_branch_reaches(arm):
    solver, table = ARMS[arm]
    rng = np.random.default_rng(190)
    eight = 0
    for q in random_q(rng, 60):
        T = fk(table, q)
        r = solver(T, table=table)
        assert r.success and r.reason is None and r.singular is None
        assert contains(r, q), (q, list(r))
        assert_all_reach(table, r, T)
        assert len(distinct(list(r))) == len(r) == len(r.names) == len(set(r.names))
        eight += len(r) == 8
        # the Puma's left and right arms reach the same wrist centres: always eight away from singularities;
        # the UR's two shoulders put p4 in different places, so the other shoulder may be out of reach
        # (ur-analytic-ik's counts agree, test_ur5_matches_ur_analytic_ik_fixture)
        assert len(r) == 8 if arm == "puma560" else len(r) in (2, 4, 6, 8)
        assert r.residual == 0 and r.orientation_residual == 0
        assert r.q == dict(zip(JOINTS, r[0]))
    assert eight >= 20


@pytest.mark.parametrize("arm", list(ARMS))
def test_the_branch_of_q_has_q_s_name(arm):
    # the names are sign choices: the branch that gives q back is the same one for a family of q
    solver, table = ARMS[arm]
    rng = np.random.default_rng(191)
    for q in random_q(rng, 20):
        r = solver(fk(table, q), table=table)
        k = int(np.argmin(np.abs(wrap_angle(np.array(list(r)) - q)).max(axis=1)))
        shoulder, rest = r.names[k].split("-", 1)
        # shoulder: the wrist centre (Puma) / p5 (UR) on the −x1 side of joint 2 for "left"
        c1, s1 = math.cos(q[0] + table[0][1]), math.sin(q[0] + table[0][1])
        T = fk(table, q)
        point = T[:3, 3] - table[5][0] * T[:3, 2]
        x1 = point[0] * c1 + point[1] * s1
        assert (x1 < 0) == (shoulder == "left")
        if arm == "puma560":  # noflip: θ5 ≤ 0 (Robotics Toolbox's convention)
            assert (wrap_angle(q[4]) <= 0) == rest.endswith("noflip")
        else:  # wrist_up: θ5 ≥ 0
            assert (wrap_angle(q[4]) >= 0) == ("wrist_up" in rest)


@pytest.mark.parametrize("arm", ["puma560", "ur5"])
def test_elbow_up_is_the_elbow_above_the_shoulder_wrist_line(arm):
    # in joint 2's plane (x1, z): the elbow a2 (cos θ2, sin θ2) above the line from the shoulder to the
    # wrist point w (Puma: the wrist centre; UR: p4, frame 3's origin) ⇔ (w × e) / w_x > 0
    solver, table = ARMS[arm]
    tree = sixr_tree(table)
    rng = np.random.default_rng(199)
    checked = 0
    for q in random_q(rng, 40):
        T = fk(table, q)
        p5 = T[:3, 3] - table[5][0] * T[:3, 2]
        for name, b in zip(*(lambda r: (r.names, list(r)))(solver(T, table=table))):
            c1, s1 = math.cos(b[0]), math.sin(b[0])
            point = p5 if arm == "puma560" else tree.position("J4", dict(zip(JOINTS, b)), limits="ignore")
            w = (point[0] * c1 + point[1] * s1, point[2] - table[0][0])
            e = (table[1][2] * math.cos(b[1]), table[1][2] * math.sin(b[1]))
            above = (w[0] * e[1] - w[1] * e[0]) / w[0] > 0
            up = "-up-" in name or "elbow_up" in name
            same_side = (w[0] < 0) == (p5[0] * c1 + p5[1] * s1 < 0)
            assert (above == up) == (same_side or arm == "puma560"), (name, b)
            checked += 1
    assert checked >= 200


@pytest.mark.parametrize("arm", list(ARMS))
def test_batch_equals_one_target_at_a_time(arm):
    solver, table = ARMS[arm]
    rng = np.random.default_rng(192)
    qs = random_q(rng, 25)
    T = fk(table, qs)
    T[3, :3, 3] += 5000.0  # one unreachable target inside the batch
    batch = solver(T, table=table)
    assert batch.batch and batch.valid.shape == (8, 25) and len(batch.names) == 8
    assert not batch.success[3] and batch.success.sum() == 24 and batch.reason[3] and batch.reason[0] == ""
    for i in range(25):
        one = solver(T[i], table=table)
        kept = [tuple(float(v[i]) for v in b) for b, ok in zip(batch, batch.valid[:, i]) if ok]
        np.testing.assert_allclose(np.array(kept).reshape(-1, 6), np.array(list(one)).reshape(-1, 6), atol=1e-12)
        assert [n for n, ok in zip(batch.names, batch.valid[:, i]) if ok] == one.names
        for j in JOINTS:
            assert batch.q[j][i] == pytest.approx(one.q[j], abs=1e-12)
        assert batch.residual[i] == pytest.approx(one.residual, abs=1e-9)
        assert batch.reason[i] == (one.reason or "")


@pytest.mark.parametrize("arm", list(ARMS))
def test_batch_branches_are_arrays_of_their_own(arm):
    """A batch's branches are kept uncopied (rows of the solver's one array): writing into one changes no
    other branch, no q and no target."""
    solver, table = ARMS[arm]
    T = fk(table, random_q(np.random.default_rng(193), 40))
    before = T.copy()
    r = solver(T, table=table)
    values = [v for b in r for v in b] + list(r.q.values())
    assert all(v.shape == (40,) for v in values)
    assert not any(np.shares_memory(a, b) for k, a in enumerate(values) for b in values[k + 1:])
    assert not any(np.shares_memory(v, T) for v in values)
    r[0][0][:] = 99.0
    assert all(not np.any(v == 99.0) for v in values[1:]) and np.array_equal(T, before)


def _as_one(batch, i):
    """Target i of a batch result as one target's (branches, names, q)."""
    keep = np.flatnonzero(batch.valid[:, i])
    return ([tuple(float(batch[b][j][i]) for j in range(6)) for b in keep], [batch.names[b] for b in keep],
            [float(batch.q[j][i]) for j in JOINTS])


@pytest.mark.parametrize("arm", ["ur5", "ur10"])
@pytest.mark.parametrize("limits", [None, UR5_LIMITS, [(-2.0, 2.5)] * 6])
def test_ur_one_target_in_floats_equals_the_array_path(arm, limits):
    # ur5 solves one target without a tool in Python floats (sixr._ur5_one, for speed) and hands the
    # singular, boundary and no-branch cases to the array path: the two must give the same answer
    from kinelib.ik import sixr
    _, table = ARMS[arm]
    rng = np.random.default_rng(193)
    T = fk(table, random_q(rng, 400))
    batch = ur5(T, table=table, limits=limits)
    geom, lim = sixr._ur_geometry(sixr._key(table)), sixr.check_limits(limits, 6)
    fast = 0
    for i in range(len(T)):
        fast += sixr._ur5_one(T[i], geom, lim) is not None
        one = ur5(T[i], table=table, limits=limits)
        branches, names, q = _as_one(batch, i)
        np.testing.assert_allclose(np.array(list(one)).reshape(-1, 6), np.array(branches).reshape(-1, 6),
                                   atol=1e-12, rtol=0)
        assert one.names == names and one.success == bool(batch.success[i]) and one.singular is None
        np.testing.assert_allclose([one.q[j] for j in JOINTS], q, atol=1e-12, rtol=0)
    assert fast >= (300 if limits is None or limits == UR5_LIMITS else 100)  # the float path was exercised


@pytest.mark.parametrize("case", ["wrist", "shoulder", "elbow", "unreachable", "tool", "nearly rigid"])
def test_ur_one_target_hands_singular_cases_to_the_array_path(case):
    from kinelib.ik import sixr
    table = dh.UR5_STANDARD_DH
    q = {"wrist": [0.6, -1.0, 1.2, -0.8, 0.0, 0.5], "elbow": [1.3, -0.8, 0.0, 0.9, -1.4, 0.2]}.get(
        case, [0.4, -1.2, 1.5, -0.6, 1.1, 0.3])
    if case == "shoulder":
        q = _ur_shoulder_q(0.3, -math.pi / 2 + 0.3, -0.6, 0.9, -0.7, table)
    T = fk(table, q)
    if case == "unreachable":
        T[:3, 3] += 5000.0
    if case == "nearly rigid":
        T[3, 0] = 1e-12  # inside the array path's tolerance, not the float path's exact check
    geom, lim = sixr._ur_geometry(sixr._key(table)), sixr.check_limits(None, 6)
    assert (sixr._ur5_one(T, geom, lim) is None) == (case != "tool")
    tool = np.eye(4) if case == "tool" else None
    one, batch = ur5(T, tool=tool), ur5(T[None], tool=tool)
    branches, names, q_batch = _as_one(batch, 0)
    assert one.names == names and (one.singular or "") == batch.singular[0]
    np.testing.assert_allclose(np.array(list(one)).reshape(-1, 6), np.array(branches).reshape(-1, 6), atol=1e-12)
    assert (case == "unreachable") == (not one.success)


@pytest.mark.parametrize("solver", [puma560, ur5])
def test_an_empty_batch_gives_an_empty_answer(solver):
    r = solver(np.zeros((0, 4, 4)))
    assert r.batch and r.valid.shape == (8, 0) and r.success.shape == (0,) and r.q["J1"].shape == (0,)


def test_tool_frame():
    rng = np.random.default_rng(193)
    tool = np.eye(4)
    tool[:3, 3] = [10.0, -20.0, 150.0]
    c, s = math.cos(0.4), math.sin(0.4)
    tool[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    for solver, table in ((puma560, dh.PUMA560_STANDARD_DH), (ur5, dh.UR5_STANDARD_DH)):
        q = random_q(rng, 1)[0]
        T = fk(table, q)
        with_tool = solver(T @ tool, table=table, tool=tool)
        np.testing.assert_allclose(np.array(list(with_tool)), np.array(list(solver(T, table=table))), atol=1e-9)


def test_the_table_is_read_not_hard_coded():
    # UR's published d1 is 89.159 mm (kinelib.dh may hold 89.459): each table's IK inverts its own FK
    rng = np.random.default_rng(194)
    for d1 in (89.159, 89.459, 120.0):
        table = ((d1, 0, 0, math.pi / 2),) + tuple(dh.UR5_STANDARD_DH[1:])
        q = random_q(rng, 1)[0]
        r = ur5(fk(table, q), table=table)
        assert contains(r, q)
        assert_all_reach(table, r, fk(table, q))
    # joint offsets in the table's θ column are taken off
    table = tuple((d, th, a, al) for (d, _, a, al), th in zip(dh.PUMA560_STANDARD_DH, (0.1, -0.2, 0.3, 0, 0.5, -0.6)))
    q = random_q(rng, 1)[0]
    r = puma560(fk(table, q), table=table)
    assert contains(r, q) and len(r) == 8


# ----------------------------------------------------------------------------- independent libraries
def _fixture(name):
    return json.loads((DATA / f"sixr_{name}.json").read_text())


def _rtb_name(config):
    return "-".join((dict(l="left", r="right")[config[0]], dict(u="up", d="down")[config[1]],
                     dict(n="noflip", f="flip")[config[2]]))


def _near_singular(q, stretched):
    return abs(math.sin(q[4])) < 1e-3 or abs(wrap_angle(q[2] - stretched)) < 1e-3


def test_puma_matches_robotics_toolbox_ikine_a_fixture():
    data = _fixture("puma560")
    table = data["table_mm"]
    np.testing.assert_allclose(np.array(table), np.array(dh.PUMA560_STANDARD_DH, float), atol=1e-9)
    generic = 0
    for case in data["cases"]:
        T = np.array(case["T"])
        r = puma560(T, table=table)
        theirs = {_rtb_name(c): s["q"] for c, s in case["ikine_a"].items() if s["success"]}
        if _near_singular(case["q"], data["stretched_theta3"]):
            assert_all_reach(table, r, T)  # near singular: ours reach; joint values are ill-conditioned there
            continue
        generic += 1
        assert sorted(r.names) == sorted(theirs)  # all eight, by the same names
        for name, q in zip(r.names, r):
            np.testing.assert_allclose(wrap_angle(np.subtract(q, theirs[name])), 0, atol=1e-9)
    assert generic >= 40


def test_puma_near_singular_fixture_cases_keep_the_toolbox_arm():
    data = _fixture("puma560")
    table = data["table_mm"]
    for case in data["cases"]:
        if not _near_singular(case["q"], data["stretched_theta3"]):
            continue
        r = puma560(np.array(case["T"]), table=table)
        # every arm (θ1, θ2, θ3) of the toolbox's answers is one of ours, to the conditioning of the case
        ours = np.array(list(r))[:, :3]
        for s in case["ikine_a"].values():
            assert np.abs(wrap_angle(ours - np.array(s["q"][:3]))).max(axis=1).min() < 1e-5


def test_ur5_matches_ur_analytic_ik_fixture():
    data = _fixture("ur5")
    table = data["table_mm"]
    assert table[0][0] == pytest.approx(89.159)  # the package's d1 (UR's published value)
    generic = eight = 0
    for case in data["cases"]:
        T = np.array(case["T"])
        r = ur5(T, table=table)
        assert_all_reach(table, r, T)
        theirs = np.array(case["solutions"])
        if abs(math.sin(case["q"][4])) < 1e-3 or abs(math.sin(case["q"][2])) < 1e-3:
            continue
        generic += 1
        assert len(r) == len(theirs)
        eight += len(r) == 8
        ours = np.array(list(r))
        d = np.abs(wrap_angle(ours[:, None, :] - theirs[None, :, :])).max(axis=2)
        assert d.min(axis=1).max() < 1e-9 and d.min(axis=0).max() < 1e-9  # the same solutions
    assert generic >= 40 and eight >= 15


def test_puma_matches_robotics_toolbox_live():
    rtb = pytest.importorskip("roboticstoolbox")
    robot = rtb.models.DH.Puma560()
    rng = np.random.default_rng(195)
    for q in random_q(rng, 10):
        T = robot.fkine(q).A
        T[:3, 3] *= 1000.0
        r = puma560(T)
        for name, ours in zip(r.names, r):
            config = "".join(part[0] for part in name.split("-"))
            theirs = robot.ikine_a(robot.fkine(q), config=config).q
            np.testing.assert_allclose(wrap_angle(np.subtract(ours, theirs)), 0, atol=1e-9)


def test_ur5_matches_ur_analytic_ik_live():
    ur = pytest.importorskip("ur_analytic_ik")
    table = _fixture("ur5")["table_mm"]
    rng = np.random.default_rng(196)
    for q in random_q(rng, 10):
        T = np.array(ur.ur5.forward_kinematics(*q))
        theirs = np.array(ur.ur5.inverse_kinematics(np.ascontiguousarray(T)))
        T[:3, 3] *= 1000.0
        ours = np.array(list(ur5(T, table=table)))
        d = np.abs(wrap_angle(ours[:, None, :] - theirs[None, :, :])).max(axis=2)
        assert len(ours) == len(theirs) and d.min(axis=1).max() < 1e-9 and d.min(axis=0).max() < 1e-9


@pytest.mark.parametrize("arm", ["puma560", "ur5"])
def test_numerical_solve_from_many_starts_finds_nothing_else(arm):
    # Levenberg-Marquardt from 48 random starts per target: every pose it converges to is one of the eight
    solver, table = ARMS[arm]
    tree = sixr_tree(table)
    rng = np.random.default_rng(197)
    found = 0
    for q in random_q(rng, 3):
        T = fk(table, q)
        ours = np.array(list(solver(T, table=table)))
        starts = random_q(rng, 48)
        r = solve(tree, "flange", np.repeat(T[None], 48, axis=0), q0={j: starts[:, i] for i, j in enumerate(JOINTS)},
                  restarts=0, tol=1e-6, rot_tol=1e-9)
        for k in np.flatnonzero(r.success):
            qk = np.array([r.q[j][k] for j in JOINTS])
            assert np.abs(wrap_angle(ours - qk)).max(axis=1).min() < 1e-4, qk
            found += 1
    assert found >= 20  # the check is not empty


# ----------------------------------------------------------------------------- singular cases
def test_puma_wrist_singular_theta5_zero_fixes_q4():
    table = dh.PUMA560_STANDARD_DH
    q = np.array([0.4, -0.3, 0.5, 0.9, 0.0, -0.4])
    T = fk(table, q)
    r = puma560(T)
    assert_all_reach(table, r, T)
    assert "wrist: θ5 = 0" in r.singular
    arm = [b for b in r if np.allclose(wrap_angle(np.subtract(b[:3], q[:3])), 0, atol=1e-9)]
    assert len(arm) == 1  # noflip and flip are one family: listed once
    b = arm[0]
    assert b[3] == 0.0 and abs(b[4]) < 1e-9 and wrap_angle(b[5] - (q[3] + q[5])) == pytest.approx(0, abs=1e-9)
    assert len(r) == 7  # the other three arms are not singular


@pytest.mark.parametrize("theta5", [1e-6, -1e-6, 1e-8, 1e-11, math.pi - 1e-7])
def test_puma_near_wrist_singular(theta5):
    table = dh.PUMA560_STANDARD_DH
    q = np.array([-1.1, 0.7, -0.4, 0.3, theta5, 1.2])
    T = fk(table, q)
    r = puma560(T)
    assert_all_reach(table, r, T)
    arm = [b for b in r if np.allclose(wrap_angle(np.subtract(b[:3], q[:3])), 0, atol=1e-9)]
    assert arm and all(wrap_angle(b[3] + b[5] - q[3] - q[5]) == pytest.approx(0, abs=1e-6)
                       or wrap_angle(b[3] - b[5] - q[3] + q[5]) == pytest.approx(0, abs=1e-6) for b in arm
                       if abs(math.sin(b[4])) < 1e-5 and b[4] * theta5 >= 0)


@pytest.mark.parametrize("delta", [0.0, 1e-6, -1e-6])
def test_puma_elbow_stretched(delta):
    table = dh.PUMA560_STANDARD_DH
    stretched = -math.atan2(table[3][0], table[2][2])
    q = np.array([0.5, 0.2, stretched + delta, 0.3, 0.8, -0.5])
    T = fk(table, q)
    r = puma560(T)
    assert_all_reach(table, r, T)
    if delta == 0.0:
        assert "elbow: stretched" in r.singular and len(r) == 4  # up and down coincide
    assert any(np.allclose(wrap_angle(np.subtract(b, q)), 0, atol=1e-5) for b in r)


@pytest.mark.parametrize("delta", [0.0, 1e-6])
def test_puma_shoulder_boundary(delta):
    # the wrist centre exactly (or 1e-6 rad from) d2 + d3 from joint 1's axis: left and right coincide
    table = dh.PUMA560_STANDARD_DH
    D = table[1][0] + table[2][0]
    rho = D / math.cos(delta)
    pw = np.array([rho * math.sin(0.7), -rho * math.cos(0.7), 900.0])
    T = np.eye(4)
    T[:3, :3] = fk(table, [0.7, 0.1, -0.2, 0.3, 0.9, 0.4])[:3, :3]
    T[:3, 3] = pw
    r = puma560(T)
    assert_all_reach(table, r, T)
    if delta == 0.0:
        assert "left and right coincide" in r.singular and len(r) == 4


def test_puma_without_shoulder_offset_wrist_centre_on_the_axis():
    # d3 = 0: the wrist centre on joint 1's axis leaves θ1 free; q1 is fixed at 0 and the result says so
    table = list(dh.PUMA560_STANDARD_DH)
    table[2] = (0.0,) + tuple(table[2][1:])
    T = np.eye(4)
    T[:3, 3] = [0.0, 0.0, 1200.0]
    r = puma560(T, table=table)
    assert_all_reach(table, r, T)
    assert "θ1 is free" in r.singular and all(b[0] == 0.0 for b in r) and len(r) == 4
    assert all(n.startswith("right") for n in r.names)


def _ur_shoulder_q(theta1, theta2, theta3, theta5, theta6, table):
    """θ4 putting p5 exactly d4 from joint 1's axis: a2 cos θ2 + a3 cos θ23 + d5 sin θ234 = 0."""
    a2, a3, d5 = table[1][2], table[2][2], table[4][0]
    x = a2 * math.cos(theta2) + a3 * math.cos(theta2 + theta3)
    theta234 = math.asin(-x / d5)
    return np.array([theta1, theta2, theta3, theta234 - theta2 - theta3, theta5, theta6])


@pytest.mark.parametrize("delta", [0.0, 1e-6, -1e-6])
def test_ur5_shoulder_singularity(delta):
    table = dh.UR5_STANDARD_DH
    q = _ur_shoulder_q(0.3, -math.pi / 2 + 0.3, -0.6, 0.9, -0.7, table)
    q[3] += delta
    T = fk(table, q)
    r = ur5(T)
    assert_all_reach(table, r, T)
    p5 = T[:3, 3] - table[5][0] * T[:3, 2]
    if delta == 0.0:
        assert math.hypot(p5[0], p5[1]) == pytest.approx(table[3][0], abs=1e-9)
        assert "shoulder singularity" in r.singular and len(r) == 4  # left and right coincide
        assert contains(r, q, tol=1e-6)


def test_ur5_wrist_singular_theta5_zero_fixes_q6():
    table = dh.UR5_STANDARD_DH
    q = np.array([0.6, -1.0, 1.2, -0.8, 0.0, 0.5])
    T = fk(table, q)
    r = ur5(T)
    assert_all_reach(table, r, T)
    assert "wrist: sin θ5 = 0" in r.singular
    same_base = [b for b in r if abs(wrap_angle(b[0] - q[0])) < 1e-9]
    assert len(same_base) == 2 and all(b[5] == 0.0 and b[4] == 0.0 for b in same_base)  # elbow up, down
    assert len(r) == 6


@pytest.mark.parametrize("theta5", [1e-6, -1e-6, 1e-9, math.pi - 1e-7])
def test_ur5_near_wrist_singular(theta5):
    table = dh.UR5_STANDARD_DH
    q = np.array([-0.6, -1.9, -1.2, 0.8, theta5, -2.5])
    T = fk(table, q)
    r = ur5(T)
    assert_all_reach(table, r, T)
    assert len(r) >= 6


@pytest.mark.parametrize("delta", [0.0, 1e-6, -1e-6])
def test_ur5_elbow_stretched(delta):
    table = dh.UR5_STANDARD_DH
    q = np.array([1.3, -0.8, delta, 0.9, -1.4, 0.2])
    T = fk(table, q)
    r = ur5(T)
    assert_all_reach(table, r, T)
    if delta == 0.0:
        assert "elbow: stretched" in r.singular
        mine = [b for b in r if abs(wrap_angle(b[0] - q[0])) < 1e-9 and abs(wrap_angle(b[4] - q[4])) < 1e-9]
        assert len(mine) == 1  # q's shoulder and wrist: elbow up and down coincide, listed once
    assert any(np.allclose(wrap_angle(np.subtract(b, q)), 0, atol=1e-5) for b in r)


# ----------------------------------------------------------------------------- joint limits
def test_puma_limits_keep_exactly_the_branches_inside():
    table = dh.PUMA560_STANDARD_DH
    rng = np.random.default_rng(198)
    lo, hi = np.array(PUMA560_LIMITS).T
    kept_some = dropped_some = 0
    for _ in range(30):
        q = rng.uniform(lo, hi)
        T = fk(table, q)
        free = puma560(T)
        limited = puma560(T, limits=PUMA560_LIMITS)
        assert contains(limited, q)  # q itself is inside
        for b in limited:
            assert np.all(np.array(b) >= lo - 1e-12) and np.all(np.array(b) <= hi + 1e-12)
        # each kept branch is a free one shifted by multiples of 2π; each free one that fits is kept
        fits = [b for b in free if all(np.ceil((l - 1e-9 - v) / (2 * math.pi)) * 2 * math.pi + v <= h + 1e-9
                                       for v, l, h in zip(b, lo, hi))]
        assert len(limited) == len(fits)
        assert set(limited.names) <= set(free.names)
        kept_some += len(limited)
        dropped_some += len(free) - len(limited)
    assert kept_some and dropped_some  # the limits do something


def test_limits_prefer_the_wrapped_angle_and_shift_by_2pi_into_the_range():
    table = dh.UR5_STANDARD_DH
    q = np.array([0.4, -1.2, 1.5, -0.6, 1.1, 0.3])
    r = ur5(fk(table, q), limits=UR5_LIMITS)
    assert len(r) == 8 and contains(r, q)  # ±2π: every branch, each joint in (−π, π]
    shifted = ur5(fk(table, q), limits=[(math.pi, 3 * math.pi)] + [None] * 5)
    assert all(math.pi <= b[0] <= 3 * math.pi for b in shifted) and len(shifted) == 8
    none = ur5(fk(table, q), limits=[(0.0, 0.1)] + [None] * 5)
    assert none == [] and not none.success and none.reason == "no branch reaches the target within the joint limits"
    assert 0.0 <= none.q["J1"] <= 0.1  # the closest guess is clipped onto the limits


# ----------------------------------------------------------------------------- failure paths
def test_unreachable_targets_give_an_empty_result_with_a_reason():
    far = np.eye(4)
    far[:3, 3] = [3000.0, 0.0, 0.0]
    for solver, table in ((puma560, dh.PUMA560_STANDARD_DH), (ur5, dh.UR5_STANDARD_DH)):
        r = solver(far)
        assert r == [] and isinstance(r, IKResult) and not r.success
        assert "out of reach" in r.reason
        assert set(r.q) == set(JOINTS) and all(np.isfinite(v) for v in r.q.values())
        pos, rot = pose_errors(table, [tuple(r.q[j] for j in JOINTS)], far)
        assert r.residual == pytest.approx(pos[0], abs=1e-9) and r.residual > 1000
        assert r.orientation_residual == pytest.approx(rot[0], abs=1e-9)
    inside = np.eye(4)
    inside[:3, 3] = [20.0, 0.0, 800.0]
    assert "shoulder offset" in puma560(inside).reason
    assert "d4" in ur5(inside).reason


@pytest.mark.parametrize("solver", [puma560, ur5])
def test_bad_targets_raise_naming_the_argument(solver):
    skew = np.eye(4)
    skew[0, 1] = 0.3
    with pytest.raises(ValueError, match="target is not a rigid transform"):
        solver(skew)
    with pytest.raises(ValueError, match="target is not a rigid transform"):
        solver(np.diag([1.0, 1.0, -1.0, 1.0]))  # a reflection
    bottom = np.eye(4)
    bottom[3, 0] = 1.0
    with pytest.raises(ValueError, match="bottom row"):
        solver(bottom)
    with pytest.raises(ValueError, match="target must have shape"):
        solver(np.eye(3))
    with pytest.raises(ValueError, match="target must be finite"):
        solver(np.full((4, 4), np.nan))
    with pytest.raises(TypeError, match="target must be a 4x4 pose"):
        solver("pose")
    with pytest.raises(ValueError, match="tool is not a rigid transform"):
        solver(np.eye(4), tool=skew)
    with pytest.raises(ValueError, match="expected 6"):
        solver(np.eye(4), limits=[(0, 1)] * 5)


def test_tables_of_the_wrong_structure_are_refused():
    with pytest.raises(ValueError, match="table is not a Puma 560-like arm.*row 3"):
        puma560(np.eye(4), table=dh.UR5_STANDARD_DH)
    with pytest.raises(ValueError, match="table is not a UR-like arm.*row 3"):
        ur5(np.eye(4), table=dh.PUMA560_STANDARD_DH)
    wrist = list(dh.PUMA560_STANDARD_DH)
    wrist[4] = (10.0, 0.0, 0.0, -math.pi / 2)  # d5 ≠ 0: not a spherical wrist
    with pytest.raises(ValueError, match="d5 = 10"):
        puma560(np.eye(4), table=wrist)
    with pytest.raises(ValueError, match="6 finite standard DH rows"):
        ur5(np.eye(4), table=dh.UR5_STANDARD_DH[:5])
