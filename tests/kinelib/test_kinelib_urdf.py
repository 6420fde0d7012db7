"""``kinelib.urdf.read_urdf``: a URDF becomes a kinelib tree with the same FK and Jacobians.

Sources of truth, by group: an independent reader, Pinocchio (cross-checked by yourdfpy), on the UR5 and
Panda URDFs of ``example-robot-data``, on Calliope's URDF and on a made-up arm with skew axes, stored in
``tests/kinelib/data/urdf_fixtures.json`` by ``tools/urdf_fixtures.py`` (and live, where the libraries are
installed); ``kinelib.robots.calliope()`` against ``calliope.urdf``, which ``tools/calliope_urdf.py`` writes
from ``reference/robots.md``; hand-computed one-joint robots (Rodrigues' rotation about a skew axis, rpy's
order, mimic); and every refusal, each naming the element."""

import importlib.util
import re
import json
import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from kinelib import rot_x, rot_y, rot_z, translate
from kinelib.ik import chain_joints, jacobian
from kinelib.orientation import matrix_from_axis_angle
from kinelib.robots import calliope
from kinelib.urdf import read_urdf
import kinelib.urdf

DATA = pathlib.Path(__file__).parent / "data"
ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = json.loads((DATA / "urdf_fixtures.json").read_text(encoding="utf-8"))
RNG_SEED = 19


def one_joint(joint_xml, extra_links=""):
    return f"""<robot name="t"><link name="a"/><link name="b"/>{extra_links}
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/>{joint_xml}</joint></robot>"""


def _mm(tree, q):
    """A URDF configuration (m, rad) in kinelib's units: prismatic joint values in mm."""
    return {name: v * 1000 if tree[name].kind == "prismatic" else v for name, v in q.items()}


def _pinocchio_jacobian(tree, tip, columns, mimic):
    """Pinocchio's columns in kinelib's order and units: a mimic joint's column added to its leader's."""
    names = chain_joints(tree, tip)
    J = np.zeros((6, len(names)))
    for k, name in enumerate(names):
        J[:, k] = columns[name]
        for follower, (leader, gain, _) in mimic.items():
            if leader == name:
                J[:, k] += gain * np.array(columns[follower])
        if tree[name].kind == "revolute":
            J[:3, k] *= 1000  # m/rad -> mm/rad; a prismatic column's m/m is mm/mm
    return J


# ----------------------------------------------------------------------------- against Pinocchio (fixture)


@pytest.mark.parametrize("name", sorted(FIXTURES["robots"]))
class TestAgainstPinocchioFixture:
    def test_fk_of_every_link(self, name):
        fixture = FIXTURES["robots"][name]
        tree = read_urdf(DATA / name)
        assert tree.root == fixture["root"]
        for i, q in enumerate(fixture["configurations"]):
            for link, poses in fixture["frames"].items():
                expected = np.array(poses[i])
                expected[:3, 3] *= 1000
                np.testing.assert_allclose(tree.to_base(link, _mm(tree, q)), expected, atol=1e-9,
                                           err_msg=f"{name}: {link}, configuration {i}")

    def test_jacobians(self, name):
        fixture = FIXTURES["robots"][name]
        tree = read_urdf(DATA / name)
        for tip, per_q in fixture["jacobians"].items():
            for i, q in enumerate(fixture["configurations"]):
                expected = _pinocchio_jacobian(tree, tip, per_q[i], fixture["mimic"])
                np.testing.assert_allclose(jacobian(tree, tip, _mm(tree, q)), expected, atol=1e-8,
                                           err_msg=f"{name}: {tip}, configuration {i}")

    def test_the_same_in_metres(self, name):
        fixture = FIXTURES["robots"][name]
        tree = read_urdf(DATA / name, units="m")
        q = fixture["configurations"][0]
        for link, poses in fixture["frames"].items():
            np.testing.assert_allclose(tree.to_base(link, q), poses[0], atol=1e-12)

    def test_a_batch_is_the_configurations_one_by_one(self, name):
        fixture = FIXTURES["robots"][name]
        tree = read_urdf(DATA / name)
        qs = [_mm(tree, q) for q in fixture["configurations"]]
        batch = {joint: np.array([q[joint] for q in qs]) for joint in qs[0]}
        link = next(iter(fixture["jacobians"]))
        stack = tree.to_base(link, batch)
        for i, q in enumerate(qs):
            np.testing.assert_allclose(stack[i], tree.to_base(link, q), atol=1e-9)


