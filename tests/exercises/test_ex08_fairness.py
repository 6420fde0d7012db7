"""ex08 graded fairly: against independent truth, over many seeds, in this process (no sandbox).

- the expected answers are right by forward kinematics of kinelib's robot models (the lift reaches the
  height or the nearest one, the optical axis passes through the point, the lift ends above the
  object, the gripper reaches the target with the pitch), and agree with ``kinelib.ik``'s solvers;
- where the task says no answer inside the limits exists, a dense search over the limits finds none;
- the hidden cases cover every rule the text states (a wrap that matters, the boundary of the reach,
  behind the head, behind Calliope, the pan axis, one branch and two), on every seed;
- the solution scores full marks and every known mistake loses points and is named, on every seed;
- an answer that ignores its input earns nothing; feedback says "degrees", "clamp" and "[]" where
  those are the slips; a student's own use of kinelib.rot_z_slides is named as the slides' rotation.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import _solution  # noqa: E402
import kinelib  # noqa: E402
import kinelib.ik as ik  # noqa: E402
from autograder import results, scoring, specs  # noqa: E402
from autograder.child import wire  # noqa: E402
from autograder.specs.base import angles_close, wrap_angle  # noqa: E402
from autograder.specs.ex08 import answers, public  # noqa: E402

SPEC = specs.load("ex08")
SEEDS = range(12)
COZMO = kinelib.robots.cozmo()
CALLIOPE = kinelib.robots.calliope()


SOLUTION = _solution.namespace("08_cozmo_calliope_ik.ipynb", drop=("from autograder",))


def grade(name, fn, seed=0):
    """One function graded in this process as the grader does it: the value crosses the wire as JSON."""
    g = SPEC.function(name)
    cases = []
    for a in SPEC.cases(seed)[name]:
        c = results.CaseResult(tuple(a), g.expected_value(a))
        try:
            value = fn(*wire.decode(wire.encode(list(a))))
            c.value = wire.read_value(json.loads(json.dumps(wire.encode_value(value))))
        except Exception as exc:  # noqa: BLE001 - a wrong version may raise, like a student's
            c.value = wire.read_value(wire.error_value(exc))
        c.used = []
        cases.append(c)
    return scoring.score_function(g, cases, len(g.public))


def hidden(name, seed):
    return SPEC.cases(seed)[name][len(SPEC.function(name).public):]


# ----------------------------------------------------------------------------- independent truth


def test_lift_angle_reaches_the_height_or_the_nearest_one_by_fk():
    lo, hi = (COZMO.position("lift_attach", {"shoulder": q})[2] for q in public.SHOULDER_LIMITS)
    assert math.isclose(lo, 8.0, abs_tol=1e-9) and math.isclose(hi, 68.0, abs_tol=1e-9)
    for seed in SEEDS:
        for (z,) in SPEC.cases(seed)["lift_angle_for_z"]:
            q = answers.expected_lift_angle_for_z(z)
            assert math.isclose(COZMO.position("lift_attach", {"shoulder": q})[2], min(max(z, lo), hi),
                                abs_tol=1e-9)


def _head_miss(q, x, z):
    """Distance (mm) of (x, 0, z) from Cozmo's optical axis at head angle q, and how far ahead it is."""
    T = COZMO.transform("camera", "base", {"head": q}, limits="ignore")
    v = np.array([x, 0.0, z]) - T[:3, 3]
    along = float(v @ T[:3, 2])
    return float(np.linalg.norm(v - along * T[:3, 2])), along


def test_head_angle_looks_at_the_point_or_is_the_limit_of_the_wrapped_angle():
    grid = np.linspace(*public.HEAD_LIMITS, 2001)
    for seed in SEEDS:
        for x, z in SPEC.cases(seed)["head_angle_to_look_at"]:
            q = answers.expected_head_angle(x, z)
            assert math.isclose(q, float(ik.cozmo_head_look_at((x, 0.0, z)).q["head"]), abs_tol=1e-9)
            miss, along = _head_miss(q, x, z)
            if miss < 1e-6 and along > 0:
                continue
            # no head angle inside the limits looks at it, and the answer is a limit
            assert q in public.HEAD_LIMITS
            assert min(_head_miss(t, x, z)[0] if _head_miss(t, x, z)[1] > 0 else 1e9 for t in grid[::20]) > 0.5


