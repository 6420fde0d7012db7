"""ex04 (Cozmo forward kinematics) graded fairly: cases that catch what the task states, feedback that
tells the truth, a text that says what is graded.

Independent truth: hand-computed corners of the footprint box (cozmo-tools' collision model of the
``cor`` frame, reference/robots.md "Collision model"), the checked lift poses of robots.md, kinelib's
Cozmo model for the mistakes' helper, and wrong versions written here with kinelib's own building
blocks (``kinelib.rot_z_slides``, ``kinelib.dh_matrix``) rather than the spec's.
"""

from __future__ import annotations

import inspect
import math
import re
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import _solution  # noqa: E402
from autograder import specs  # noqa: E402
from autograder.selfcheck import grade_in_process  # noqa: E402
from autograder.launcher import Limits  # noqa: E402
from autograder.specs.ex04 import answers as ex04_answers, public as ex04_public  # noqa: E402
from autograder.specs.base import Raised  # noqa: E402

NOTEBOOK = ROOT / "solutions" / "04_cozmo_forward_kinematics.ipynb"
SPEC = specs.load("ex04")
SEEDS = range(5)


def solution_namespace():
    """The solution notebook's definitions (pictures and self-checks left out)."""
    return _solution.namespace(NOTEBOOK)


@pytest.fixture(scope="module")
def solution():
    return solution_namespace()


def markdown() -> str:
    return "\n\n".join(c.source for c in nbformat.read(NOTEBOOK, 4).cells if c.cell_type == "markdown")


# ----------------------------------------------------------------------------- independent truth


def test_footprint_box_is_the_hand_computed_rectangle_whatever_the_joints(solution):
    # 95 x 60 mm centred on cor, which is 19 mm behind the base origin: x from −19 − 47.5 to −19 + 47.5
    import kinelib.robots
    assert kinelib.robots.COZMO_FOOTPRINT == (95.0, 60.0)
    assert sorted(map(tuple, ex04_public.FOOTPRINT_CORNERS)) == [(-47.5, -30.0, 0.0), (-47.5, 30.0, 0.0),
                                                          (47.5, -30.0, 0.0), (47.5, 30.0, 0.0)]
    by_hand = [[-66.5, -30.0, 0.0], [28.5, 30.0, 0.0]]
    for shoulder, head in [(0.0, 0.0), (0.7, -0.4)]:
        assert np.allclose(ex04_answers.expected_bounding_box({"cor": ex04_public.FOOTPRINT_CORNERS}, shoulder, head), by_hand)
        assert np.allclose(solution["bounding_box"]({"cor": ex04_public.FOOTPRINT_CORNERS}, shoulder, head), by_hand)
    # the text's example says the same numbers
    assert "[[−66.5, −30, 0], [28.5, 30, 0]]" in markdown()


def test_lift_at_the_height_limits_is_where_robots_md_checks_it(solution):
    # robots.md: lift_attach at (25.7, 0, 8.0) in base at lift height 32, (7.34, 0, 68.0) at 92
    for height, where in [(32, (25.7, 0.0, 8.0)), (92, (7.34, 0.0, 68.0))]:
        q = solution["lift_angle"](height)
        in_cor = solution["lift_attach_in_cor"](q)[:3, 3]
        assert np.allclose(in_cor + [-19.0, 0, 0], where, atol=0.01)
        # Part 1 and Parts 2-4 use different pivots (45 vs 21 mm): 24 mm apart, as robots.md says
        assert math.isclose(solution["lift_height"](q) - where[2], 24.0, abs_tol=0.01)


def test_the_mistakes_helper_without_a_slip_is_kinelib_s_cozmo():
    import kinelib.robots
    robot = kinelib.robots.cozmo()
    rng = np.random.default_rng(4)
    for shoulder, head in zip(rng.uniform(*ex04_public.SHOULDER_LIMITS, 4), rng.uniform(*ex04_public.HEAD_LIMITS, 4)):
        frames = ex04_answers._frames(shoulder, head)
        for name, T in frames.items():
            assert np.allclose(T, robot.transform(name, "base", {"shoulder": shoulder, "head": head}), atol=1e-12)


def test_solution_takes_points_as_lists_tuples_or_an_n_by_3_array(solution):
    rng = np.random.default_rng(0)
    pts = rng.uniform(-30, 30, (5, 3))
    box = solution["bounding_box"]({"camera": pts, "head": [tuple(p) for p in pts]}, 0.3, 0.2)
    assert np.allclose(box, ex04_answers.expected_bounding_box({"camera": pts.tolist(), "head": pts.tolist()}, 0.3, 0.2))


# ----------------------------------------------------------------------------- cases that catch the rules


@pytest.mark.parametrize("seed", SEEDS)
def test_lift_angle_cases_cover_both_ends_just_outside_and_far_outside(seed):
    heights = [h for (h,) in SPEC.cases(seed)["lift_angle"]]
    public = [h for (h,) in SPEC.function("lift_angle").public]
    assert 32.0 in public and 92.0 in public                          # both ends, included
    assert any(h > 111 for h in public)                                # math.asin raises there by itself
    hidden = heights[len(public):]
    assert any(31 <= h < 32 for h in hidden) and any(92 < h <= 93 for h in hidden)
    assert any(h < 45 - 66 for h in hidden)                            # np.arcsin: NaN
    assert sum(32 <= h <= 92 for h in hidden) >= 4