def test_the_fixture_covers_what_it_says():
    robots = FIXTURES["robots"]
    assert set(robots) == {"ur5_robot.urdf", "panda.urdf", "calliope.urdf", "skew_axes.urdf"}
    for fixture in robots.values():
        assert len(fixture["configurations"]) >= 5
        assert fixture["pinocchio_vs_yourdfpy"] < 1e-9   # the second opinion agreed when it was made
    assert robots["panda.urdf"]["mimic"] == {"panda_finger_joint2": ["panda_finger_joint1", 1.0, 0.0]}


# ----------------------------------------------------------------------------- against Pinocchio (live)


def _random_values(pin, model, tree, name):
    """A random configuration of Pinocchio's model (its q) and the same as kinelib joint values (m, rad)."""
    q = pin.randomConfiguration(model)
    values = {}
    for k, joint in enumerate(model.names[1:], start=1):
        j = model.joints[k]
        values[joint] = float(np.arctan2(q[j.idx_q + 1], q[j.idx_q]) if j.nq == 2 else q[j.idx_q])
    mimic = {j.get("name") for j in ET.parse(DATA / name).getroot().findall("joint") if j.find("mimic") is not None}
    for follower in sorted(mimic):  # Pinocchio is built without its mimic option: give the follower its value
        q[model.joints[model.getJointId(follower)].idx_q] = tree[follower].gain * values[tree[follower].follows]
        del values[follower]
    return q, values, {f: (tree[f].follows, tree[f].gain, 0.0) for f in mimic}


LIVE = (("ur5_robot.urdf", "tool0"), ("skew_axes.urdf", "tip"), ("panda.urdf", "panda_hand_tcp"),
        ("calliope.urdf", "GripperFrame"))


