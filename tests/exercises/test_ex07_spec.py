"""ex07 (velocity kinematics) on its own, in this process: the cases cover every rule of the statement, the
solution gets full marks, honest answers in other forms do too, and every known mistake loses points and is
named on the public cases (so the notebook's self-check names it).

The sandboxed end-to-end grading (solution full marks, blank zero, each mistake pasted into the solution)
is tests/exercises/test_exercise_grading.py (``-k ex07``).  The truth here is written out by hand: Jacobians
of small arms worked on paper, the power balance τ·q̇ = F·(J q̇), Cauchy-Binet for det(J Jᵀ), central
differences of the forward kinematics; never the spec's reference.
"""

from __future__ import annotations

import inspect
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import _solution  # noqa: E402
from autograder import specs  # noqa: E402
from autograder.child.wire import Symbol, Value  # noqa: E402
from autograder.selfcheck import grade_in_process  # noqa: E402
from autograder.specs.ex07 import answers, public  # noqa: E402

SPEC = specs.load("ex07")
SOLUTION = ROOT / "solutions" / "07_velocity_kinematics.ipynb"


@pytest.fixture(scope="module")
def ns():
    """The solution notebook's definitions (pictures and self-checks left out)."""
    return _solution.namespace(SOLUTION)


def value(x):
    return Value(array=np.asarray(x, dtype=float))


def expected(name, *args):
    return SPEC.function(name).expected_value(args)


def rot_z(t):
    return np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1.0]])


def tip(t0, t1, L1, L2):
    return np.array([L1 * math.cos(t0) + L2 * math.cos(t0 + t1), L1 * math.sin(t0) + L2 * math.sin(t0 + t1)])


# ----------------------------------------------------------------------------- the reference against hand truth


def test_two_link_jacobian_by_hand_and_by_differences():
    # at (0, π/2) the tip is at (L1, L2): J = [[−L2, −L2], [L1, 0]]
    assert np.allclose(expected("jacobian_2link", 0.0, math.pi / 2, 10.0, 7.0), [[-7, -7], [10, 0]])
    for q in [(0.3, 1.1), (-2.0, 2.5), (1.0, 0.0)]:
        h = 1e-6
        fd = np.column_stack([(tip(q[0] + h, q[1], 6, 9) - tip(q[0] - h, q[1], 6, 9)) / (2 * h),
                              (tip(q[0], q[1] + h, 6, 9) - tip(q[0], q[1] - h, 6, 9)) / (2 * h)])
        assert np.allclose(expected("jacobian_2link", *q, 6.0, 9.0), fd, atol=1e-6)


def test_symbolic_reference_is_the_jacobian_at_every_point():
    args = (Symbol("a"), Symbol("b"), Symbol("c"), Symbol("d"))
    points = public.points_2link(args)
    values = expected("jacobian_2link_sym", *args)
    assert values.shape == (public.N_POINTS, 2, 2)
    for p, J in zip(points, values):
        t0, t1, L1, L2 = p["a"], p["b"], p["c"], p["d"]
        assert math.isclose(np.linalg.det(J), L1 * L2 * math.sin(t1), rel_tol=1e-9, abs_tol=1e-9)   # det = L1 L2 sin θ1
        assert np.allclose(J[:, 1], L2 * np.array([-math.sin(t0 + t1), math.cos(t0 + t1)]))


def test_geometric_jacobian_public_cases_by_hand():
    rr, scara, rpr = public.PUBLIC["geometric_jacobian"]
    assert np.allclose(expected("geometric_jacobian", *rr), [[-7, -7], [10, 0], [0, 0], [0, 0], [0, 0], [1, 1]])
    # SCARA: p = (30, 5, 25); joint 1 at the base, joint 2 at (20, 0, 0), both about z; joint 3 slides along −z
    assert np.allclose(expected("geometric_jacobian", *scara),
                       [[-5, -5, 0], [30, 10, 0], [0, 0, -1], [0, 0, 0], [0, 0, 0], [1, 1, 0]])
    # RPR: x × (8, −2, 10) = (0, −10, −2); the slide (0, 1, 1)/√2; z × (5, 2, 8) = (−2, 5, 0)
    h = math.sqrt(0.5)
    assert np.allclose(expected("geometric_jacobian", *rpr),
                       [[0, 0, -2], [-10, h, 5], [-2, h, 0], [1, 0, 0], [0, 0, 0], [0, 0, 1]])


