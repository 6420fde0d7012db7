"""The exercise specs ex02, ex04, ex08, ex09 on their own, without the sandbox.

- ex02 (symbolic): the solution and every known mistake, graded in this process the way the sandbox
  does it (call with sympy symbols, substitute ``points_at`` into the result, compare in the grader):
  this checks the spec even where the sandbox cannot import sympy yet;
- the trusted helpers of ex08 agree with kinelib.ik's solvers on the exercise's own cases;
- the references of ex04 reproduce the checked poses of ``reference/robots.md``;
- hidden cases are reproducible (same seed, same cases) and differ between seeds;
- every wrong version of every spec is self-contained: its pasteable chunk (``base.wrong_source``,
  what the tests and tools paste into submissions) runs on its own and gives what it gives in the spec.
"""

from __future__ import annotations

import inspect
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import _solution  # noqa: E402
from autograder import results, scoring, specs  # noqa: E402
from autograder.child import wire  # noqa: E402
from autograder.specs.base import wrap_angle  # noqa: E402
from autograder.specs.ex08 import answers as ex06_answers, public as ex06_public  # noqa: E402
from autograder.specs.ex04 import answers as ex04_answers  # noqa: E402


def solution_namespace(name):
    """The solution notebook's definitions (pictures and self-checks left out)."""
    return _solution.namespace(name)


def grade_symbolic(g, fn, seed=0):
    """Grade one ex02 function in this process, as the sandbox would: a TestResult."""
    spec = specs.load("ex02")
    case_results = []
    for a in spec.cases(seed)[g.name]:
        c = results.CaseResult(tuple(a), g.expected_value(a))
        try:
            value = fn(*wire.decode(wire.encode(list(a))))
            value = wire.evaluate_symbolic(value, g.points_at(a))
            c.value = wire.read_value(json.loads(json.dumps(wire.encode_value(value))))
        except Exception as exc:  # noqa: BLE001
            c.value = wire.read_value(wire.error_value(exc))
        c.used = []
        case_results.append(c)
    return scoring.score_function(g, case_results, len(g.public))


@pytest.fixture(scope="module")
def ex02_solution():
    return solution_namespace("02_symbolic_transforms.ipynb")


EX02 = specs.load("ex02")


@pytest.mark.parametrize("name", [g.name for g in EX02.functions])
def test_ex02_solution_full_marks_in_process(ex02_solution, name):
    g = EX02.function(name)
    r = grade_symbolic(g, ex02_solution[name])
    assert r.score == r.max_score, r.output


@pytest.mark.parametrize("name, k", [(g.name, k) for g in EX02.functions for k in range(len(g.mistakes))],
                         ids=[f"{g.name}-{m.name}" for g in EX02.functions for m in g.mistakes])
def test_ex02_mistake_named_in_process(name, k):
    g = EX02.function(name)
    r = grade_symbolic(g, inspect.unwrap(g.mistakes[k].wrong))   # the sympy function, not its numbers
    assert r.mistake == g.mistakes[k].name, r.output
    assert g.mistakes[k].hint in r.output
    # an answer in the notebook's own symbols passes the first public case (its symbols' names), no other
    assert r.score == 0 or (r.passed == 1 and r.public_passed == 1 and r.score < r.max_score)


def test_ex02_answer_in_global_symbols_fails_the_hidden_case(ex02_solution):
    """An answer that ignores its arguments and uses the notebook's symbols passes only the first public case
    (the notebook's names): the second public case, in other symbols, shows it to the self-check."""
    import sympy as sp

    theta, px, py = sp.symbols("theta p_x p_y", real=True)
    g = EX02.function("rotate_about_sym")
    r = grade_symbolic(g, lambda a, b, c: ex02_solution["rotate_about_sym"](px, py, theta))
    assert r.passed == 1 and r.public_passed == 1 and r.public == 2 and r.total == 5
    assert r.mistake == "other symbols than the arguments"


def test_ex02_numbers_instead_of_symbols_fail():
    g = EX02.function("dh_sym")
    r = grade_symbolic(g, lambda d, theta, r, alpha: np.eye(4))
    assert r.score == 0


# ----------------------------------------------------------------------------- ex08 against kinelib.ik

EX08 = specs.load("ex08")


def test_ex06_head_agrees_with_kinelib():
    import kinelib.ik as ik
    for seed in range(3):
        for x, z in EX08.cases(seed)["head_angle_to_look_at"]:
            assert math.isclose(ex06_answers.expected_head_angle(x, z),
                                float(ik.cozmo_head_look_at((x, 0.0, z)).q["head"]), abs_tol=1e-9)


def test_ex06_turn_and_drive_agrees_with_kinelib():
    import kinelib.ik as ik
    for x, y, shoulder in EX08.cases(0)["turn_and_drive"]:
        z = 21.0 + 66.0 * math.sin(shoulder)           # the lift height that this shoulder angle gives
        r = ik.cozmo_approach((x, y, z))
        turn, distance = ex06_answers.expected_turn_and_drive(x, y, shoulder)
        assert math.isclose(r.q["shoulder"], shoulder, abs_tol=1e-9)
        assert abs(float(wrap_angle(turn - r.heading))) < 1e-9 and math.isclose(distance, r.distance, abs_tol=1e-6)


def test_ex06_lift_angle_for_z_reaches_the_height_by_fk():
    import kinelib
    robot = kinelib.robots.cozmo()
    for (z,) in EX08.cases(0)["lift_angle_for_z"]:
        q = ex06_answers.expected_lift_angle_for_z(z)
        reached = robot.position("lift_attach", {"shoulder": q})[2]
        lo, hi = (robot.position("lift_attach", {"shoulder": v})[2] for v in ex06_public.SHOULDER_LIMITS)
        assert math.isclose(reached, min(max(z, lo), hi), abs_tol=1e-9)