def test_turn_and_drive_puts_the_lift_above_the_object_facing_it():
    for seed in SEEDS:
        for x, y, shoulder in SPEC.cases(seed)["turn_and_drive"]:
            turn, distance = answers.expected_turn_and_drive(x, y, shoulder)
            assert -math.pi < turn <= math.pi
            # the move, as the world joint's pose: turn about cor (x = −19), then drive along the heading
            cor = np.array([-19.0, 0.0])
            u = np.array([math.cos(turn), math.sin(turn)])
            base = cor + (19.0 + distance) * u   # cor is 19 mm behind the base origin, along the heading
            pose = {"world": np.array([base[0], base[1], turn]), "shoulder": shoulder}
            lift = COZMO.position("lift_attach", pose, in_frame="world")   # the world frame: the old base frame
            assert np.allclose(lift[:2], [x, y], atol=1e-6), (x, y, shoulder)
            to_object = np.array([x, y]) - cor
            assert np.linalg.norm(to_object - (to_object @ u) * u) < 1e-6 and to_object @ u > 0


def _looks_at(pan, tilt, p, tol=1e-6):
    T = CALLIOPE.transform("CameraFrame", "BaseFrame", {"NECK:pan": pan, "NECK:tilt": tilt}, limits="ignore")
    v = np.asarray(p, dtype=float) - T[:3, 3]
    along = float(v @ T[:3, 2])
    return along > 0 and float(np.linalg.norm(v - along * T[:3, 2])) <= tol * (1 + np.linalg.norm(v))


def _best_look_inside_limits(p, n=181):
    """The smallest angle (degrees) between the optical axis and the point, over a grid of the limits."""
    pans, tilts = np.meshgrid(np.linspace(*public.NECK_LIMITS, n), np.linspace(*public.NECK_LIMITS, n))
    T = CALLIOPE.transform("CameraFrame", "BaseFrame", {"NECK:pan": pans.ravel(), "NECK:tilt": tilts.ravel()})
    v = np.asarray(p, dtype=float) - T[:, :3, 3]
    cos = np.einsum("ij,ij->i", v, T[:, :3, 2]) / np.linalg.norm(v, axis=1)
    return math.degrees(math.acos(min(1.0, float(cos.max()))))


def test_calliope_look_at_by_fk_and_as_kinelib_says():
    kinds = {"facing": 0, "turned": 0, "neither": 0, "pan axis": 0}
    for seed in SEEDS:
        for args in SPEC.cases(seed)["calliope_look_at"]:
            pan, tilt = answers.expected_calliope_look_at(*args)
            pairs, inside = answers.look_branches(*args)
            r = ik.calliope_look_at(args)
            assert bool(r.success) == any(inside), args
            if any(inside):
                assert all(abs(a) <= math.radians(150) + 1e-12 for a in (pan, tilt))
                assert _looks_at(pan, tilt, args), args
                assert _looks_at(r.q["NECK:pan"], r.q["NECK:tilt"], args)
                kinds["pan axis" if args[:2] == (public.PAN_X, 0.0) else "facing" if inside[0] else "turned"] += 1
            else:
                # kinelib's closest q is the same pair, and nothing inside the limits looks at the point
                assert angles_close([pan, tilt], [r.q["NECK:pan"], r.q["NECK:tilt"]])
                assert _best_look_inside_limits(args) > 3.0, args
                kinds["neither"] += 1
            # either pair inside the limits that looks at it is right, and the judge takes it
            for pair, ok in zip(pairs, inside):
                if ok:
                    assert _looks_at(*pair, args)
                    assert public.judge_calliope_look_at(args, (pan, tilt), wire.Value(array=np.array(pair))).ok
    assert all(n >= len(SEEDS) for n in kinds.values()), kinds