def test_geometric_jacobian_matches_differences_of_a_three_joint_arm():
    # a spatial RRP arm written out: base yaw q0 about z, shoulder pitch q1 about the turned y axis, a slide q2
    def fk(q):
        q0, q1, q2 = q
        r = 10 + q2
        return np.array([r * math.cos(q1) * math.cos(q0), r * math.cos(q1) * math.sin(q0), 5 - r * math.sin(q1)])

    q = np.array([0.4, 0.3, 2.0])
    p = fk(q)
    y1 = np.array([-math.sin(q[0]), math.cos(q[0]), 0.0])
    slide = (p - [0, 0, 5]) / np.linalg.norm(p - [0, 0, 5])
    J = expected("geometric_jacobian", "RRP", np.array([[0, 0, 1.0], y1, slide]),
                 np.array([[0, 0, 0.0], [0, 0, 5.0], [0, 0, 5.0]]), p)
    h = 1e-6
    fd = np.column_stack([(fk(q + h * e) - fk(q - h * e)) / (2 * h) for e in np.eye(3)])
    assert np.allclose(J[:3], fd, atol=1e-5)
    assert np.allclose(J[3:, 2], 0) and np.allclose(J[3:, 0], [0, 0, 1]) and np.allclose(J[3:, 1], y1)


def test_tool_jacobian_by_hand_and_identities():
    J, R = public.PUBLIC["tool_jacobian"][0]
    assert np.allclose(R, rot_z(math.pi / 2))
    Jt = expected("tool_jacobian", J, R)
    assert np.allclose(Jt[:3, 0], [10, 7, 0]) and np.allclose(Jt[3:, 0], [0, 0, 1])
    rng = np.random.default_rng(3)
    J6 = rng.normal(size=(6, 4))
    assert np.allclose(expected("tool_jacobian", J6, np.eye(3)), J6)
    R = answers.random_rotation(rng)
    Jt = expected("tool_jacobian", J6, R)
    qd = rng.normal(size=4)
    # rotating changes coordinates, not lengths; and going back with R gives the base twist
    assert math.isclose(np.linalg.norm(Jt[:3] @ qd), np.linalg.norm(J6[:3] @ qd))
    assert np.allclose(R @ Jt[3:], J6[3:])


def test_is_singular_public_answers_by_hand():
    got = [expected("is_singular", *case) for case in public.PUBLIC["is_singular"]]
    assert got == [False, True, True, False, False, False, True]
    # the stories the public cases tell: det(J) and the smallest singular value disagree on the two scaled arms
    _, folded, big, small, *_ = public.PUBLIC["is_singular"]
    assert np.linalg.det(folded[0]) != 0                       # sin π rounds off 0
    assert abs(np.linalg.det(big[0])) > big[1] and abs(np.linalg.det(small[0])) < small[1]


def test_manipulability_by_hand():
    for t1 in (0.4, -0.9, 2.0):
        assert math.isclose(expected("manipulability", public.planar_2link_jacobian(0.3, t1, 10.0, 7.0)),
                            70 * abs(math.sin(t1)), rel_tol=1e-9)
    # Cauchy-Binet: det(J Jᵀ) of a 2x3 is the sum of its squared 2x2 minors
    J = np.array([[1.0, 2.0, 3.0], [0.0, 1.0, 4.0]])
    minors = [1 * 1 - 2 * 0, 1 * 4 - 3 * 0, 2 * 4 - 3 * 1]
    assert math.isclose(expected("manipulability", J), math.sqrt(sum(m * m for m in minors)))
    assert expected("manipulability", J.T) == 0.0                   # more rows than joints
    assert expected("manipulability", public.PUBLIC["manipulability"][3][0]) == 0.0


def test_joint_torques_by_hand_and_the_power_balance():
    J = public.planar_2link_jacobian(0.0, math.pi / 2, 10.0, 7.0)
    assert np.allclose(expected("joint_torques", J, np.array([0.0, -5.0])), [-50, 0])
    rng = np.random.default_rng(5)
    J, F, qd = rng.normal(size=(6, 4)), rng.normal(size=6), rng.normal(size=4)
    assert math.isclose(expected("joint_torques", J, F) @ qd, F @ (J @ qd))


# ----------------------------------------------------------------------------- the cases cover every rule


