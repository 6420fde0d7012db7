"""ex06 (orientation) on its own, in this process: the cases cover every rule of the statement, honest
answers in unusual forms get full marks, wrong ones do not, and every known mistake is named on the public
cases too (so the notebook's self-check names it).

The sandboxed end-to-end grading (solution full marks, blank zero, each mistake pasted into the solution)
is tests/exercises/test_exercise_grading.py (``-k ex06``).  The truth here is written out by hand: the
rotation by π about a as 2aaᵀ − I, quaternions of 90° turns, the gimbal-lock matrix, never the reference.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import _solution  # noqa: E402
from autograder import specs  # noqa: E402
from autograder.selfcheck import grade_in_process  # noqa: E402
from autograder.specs.ex06 import answers, public  # noqa: E402
from autograder.child.wire import Value  # noqa: E402

SPEC = specs.load("ex06")
SOLUTION = ROOT / "solutions" / "06_orientation.ipynb"


@pytest.fixture(scope="module")
def ns():
    """The solution notebook's definitions (pictures and self-checks left out)."""
    return _solution.namespace(SOLUTION)


def value(x):
    return Value(array=np.asarray(x, dtype=float))


def rotation_angle(R):
    return math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))


# ----------------------------------------------------------------------------- the cases cover every rule


def test_hidden_cases_are_seeded():
    a, b, c = SPEC.cases(7), SPEC.cases(7), SPEC.cases(8)
    for name in a:
        assert len(a[name]) > len(SPEC.function(name).public)
        assert repr(a[name]) == repr(b[name])
        assert repr(a[name]) != repr(c[name])


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_hidden_cases_hold_the_hard_cases(seed):
    cases = SPEC.cases(seed)
    angles = [rotation_angle(np.asarray(R)) for (R,) in cases["rotation_vector_from_matrix"]]
    assert any(abs(t - math.pi) < 1e-12 for t in angles)                 # exactly 180°
    assert any(t == 0 for t in angles)                                    # the identity
    assert any(2.0 < t < 3.0 for t in angles)                             # wide: the symmetric part decides
    locked = [R for (R,) in cases["rpy_from_matrix"] if abs(np.asarray(R)[2, 0]) == 1.0]
    assert len(locked) >= 2 and {np.asarray(R)[2, 0] for R in locked} == {-1.0, 1.0}  # pitch +90° and −90°
    assert all(np.asarray(R)[0, 0] == 0 and np.asarray(R)[2, 2] == 0 for R in locked)  # cos(pitch) exactly 0
    quats = [np.asarray(q) for (q,) in cases["matrix_from_quaternion"]]
    assert any(not q.any() for q in quats)                                # the zero quaternion
    assert any(abs(np.linalg.norm(q) - 1) > 0.1 for q in quats if q.any())  # not unit
    slerps = cases["quaternion_slerp"]
    assert any(np.dot(q0, q1) < 0 for q0, q1, _ in slerps)                # the shortest-path flip
    assert any(np.allclose(q0, q1) for q0, q1, _ in slerps)               # equal ends
    errors = [rotation_angle(np.asarray(G) @ np.asarray(R).T) for G, R in cases["orientation_error"]]
    assert any(abs(t - math.pi) < 1e-9 for t in errors) and any(t < 1e-9 for t in errors)
    wraps = [(G, R) for G, R in cases["orientation_error"]
             if np.allclose(np.asarray(G)[2], [0, 0, 1]) and np.allclose(np.asarray(R)[2], [0, 0, 1])]
    assert wraps and all(abs(math.atan2(G[1][0], G[0][0]) - math.atan2(R[1][0], R[0][0])) > math.pi
                         for G, R in wraps)                               # turning further than π: wrap
    axes = [np.linalg.norm(a) for a, _ in cases["matrix_from_axis_angle"]]
    assert any(abs(n - 1) > 0.1 for n in axes)                            # an axis to normalise


# ----------------------------------------------------------------------------- the solution, honest unusual forms


@pytest.mark.parametrize("seed", [0, 3])
def test_solution_full_marks_on_public_and_hidden_cases(ns, seed):
    results = grade_in_process(SPEC, {g.name: ns[g.name] for g in SPEC.functions}, public_only=False, seed=seed)
    for name, r in results.items():
        assert r.score == r.max_score, (name, r.output)
    assert sum(r.max_score for r in results.values()) == SPEC.max_score == 20