def _arm_faces(q, p):
    psi = q[0] + public.HEADING0
    return (p[0] - public.BASE_AXIS[0]) * math.cos(psi) + (p[1] - public.BASE_AXIS[1]) * math.sin(psi) >= 0


def test_calliope_arm_solutions_reach_by_fk_and_are_kinelibs_facing_branches():
    sizes = {0: 0, 1: 0, 2: 0}
    for seed in SEEDS:
        for args in SPEC.cases(seed)["calliope_arm_ik"]:
            mine = answers.expected_arm(*args)
            sizes[len(mine)] += 1
            for sol in mine:
                assert all(-math.pi < a <= math.pi for a in sol)
                assert public._in_arm_limits(sol)
                assert np.allclose(public.gripper_position(sol), args[:3], atol=1e-6)
                assert angles_close(sum(sol[1:]), args[3])
            theirs = [tuple(float(v) for v in b[:4]) for b in ik.calliope_arm(args[:3], args[3])]
            facing = [t for t in theirs if _arm_faces(t, args)]
            assert len(facing) == len(mine), (args, mine, theirs)
            for sol, t in zip(mine, facing):
                assert angles_close(sol, t), (args, mine, theirs)
    assert sizes[0] >= 2 * len(SEEDS) and sizes[1] >= len(SEEDS) and sizes[2] >= 3 * len(SEEDS), sizes


# ----------------------------------------------------------------------------- the cases cover every rule


@pytest.mark.parametrize("seed", SEEDS)
def test_hidden_cases_hold_every_rule(seed):
    arm = hidden("calliope_arm_ik", seed)
    # the wrap before the limits matters, and what it saves is right by FK
    wrap_cases = [a for a in arm if len(answers.arm_limits_before_wrap(*a)) < len(answers.expected_arm(*a))]
    assert len(wrap_cases) >= 2
    # the boundary of the reach: two equal entries, c2 past 1 by round-off only
    boundary = [a for a in arm if len(answers.expected_arm(*a)) == 2
                and angles_close(*answers.expected_arm(*a))]
    assert boundary and all(1 < answers._arm_plane(*a)[3] < 1 + 1e-12 for a in boundary)
    # the base's limits and out of reach: []
    assert sum(not answers.expected_arm(*a) for a in arm) >= 2
    # a target the arm reaches inside the limits only over its back, which the task leaves out
    backs = [(a, s) for a in arm for s in answers.arm_over_the_back_too(*a)
             if not any(angles_close(s, e) for e in answers.expected_arm(*a))]
    assert backs
    for a, sol in backs:   # really a solution by FK, reaching over the back
        assert np.allclose(public.gripper_position(sol), a[:3], atol=1e-6) and angles_close(sum(sol[1:]), a[3])
        assert answers._ahead(sol, a) < 0 and public._in_arm_limits(sol)
    # behind the head, a little above the pivot: the wrap decides
    head = hidden("head_angle_to_look_at", seed)
    assert any(answers.head_no_wrap(*a) != answers.expected_head_angle(*a) for a in head)
    # the lift: exactly at a limit, and past asin's domain on both sides
    zs = [a[0] for a in hidden("lift_angle_for_z", seed)]
    assert any(z in (8.0, 68.0) for z in zs) and min(zs) < -45 and max(zs) > 87
    # no case twice, no hidden case equal to a public one
    for name, cases in SPEC.cases(seed).items():
        assert len(set(cases)) == len(cases), name


# ----------------------------------------------------------------------------- scores and feedback


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("name", [g.name for g in SPEC.functions])
def test_solution_full_marks(name, seed):
    r = grade(name, SOLUTION[name], seed)
    assert r.score == r.max_score, r.output


MISTAKES = [(g.name, k, m.name) for g in SPEC.functions for k, m in enumerate(g.mistakes)]