def test_hidden_cases_are_seeded():
    a, b, c = SPEC.cases(7), SPEC.cases(7), SPEC.cases(8)
    for name in a:
        assert len(a[name]) > len(SPEC.function(name).public)
        assert repr(a[name]) == repr(b[name])
        assert repr(a[name]) != repr(c[name])


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_hidden_cases_hold_the_hard_cases(seed):
    cases = {name: list(v)[len(SPEC.function(name).public):] for name, v in SPEC.cases(seed).items()}
    geo = cases["geometric_jacobian"]
    assert sum("P" in t and "R" in t for t, *_ in geo) >= 2              # prismatic and revolute joints together
    sing = [(np.asarray(J), tol) for J, tol in cases["is_singular"]]
    assert {J.shape[0] > J.shape[1] for J, _ in sing} == {True, False}   # tall and not
    assert any(J.shape[0] < J.shape[1] for J, _ in sing)                 # wide (redundant)
    answers_ = [expected("is_singular", J, tol) for J, tol in sing]
    assert answers_.count(True) >= 3 and answers_.count(False) >= 3
    square = [(J, tol) for J, tol in sing if J.shape[0] == J.shape[1]]
    assert any(abs(np.linalg.det(J)) > tol and expected("is_singular", J, tol) for J, tol in square)
    assert any(abs(np.linalg.det(J)) < tol and not expected("is_singular", J, tol) for J, tol in square)
    manip = [np.asarray(J) for (J,) in cases["manipulability"]]
    assert sum(J.shape[0] > J.shape[1] for J in manip) >= 2 and sum(J.shape[0] < J.shape[1] for J in manip) >= 2
    assert any(J.shape[0] == J.shape[1] and np.linalg.det(J) < 0 for J in manip)
    assert sum(np.shape(J)[0] != np.shape(J)[1] for J, _ in cases["joint_torques"]) >= 2
    assert any(np.shape(J)[0] == 6 for J, _ in cases["joint_torques"])
    assert {t1 for _, t1, _, _ in cases["jacobian_2link"]} >= {0.0, math.pi}


# ----------------------------------------------------------------------------- the solution and honest variants


@pytest.mark.parametrize("seed", [0, 3])
def test_solution_full_marks_on_public_and_hidden_cases(ns, seed):
    results = grade_in_process(SPEC, {g.name: ns[g.name] for g in SPEC.functions}, public_only=False, seed=seed)
    for name, r in results.items():
        assert r.score == r.max_score, (name, r.output)
    assert sum(r.max_score for r in results.values()) == SPEC.max_score == 17


def test_honest_variants_get_full_marks(ns):
    import sympy as sp

    def sym_by_hand(theta0, theta1, L1, L2):         # written out, unsimplified, as a nested list
        return [[-L1 * sp.sin(theta0) - L2 * sp.sin(theta0 + theta1), -L2 * sp.sin(theta0 + theta1)],
                [L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1), L2 * sp.cos(theta0 + theta1)]]

    def manipulability_svd(J):
        J = np.asarray(J, dtype=float)
        return 0.0 if J.shape[0] > J.shape[1] else float(np.prod(np.linalg.svd(J, compute_uv=False)))

    def singular_by_rank(J, tol):
        return np.linalg.matrix_rank(J, tol=tol) < min(np.shape(J))

    def torques_as_list(J, F):
        return [float(t) for t in np.asarray(J).T @ np.asarray(F)]

    def geometric_lists(joint_types, axes, origins, p):
        return [[*(np.cross(z, np.subtract(p, o)) if k == "R" else z), *(z if k == "R" else (0, 0, 0))]
                for k, z, o in zip(joint_types, axes, origins)]

    fns = {"jacobian_2link_sym": sym_by_hand, "manipulability": manipulability_svd, "is_singular": singular_by_rank,
           "joint_torques": torques_as_list,
           "geometric_jacobian": lambda *a: np.asarray(geometric_lists(*a), dtype=float).T.tolist()}
    results = grade_in_process(SPEC, fns, public_only=False, seed=1)
    assert all(r.score == r.max_score for r in results.values()), {k: r.output for k, r in results.items()}


def test_judges_reject_wrong_shapes_and_say_so():
    J6 = expected("geometric_jacobian", *public.PUBLIC["geometric_jacobian"][1])
    out = public.compare_matrix(None, J6, value(J6.T))
    assert not out.ok and "6x3" in out.detail
    assert not public.compare_bool(None, True, value([1.0, 1.0])).ok
    out = public.compare_scalar(None, 2.0, value([2.0, 2.0]))
    assert not out.ok and "one number" in out.detail
    args = public.PUBLIC["jacobian_2link_sym"][0]
    exp = expected("jacobian_2link_sym", *args)
    out = public.COMPARE_SYM(args, exp, value(exp[:, :, :1]))
    assert not out.ok and "2x1" in out.detail
    assert public.COMPARE_SYM(args, exp, value(exp)).ok


# ----------------------------------------------------------------------------- the mistakes


MISTAKES = [(g.name, k, m.name) for g in SPEC.functions for k, m in enumerate(g.mistakes)]


@pytest.mark.parametrize("name, k, mistake", MISTAKES, ids=[f"{n}-{m}" for n, _, m in MISTAKES])
def test_every_mistake_loses_points_and_is_named_by_the_self_check(name, k, mistake):
    wrong = inspect.unwrap(SPEC.function(name).mistakes[k].wrong)    # the symbolic ones: the sympy function
    r = grade_in_process(SPEC, {name: wrong}, public_only=True)[name]
    assert r.score < r.max_score
    assert r.mistake == mistake, r.output
    assert SPEC.function(name).mistakes[k].hint in r.output


