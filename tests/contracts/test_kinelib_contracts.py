"""kinelib's contracts: acceptance checks written from the course's conventions (docs/conventions.md)
and reference/robots.md.

Every expected value here is derived independently of kinelib: from the
formulas and tables of the design and the robot reference, or from tiny
submissions written from the contract text alone.  Nothing is compared with
the repository's own outputs or solutions.
"""

from __future__ import annotations

import importlib.util
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy

import kinelib
from kinelib.robots import calliope, cozmo

ROOT = Path(__file__).resolve().parents[2]
RNG_SEED = 20240611


# --------------------------------------------------------------------------- independent truth
def _rz(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rx(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _ry(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def _tr(x, y, z):
    T = np.eye(4)
    T[:3, 3] = [x, y, z]
    return T


def _dh(d, theta, r, alpha):
    """reference/robots.md, written out entry by entry."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, r * ct],
                     [st, ct * ca, -ct * sa, r * st],
                     [0, sa, ca, d],
                     [0, 0, 0, 1.0]])


def _robots_reference():
    """tests/kinelib/robots_reference.py, loaded by its path (the test folders are not packages)."""
    path = ROOT / "tests" / "kinelib" / "robots_reference.py"
    spec = importlib.util.spec_from_file_location("robots_reference", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # where its dataclass looks its module up
    spec.loader.exec_module(module)
    return module


# reference/robots.md's Calliope5KP table, read from the document itself: frame name -> row
# (parent, kind, θ, d, α, r, q_offset, limits; mm, radians)
CALLIOPE = _robots_reference().reference_table("Calliope5KP")
CALLIOPE_NAMED = ["BaseFrame", "WHEEL:L", "WHEEL:R", "NECK:pan", "NECK:tilt", "CameraFrame",
                  "ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot", "GripperFrame",
                  "ARM:gripperLeft", "LeftFingerFrame", "ARM:gripperRight", "RightFingerFrame"]
COZMO_NAMES = ["base", "world", "cor", "front_axle", "back_axle", "shoulder", "lift_attach", "head",
               "camera_dummy", "camera"]
COZMO_PARENTS = {"base": None, "world": "base", "cor": "base", "front_axle": "base", "back_axle": "base",
                 "shoulder": "base", "lift_attach": "shoulder", "head": "base", "camera_dummy": "head",
                 "camera": "camera_dummy"}


def _calliope_to_base(frame, q):
    """Independent FK from the reference/robots.md table: the frame's link frame in BaseFrame."""
    T = np.eye(4)
    while frame is not None:
        row = CALLIOPE[frame]
        link = _dh(row.d, row.theta, row.r, row.alpha)
        if row.kind == "revolute":
            link = link @ _rz(q.get(frame, 0.0) + row.q_offset)
        T = link @ T
        frame = row.parent
    return T


def _random_calliope_q(rng):
    # the arm's and neck's joints (the wheels' .kin range -100 .. 100 is not an angle: they stay at 0)
    return {name: rng.uniform(*row.limits) for name, row in CALLIOPE.items()
            if row.kind == "revolute" and not name.startswith("WHEEL")}


# --------------------------------------------------------------------------- import and transforms
def test_import_from_repo_root():
    out = subprocess.run([sys.executable, "-c", "import kinelib; print(kinelib.__name__)"], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "kinelib"


@pytest.mark.parametrize("name, truth", [("rot_x", _rx), ("rot_y", _ry), ("rot_z", _rz)])
def test_rotations_numbers_arrays_symbols(name, truth):
    f = getattr(kinelib, name)
    rng = np.random.default_rng(RNG_SEED)
    angles = rng.uniform(-math.pi, math.pi, 7)
    for a in angles:
        T = f(float(a))
        assert isinstance(T, np.ndarray) and T.shape == (4, 4) and T.dtype.kind == "f"
        np.testing.assert_allclose(T, truth(a), atol=1e-12)
    stack = f(angles)
    assert isinstance(stack, np.ndarray) and stack.shape == (7, 4, 4)
    np.testing.assert_allclose(stack, [truth(a) for a in angles], atol=1e-12)
    t = sympy.Symbol("t")
    M = f(t)
    assert isinstance(M, sympy.MatrixBase) and M.shape == (4, 4)
    np.testing.assert_allclose(np.array(M.subs(t, 0.7).evalf(), dtype=float), truth(0.7), atol=1e-12)


def test_translate_numbers_arrays_symbols():
    T = kinelib.translate(1, -2, 3.5)
    assert isinstance(T, np.ndarray) and T.shape == (4, 4) and T.dtype.kind == "f"
    np.testing.assert_allclose(T, _tr(1, -2, 3.5))
    xs = np.arange(4.0)
    stack = kinelib.translate(xs, 2 * xs, -xs)
    assert stack.shape == (4, 4, 4)
    np.testing.assert_allclose(stack, [_tr(x, 2 * x, -x) for x in xs])
    a, b, c = sympy.symbols("a b c")
    M = kinelib.translate(a, b, c)
    assert isinstance(M, sympy.MatrixBase) and M.shape == (4, 4)
    assert M[:3, 3] == sympy.Matrix([a, b, c])


def test_active_rotation_convention():
    np.testing.assert_allclose(kinelib.rot_z(math.pi / 2) @ [1, 0, 0, 1], [0, 1, 0, 1], atol=1e-12)
    np.testing.assert_allclose(kinelib.rot_x(math.pi / 2) @ [0, 1, 0, 1], [0, 0, 1, 1], atol=1e-12)
    np.testing.assert_allclose(kinelib.rot_y(math.pi / 2) @ [0, 0, 1, 1], [1, 0, 0, 1], atol=1e-12)
    # a direction (w = 0) is not moved by a translation
    np.testing.assert_allclose(kinelib.translate(5, 5, 5) @ [1, 0, 0, 0], [1, 0, 0, 0])


def test_dh_matrix_is_robots_md_formula():
    rng = np.random.default_rng(RNG_SEED + 1)
    rows = rng.uniform(-3, 3, (6, 4)) * [50, 1, 50, 1]
    for d, th, r, al in rows:
        T = kinelib.dh_matrix(d, th, r, al)
        assert isinstance(T, np.ndarray) and T.shape == (4, 4)
        np.testing.assert_allclose(T, _dh(d, th, r, al), atol=1e-9)
        np.testing.assert_allclose(T, _rz(th) @ _tr(0, 0, d) @ _tr(r, 0, 0) @ _rx(al), atol=1e-9)
    stack = kinelib.dh_matrix(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3])
    assert stack.shape == (6, 4, 4)
    np.testing.assert_allclose(stack, [_dh(*row) for row in rows], atol=1e-9)
    stack = kinelib.dh_matrix(10.0, rows[:, 1], 5.0, 0.3)  # arrays of angles only
    assert stack.shape == (6, 4, 4)
    syms = sympy.symbols("d theta r alpha")
    M = kinelib.dh_matrix(*syms)
    assert isinstance(M, sympy.MatrixBase) and M.shape == (4, 4)
    vals = dict(zip(syms, (12.0, 0.4, -7.0, 1.1)))
    np.testing.assert_allclose(np.array(M.subs(vals).evalf(), dtype=float), _dh(12.0, 0.4, -7.0, 1.1),
                               atol=1e-9)


@pytest.mark.parametrize("call", [lambda: kinelib.rot_z("x"), lambda: kinelib.translate("a", 0, 0),
                                  lambda: kinelib.dh_matrix(0, "t", 0, 0),
                                  lambda: kinelib.rot_z(np.zeros((2, 2)))])
def test_bad_transform_input_is_a_clear_error(call):
    with pytest.raises((TypeError, ValueError)):
        call()


# --------------------------------------------------------------------------- robots
def test_cozmo_frame_names_and_tree():
    t = cozmo()
    assert sorted(t.frames) == sorted(COZMO_NAMES)
    for name, parent in COZMO_PARENTS.items():
        assert t.parent(name) == parent, name


def test_calliope_frame_names_and_tree():
    t = calliope()
    assert set(CALLIOPE_NAMED) <= set(t.frames)
    # only the two frames reference/robots.md leaves unnamed may be added
    assert len(t.frames) == len(CALLIOPE_NAMED) + 2
    for name in CALLIOPE_NAMED:
        parent = CALLIOPE[name].parent
        if parent in ("axle", "camera_mount"):  # unnamed in the .kin: any name, same grandparent
            assert t.parent(t.parent(name)) == CALLIOPE[parent].parent, name
        else:
            assert t.parent(name) == parent, name


def _origin(T):
    return (T @ [0, 0, 0, 1])[:3]


def test_cozmo_checked_poses_of_robots_md():
    t = cozmo()
    np.testing.assert_allclose(_origin(t.transform("shoulder", "base", {})), [-39, 0, 21], atol=1e-9)
    np.testing.assert_allclose(_origin(t.transform("head", "base", {})), [-10, 0, 35], atol=1e-9)
    cam = t.transform("camera", "base", {"head": 0.0})
    np.testing.assert_allclose(_origin(cam), [5, 0, 27.5], atol=1e-9)
    np.testing.assert_allclose(cam @ [0, 0, 1, 0], [1, 0, 0, 0], atol=1e-9)  # camera z = base +x
    np.testing.assert_allclose(cam @ [1, 0, 0, 0], [0, -1, 0, 0], atol=1e-9)  # x right
    np.testing.assert_allclose(cam @ [0, 1, 0, 0], [0, 0, -1, 0], atol=1e-9)  # y down
    for h, expected in [(32, [25.7, 0, 8.0]), (92, [7.34, 0, 68.0])]:
        q = math.asin((h - 45) / 66)  # the SDK's formula, reference/robots.md
        T = t.transform("lift_attach", "base", {"shoulder": q})
        np.testing.assert_allclose(_origin(T), expected, atol=0.01)
        # the four-bar keeps it level: the orientation of q = 0, RotX(α = π/2) from the table
        np.testing.assert_allclose(T[:3, :3], _rx(math.pi / 2)[:3, :3], atol=1e-9)


def test_transform_direction_and_common_ancestor():
    t = cozmo()
    q = {"shoulder": math.radians(30)}
    # the lecture's worked problem: lift -> shoulder -> base -> cor
    expected = [-39 + 66 * math.cos(math.radians(30)) + 19, 0, 21 + 66 * math.sin(math.radians(30))]
    np.testing.assert_allclose(_origin(t.transform("lift_attach", "cor", q)), expected, atol=1e-9)
    # from_frame into to_frame, and the reverse is the inverse
    A = t.transform("camera", "lift_attach", {"shoulder": 0.3, "head": 0.2})
    B = t.transform("lift_attach", "camera", {"shoulder": 0.3, "head": 0.2})
    np.testing.assert_allclose(A @ B, np.eye(4), atol=1e-9)
    base_cam = t.transform("camera", "base", {"head": 0.2})
    base_lift = t.transform("lift_attach", "base", {"shoulder": 0.3})
    np.testing.assert_allclose(A, np.linalg.inv(base_lift) @ base_cam, atol=1e-9)


def test_missing_joints_are_zero():
    t = cozmo()
    np.testing.assert_allclose(t.transform("camera", "lift_attach", {}),
                               t.transform("camera", "lift_attach", {"head": 0.0, "shoulder": 0.0}))
    np.testing.assert_allclose(t.transform("camera", "lift_attach", {"head": 0.1}),
                               t.transform("camera", "lift_attach", {"head": 0.1, "shoulder": 0.0}))


def test_calliope_fk_matches_the_kin_table():
    t = calliope()
    rng = np.random.default_rng(RNG_SEED + 2)
    for _ in range(5):
        q = _random_calliope_q(rng)
        for frame in ("GripperFrame", "CameraFrame", "LeftFingerFrame", "RightFingerFrame", "WHEEL:L"):
            np.testing.assert_allclose(t.transform(frame, "BaseFrame", q), _calliope_to_base(frame, q),
                                       atol=1e-6, err_msg=frame)
        # between branches, through BaseFrame
        np.testing.assert_allclose(
            t.transform("CameraFrame", "GripperFrame", q),
            np.linalg.inv(_calliope_to_base("GripperFrame", q)) @ _calliope_to_base("CameraFrame", q),
            atol=1e-6)
        # within one branch, through ARM:wristrot
        np.testing.assert_allclose(
            t.transform("LeftFingerFrame", "RightFingerFrame", q),
            np.linalg.inv(_calliope_to_base("RightFingerFrame", q)) @ _calliope_to_base("LeftFingerFrame", q),
            atol=1e-6)


def test_batches_of_assignments():
    t = calliope()
    rng = np.random.default_rng(RNG_SEED + 3)
    qs = [_random_calliope_q(rng) for _ in range(6)]
    batch = {name: np.array([q[name] for q in qs]) for name in qs[0]}
    stack = t.transform("GripperFrame", "CameraFrame", batch)
    assert stack.shape == (6, 4, 4)
    for k, q in enumerate(qs):
        np.testing.assert_allclose(stack[k], np.linalg.inv(_calliope_to_base("CameraFrame", q))
                                   @ _calliope_to_base("GripperFrame", q), atol=1e-6)
    # a batch of one joint, the others single numbers
    heads = np.linspace(-0.4, 0.7, 5)
    stack = cozmo().transform("camera", "base", {"head": heads, "shoulder": 0.1})
    assert stack.shape == (5, 4, 4)
    for k, h in enumerate(heads):
        np.testing.assert_allclose(stack[k], cozmo().transform("camera", "base", {"head": float(h)}))


@pytest.mark.parametrize("frm, to, q, culprit", [
    ("camera", "nose", {}, "nose"),
    ("nose", "base", {}, "nose"),
    ("camera", "base", {"neck": 0.1}, "neck"),
])
def test_unknown_names_are_clear_errors(frm, to, q, culprit):
    with pytest.raises((KeyError, ValueError)) as info:
        cozmo().transform(frm, to, q)
    assert culprit in str(info.value)


def test_out_of_limit_and_bad_values_name_the_joint():
    with pytest.raises(ValueError) as info:
        cozmo().transform("camera", "base", {"head": math.radians(80)})
    assert "head" in str(info.value)
    with pytest.raises((TypeError, ValueError)) as info:
        cozmo().transform("camera", "base", {"head": "up"})
    assert "head" in str(info.value)
    with pytest.raises(ValueError) as info:
        cozmo().transform("camera", "base", {"head": np.zeros((2, 2))})
    assert "head" in str(info.value)


def test_lecture_spellings_get_a_suggestion():
    for spelled, real in [("NECK:PAN", "NECK:pan"), ("NECK:TILT", "NECK:tilt"),
                          ("ARM:gripperleft", "ARM:gripperLeft"), ("ARM:gripperright", "ARM:gripperRight")]:
        with pytest.raises(KeyError) as info:
            calliope().transform(spelled, "BaseFrame", {})
        assert real in str(info.value), spelled