def test_either_sign_at_exactly_180_degrees_passes():
    a = np.array([1.0, 2.0, 2.0]) / 3
    R = 2 * np.outer(a, a) - np.eye(3)
    for w in (math.pi * a, -math.pi * a):
        assert public.judge_rotation_vector((R,), None, value(w)).ok
        assert public.judge_orientation_error((R, np.eye(3)), None, value(w)).ok
    # the same turn written as ω + 2π·a is not wrapped
    out = public.judge_rotation_vector((np.eye(3),), None, value(2 * math.pi * a))
    assert not out.ok and "wrap" in out.detail


def test_any_split_at_gimbal_lock_passes_and_pitch_must_be_in_range():
    R = answers._gimbal_lock(0.7, 1.0, 0.2)            # only roll − yaw = 0.5 is defined
    for roll, yaw in [(0.5, 0.0), (0.7, 0.2), (0.0, -0.5), (1.0 + 2 * math.pi, 0.5)]:
        assert public.judge_rpy((R,), None, value([roll, math.pi / 2, yaw])).ok
    assert not public.judge_rpy((R,), None, value([0.0, math.pi / 2, 0.0])).ok
    # the same matrix from pitch π − p with roll and yaw turned by π: pitch out of range
    Ry = np.array([[math.cos(0.4), 0, math.sin(0.4)], [0, 1, 0], [-math.sin(0.4), 0, math.cos(0.4)]])
    Q = answers._rz(0.3) @ Ry @ answers._rx(0.2)
    assert public.judge_rpy((Q,), None, value([0.2, 0.4, 0.3])).ok
    other = [0.2 + math.pi, math.pi - 0.4, 0.3 + math.pi]
    out = public.judge_rpy((Q,), None, value(other))
    assert not out.ok and "outside" in out.detail


def test_slerp_accepts_q_or_minus_q_and_the_public_halfway_case_is_right():
    h = math.sqrt(0.5)
    expected = SPEC.function("quaternion_slerp").expected_value(((1.0, 0, 0, 0), (h, 0, 0, h), 0.5))
    by_hand = [math.cos(math.pi / 8), 0, 0, math.sin(math.pi / 8)]       # half of 90° about z
    assert np.allclose(expected, by_hand)
    assert public.judge_quaternion(None, expected, value(by_hand)).ok
    assert public.judge_quaternion(None, expected, value(-np.array(by_hand))).ok
    assert not public.judge_quaternion(None, expected, value([1.0, 0, 0, 0])).ok