@pytest.mark.parametrize("name, k, mistake", MISTAKES, ids=[f"{n}-{m}" for n, _, m in MISTAKES])
def test_every_mistake_fails_two_hidden_cases(name, k, mistake):
    wrong = inspect.unwrap(SPEC.function(name).mistakes[k].wrong)
    for seed in (0, 1):
        r = grade_in_process(SPEC, {name: wrong}, public_only=False, seed=seed)[name]
        assert (r.total - r.public) - (r.passed - r.public_passed) >= 2, r.output
        assert r.mistake == mistake, r.output


def test_the_issue_s_mistakes_are_all_known():
    names = {(g.name, m.name) for g in SPEC.functions for m in g.mistakes}
    for needed in [("geometric_jacobian", "prismatic column as a revolute one"),
                   ("geometric_jacobian", "prismatic column [0; z]"), ("geometric_jacobian", "o − p for p − o"),
                   ("tool_jacobian", "R for Rᵀ"), ("tool_jacobian", "not rotated"), ("jacobian_2link", "degrees"),
                   ("joint_torques", "J F (not transposed)"), ("manipulability", "det(J) of a non-square J"),
                   ("manipulability", "det(Jᵀ J)"), ("manipulability", "no square root")]:
        assert needed in names


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_written_out_references_are_kinelibs_jacobians_on_calliopes_arm(seed):
    # geometric_jacobian's and tool_jacobian's references (answers.py) against kinelib.velocity on a real arm:
    # each joint turns about its own frame's z axis through its origin (kinelib's trees)
    from kinelib.robots import calliope
    from kinelib.velocity import jacobian_base, jacobian_tool

    tree, frame = calliope(), "GripperFrame"
    joints = [n for n in tree.path_to_root(frame)[::-1] if tree[n].movable]
    rng = np.random.default_rng(seed)
    q = {n: float(rng.uniform(-0.8, 0.8)) for n in joints}
    frames = [tree.to_base(n, q, limits="ignore") for n in joints]
    T = tree.to_base(frame, q, limits="ignore")
    J = expected("geometric_jacobian", "R" * len(joints), np.array([f[:3, 2] for f in frames]),
                 np.array([f[:3, 3] for f in frames]), T[:3, 3])
    assert J.shape == (6, 5)
    assert np.allclose(J, jacobian_base(tree, frame, q), atol=1e-9)
    assert np.allclose(expected("tool_jacobian", J, T[:3, :3]), jacobian_tool(tree, frame, q), atol=1e-9)


def test_the_two_link_reference_is_the_hand_formula():
    for t0, t1, L1, L2 in public.PUBLIC["jacobian_2link"] + [(0.7, -2.0, 3.0, 11.0)]:
        s0, c0, s01, c01 = math.sin(t0), math.cos(t0), math.sin(t0 + t1), math.cos(t0 + t1)
        by_hand = [[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]]
        assert np.allclose(expected("jacobian_2link", t0, t1, L1, L2), by_hand)


@pytest.mark.parametrize("seed", [0, 1])
def test_no_case_raises(seed):
    # no rule of ex07 asks for an exception: a case whose reference raises is a broken case
    for g in SPEC.functions:
        for args in SPEC.cases(seed)[g.name]:
            assert type(g.expected_value(args)).__name__ != "Raised", (g.name, args)


def test_float32_answers_of_the_numeric_jacobians_and_statics_pass(ns):
    # docs/exercises.md: an honest answer in float32 keeps its points (the inputs rounded to float32 too)
    def in_float32(fn):
        def wrapped(*args):
            args = [np.asarray(a, dtype=np.float32) if isinstance(a, np.ndarray) else a for a in args]
            return np.asarray(fn(*args), dtype=np.float32)
        return wrapped

    names = ("jacobian_2link", "geometric_jacobian", "tool_jacobian", "joint_torques")
    for seed in (0, 1, 2):
        results = grade_in_process(SPEC, {n: in_float32(ns[n]) for n in names}, public_only=False, seed=seed)
        assert all(r.score == r.max_score for r in results.values()), {k: r.output for k, r in results.items()}
    # the tolerance grows with the entries, never to the size of a slip: an entry off by 1e-3 of the largest fails
    J = np.array([[100.0, 0.0], [0.0, 1.0]])
    assert public.compare_matrix(None, J, value(J + [[0, 0], [0, 1e-5]])).ok
    assert not public.compare_matrix(None, J, value(J + [[0, 0], [0, 0.1]])).ok