@pytest.mark.parametrize("seed", SEEDS)
def test_angle_cases_reach_both_joint_limits(seed):
    cases = SPEC.cases(seed)
    for name, limits in [("lift_height", ex04_public.SHOULDER_LIMITS), ("lift_attach_in_cor", ex04_public.SHOULDER_LIMITS),
                         ("camera_in_base", ex04_public.HEAD_LIMITS)]:
        angles = [a for (a,) in cases[name]]
        assert min(angles) == limits[0] and max(angles) == limits[1], name


@pytest.mark.parametrize("seed", SEEDS)
def test_bounding_box_hidden_cases_use_every_frame_and_the_footprint(seed):
    hidden = SPEC.cases(seed)["bounding_box"][len(ex04_public.BOX_PUBLIC):]
    assert {f for parts, _, _ in hidden for f in parts} == set(ex04_public.FRAMES)
    assert any(np.array_equal(np.asarray(parts.get("cor", []), dtype=float), ex04_public.FOOTPRINT_CORNERS)
               for parts, _, _ in hidden)
    # both layouts the statement allows: lists of triples and (N, 3) arrays
    kinds = {type(p) for parts, _, _ in hidden for p in parts.values()}
    assert kinds == {list, np.ndarray}, kinds


def test_public_bounding_box_cases_use_every_frame():
    assert {f for parts, _, _ in ex04_public.BOX_PUBLIC for f in parts} == set(ex04_public.FRAMES)


@pytest.mark.parametrize("seed", SEEDS)
def test_no_case_twice_and_no_two_cases_expect_the_same(seed):
    """So a case is never listed twice, and an answer that ignores its input passes at most one case.

    The one exception: lift_angle's ends, 32 and 92 mm, are public (as floats) and hidden (as the statement's
    ints), since the rule "both ends included" needs two hidden cases and has no other heights; an answer
    that ignores its input still gets no credit (``scoring.ignores_input``).
    """
    for g in SPEC.functions:
        cases = SPEC.cases(seed)[g.name]
        assert len({repr(c) for c in cases}) == len(cases), g.name
        if g.name == "lift_angle":
            assert [c for c in cases if c in ((32,), (92,))] == [(32.0,), (92.0,), (32,), (92,)]
            cases = [c for c in cases if not (isinstance(c[0], int) and c[0] in (32, 92))]
        values = [g.expected_value(c) for c in cases]
        numbers = [np.asarray(v, dtype=float) for v in values if not isinstance(v, Raised)]
        for i, a in enumerate(numbers):
            for b in numbers[i + 1:]:
                assert not np.allclose(a, b, atol=1e-6), (g.name, a)


def _constant(value):
    def answer(*args):
        return value
    return answer


def _always_raise(*args):
    raise ValueError("out of range")


def test_an_answer_that_ignores_its_input_earns_nothing():
    first = {g.name: g.expected_value(g.public[0]) for g in SPEC.functions}
    functions = {name: _constant(value) for name, value in first.items()}
    results = grade_in_process(SPEC, functions, public_only=False, seed=1)
    for name, result in results.items():
        assert result.passed >= 1 and result.score == 0, (name, result.output)
    raising = grade_in_process(SPEC, {"lift_angle": _always_raise}, public_only=False, seed=1)["lift_angle"]
    assert raising.passed >= 3 and raising.score == 0, raising.output


# ----------------------------------------------------------------------------- every mistake, named


MISTAKES = [(g.name, k, m.name) for g in SPEC.functions for k, m in enumerate(g.mistakes)]


@pytest.mark.parametrize("name, k, mistake", MISTAKES, ids=[f"{n}-{m}" for n, _, m in MISTAKES])
def test_each_mistake_fails_a_public_case_and_is_named_by_the_self_check(name, k, mistake):
    g = SPEC.function(name)
    wrong = g.mistakes[k].wrong
    public = grade_in_process(SPEC, {name: wrong}, public_only=True)[name]
    assert public.passed < public.total and public.mistake == mistake, public.output
    assert g.mistakes[k].hint in public.output
    for seed in (0, 1):
        full = grade_in_process(SPEC, {name: wrong}, public_only=False, seed=seed)[name]
        assert full.score < full.max_score and full.mistake == mistake, full.output


# ----------------------------------------------------------------------------- feedback that tells the truth
# Wrong versions written as a student would, with kinelib's building blocks (not the spec's code).


def test_degrees_returned_is_called_degrees():
    def lift_angle(h):
        if not 32 <= h <= 92:
            raise ValueError(h)
        return math.degrees(math.asin((h - 45) / 66))
    r = grade_in_process(SPEC, {"lift_angle": lift_angle})["lift_angle"]
    assert r.mistake == "degrees" and "you returned degrees" in r.output