def test_matrix_from_quaternion_public_cases_by_hand():
    g = SPEC.function("matrix_from_quaternion")
    h = math.sqrt(0.5)
    assert np.allclose(g.expected_value(((h, 0, 0, h),)), [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    # (1, 1, 1, 1)/2 is 120° about (1, 1, 1): x -> y -> z -> x
    assert np.allclose(g.expected_value(((1.0, 1.0, 1.0, 1.0),)), [[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    assert type(g.expected_value(((0.0, 0.0, 0.0, 0.0),))).__name__ == "Raised"


def test_nested_lists_and_columns_are_read_like_arrays(ns):
    as_list = {name: (lambda f: lambda *a: np.asarray(f(*a)).reshape(-1, 1).tolist())(ns[name])
               for name in ("rotation_vector_from_matrix", "rpy_from_matrix", "orientation_error")}
    results = grade_in_process(SPEC, as_list, public_only=False)
    assert all(r.score == r.max_score for r in results.values()), {k: r.output for k, r in results.items()}


# ----------------------------------------------------------------------------- the mistakes, on the public cases


MISTAKES = [(g.name, k, m.name) for g in SPEC.functions for k, m in enumerate(g.mistakes)]


@pytest.mark.parametrize("name, k, mistake", MISTAKES, ids=[f"{n}-{m}" for n, _, m in MISTAKES])
def test_every_mistake_loses_points_and_is_named_by_the_self_check(name, k, mistake):
    r = grade_in_process(SPEC, {name: SPEC.function(name).mistakes[k].wrong}, public_only=True)[name]
    assert r.score < r.max_score
    assert r.mistake == mistake, r.output
    assert SPEC.function(name).mistakes[k].hint in r.output


def test_the_brief_s_mistakes_are_all_known():
    names = {m.name for g in SPEC.functions for m in g.mistakes}
    for needed in ("(x, y, z, w) order", "RPY order reversed", "angle not wrapped", "R·R_goalᵀ"):
        assert needed in names


# ----------------------------------------------------------------------------- float32 and round-off at the boundaries


def test_float32_pi_and_half_pi_pass_and_a_real_overshoot_does_not():
    # float32 π is 3.14159274 (8.7e-8 above π), float32 π/2 is 4.4e-8 above π/2: honest answers
    half = np.diag([-1.0, 1.0, -1.0])
    w32 = np.array([0, np.pi, 0], dtype=np.float32)
    assert float(np.linalg.norm(w32)) > math.pi
    assert public.judge_rotation_vector((half,), None, value(w32)).ok
    assert public.judge_orientation_error((half @ answers._rx(0.3), answers._rx(0.3)), None, value(w32)).ok
    locked = answers._gimbal_lock(0.5, 1.0, 0.0)
    assert public.judge_rpy((locked,), None, value(np.array([0.5, math.pi / 2, 0.0], dtype=np.float32))).ok
    # past π by a millidegree-sized 1e-3 rad is a turn the other way, not round-off
    out = public.judge_rotation_vector((half,), None, value([0, math.pi + 1e-3, 0]))
    assert not out.ok and "wrap" in out.detail
    assert not public.judge_rpy((locked,), None, value([0.5, math.pi / 2 + 1e-3, 0.0])).ok


@pytest.mark.parametrize("seed", [0, 1])
def test_no_mistake_is_named_where_its_own_answer_is_right(seed):
    # a wrong version can give a right answer on some case (±ω at 180°, equal ends, float32 neighbours):
    # there it must never be the named explanation, whatever it matches
    for g in SPEC.functions:
        for args in SPEC.cases(seed)[g.name]:
            expected = g.expected_value(args)
            for m in g.mistakes:
                try:
                    wrong = np.asarray(m.wrong(*args), dtype=float)
                except Exception:  # noqa: BLE001 - a wrong version that raises is no right answer
                    continue
                got = value(wrong)
                if g.compare(args, expected, got).ok:
                    assert not m.detect(args, expected, got), (g.name, m.name, args)
                    g32 = value(wrong.astype(np.float32))
                    assert not m.detect(args, expected, g32), (g.name, m.name, "float32", args)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_round_off_identities_are_past_one_in_any_order_of_summation(seed):
    # the cases an unclipped acos fails on: a trace above 3 (so (trace − 1)/2 > 1, both steps exact
    # there) or q0·q1 above 1, however the sum is taken
    cases = SPEC.cases(seed)

    def above(terms, bound):
        return min(sum(terms), sum(terms[::-1]), float(np.sum(terms))) > bound

    rot = [np.diag(np.asarray(R)).tolist() for (R,) in cases["rotation_vector_from_matrix"]]
    assert sum(above(d, 3) for d in rot) >= 3                          # one public, two hidden
    err = [np.diag(np.asarray(G) @ np.asarray(R).T).tolist() for G, R in cases["orientation_error"]]
    assert sum(above(d, 3) for d in err) >= 3
    dots = [(np.asarray(q0) * np.asarray(q1)).tolist() for q0, q1, _ in cases["quaternion_slerp"]]
    assert sum(above(p, 1) or above([-x for x in p], 1) for p in dots) >= 3
    locked = [np.asarray(R) for (R,) in cases["rpy_from_matrix"] if abs(np.asarray(R)[2, 0]) > 1]
    assert len(locked) >= 3


def test_the_gimbal_lock_rule_the_text_states():
    from kinelib.orientation import matrix_from_rpy

    for sign in (1.0, -1.0):
        R = matrix_from_rpy(0.7, sign * math.pi / 2, 0.2)
        right = math.atan2(-R[1, 2], R[1, 1])
        assert np.allclose(matrix_from_rpy(right, sign * math.pi / 2, 0.0), R)
        wrong = math.atan2(R[0, 1], R[1, 1])
        assert np.allclose(matrix_from_rpy(wrong, sign * math.pi / 2, 0.0), R) == (sign > 0)
    assert math.isclose(math.atan2(matrix_from_rpy(0.7, -math.pi / 2, 0.2)[0, 1],
                                   matrix_from_rpy(0.7, -math.pi / 2, 0.2)[1, 1]), -(0.7 + 0.2))


def test_the_intro_states_the_course_s_one_rule_for_top_level_calls():
    import nbformat
    md = [c.source for c in nbformat.read(SOLUTION, 4).cells if c.cell_type == "markdown"]
    assert not any("don't call them" in m for m in md)
    assert "CPU budget of 10 s" in md[0] and "so may your own experiments" in md[0]
    pictures = [m for m in md if m.startswith("### Picture")]
    assert pictures and all("CPU budget" in m for m in pictures)