@pytest.mark.parametrize("name, tip", LIVE)
def test_live_against_pinocchio(name, tip):
    pin = pytest.importorskip("pinocchio")
    pin.seed(RNG_SEED)
    model = pin.buildModelFromUrdf(str(DATA / name))
    data = model.createData()
    tree = read_urdf(DATA / name)
    fid = model.getFrameId(tip, pin.FrameType.BODY)
    for _ in range(5):
        q, values, mimic = _random_values(pin, model, tree, name)
        pin.framesForwardKinematics(model, data, q)
        expected = data.oMf[fid].homogeneous.copy()
        expected[:3, 3] *= 1000
        np.testing.assert_allclose(tree.to_base(tip, _mm(tree, values)), expected, atol=1e-9)
        pin.computeJointJacobians(model, data, q)
        J = pin.computeFrameJacobian(model, data, q, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        columns = {joint: J[:, model.joints[k].idx_v] for k, joint in enumerate(model.names[1:], start=1)}
        np.testing.assert_allclose(jacobian(tree, tip, _mm(tree, values)),
                                   _pinocchio_jacobian(tree, tip, columns, mimic), atol=1e-8)


@pytest.mark.parametrize("name, tip", LIVE)
def test_live_against_yourdfpy(name, tip):
    yourdfpy = pytest.importorskip("yourdfpy")
    rng = np.random.default_rng(RNG_SEED)
    other = yourdfpy.URDF.load(str(DATA / name), load_meshes=False, build_collision_scene_graph=False,
                               load_collision_meshes=False)
    tree = read_urdf(DATA / name)
    for _ in range(5):
        values = {}
        for joint in tree.joints:
            lo, hi = tree[joint].limits or (-np.pi, np.pi)
            values[joint] = float(rng.uniform(lo, hi)) / (1000 if tree[joint].kind == "prismatic" else 1)
        other.update_cfg({j: v for j, v in values.items() if j in other.actuated_joint_names})
        theirs = other.get_transform(tip, other.base_link).copy()
        theirs[:3, 3] *= 1000
        np.testing.assert_allclose(tree.to_base(tip, _mm(tree, values)), theirs, atol=1e-9)


# ----------------------------------------------------------------------------- Calliope from reference/robots.md


def _calliope_frame(frame):
    """calliope.urdf's link for a frame of kinelib.robots.calliope(): X_link for a movable X, X itself if fixed."""
    return frame if calliope()[frame].kind == "fixed" else f"{frame}_link"


class TestCalliope:
    def test_the_file_is_what_the_script_writes(self):
        spec = importlib.util.spec_from_file_location("calliope_urdf", ROOT / "tools" / "calliope_urdf.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        # The same text, numbers to 1e-12: the script's trigonometry may differ in the last bit on
        # another CPU (the committed file was written on one; Prescott's kernel printed 4625997165
        # where it has 46259971654).
        number = re.compile(r"-?\d+\.\d+(?:e-?\d+)?")
        ours, committed = module.urdf(), (DATA / "calliope.urdf").read_text(encoding="utf-8")
        assert number.split(ours) == number.split(committed)
        np.testing.assert_allclose([float(x) for x in number.findall(ours)],
                                   [float(x) for x in number.findall(committed)], rtol=1e-12, atol=1e-15)

    def test_same_joints_limits_and_kinds(self):
        ours, theirs = read_urdf(DATA / "calliope.urdf"), calliope()
        assert ours.joints == theirs.joints
        for joint in theirs.joints:
            if theirs[joint].continuous:  # the .kin file's ±100 for the wheels are not angles; URDF has none
                assert ours[joint].continuous and ours[joint].limits is None
            else:
                np.testing.assert_allclose(ours[joint].limits, theirs[joint].limits, atol=1e-15)

    def test_fk_of_every_frame(self):
        ours, theirs = read_urdf(DATA / "calliope.urdf"), calliope()
        rng = np.random.default_rng(RNG_SEED)
        q = {j: rng.uniform(*(theirs[j].limits if not theirs[j].continuous else (-10, 10)), 50) for j in theirs.joints}
        for frame in theirs.frames:
            np.testing.assert_allclose(ours.to_base(_calliope_frame(frame), q), theirs.to_base(frame, q), atol=1e-9,
                                       err_msg=frame)

    def test_jacobians(self):
        ours, theirs = read_urdf(DATA / "calliope.urdf"), calliope()
        rng = np.random.default_rng(RNG_SEED)
        q = {j: rng.uniform(*(theirs[j].limits if not theirs[j].continuous else (-10, 10)), 20) for j in theirs.joints}
        for frame in ("GripperFrame", "CameraFrame", "LeftFingerFrame"):
            assert chain_joints(ours, frame) == chain_joints(theirs, frame)
            np.testing.assert_allclose(jacobian(ours, frame, q), jacobian(theirs, frame, q), atol=1e-9)


# ----------------------------------------------------------------------------- the UR5 URDF against UR's DH table

# Universal Robots' published standard DH table of the UR5 (mm, rad; "Parameters for calculations of kinematics
# and dynamics"), retyped: d1 = 89.159 as in the URDF (kinelib.dh.UR5_STANDARD_DH has 89.459, Robotics
# Toolbox's value; 0.3 mm higher).
UR5_PUBLISHED = [(89.159, 0, 0, np.pi / 2), (0, 0, -425.0, 0), (0, 0, -392.25, 0), (109.15, 0, 0, np.pi / 2),
                 (94.65, 0, 0, -np.pi / 2), (82.3, 0, 0, 0)]


def test_ur5_urdf_is_urs_dh_table():
    # ur_description's "base" frame is UR's DH base, its "tool0" the DH tool frame: equal for every q (to the
    # URDF's π/2, written 1.57079632679)
    from kinelib import chain_fk, standard_to_tree

    ur5 = read_urdf(DATA / "ur5_robot.urdf")
    names = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
             "wrist_3_joint"]
    q = np.random.default_rng(RNG_SEED).uniform(-np.pi, np.pi, (30, 6))
    rows = standard_to_tree(UR5_PUBLISHED)
    np.testing.assert_allclose(ur5.transform("tool0", "base", dict(zip(names, q.T))),
                               chain_fk(rows, [*q.T, np.zeros(30)]), atol=1e-7)


# ----------------------------------------------------------------------------- units


class TestUnits:
    def test_lengths_become_exact_millimetres(self):
        ur5 = read_urdf(DATA / "ur5_robot.urdf")
        # the file's 0.089159 m is the tree's 89.159 mm, the float that the text 89.159 reads as
        assert ur5.to_base("shoulder_link")[2, 3] == 89.159
        np.testing.assert_allclose(ur5.to_base("tool0")[:3, 3], [817.25, 191.45, -5.491], atol=1e-9)

    def test_metres_on_request(self):
        ur5_mm, ur5_m = read_urdf(DATA / "ur5_robot.urdf"), read_urdf(DATA / "ur5_robot.urdf", units="m")
        q = {"shoulder_lift_joint": -1.0, "elbow_joint": 0.5}
        np.testing.assert_allclose(ur5_m.position("tool0", q) * 1000, ur5_mm.position("tool0", q), atol=1e-9)

    def test_prismatic_values_and_limits_are_millimetres(self):
        panda = read_urdf(DATA / "panda.urdf")
        assert panda["panda_finger_joint1"].limits == (0.0, 40.0)   # the file's 0 .. 0.04 m
        open_ = panda.transform("panda_leftfinger", "panda_hand", {"panda_finger_joint1": 25.0})
        shut = panda.transform("panda_leftfinger", "panda_hand", {"panda_finger_joint1": 0.0})
        np.testing.assert_allclose(open_[:3, 3] - shut[:3, 3], [0, 25, 0], atol=1e-12)
        right = panda.transform("panda_rightfinger", "panda_hand", {"panda_finger_joint1": 25.0})
        np.testing.assert_allclose(right[:3, 3] - shut[:3, 3] * [1, -1, 1], [0, -25, 0], atol=1e-12)

    def test_prismatic_mimic_offset_is_millimetres(self):
        tree = read_urdf("""<robot name="t"><link name="a"/><link name="b"/><link name="c"/>
          <joint name="s" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
            <limit lower="-1" upper="1"/></joint>
          <joint name="f" type="prismatic"><parent link="a"/><child link="c"/><axis xyz="1 0 0"/>
            <mimic joint="s" multiplier="2" offset="0.005"/></joint></robot>""")
        np.testing.assert_allclose(tree.position("c", {"s": 10.0}), [25.0, 0, 0], atol=1e-12)

    def test_a_mimic_across_kinds_converts_its_multiplier(self):
        # a slide of 0.01 m per radian of the leader: 10 mm per rad
        tree = read_urdf("""<robot name="t"><link name="a"/><link name="b"/><link name="c"/>
          <joint name="r" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
          <joint name="s" type="prismatic"><parent link="a"/><child link="c"/><axis xyz="1 0 0"/>
            <mimic joint="r" multiplier="0.01"/></joint></robot>""")
        np.testing.assert_allclose(tree.position("c", {"r": 2.0}), [20.0, 0, 0], atol=1e-12)
        metres = read_urdf(DATA / "skew_axes.urdf", units="m")
        assert metres["j5"].gain == -0.5

    def test_bad_units(self):
        with pytest.raises(ValueError, match="units must be 'mm'"):
            read_urdf(DATA / "ur5_robot.urdf", units="cm")


# ----------------------------------------------------------------------------- small robots by hand


class TestByHand:
    @pytest.mark.parametrize("axis", [(1, 1, 0), (0.6, -0.8, 0), (1, 2, 3), (0, 0, -1), (0, -1, 0)])
    def test_an_axis_in_any_direction(self, axis):
        # a turn q about the axis through the joint's origin: Rodrigues' rotation, placed at the origin
        xyz, rpy = (0.1, -0.05, 0.2), (0.3, -0.2, 0.9)
        tree = read_urdf(one_joint(f'<origin xyz="{" ".join(map(str, xyz))}" rpy="{" ".join(map(str, rpy))}"/>'
                                   f'<axis xyz="{" ".join(map(str, axis))}"/><limit lower="-4" upper="4"/>'))
        origin = translate(*(1000 * np.array(xyz))) @ rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0])
        for q in (-2.0, 0.0, 0.7, 3.1):
            turn = np.eye(4)
            turn[:3, :3] = matrix_from_axis_angle(axis, q)
            np.testing.assert_allclose(tree.to_base("b", {"j": q}), origin @ turn, atol=1e-9)

    def test_random_robots_against_the_urdf_formula(self):
        # 40 random trees, every joint kind, axes exactly along ±z and ±x, a hair off z (the tilted frame's
        # case), and anywhere: every link's pose is the URDF's own product origin · motion, written out here
        rng = np.random.default_rng(RNG_SEED)
        special = [(0, 0, 1), (0, 0, -1), (1, 0, 0), (-1, 0, 0), (1e-7, 0, 1), (0, -3e-4, 1), (2e-13, 0, -1)]
        for trial in range(40):
            n = int(rng.integers(1, 7))
            joints, parents, kinds = [], [], []
            for i in range(1, n + 1):
                parent = int(rng.integers(0, i))
                kind = str(rng.choice(["revolute", "continuous", "prismatic", "fixed"]))
                axis = special[int(rng.integers(len(special)))] if rng.random() < 0.5 else tuple(rng.normal(size=3))
                xyz = tuple(rng.uniform(-0.3, 0.3, 3)) if rng.random() < 0.8 else (0.0, 0.0, 0.0)
                rpy = tuple(rng.uniform(-np.pi, np.pi, 3)) if rng.random() < 0.6 else (0.0, 0.0, 0.0)
                joints.append((kind, parent, np.array(axis, float), xyz, rpy))
            text = [f'<robot name="r{trial}">'] + [f'<link name="L{i}"/>' for i in range(n + 1)]
            for i, (kind, parent, axis, xyz, rpy) in enumerate(joints, start=1):
                text.append(f'<joint name="j{i}" type="{kind}"><parent link="L{parent}"/><child link="L{i}"/>'
                            f'<origin xyz="{" ".join(map(repr, map(float, xyz)))}" '
                            f'rpy="{" ".join(map(repr, map(float, rpy)))}"/>'
                            f'<axis xyz="{" ".join(map(repr, map(float, axis)))}"/>'
                            f'<limit lower="-10" upper="10"/></joint>')
            tree = read_urdf("".join(text) + "</robot>")
            for _ in range(3):
                q = {f"j{i}": float(rng.uniform(-0.2, 0.2) if kind == "prismatic" else rng.uniform(-np.pi, np.pi))
                     for i, (kind, *_) in enumerate(joints, start=1) if kind != "fixed"}
                poses = {0: np.eye(4)}
                for i, (kind, parent, axis, xyz, rpy) in enumerate(joints, start=1):
                    origin = np.eye(4)
                    origin[:3, :3] = (rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0]))[:3, :3]
                    origin[:3, 3] = xyz
                    motion = np.eye(4)
                    if kind in ("revolute", "continuous"):
                        motion[:3, :3] = matrix_from_axis_angle(axis, q[f"j{i}"])
                    elif kind == "prismatic":
                        motion[:3, 3] = axis / np.linalg.norm(axis) * q[f"j{i}"]
                    poses[i] = poses[parent] @ origin @ motion
                q_mm = {name: v * 1000 if tree[name].kind == "prismatic" else v for name, v in q.items()}
                for i in range(1, n + 1):
                    expected = poses[i].copy()
                    expected[:3, 3] *= 1000
                    np.testing.assert_allclose(tree.to_base(f"L{i}", q_mm), expected, rtol=0, atol=5e-8,
                                               err_msg=f"trial {trial}, link L{i}: {joints[i - 1]}")

    def test_a_nearly_vertical_axis_goes_round_a_tilted_frame(self):
        tree = read_urdf(one_joint('<origin xyz="0.1 0.2 0"/><axis xyz="0.00001 0 1"/><limit lower="-4" upper="4"/>'))
        assert tree.frames[:3] == ["a", "j[0]", "j"]
        assert max(abs(tree["j"].d), abs(tree["j"].r)) < 1000   # no far-away common normal
        exact = read_urdf(one_joint('<origin xyz="0.1 0.2 0"/><axis xyz="0 0 1"/><limit lower="-4" upper="4"/>'))
        assert "j[0]" not in exact

    def test_the_default_axis_is_x(self):
        tree = read_urdf(one_joint('<limit lower="-1" upper="1"/>'))
        np.testing.assert_allclose(tree.to_base("b", {"j": 0.5}), rot_x(0.5), atol=1e-12)

    def test_rpy_is_roll_then_pitch_then_yaw_about_fixed_axes(self):
        tree = read_urdf(one_joint('<origin rpy="0.1 0.2 0.3"/><limit lower="-1" upper="1"/>'))
        np.testing.assert_allclose(tree.to_base("b"), rot_z(0.3) @ rot_y(0.2) @ rot_x(0.1), atol=1e-12)

    def test_continuous_and_limits(self):
        tree = read_urdf(one_joint('<limit lower="-0.5" upper="1.5"/>'))
        assert tree["j"].limits == (-0.5, 1.5)
        with pytest.raises(ValueError, match="outside its limits"):
            tree.to_base("b", {"j": 2.0})
        free = read_urdf(one_joint("").replace('type="revolute"', 'type="continuous"'))
        assert free["j"].continuous and free["j"].limits is None
        free.to_base("b", {"j": 100.0})

    def test_a_mimic_joint_follows(self):
        tree = read_urdf(DATA / "skew_axes.urdf")
        assert tree.joints == ["j1", "j2", "j3", "j4"]
        assert tree["j5"].follows == "j1" and tree["j5"].gain == -0.5 and tree["j5"].q_offset == 0.1
        with pytest.raises(ValueError, match="follows 'j1'"):
            tree.to_base("side", {"j5": 0.3})

    def test_a_mimic_before_its_leader_in_the_file(self):
        tree = read_urdf("""<robot name="t"><link name="a"/><link name="b"/><link name="c"/>
          <joint name="f" type="revolute"><parent link="a"/><child link="c"/><mimic joint="s"/>
            <limit lower="-1" upper="1"/></joint>
          <joint name="s" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1"/></joint>
          </robot>""")
        assert tree.joints == ["s"] and tree["f"].follows == "s"

    def test_meshes_inertials_and_other_tags_are_ignored(self):
        plain = read_urdf(one_joint('<origin xyz="0 0 0.1"/><limit lower="-1" upper="1"/>'))
        dressed = read_urdf(one_joint(
            '<origin xyz="0 0 0.1"/><limit lower="-1" upper="1" effort="3" velocity="2"/>'
            '<dynamics damping="0.1"/><safety_controller k_velocity="1"/>').replace(
            '<link name="b"/>', '<link name="b"><visual><geometry><mesh filename="package://x/b.dae"/></geometry>'
            '</visual><inertial><mass value="1"/><origin xyz="0.5 0 0"/></inertial>'
            '<collision><geometry><box size="1 1 1"/></geometry></collision></link>').replace(
            "</robot>", '<transmission name="t"><joint name="j"/></transmission><gazebo/>'
            '<material name="red"/></robot>'))
        assert dressed.frames == plain.frames
        np.testing.assert_allclose(dressed.to_base("b", {"j": 0.4}), plain.to_base("b", {"j": 0.4}))

    def test_source_as_path_text_or_bytes(self):
        text = (DATA / "skew_axes.urdf").read_text(encoding="utf-8")
        for source in (DATA / "skew_axes.urdf", str(DATA / "skew_axes.urdf"), text, text.encode()):
            assert read_urdf(source).frames == read_urdf(DATA / "skew_axes.urdf").frames
        assert read_urdf(text, name="mine").name == "mine"
        assert read_urdf(text).name == "skew_axes"