def test_ex06_calliope_look_at_kinelib_answers_pass_the_judge():
    import kinelib.ik as ik
    from autograder.specs.base import Value
    for args in EX08.cases(0)["calliope_look_at"]:
        for branch in ik.calliope_look_at(args):
            got = Value(array=np.array(branch, dtype=float))
            assert ex06_public.judge_calliope_look_at(args, None, got).ok
        expected = ex06_answers.expected_calliope_look_at(*args)
        assert ex06_public.judge_calliope_look_at(args, None, Value(array=np.array(expected))).ok


def test_ex06_arm_solutions_are_kinelib_branches():
    import kinelib.ik as ik
    for args in EX08.cases(0)["calliope_arm_ik"]:
        mine = ex06_answers.expected_arm(*args)
        theirs = [tuple(float(v) for v in b[:4]) for b in ik.calliope_arm(args[:3], args[3])]
        for sol in mine:
            assert any(np.all(np.abs(wrap_angle(np.subtract(sol, t))) < 1e-6) for t in theirs), (args, sol)
            assert np.allclose(ex06_public.gripper_position(sol), args[:3], atol=1e-6)


# ----------------------------------------------------------------------------- ex04 and the reference poses


def test_ex04_references_match_robots_md():
    cam = ex04_answers.expected_camera_in_base(0.0)
    assert np.allclose(cam[:3, 3], [5, 0, 27.5]) and np.allclose(cam[:3, 2], [1, 0, 0])
    lift = ex04_answers.expected_lift_attach_in_cor(0.0)
    assert np.allclose(lift[:3, 3], [27 + 19, 0, 21])
    box = ex04_answers.expected_bounding_box({"lift_attach": [[0, 0, 0]]}, 0.0, 0.0)
    assert np.allclose(box, [[27, 0, 21], [27, 0, 21]])


@pytest.mark.parametrize("exercise", ["ex02", "ex04", "ex08", "ex09"])
def test_hidden_cases_are_seeded(exercise):
    spec = specs.load(exercise)
    a, b, c = (json.dumps(wire.encode(spec.cases(s))) for s in (0, 0, 1))
    assert a == b and a != c


# ----------------------------------------------------------------------------- what Graded says apart


def test_a_graded_function_needs_kinelibs_version_or_an_expected_rule():
    from autograder.specs.base import Graded, compare_allclose

    with pytest.raises(ValueError, match="'f': give compare_with"):
        Graded(name="f", points=1, generate=lambda rng: [], public=[], compare=compare_allclose)


def test_compare_with_is_always_off_limits_and_named_once():
    from autograder.specs.base import Graded, compare_allclose

    g = Graded(name="f", points=1, generate=lambda rng: [], public=[], compare=compare_allclose,
               compare_with="kinelib.rot_z", off_limits=("kinelib.rot_x", "kinelib.rot_z"))
    assert g.off_limits == ("kinelib.rot_z", "kinelib.rot_x")


@pytest.mark.parametrize("exercise", specs.available())
def test_every_off_limits_name_is_a_kinelib_function(exercise):
    """A tripwire on a name that does not resolve would guard nothing (a typo, a renamed function)."""
    from autograder.specs.base import resolve

    for g in specs.load(exercise).functions:
        assert g.off_limits, f"{g.name}: nothing of kinelib's is off limits"
        for dotted in g.off_limits:
            assert dotted.startswith("kinelib.") and callable(resolve(dotted)), (g.name, dotted)


def test_ex06_lift_angle_for_z_is_not_compared_with_cozmo_approach():
    """Issue 17: cozmo_approach's lift formula has another pivot; it is off limits, not the reference."""
    g = specs.load("ex08").function("lift_angle_for_z")
    assert g.compare_with is None and "kinelib.ik.cozmo_approach" in g.off_limits


# ----------------------------------------------------------------------------- wrong versions, self-contained

WRONG_VERSIONS = [(e, g.name, k, m.name) for e in specs.available() for g in specs.load(e).functions
                  for k, m in enumerate(g.mistakes)]


def _outcome(fn, args):
    """What a call gives, comparably: the class of what it raised, or its value as rounded text."""
    try:
        value = fn(*args)
    except NameError as exc:
        pytest.fail(f"not self-contained: {exc}")
    except Exception as exc:  # noqa: BLE001 - a wrong version may raise, as a student's would
        return ("raises", type(exc).__name__)
    try:
        return ("value", repr(np.round(np.asarray(value, dtype=float), 9).tolist()))
    except (TypeError, ValueError):
        return ("other", repr(value))


@pytest.mark.parametrize("exercise, function, k, mistake", WRONG_VERSIONS,
                         ids=[f"{e}-{f}-{m}" for e, f, _, m in WRONG_VERSIONS])
def test_every_wrong_version_runs_on_its_own(exercise, function, k, mistake):
    """Pasted alone into a fresh namespace, the chunk defines ``function``, which does what the wrong version does."""
    from autograder.specs.base import wrong_source

    m = specs.load(exercise).function(function).mistakes[k]
    namespace = {"__name__": "pasted"}
    exec(compile(wrong_source(m.wrong, function), f"<{exercise} {function}: {mistake}>", "exec"), namespace)
    pasted, original = namespace[function], inspect.unwrap(m.wrong)
    for case in specs.load(exercise).function(function).public:
        args = wire.decode(wire.encode(list(case)))   # as the sandbox passes them (sympy symbols for Symbol)
        assert _outcome(pasted, args) == _outcome(original, args), case
