"""ex10 (six-joint arms) on its own, in this process: the references agree with truth worked by hand, the
cases cover every rule of the statement, the solution gets full marks, honest answers in other forms do too,
and every known mistake loses points and is named on the public cases (so the notebook's self-check names it).

The sandboxed end-to-end grading (solution full marks, blank zero, each mistake pasted into the solution)
is tests/exercises/test_exercise_grading.py (``-k ex10``).  The truth here is written out by hand: turns about
axes drawn on paper, the Puma 560's wrist centre at the zero configuration from its DH table, a DH chain
multiplied out with numpy in this file; never the spec's reference.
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
from autograder.child.wire import Value  # noqa: E402
from autograder.selfcheck import grade_in_process  # noqa: E402
from autograder.specs.ex10 import answers, public  # noqa: E402

SPEC = specs.load("ex10")
SOLUTION = ROOT / "solutions" / "10_six_joint_arms.ipynb"


@pytest.fixture(scope="module")
def ns():
    """The solution notebook's definitions (pictures and not-graded checks left out)."""
    return _solution.namespace(SOLUTION)


def expected(name, *args):
    return SPEC.function(name).expected_value(args)


def judge(name, args, got):
    g = SPEC.function(name)
    return g.compare(args, g.expected_value(args), Value(array=np.asarray(got, dtype=float)))


def rot_z(t):
    return np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1.0]])