# ----------------------------------------------------------------------------- refusals


def _robot(body, links=("a", "b", "c")):
    return '<robot name="t">' + "".join(f'<link name="{n}"/>' for n in links) + body + "</robot>"


def _joint(name, parent, child, kind="fixed", inner=""):
    return f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{inner}</joint>'


class TestRefusals:
    @pytest.mark.parametrize("text, words", [
        (_robot(_joint("j", "a", "b", "floating")), r'<joint name="j"> is floating'),
        (_robot(_joint("j", "a", "b", "planar")), r'<joint name="j"> is planar.*two prismatic'),
        (_robot(_joint("j", "a", "b", "ball")), r"type='ball'"),
        (_robot(_joint("j", "a", "b") + _joint("k", "c", "b")), r"link 'b' has two parents.*\"j\".*\"k\""),
        (_robot(_joint("j", "a", "b") + _joint("k", "b", "c") + _joint("m", "c", "a")), "loop"),
        (_robot(_joint("j", "a", "b") + _joint("k", "b", "c") + _joint("m", "c", "b"), links=("a", "b", "c")),
         "two parents"),
        (_robot(_joint("j", "a", "b")), r"links 'a', 'c' have no parent"),
        (_robot(_joint("j", "a", "z")), r"<joint name=\"j\">: its child link 'z' is not a <link>"),
        (_robot('<joint name="j" type="fixed"><parent link="a"/></joint>'), r'needs a <child link'),
        (_robot(_joint("j", "a", "a")), "to itself"),
        (_robot(_joint("j", "a", "b", "revolute", '<axis xyz="0 0 0"/>'), ("a", "b")), "zero vector"),
        (_robot(_joint("j", "a", "b", "revolute", '<limit lower="1" upper="-1"/>'), ("a", "b")),
         "lower must not exceed upper"),
        (_robot(_joint("j", "a", "b", "fixed", '<origin xyz="0 0 one"/>'), ("a", "b")),
         r"<joint name=\"j\"> <origin>: xyz=\"0 0 one\" holds 'one'"),
        (_robot(_joint("j", "a", "b", "fixed", '<origin rpy="0 0"/>'), ("a", "b")), "must be 3 numbers"),
        (_robot(_joint("j", "a", "b", "fixed", '<origin xyz="0 0 inf"/>'), ("a", "b")), "finite"),
        (_robot(_joint("j", "a", "b", "revolute", '<mimic joint="nobody"/>'), ("a", "b")),
         "mimics 'nobody', but there is no joint of that name"),
        ('<robot name="empty"></robot>', "has no <link>"),
        (_robot(_joint("j", "a", "b") + _joint("k", "a", "c", "revolute", '<mimic joint="j"/>')),
         "mimics 'j', which is not a movable joint"),
        (_robot(_joint("j", "a", "b") + _joint("j", "a", "c")), "two joints are named 'j'"),
        (_robot("", links=("a", "a")), "two links are named 'a'"),
        ('<robot name="t"><link name="a"/><link/></robot>', "a <link> has no name"),
        ("<model/>", "top element must be <robot>, not <model>"),
        ("<robot><link name='a'>", "not well-formed XML"),
        ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:macro name="m"/><link name="a"/></robot>',
         "xacro"),
        ('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaa">]><robot name="&a;"><link name="a"/></robot>',
         "refuses document types and entities"),
        ('<robot name="t"><!ENTITY x "y"><link name="a"/></robot>', "<!ENTITY"),
    ])
    def test_clear_errors(self, text, words):
        with pytest.raises(ValueError, match=words):
            read_urdf(text)

    def test_a_link_named_like_a_joint_is_renamed_with_a_warning(self):
        # ANYmal's pattern: the drive's link LF_HAA, its output joint LF_HAA, the joint's child LF_HIP
        text = _robot(_joint("mount", "a", "b") + _joint("b", "b", "c", "revolute",
                                                           '<axis xyz="1 0 0"/><origin xyz="0.1 0 0"/>'))
        with pytest.warns(UserWarning, match=r"1 link\(s\) share their name with a joint.*'b \(link\)'"):
            tree = read_urdf(text)
        assert tree.urdf_links == {"a": "a", "b": "b (link)", "c": "c"}
        assert tree.joints == ["b"] and tree.parent("b") == "b (link)"
        np.testing.assert_allclose(tree.to_base("c", {"b": 0.5}), translate(100, 0, 0) @ rot_x(0.5), atol=1e-12)

    def test_urdf_links_is_the_identity_without_clashes(self):
        tree = read_urdf(DATA / "ur5_robot.urdf")
        assert all(link == frame for link, frame in tree.urdf_links.items()) and len(tree.urdf_links) == 11

    def test_a_doctype_in_another_encoding(self):
        text = '<?xml version="1.0" encoding="UTF-16"?><!DOCTYPE r [<!ENTITY a "b">]><robot name="&a;"/>'
        with pytest.raises(ValueError, match="document type or entity declaration"):
            read_urdf(text.encode("utf-16"))

    def test_size_limit(self, tmp_path, monkeypatch):
        path = tmp_path / "big.urdf"
        path.write_text(_robot("") + " " * 5000, encoding="utf-8")
        monkeypatch.setattr(kinelib.urdf, "MAX_BYTES", 1000)
        with pytest.raises(ValueError, match="more than read_urdf's limit of 1000"):
            read_urdf(path)
        with pytest.raises(ValueError, match="limit of 1000"):
            read_urdf(path.read_text(encoding="utf-8"))

    def test_missing_file_and_wrong_type(self, tmp_path):
        with pytest.raises(FileNotFoundError, match="no URDF file"):
            read_urdf(tmp_path / "nothing.urdf")
        with pytest.raises(TypeError, match="path or the URDF's XML text"):
            read_urdf(42)