@pytest.mark.parametrize("name, k, mistake", MISTAKES, ids=[f"{n}-{m}" for n, _, m in MISTAKES])
def test_every_mistake_loses_points_and_is_named_on_every_seed(name, k, mistake):
    m = SPEC.function(name).mistakes[k]
    for seed in SEEDS:
        r = grade(name, m.wrong, seed)
        assert r.score < r.max_score, (seed, r.output)
        assert r.mistake == mistake, (seed, r.output)
        assert m.hint in r.output


CONSTANTS = {"lift_angle_for_z": [0.0, public.SHOULDER_LIMITS[0], public.SHOULDER_LIMITS[1]],
             "head_angle_to_look_at": [0.0, public.HEAD_LIMITS[0], public.HEAD_LIMITS[1]],
             "turn_and_drive": [(0.0, 0.0), (math.pi, 0.0)],
             "calliope_look_at": [(0.0, 0.0), (math.radians(150), 0.0)],
             "calliope_arm_ik": [[], None, [(0.0, 0.0, 0.0, 0.0)]]}


@pytest.mark.parametrize("name", list(CONSTANTS))
def test_an_answer_that_ignores_its_input_earns_nothing(name):
    for constant in CONSTANTS[name]:
        for seed in range(4):
            r = grade(name, lambda *args, c=constant: c, seed)
            assert r.score == 0, (constant, r.output)


def test_degrees_are_called_degrees_not_a_turn_of_thousands_of_degrees():
    r = grade("turn_and_drive", answers.turn_degrees)
    assert "degrees" in r.output and "5157" not in r.output and "°, drive" not in r.output
    for name, wrong in [("head_angle_to_look_at", answers.head_degrees), ("calliope_look_at", answers.look_degrees),
                        ("calliope_arm_ik", answers.arm_degrees),
                        ("lift_angle_for_z", answers.lift_angle_for_z_degrees)]:
        assert "you returned degrees" in grade(name, wrong).output


def lift_angle_for_z_nan(z):
    """np.arcsin unclamped: past ±1 the NaN a student gets (the hint's detector knows it, no wrong version does)."""
    q = np.arcsin((z - 21.0) / 66.0)
    return float(np.clip(q, np.arcsin(-13 / 66), np.arcsin(47 / 66)))


def test_nan_feedback_says_clamp_before_asin():
    with np.errstate(invalid="ignore"):   # np.arcsin past ±1: the NaN a student gets
        r = grade("lift_angle_for_z", lift_angle_for_z_nan)
    assert "NaN" in r.output and "Clamp it into [−1, 1] before asin" in r.output

    def look_nan(x, y, z):   # np.arcsin unclamped on a point too close: NaN, the judge says clamp
        return (float("nan"), 0.0)

    assert "clamp its argument" in grade("calliope_look_at", look_nan).output


def test_none_where_the_rule_is_an_empty_list_is_said():
    r = grade("calliope_arm_ik", answers.arm_none_for_no_solution)
    assert "return [] (an empty list), not None" in r.output and r.score < r.max_score


