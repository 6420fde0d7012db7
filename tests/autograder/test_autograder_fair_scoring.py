"""Scoring rules that hold for every exercise: an answer that ignores its input earns nothing, a case
drawn twice counts once, None where [] is the rule gets its own hint, numbers read as a person writes them.

The truth each test uses is independent of the rule it checks: the specs' own reference answers, and
functions written here whose behaviour is known by construction (a constant, the reference itself).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from autograder import selfcheck, specs
from autograder.results import CaseResult
from autograder.scoring import ignores_input, score_function
from autograder.specs.base import Raised, Spec, _distinct
from autograder.child.wire import Value, short

SEED = 7


def _constant(answer):
    """A graded function that returns ``answer`` (or raises it) whatever it is given."""
    def fn(*args, **kwargs):
        if isinstance(answer, Raised):
            raise {"ValueError": ValueError, "ZeroDivisionError": ZeroDivisionError,
                   "TypeError": TypeError, "KeyError": KeyError}[answer.name]("constant")
        return answer
    return fn


def _answers(spec, g):
    """The reference's answers to every case of ``g``, distinct ones first-seen order."""
    cases = spec.cases(SEED)[g.name]
    out, keys = [], set()
    for a in cases:
        e = g.expected_value(a)
        key = repr(e) if isinstance(e, Raised) else short(e, limit=10**6)
        if key not in keys:
            keys.add(key)
            out.append(e)
    return out


FUNCTIONS = [(ex, g.name) for ex in specs.available() for g in specs.load(ex).functions]


@pytest.mark.parametrize("exercise, name", FUNCTIONS)
def test_an_answer_that_ignores_its_input_earns_nothing(exercise, name):
    spec = specs.load(exercise)
    g = spec.function(name)
    answers = _answers(spec, g)
    assert len(answers) > 1, f"{exercise}.{name}: every case expects the same answer, so a constant passes"
    for answer in answers[:3]:
        result = selfcheck.grade_in_process(spec, {name: _constant(answer)}, public_only=False, seed=SEED)[name]
        assert result.score == 0, f"{exercise}.{name} returning {short(answer)} always scored {result.score}"
        assert result.passed == 0 or "whatever its input" in result.output


def _case(expected, array=None, **value):
    v = Value(array=None if array is None else np.asarray(array, dtype=float), **value)
    return CaseResult((0,), expected, v)


def test_the_same_answer_to_different_questions_is_flagged_and_honest_answers_are_not():
    assert ignores_input([_case([], []), _case([], []), _case([[1.0, 2.0]], [])])
    assert ignores_input([_case(Raised("ValueError"), error=["ValueError"]), _case(0.5, error=["ValueError"])])
    assert not ignores_input([_case(1.0, 1.0), _case(2.0, 2.0)])            # right each time
    assert not ignores_input([_case(1.0, 1.0), _case(1.0, 1.0)])            # the questions have one answer
    assert not ignores_input([_case(1.0, 1.0)])                            # one case says nothing
    assert not ignores_input([_case(1.0, 3.0), _case(2.0, 4.0)])            # wrong, but not constant


def test_a_right_answer_that_happens_to_repeat_keeps_its_points():
    """Two of three questions share an answer, and the student gets all three right: full marks."""
    from autograder.specs.base import Graded, compare_allclose

    g = Graded(name="f", points=3, compare_with="kinelib.rot_z", generate=lambda rng: [], public=[],
               compare=compare_allclose)
    cases = [_case(1.0, 1.0), _case(1.0, 1.0), _case(2.0, 2.0)]
    assert score_function(g, cases, 0).score == 3
    cases = [_case(1.0, 1.0), _case(1.0, 1.0), _case(2.0, 1.0)]          # constant: the two right ones do not count
    result = score_function(g, cases, 0)
    assert result.score == 0 and result.passed == 2 and "whatever its input" in result.output