def test_nan_from_arcsin_gets_the_check_first_hint_and_a_math_asin_student_another():
    def with_numpy(h):
        return np.arcsin((h - 45) / 66)

    def with_math(h):
        return math.asin((h - 45) / 66)
    with np.errstate(invalid="ignore"):
        r = grade_in_process(SPEC, {"lift_angle": with_numpy})["lift_angle"]
    assert r.mistake == "NaN from arcsin" and "np.arcsin returned NaN" in r.output, r.output
    r = grade_in_process(SPEC, {"lift_angle": with_math})["lift_angle"]
    assert r.mistake == "no range check" and "NaN" not in r.output.split("known mistake:")[1].split("\n")[0]


def test_rot_z_slides_is_named_the_slides_transposed_rot_z_not_a_sign_error():
    from kinelib import dh_matrix, invert_transform, rot_z_slides

    def camera_in_base(head):
        return (dh_matrix(35, 0, -10, math.pi / 2) @ rot_z_slides(head) @ dh_matrix(0, -math.pi / 2, 7.5, -math.pi / 2)
                @ dh_matrix(15, -math.pi / 2, 0, 0))

    def lift_attach_in_cor(shoulder):
        return (invert_transform(dh_matrix(0, 0, -19, 0)) @ dh_matrix(21, 0, -39, math.pi / 2) @ rot_z_slides(shoulder)
                @ dh_matrix(0, 0, 66, 0) @ rot_z_slides(-shoulder))
    results = grade_in_process(SPEC, {"camera_in_base": camera_in_base, "lift_attach_in_cor": lift_attach_in_cor})
    for r in results.values():
        assert r.mistake == "the slides' transposed RotZ", r.output
        assert "kinelib.rot_z_slides" in r.output and "sign" not in r.output


def test_the_sdk_pivot_in_the_frames_and_the_frames_pivot_in_the_sdk_formula_are_named():
    from kinelib import dh_matrix, invert_transform, rot_z

    def lift_attach_in_cor(shoulder):
        return (invert_transform(dh_matrix(0, 0, -19, 0)) @ dh_matrix(45, 0, -39, math.pi / 2) @ rot_z(shoulder)
                @ dh_matrix(0, 0, 66, 0) @ rot_z(-shoulder))

    def lift_height(angle):
        return 21 + 66 * math.sin(angle)
    results = grade_in_process(SPEC, {"lift_attach_in_cor": lift_attach_in_cor, "lift_height": lift_height})
    assert results["lift_attach_in_cor"].mistake == "shoulder at 45 mm"
    assert results["lift_height"].mistake == "pivot at 21 mm"


def test_four_bar_sign_and_camera_offsets_are_named():
    from kinelib import dh_matrix, invert_transform, rot_z

    def lift_attach_in_cor(shoulder):
        return (invert_transform(dh_matrix(0, 0, -19, 0)) @ dh_matrix(21, 0, -39, math.pi / 2) @ rot_z(shoulder)
                @ dh_matrix(0, 0, 66, 0) @ rot_z(shoulder))

    def camera_in_base(head):
        return (dh_matrix(35, 0, -10, math.pi / 2) @ rot_z(head) @ dh_matrix(0, -math.pi / 2, 15, -math.pi / 2)
                @ dh_matrix(7.5, -math.pi / 2, 0, 0))
    results = grade_in_process(SPEC, {"lift_attach_in_cor": lift_attach_in_cor, "camera_in_base": camera_in_base})
    assert results["lift_attach_in_cor"].mistake == "four-bar the wrong way"
    assert results["camera_in_base"].mistake == "camera offsets swapped"


# ----------------------------------------------------------------------------- the text says what is graded


def test_every_kinelib_call_of_the_solution_has_its_signature_in_the_text():
    import kinelib
    text = markdown()
    code = "\n".join(c.source for c in nbformat.read(NOTEBOOK, 4).cells if c.cell_type == "code")
    imported = set(re.findall(r"from kinelib import ([\w, ]+)", code)[0].replace(" ", "").split(","))
    called = {n for n in imported if re.search(rf"\b{n}\(", code)}
    called |= set(re.findall(r"kinelib\.(\w+)\(", code))
    assert {"dh_matrix", "rot_z", "invert_transform"} <= called
    for name in called:
        params = ", ".join(p.name for p in inspect.signature(getattr(kinelib, name)).parameters.values()
                           if p.default is inspect.Parameter.empty)
        assert f"kinelib.{name}({params})" in text, name


def test_the_text_states_the_rules_the_cases_check():
    text = markdown()
    assert "both ends" in text and "ValueError" in text and "far outside" in text
    assert f"{Limits().load_seconds:g} s of CPU" in text               # the grader's per-cell budget
    assert "don't call them in other top-level code" not in text       # the pictures do call them
    assert "Rectangle(point(), dimensions=(95, 60))" in text and "COZMO_FOOTPRINT" in text
    assert "no source gives Cozmo's outline" not in text
    assert "(N, 4) array of rows" in text and "(x, y, z)" in text