def test_kinelibs_rot_z_slides_in_the_arm_is_named_as_the_slides_rotation():
    """A student who turns the gripper offset with kinelib's rotations: rot_z passes, rot_z_slides is named."""
    def arm_with(rot):
        def solve(x, y, z, pitch):
            bx, by = public.BASE_AXIS
            dx, dy = x - bx, y - by
            a = math.sqrt(dx * dx + dy * dy - 1.376 ** 2)
            base = math.atan2(dy, dx) + math.atan2(1.376, a) - math.radians(5.0)
            off = rot(pitch) @ np.array([175.0, -22.5, 0.0, 0.0])
            hw, vw = a - 102.327 - off[0], z - 134.345 - off[1]
            L1, L2 = 146.45, 122.19
            c2 = (hw * hw + vw * vw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
            if c2 * c2 > 1 + 1e-12:
                return []
            c2 = max(-1.0, min(1.0, c2))
            out = []
            for sign in (1, -1):
                s2 = sign * math.sqrt(1 - c2 * c2)
                elbow = math.atan2(s2, c2)
                shoulder = math.atan2(vw, hw) - math.atan2(L2 * s2, L1 + L2 * c2)
                q = tuple(float(wrap_angle(t)) for t in (base, shoulder, elbow, pitch - shoulder - elbow))
                if public._in_arm_limits(q):
                    out.append(q)
            return out
        return solve

    good = grade("calliope_arm_ik", arm_with(kinelib.rot_z))
    assert good.score == good.max_score, good.output
    slides = grade("calliope_arm_ik", arm_with(kinelib.rot_z_slides))
    assert slides.score < slides.max_score
    assert slides.mistake == "gripper offset turned by the slides' rotation", slides.output


def test_unwrapped_but_equivalent_answers_are_accepted():
    """Judged by what the answer does: angles off by 2π, and pan/tilt given as the other branch, pass."""
    shifted = {
        "calliope_look_at": lambda *a: tuple(v + 2 * math.pi for v in SOLUTION["calliope_look_at"](*a)),
        "turn_and_drive": lambda *a: (SOLUTION["turn_and_drive"](*a)[0] - 2 * math.pi, SOLUTION["turn_and_drive"](*a)[1]),
        "calliope_arm_ik": lambda *a: [tuple(np.array(s) + 2 * math.pi) for s in SOLUTION["calliope_arm_ik"](*a)],
    }
    for name, fn in shifted.items():
        for seed in range(4):
            r = grade(name, fn, seed)
            assert r.score == r.max_score, (name, r.output)

    def turned_when_possible(x, y, z):   # prefers the over-the-top pair wherever it exists
        pairs, inside = answers.look_branches(x, y, z)
        return pairs[1] if inside[1] else SOLUTION["calliope_look_at"](x, y, z)

    for seed in range(4):
        assert grade("calliope_look_at", turned_when_possible, seed).score == 3


def test_kinelibs_look_at_puts_the_facing_pair_first_alone_and_in_a_batch():
    """The reference the text cites: facing first also past 90° of pan, and a batch answers as one call does."""
    rng = np.random.default_rng(6)
    targets = []
    for _ in range(20):
        az, d = math.radians(float(rng.uniform(95, 145))) * float(rng.choice([-1, 1])), float(rng.uniform(400, 1500))
        targets.append((public.PAN_X + d * math.cos(az), d * math.sin(az),
                        public.TILT_Z + float(rng.uniform(300, 900))))
    batch = ik.calliope_look_at(np.array(targets))
    both = 0
    for k, t in enumerate(targets):
        one = ik.calliope_look_at(t)
        facing = answers.look_branches(*t)[0][0]
        both += len(one) == 2
        assert angles_close(one[0], facing)    # facing first, when the turned-round pair is inside too
        assert angles_close([one.q["NECK:pan"], one.q["NECK:tilt"]], facing)
        assert angles_close([batch.q["NECK:pan"][k], batch.q["NECK:tilt"][k]], facing)
    assert both >= 5


# ----------------------------------------------------------------------------- float32 and the range boundaries


def _f32(x):
    return wire.read_value(json.loads(json.dumps(wire.encode_value(x))))


def test_a_float32_arm_answer_exactly_at_a_joint_limit_passes():
    # the wrist's upper limit 135° rounds *up* in float32 (and the shoulder's −57° down): an honest
    # float32 answer at the limit is a hair outside it, inside the judge's 1e-6
    lo_sh, _ = public.ARM_LIMITS[1]
    _, hi_wr = public.ARM_LIMITS[3]
    assert float(np.float32(hi_wr)) > hi_wr and float(np.float32(lo_sh)) < lo_sh
    for q in ([0.2, 0.4, -0.9, hi_wr], [-0.3, lo_sh, 1.2, 0.3]):
        args = answers._arm_target(q)
        expected = answers.expected_arm(*args)
        assert any(angles_close(sol, q) for sol in expected), (q, expected)
        got = [tuple(np.float32(v) for v in sol) for sol in expected]
        assert public.judge_arm(args, expected, _f32(got)).ok
    far = [tuple(float(v) + (0.01 if k == 3 else 0.0) for k, v in enumerate(sol)) for sol in expected]
    assert not public.judge_arm(args, expected, _f32(far)).ok


def test_a_float32_look_at_one_ulp_past_150_degrees_passes_and_a_real_overshoot_does_not():
    lim = public.NECK_LIMITS[1]
    az = lim                                           # a point whose facing pan is exactly 150°
    point = (public.PAN_X + 1000 * math.cos(az), 1000 * math.sin(az), public.TILT_Z + 300.0)
    expected = answers.expected_calliope_look_at(*point)
    assert math.isclose(expected[0], lim, abs_tol=1e-12)
    pan32 = np.nextafter(np.float32(lim), np.float32(4))          # float32 atan2 is good to one ulp
    assert float(pan32) > lim
    assert public.judge_calliope_look_at(point, expected, _f32((pan32, np.float32(expected[1])))).ok
    out = public.judge_calliope_look_at(point, expected, _f32((lim + 1e-4, expected[1])))
    assert not out.ok


def test_minus_pi_for_the_turn_straight_behind_passes():
    # (−π, π] meets atan2(−0.0, x < 0) = −π: the text allows it (angles compared modulo 2π)
    args = (-60.0, 0.0, 0.0)
    expected = answers.expected_turn_and_drive(*args)
    assert expected[0] == math.pi and math.atan2(-0.0, -41.0) == -math.pi
    for turn in (-math.pi, np.float32(-math.pi), np.float32(math.pi)):
        assert public.judge_turn_and_drive(args, expected, _f32((turn, expected[1]))).ok
    r = grade("turn_and_drive", lambda x, y, s: (math.atan2(-0.0 * y - 0.0, x + 19.0),
                                                 math.hypot(x + 19.0, y) - 19.0 - (-39.0 + 66.0 * math.cos(s)))
              if y == 0 else SOLUTION["turn_and_drive"](x, y, s))
    assert r.score == r.max_score, r.output


def test_the_stretched_boundary_refused_is_named_as_the_missing_clip():
    args = public.PUBLIC["calliope_arm_ik"][3]
    expected = answers.expected_arm(*args)
    assert len(expected) == 2 and angles_close(expected[0], expected[1])
    assert answers._arm_plane(*args)[3] > 1                    # c2 past 1 by round-off
    g = SPEC.function("calliope_arm_ik")
    names = [m.name for m in g.mistakes if m.detect is not None and m.detect(args, expected, _f32([]))]
    assert names == ["no clip of c2 at the boundary"], names
    assert public.judge_arm(args, expected, _f32([])).ok is False


@pytest.mark.parametrize("name", ["lift_angle_for_z", "head_angle_to_look_at"])
def test_float32_at_the_cozmo_limits_passes(name):
    g = SPEC.function(name)
    cases = ([(8.0,), (68.0,), (500.0,), (-500.0,)] if name == "lift_angle_for_z"
             else [(60.0, 200.0), (60.0, -200.0), (-109.93, 38.753)])
    for args in cases:
        expected = g.expected_value(args)
        assert g.compare(args, expected, _f32(np.float32(expected))).ok, args


def test_the_intro_states_the_course_s_one_rule_and_what_the_judge_allows():
    md = [c.source for c in nbformat.read(ROOT / "solutions" / "08_cozmo_calliope_ik.ipynb", 4).cells
          if c.cell_type == "markdown"]
    assert not any("don't call them" in m.lower() for m in md)
    assert "CPU budget of 10 s" in md[0] and "so may your own experiments" in md[0]
    assert "modulo $2\\pi$" in md[0] and "10^{-6}" in md[0]      # −π for π, and float32 at a limit
    assert any("±150°**, both ends" in m for m in md)
    assert public.LIMIT_TOL == 1e-6