def test_a_case_drawn_twice_is_graded_once():
    from autograder.specs.base import Graded, compare_allclose

    g = Graded(name="f", points=1, compare_with="kinelib.rot_z", public=[(0.5,), (np.array([1.0, 2.0]),)],
               generate=lambda rng: [(0.5,), (np.array([1.0, 2.0]),), (0.25,), (0.25,)], compare=compare_allclose)
    spec = Spec(exercise="ex99", title="t", version="1", functions=[g])
    assert [a[0] if np.ndim(a[0]) == 0 else tuple(a[0]) for a in spec.cases(0)["f"]] == [0.5, (1.0, 2.0), 0.25]
    assert _distinct([(1, {"a": 1.0}), (1, {"a": 1.0}), (1, {"a": 2.0})]) == [(1, {"a": 1.0}), (1, {"a": 2.0})]


@pytest.mark.parametrize("exercise", specs.available())
def test_no_exercise_lists_a_case_twice(exercise):
    from autograder.child.wire import encode
    import json

    for name, cases in specs.load(exercise).cases(SEED).items():
        keys = [json.dumps(encode(c), sort_keys=True) for c in cases]
        assert len(keys) == len(set(keys)), f"{exercise}.{name}"


def test_none_where_the_rule_is_an_empty_list_gets_its_own_hint():
    from autograder.specs.base import compare_allclose

    out = compare_allclose((), [], Value(is_none=True))
    assert not out.ok and "[]" in out.detail and "not None" in out.detail
    out = compare_allclose((), [1.0], Value(is_none=True))
    assert not out.ok and "[]" not in out.detail and "return" in out.detail


@pytest.mark.parametrize("value, text", [
    (4.0, "4"), ([1.0, 0.5, -2.0], "[1, 0.5, -2]"), (np.eye(2), "[[1, 0], [0, 1]]"), (math.pi, "3.1416"),
    (-0.0, "0"), ([1e-7, 3.0], "[0, 3]"), (float("nan"), "nan"), (123456.0, "123456"), (2.5e20, "2.5e+20"),
])
def test_numbers_in_feedback_read_as_a_person_writes_them(value, text):
    assert short(value) == text


def test_a_symbolic_input_is_shown_by_its_name():
    from autograder.scoring import describe_args
    from autograder.child.wire import Symbol

    assert describe_args("dh_sym", (Symbol("theta"), 2.0, 0.5)) == "dh_sym(theta, 2, 0.5)"


def test_an_off_limits_call_is_named_and_only_compare_with_is_this_very_function():
    """No credit for a call of any off-limits kinelib function; "kinelib's version of this very
    function" is said only when the function called is ``compare_with``, else the one called is named."""
    from autograder.specs.base import Graded, compare_allclose

    own = Graded(name="f", points=1, compare_with="kinelib.rot_z", off_limits=("kinelib.rot_x",),
                 generate=lambda rng: [], public=[], compare=compare_allclose)
    other = Graded(name="g", points=1, expected=lambda x: 1.0, off_limits=("kinelib.ik.jacobian",),
                   generate=lambda rng: [], public=[], compare=compare_allclose)
    assert own.off_limits == ("kinelib.rot_z", "kinelib.rot_x")

    def graded(g, used):
        c = _case(1.0, 1.0)
        c.used = used
        return score_function(g, [c], 0)

    r = graded(own, ["kinelib.rot_z"])
    assert r.score == 0 and "calls kinelib.rot_z, kinelib's version of this very function" in r.output
    r = graded(own, ["kinelib.rot_x"])
    assert r.score == 0 and "calls kinelib.rot_x from kinelib, which is off limits in this exercise" in r.output
    assert "this very function" not in r.output
    r = graded(other, ["kinelib.ik.jacobian"])
    assert r.score == 0 and r.off_limits == ["kinelib.ik.jacobian"]
    assert "calls kinelib.ik.jacobian from kinelib, which is off limits in this exercise" in r.output
    assert "this very function" not in r.output
    assert graded(other, ["numpy.cos"]).score == 1          # a call that is not off limits costs nothing