def dh(d, theta, a, alpha):
    """Standard DH, written out: RotZ(θ) TransZ(d) TransX(a) RotX(α)."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])


#: The Puma 560's first four rows (d, θ offset, a, α), mm, typed from Corke's table (kinelib's PUMA560_STANDARD_DH).
PUMA4 = [(671.83, 0, 0, math.pi / 2), (0, 0, 431.8, 0), (150.05, 0, 20.3, -math.pi / 2), (431.8, 0, 0, math.pi / 2)]


def wrist_by_hand(q):
    T = np.eye(4)
    for (d, off, a, alpha), t in zip(PUMA4, [*q, 0.0]):
        T = T @ dh(d, off + t, a, alpha)
    return T[:3, 3]


# ----------------------------------------------------------------------------- the references against hand truth


def test_twist_exponential_by_hand():
    # a quarter turn about z through the base is RotZ(π/2)
    T = expected("twist_exp", np.array([0, 0, 1.0, 0, 0, 0]), math.pi / 2)
    assert np.allclose(T[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]]) and np.allclose(T[:3, 3], 0)
    # the same turn about the parallel axis through (100, 0, 0): the origin goes to (100, -100, 0), the axis stays
    T = expected("twist_exp", np.array([0, 0, 1.0, 0, -100.0, 0]), math.pi / 2)
    assert np.allclose(T[:3, 3], [100, -100, 0]) and np.allclose(T @ [100, 0, 7, 1], [100, 0, 7, 1])
    # a translation: 25 mm along (0.6, 0, 0.8); θ = 0: the identity
    assert np.allclose(expected("twist_exp", np.array([0, 0, 0, 0.6, 0, 0.8]), 25.0)[:3, 3], [15, 0, 20])
    assert np.allclose(expected("twist_exp", np.array([0, 1.0, 0, 0, 0, -50.0]), 0.0), np.eye(4))


def test_twist_exponential_fixes_its_axis_and_turns_by_theta():
    rng = np.random.default_rng(1)
    for _ in range(5):
        w, q, t = answers._unit(rng), rng.uniform(-100, 100, 3), float(rng.uniform(-3, 3))
        T = expected("twist_exp", np.concatenate([w, -np.cross(w, q)]), t)
        assert np.allclose(T @ [*(q + 40 * w), 1], [*(q + 40 * w), 1])          # points on the axis stay
        assert math.isclose(np.trace(T[:3, :3]), 1 + 2 * math.cos(t), abs_tol=1e-12)
        assert np.allclose(T[:3, :3] @ w, w)


def test_screw_axis_by_hand():
    # -z × (0, 50, 0) = (50, 0, 0); the axis of length 2 is normalised
    assert np.allclose(expected("screw_axis_revolute", np.array([0, 0, 2.0]), np.array([0, 50.0, 0])),
                       [0, 0, 1, 50, 0, 0])
    S = expected("screw_axis_revolute", np.array([0, -3.0, 4.0]), np.array([-5.0, 7.0, 1.0]))
    w, v = S[:3], S[3:]
    assert np.allclose(w, [0, -0.6, 0.8]) and np.allclose(v + np.cross(w, [-5, 7, 1]), 0) and abs(w @ v) < 1e-12


def test_poe_reference_on_the_planar_arm_by_hand():
    M, S, _ = public.PUBLIC["poe_fk_space"][0]
    for q in [(0.0, math.pi / 2), (0.3, 1.1), (-2.0, 0.4)]:
        tip = [100 * math.cos(q[0]) + 60 * math.cos(q[0] + q[1]), 100 * math.sin(q[0]) + 60 * math.sin(q[0] + q[1]), 0]
        T = expected("poe_fk_space", M, S, np.array(q))
        assert np.allclose(T[:3, 3], tip) and np.allclose(T[:3, :3], rot_z(q[0] + q[1]))
    assert np.allclose(expected("poe_fk_space", M, S, np.array([0.0, math.pi / 2]))[:3, 3], [100, 60, 0])


def test_poe_of_the_puma_is_its_dh_chain_multiplied_out_here():
    from kinelib.dh import PUMA560_STANDARD_DH
    M, S = public.puma_screws()
    rng = np.random.default_rng(2)
    for q in rng.uniform(-math.pi, math.pi, (5, 6)):
        T = np.eye(4)
        for (d, off, a, alpha), t in zip(PUMA560_STANDARD_DH, q):
            T = T @ dh(d, off + t, a, alpha)
        assert np.allclose(expected("poe_fk_space", M, S, q), T, atol=1e-9)
        assert np.allclose(expected("poe_fk_body", *public.body_case(M, S, q)), T, atol=1e-9)


def test_wrist_centre_by_hand():
    assert np.allclose(expected("wrist_centre", *public.PUBLIC["wrist_centre"][0]), [300, 100, 443.75])
    assert np.allclose(expected("wrist_centre", *public.PUBLIC["wrist_centre"][2]), [0, 100, 0])   # z = (0, -1, 0)


def test_puma_zero_configuration_by_hand():
    # at q = 0: x = a2 + a3 = 452.1, y = -d3 (z1 = -y), z = d1 + d4 = 1103.63
    assert np.allclose(wrist_by_hand([0, 0, 0]), [452.1, -150.05, 1103.63])
    assert np.allclose(public.puma_wrist([0, 0, 0]), [452.1, -150.05, 1103.63])
    arms = expected("puma_arm_solutions", np.array([452.1, -150.05, 1103.63]))
    assert len(arms) == 4 and any(np.allclose(answers.public.wrap_angle(a), 0, atol=1e-9) for a in arms)


def test_puma_reference_reaches_every_reachable_case_four_times():
    for (pc,) in SPEC.cases(seed=0)["puma_arm_solutions"]:
        arms = expected("puma_arm_solutions", pc)
        assert len(arms) in (0, 4)
        for a in arms:
            assert np.linalg.norm(wrist_by_hand(a) - pc) < 1e-6
        if len(arms) == 0:   # out of reach: too far, or inside the shoulder offset's cylinder
            rho = math.hypot(pc[0], pc[1])
            assert rho < 150.05 or np.linalg.norm([rho, pc[2] - 671.83]) > 431.8 + 431.8 + 150.05


# ----------------------------------------------------------------------------- the cases cover every rule


def test_every_rule_has_a_public_case_and_two_hidden_ones():
    for seed in (0, 1):
        cases = SPEC.cases(seed=seed)
        pub = {g.name: len(g.public) for g in SPEC.functions}
        hidden = {k: v[pub[k]:] for k, v in cases.items()}
        rules = {
            "twist_exp θ = 0": ("twist_exp", lambda a: a[1] == 0.0),
            "twist_exp ω = 0": ("twist_exp", lambda a: not np.any(a[0][:3])),
            "screw axis not unit": ("screw_axis_revolute", lambda a: abs(np.linalg.norm(a[0]) - 1) > 1e-3),
            "arm out of reach": ("puma_arm_solutions", lambda a: len(expected("puma_arm_solutions", *a)) == 0),
            "arm reachable": ("puma_arm_solutions", lambda a: len(expected("puma_arm_solutions", *a)) == 4),
        }
        for rule, (fn, holds) in rules.items():
            g = SPEC.function(fn)
            assert any(holds(a) for a in g.public), rule
            assert sum(holds(a) for a in hidden[fn]) >= 2, rule


# ----------------------------------------------------------------------------- the solution and honest variants


@pytest.mark.parametrize("seed", [0, 1])
def test_solution_full_marks_in_process(ns, seed):
    results = grade_in_process(SPEC, {g.name: ns[g.name] for g in SPEC.functions}, public_only=False, seed=seed)
    assert all(r.score == r.max_score for r in results.values()), {k: r.output for k, r in results.items()
                                                                    if r.score != r.max_score}


def test_arm_answers_in_any_order_and_any_turn_pass(ns):
    for (pc,) in public.PUBLIC["puma_arm_solutions"][:3]:
        arms = np.array(ns["puma_arm_solutions"](pc))
        shifted = arms[::-1] + 2 * math.pi * np.array([1, -1, 0])
        assert judge("puma_arm_solutions", (pc,), shifted).ok
        assert judge("puma_arm_solutions", (pc,), arms.astype(np.float32)).ok


def test_arm_judge_refuses_duplicates_and_missing_solutions(ns):
    (pc,) = public.PUBLIC["puma_arm_solutions"][0]
    arms = np.array(ns["puma_arm_solutions"](pc))
    assert not judge("puma_arm_solutions", (pc,), arms[:3]).ok
    out = judge("puma_arm_solutions", (pc,), np.vstack([arms[:3], arms[:1] + 2 * math.pi]))
    assert not out.ok and "same arm configuration" in out.detail
    assert not judge("puma_arm_solutions", (pc,), arms + [0, 0, 0.01]).ok
    assert judge("puma_arm_solutions", (np.array([1500.0, 0, 600]),), np.zeros((0, 3))).ok


def test_honest_other_forms_pass(ns):
    S, t = public.PUBLIC["twist_exp"][2]
    assert judge("twist_exp", (S, t), ns["twist_exp"](list(S), t).tolist()).ok          # nested lists
    assert judge("twist_exp", (S, t), np.asarray(ns["twist_exp"](S, t), dtype=np.float32)).ok
    w, q = public.PUBLIC["screw_axis_revolute"][2]
    assert judge("screw_axis_revolute", (w, q), ns["screw_axis_revolute"](tuple(w), list(q)).reshape(6, 1)).ok


# ----------------------------------------------------------------------------- known mistakes on the public cases


MISTAKES = [(g.name, k, m.name) for g in SPEC.functions for k, m in enumerate(g.mistakes)]


@pytest.mark.parametrize("fn, k, name", MISTAKES, ids=[f"{f}-{n}" for f, _, n in MISTAKES])
def test_mistake_is_named_on_the_public_cases(fn, k, name):
    import inspect
    m = SPEC.function(fn).mistakes[k]
    r = grade_in_process(SPEC, {fn: inspect.unwrap(m.wrong)}, public_only=True, seed=0)[fn]
    assert r.score < r.max_score and r.mistake == name, r.output


def test_hidden_cases_are_seeded():
    import json

    from autograder.child import wire
    a, b, c = (json.dumps(wire.encode(SPEC.cases(s))) for s in (0, 0, 1))
    assert a == b and a != c


F32 = '''
f = np.float32


def skew(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]], dtype=f)


def twist_exp(S, theta):
    S = np.asarray(S, dtype=f)
    w, v, th = S[:3], S[3:], f(theta)
    T = np.eye(4, dtype=f)
    if not np.any(w):
        T[:3, 3] = v * th
        return T
    K = skew(w)
    T[:3, :3] = np.eye(3, dtype=f) + np.sin(th) * K + (1 - np.cos(th)) * K @ K
    T[:3, 3] = (np.eye(3, dtype=f) * th + (1 - np.cos(th)) * K + (th - np.sin(th)) * K @ K) @ v
    return T


def poe_fk_space(M, screws, thetas):
    T = np.eye(4, dtype=f)
    for S, t in zip(screws, thetas):
        T = T @ twist_exp(S, t)
    return T @ np.asarray(M, dtype=f)


def poe_fk_body(M, screws, thetas):
    T = np.asarray(M, dtype=f)
    for S, t in zip(screws, thetas):
        T = T @ twist_exp(S, t)
    return T


def wrist_centre(T, d6):
    T = np.asarray(T, dtype=f)
    return T[:3, 3] - f(d6) * T[:3, 2]
'''


@pytest.mark.parametrize("seed", range(4))
def test_an_honest_float32_solution_keeps_full_marks(ns, seed):
    namespace = {"np": np}
    exec(F32, namespace)
    functions = {name: namespace[name] for name in ("twist_exp", "poe_fk_space", "poe_fk_body", "wrist_centre")}
    functions["puma_arm_solutions"] = lambda pc: np.asarray(ns["puma_arm_solutions"](pc), dtype=np.float32)
    results = grade_in_process(SPEC, functions, public_only=False, seed=seed)
    assert all(r.score == r.max_score for r in results.values()), {k: r.output for k, r in results.items()
                                                                    if r.score != r.max_score}
