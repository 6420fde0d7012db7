"""Fair grading of ex01-ex03 (issue 10) and the DH-conversion part of ex03 (issue 12).

- honest answers in other forms (lists, tuples, arrays, float32, equivalent DH rows, answers unsimplified,
  a list of sympy expressions) get full marks, on the public and the hidden cases;
- the hidden cases cover every rule the statements give (list and column inputs, nested lists, a pure
  translation, every relation of two frames in a tree, one-joint tables and joint offsets);
- symbolic feedback shows the values substituted where the answer differs, and ``math.cos`` on a symbol
  gets the ``sympy.cos`` hint; an answer in other symbols than its arguments is told so;
- the exercise texts no longer contradict themselves (the ``invert_transform`` docstring, one layout
  for stacks of points, the slides read as row vectors);
- two of these honest submissions through the sandbox (``kinegrade``), full marks.

The truth is the spec's own judging on inputs chosen here, the standard DH product written out, and
the statements' words.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import nbformat
import numpy as np
import pytest
import sympy as sp

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from autograder import specs  # noqa: E402
from autograder.selfcheck import grade_in_process  # noqa: E402
from autograder.specs.base import FLOAT_ON_SYMBOL, short  # noqa: E402

SEEDS = (0, 1, 7)

pytestmark = pytest.mark.filterwarnings("ignore::PendingDeprecationWarning")   # np.matrix answers on purpose


def grade(exercise, fns, seed=0, public_only=False):
    """``{name: TestResult}`` of live functions, graded in this process on public and hidden cases."""
    return grade_in_process(specs.load(exercise), fns, public_only=public_only, seed=seed)


def assert_full_marks(exercise, fns):
    for seed in SEEDS:
        for name, r in grade(exercise, fns, seed).items():
            assert r is not None and r.passed == r.total, (name, seed, r.output if r else None)
            assert r.score == r.max_score, (name, seed, r.output)


# ----------------------------------------------------------------------------- ex03: standard DH -> tree rows


def _rz(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rx(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _tr(x, y, z):
    T = np.eye(4)
    T[:3, 3] = [x, y, z]
    return T


def standard_fk(table, q):
    """The standard DH product written out (Spong, Corke): Π RotZ(θ + q)·TransZ(d)·TransX(a)·RotX(α)."""
    T = np.eye(4)
    for (d, theta, a, alpha), qi in zip(table, q):
        T = T @ _rz(theta + qi) @ _tr(0, 0, d) @ _tr(a, 0, 0) @ _rx(alpha)
    return T


def tree_fk(rows, q):
    """This course's chain (Π dh_matrix(row)·RotZ(q)) with the last row fixed, written out."""
    T = np.eye(4)
    for (d, theta, r, alpha), qi in zip(rows, list(q) + [0.0]):
        T = T @ _rz(theta) @ _tr(0, 0, d) @ _tr(r, 0, 0) @ _rx(alpha) @ _rz(qi)
    return T


def honest_rows(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [tuple(r) for r in table]


def offset_in_the_zero_row(table):
    # RotZ(θ1)·RotZ(q1) = RotZ(q1)·RotZ(θ1): the first offset may sit in the zero row
    rows = [(0.0, table[0][1], 0.0, 0.0), (table[0][0], 0.0, table[0][2], table[0][3])]
    return rows + [tuple(r) for r in table[1:]]


def angles_plus_two_pi(table):
    return np.array([(d, t + 2 * np.pi, a, al - 2 * np.pi) for d, t, a, al in honest_rows(table)])


def as_float32_array(table):
    return np.array(honest_rows(table), dtype=np.float32).astype(np.float64)


def as_lists(table):
    return [list(r) for r in honest_rows(table)]


@pytest.mark.parametrize("fn", [honest_rows, offset_in_the_zero_row, angles_plus_two_pi, as_float32_array,
                                as_lists])
def test_standard_to_tree_in_other_forms_gets_full_marks(fn):
    assert_full_marks("ex03", {"standard_to_tree": fn})


def test_the_honest_rows_really_reproduce_the_published_arms():
    """An independent check of what the grader accepts: the rows' chain is the standard product."""
    from kinelib.dh import PUMA560_STANDARD_DH, UR5_STANDARD_DH

    rng = np.random.default_rng(4)
    for table in (PUMA560_STANDARD_DH, UR5_STANDARD_DH):
        for q in rng.uniform(-np.pi, np.pi, (5, 6)):
            np.testing.assert_allclose(tree_fk(offset_in_the_zero_row(table), q), standard_fk(table, q), atol=1e-9)


def test_standard_to_tree_an_equivalent_float32_answer_is_not_a_near_miss():
    # float32 rounding of published millimetres stays far inside the pose tolerance
    rows = as_float32_array([(671.83, 0.1, 431.8, 1.5707963)])
    np.testing.assert_allclose(tree_fk(rows, [0.3]), standard_fk([(671.83, 0.1, 431.8, 1.5707963)], [0.3]),
                               atol=1e-3)


def test_standard_to_tree_wrong_answers_lose_points_with_a_reason():
    spec = specs.load("ex03")
    g = spec.function("standard_to_tree")
    for m in g.mistakes:
        r = grade("ex03", {"standard_to_tree": m.wrong})["standard_to_tree"]
        assert r.score < r.max_score and r.mistake == m.name, (m.name, r.output)
    # ignoring the input earns nothing, and so does a constant table
    r = grade("ex03", {"standard_to_tree": lambda table: [(0, 0, 0, 0)] * 7})["standard_to_tree"]
    assert r.score == 0
    # the wrong number of rows is said in words
    r = grade("ex03", {"standard_to_tree": lambda table: [(0, 0, 0, 0)] + list(table)[:-1]})["standard_to_tree"]
    assert "the task asks for n + 1" in r.output


def test_standard_to_tree_feedback_names_the_q_where_the_pose_differs():
    r = grade("ex03", {"standard_to_tree": lambda t: [tuple(x) for x in t] + [(0, 0, 0, 0)]},
              public_only=True)["standard_to_tree"]
    assert "at q = " in r.output and "tool frame" in r.output and "rotation off by" in r.output


def test_standard_to_tree_hidden_cases_cover_one_joint_and_offsets():
    spec = specs.load("ex03")
    for seed in SEEDS:
        hidden = spec.cases(seed)["standard_to_tree"][len(spec.function("standard_to_tree").public):]
        sizes = {len(a[0]) for a in hidden}
        assert 1 in sizes and max(sizes) >= 6
        assert all(any(abs(row[1]) > 0.2 for row in a[0]) for a in hidden)   # every table has an offset
        assert any(abs(row[3]) not in (0.0, np.pi / 2) for a in hidden for row in a[0])   # a general twist


# ----------------------------------------------------------------------------- ex03: frame_to_frame, chain_fk


def _ancestors(parent, f):
    out = [f]
    while parent[out[-1]] is not None:
        out.append(parent[out[-1]])
    return out


def test_frame_to_frame_hidden_cases_cover_every_relation_the_statement_names():
    spec = specs.load("ex03")
    for seed in SEEDS:
        kinds = set()
        for parent, _, i, j in spec.cases(seed)["frame_to_frame"]:
            up_i, up_j = _ancestors(parent, i), _ancestors(parent, j)
            c = next(f for f in up_i if f in up_j)
            if i == j:
                kinds.add("same")
            elif c == j:
                kinds.add("j above i, two links" if up_i.index(j) >= 2 else "j above i")
            elif c == i:
                kinds.add("i above j")
            else:
                kinds.add("cousins" if parent[c] is not None else "through the root")
            kinds |= {"i root"} if parent[i] is None else set()
            kinds |= {"j root"} if parent[j] is None else set()
        assert {"same", "j above i, two links", "i above j", "cousins", "i root", "j root"} <= kinds, kinds


def through_the_root(parent, to_parent, i, j):
    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return np.linalg.solve(to_root(j), to_root(i))


def recursive(parent, to_parent, i, j):
    def up(f):
        return np.eye(4) if parent[f] is None else up(parent[f]) @ np.asarray(to_parent[f])
    return np.matrix(up(j)).I @ up(i)


def chain_fk_reduce(dh_rows, q):
    from functools import reduce

    def dh(d, theta, r, alpha):
        return _rz(theta) @ _tr(0, 0, d) @ _tr(r, 0, 0) @ _rx(alpha)
    return reduce(np.matmul, [dh(*row) @ _rz(qi) for row, qi in zip(dh_rows, q)], np.eye(4)).tolist()


def test_frame_to_frame_and_chain_fk_in_other_forms_get_full_marks():
    assert_full_marks("ex03", {"frame_to_frame": through_the_root})
    assert_full_marks("ex03", {"frame_to_frame": recursive})
    assert_full_marks("ex03", {"chain_fk": chain_fk_reduce})


# ----------------------------------------------------------------------------- ex01


def to_cartesian_tuple(v):
    x, y, z, w = np.ravel(np.asarray(v, dtype=float))
    if w == 0:
        raise ValueError("a direction")
    return (x / w, y / w, z / w)


def invert_transform_block(T):
    T = np.array(T, dtype=np.float32).astype(float)
    R, t = T[:3, :3], T[:3, 3:]
    return np.block([[R.T, -R.T @ t], [np.zeros((1, 3)), np.ones((1, 1))]])


def invert_transform_matrix(T):
    M = np.matrix(T, dtype=float)
    out = np.matrix(np.eye(4))
    out[:3, :3] = M[:3, :3].T
    out[:3, 3] = -M[:3, :3].T * M[:3, 3]
    return out


def rotate_about_list(p, theta):
    c, s = math.cos(theta), math.sin(theta)
    px, py = p[0], p[1]
    return [[c, -s, 0, px - c * px + s * py], [s, c, 0, py - s * px - c * py], [0, 0, 1, 0], [0, 0, 0, 1]]


def test_ex01_other_forms_get_full_marks():
    assert_full_marks("ex01", {"to_cartesian": to_cartesian_tuple, "rotate_about": rotate_about_list,
                               "invert_transform": invert_transform_matrix})


def test_ex01_float32_inverse_gets_full_marks():
    # float32 rounding (about 1e-7 relative) is far inside the pose tolerances (1e-6, 1e-6·(1 + |t|))
    assert_full_marks("ex01", {"invert_transform": invert_transform_block})


def test_ex01_hidden_cases_cover_lists_columns_nested_lists_and_pure_motions():
    spec = specs.load("ex01")
    for seed in SEEDS:
        cart = spec.cases(seed)["to_cartesian"]
        assert any(isinstance(a[0], list) for a in cart[4:])
        assert any(isinstance(a[0], np.ndarray) and a[0].shape == (4, 1) for a in cart[4:])
        assert any(np.ravel(a[0])[3] < 0 for a in cart[4:])
        inv = spec.cases(seed)["invert_transform"][2:]
        assert any(isinstance(a[0], list) for a in inv)
        mats = [np.asarray(a[0], dtype=float) for a in inv]
        assert any(np.allclose(M[:3, :3], np.eye(3)) and np.linalg.norm(M[:3, 3]) > 1 for M in mats)
        assert any(np.allclose(M[:3, 3], 0) and not np.allclose(M[:3, :3], np.eye(3)) for M in mats)


# ----------------------------------------------------------------------------- ex02: symbolic feedback


def fk_as_list(theta0, theta1, L1, L2):
    # a plain list of sympy expressions, unsimplified, with a sympy number in it
    T = sp.Matrix(kinelib_rot_z(theta0)) * sp.Matrix([[1, 0, 0, L1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    tip = T * sp.Matrix(kinelib_rot_z(theta1)) * sp.Matrix([L2 * sp.Rational(2, 2), 0, 0, 1])
    return [tip[0], tip[1]]


def kinelib_rot_z(t):
    import kinelib
    return kinelib.rot_z(t)


def center_unsimplified(dx, dy, theta):
    half = sp.cot(theta / 2) / 2
    return sp.Matrix([[dx / 2 - dy * half], [dy / 2 + dx * half]])


def test_ex02_other_forms_get_full_marks():
    assert_full_marks("ex02", {"fk_2link_sym": fk_as_list, "rotation_center_sym": center_unsimplified})


def test_ex02_wrong_answer_shows_the_values_substituted():
    def wrong(theta0, theta1, L1, L2):
        return sp.Matrix([L1 * sp.cos(theta0) + L2 * sp.cos(theta1), L1 * sp.sin(theta0) + L2 * sp.sin(theta1)])
    r = grade("ex02", {"fk_2link_sym": wrong}, public_only=True)["fk_2link_sym"]
    g = specs.load("ex02").function("fk_2link_sym")
    point = g.points_at(g.public[0])[0]
    assert "substituted for the symbols" in r.output
    # the first point, with the reference's value there, computed here by hand
    t0, t1, L1, L2 = (point[k] for k in ("theta0", "theta1", "L1", "L2"))
    assert f"theta0 = {short(t0)}, theta1 = {short(t1)}, L1 = {short(L1)}, L2 = {short(L2)}" in r.output
    x, y = L1 * math.cos(t0) + L2 * math.cos(t0 + t1), L1 * math.sin(t0) + L2 * math.sin(t0 + t1)
    assert f"the right value {short(np.array([[x], [y]]))}" in r.output
    xw, yw = L1 * math.cos(t0) + L2 * math.cos(t1), L1 * math.sin(t0) + L2 * math.sin(t1)
    assert f"your answer is {short(np.array([[xw], [yw]]))}" in r.output


def _line(output: str, head: str) -> str:
    return next(line.strip()[len(head):] for line in output.splitlines() if line.strip().startswith(head))


def test_ex02_expected_and_received_show_the_same_points_in_the_same_shape():
    """Issue 20, 6(c): "expected" showed one point's value while "received" showed every point's."""
    import ast

    def wrong(theta0, theta1, L1, L2):
        return sp.Matrix([L1 * sp.cos(theta0) + L2 * sp.cos(theta1), L1 * sp.sin(theta0) + L2 * sp.sin(theta1)])
    r = grade("ex02", {"fk_2link_sym": wrong}, public_only=True)["fk_2link_sym"]
    g = specs.load("ex02").function("fk_2link_sym")
    points = g.points_at(g.public[0])
    expected = np.array(ast.literal_eval(_line(r.output, "expected: ")), dtype=float)
    received = np.array(ast.literal_eval(_line(r.output, "received: ")), dtype=float)
    assert expected.shape == received.shape == (len(points), 2, 1)
    # at every point, the right tip and the wrong one, computed here by hand (to the 4 decimals shown)
    for k, p in enumerate(points):
        t0, t1, L1, L2 = (p[n] for n in ("theta0", "theta1", "L1", "L2"))
        right = [L1 * math.cos(t0) + L2 * math.cos(t0 + t1), L1 * math.sin(t0) + L2 * math.sin(t0 + t1)]
        slip = [L1 * math.cos(t0) + L2 * math.cos(t1), L1 * math.sin(t0) + L2 * math.sin(t1)]
        assert np.allclose(expected[k].ravel(), right, atol=1e-4), k
        assert np.allclose(received[k].ravel(), slip, atol=1e-4), k


def test_ex02_a_row_is_not_the_column_asked_for():
    def row(theta0, theta1, L1, L2):
        return sp.Matrix([[L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1),
                           L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1)]])
    r = grade("ex02", {"fk_2link_sym": row})["fk_2link_sym"]
    assert r.passed == 0 and r.public_passed == 0 and r.mistake == "row instead of column"
    assert "2x1" in r.output


def test_ex02_the_cotangent_sign_slip_is_not_told_its_rotation_is_transposed():
    def cot_sign(dx, dy, theta):
        k = sp.cot(theta / 2)
        return sp.Matrix([(dx + dy * k) / 2, (dy - dx * k) / 2])
    r = grade("ex02", {"rotation_center_sym": cot_sign})["rotation_center_sym"]
    assert r.score == 0 and r.mistake == "cotangent sign"
    assert "transposed rotation" not in (r.mistakes or [r.mistake])


def test_ex02_math_cos_on_a_symbol_gets_the_sympy_hint():
    def with_math(px, py, theta):
        c, s = math.cos(theta), math.sin(theta)
        return sp.Matrix([[c, -s, 0, px - c * px + s * py], [s, c, 0, py - s * px - c * py], [0, 0, 1, 0],
                          [0, 0, 0, 1]])
    r = grade("ex02", {"rotate_about_sym": with_math})["rotate_about_sym"]
    assert r.score == 0 and FLOAT_ON_SYMBOL in r.output and "sympy.cos" in r.output

    def with_numpy(d, theta, r_, alpha):
        return sp.Matrix([[np.cos(theta), 0, 0, r_], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]])
    r = grade("ex02", {"dh_sym": with_numpy})["dh_sym"]
    assert r.score == 0 and FLOAT_ON_SYMBOL in r.output


def test_ex02_an_answer_in_other_symbols_is_told_so_and_not_sent_to_sympy_cos():
    def globals_(px, py, theta):
        a, b, t = sp.symbols("p_x p_y theta", real=True)
        return sp.Matrix([[sp.cos(t), -sp.sin(t), 0, a - a * sp.cos(t) + b * sp.sin(t)],
                          [sp.sin(t), sp.cos(t), 0, b - a * sp.sin(t) - b * sp.cos(t)], [0, 0, 1, 0], [0, 0, 0, 1]])
    r = grade("ex02", {"rotate_about_sym": globals_})["rotate_about_sym"]
    # the first public case is in the notebook's own names; the second public one and the hidden ones are not
    assert r.passed == 1 and r.public_passed == 1 and r.public == 2 and r.total == 5
    assert r.mistake == "other symbols than the arguments"
    assert "still contains the symbol" in r.output and FLOAT_ON_SYMBOL not in r.output


# ----------------------------------------------------------------------------- the exercise texts


def _cells(name, kind=None):
    nb = nbformat.read(ROOT / "exercises" / name, 4)
    return [c.source for c in nb.cells if kind is None or c.cell_type == kind]


def test_invert_transform_stub_does_not_give_the_answer():
    code = "\n".join(_cells("01_homogeneous_coordinates.ipynb", "code"))
    stub = code[code.index("def invert_transform"):].split("raise NotImplementedError")[0]
    assert "R^T" not in stub and "Rᵀ" not in stub and "-R" not in stub


def test_one_layout_for_stacks_of_points():
    for name in ("01_homogeneous_coordinates.ipynb", "02_symbolic_transforms.ipynb", "03_frames_chains_trees.ipynb"):
        text = "\n".join(_cells(name))
        assert "4×N" not in text and "4xN" not in text, name
    assert "(N, 4)" in "\n".join(_cells("01_homogeneous_coordinates.ipynb", "markdown"))


def test_ex03_says_what_the_slides_code_does_not_row_vectors():
    text = "\n".join(_cells("03_frames_chains_trees.ipynb", "markdown"))
    assert "row-vector way of writing" not in text and "the row-vector order" not in text
    assert "not a row-vector form" in text and "column vectors" in text
    assert "DH confusion fixed" in text and "dh_matrix(-d, -theta, -r, -alpha)" in text


def test_every_part_that_draws_says_the_cell_budget_and_no_rule_forbids_calling_at_top_level():
    for name in ("01_homogeneous_coordinates.ipynb", "02_symbolic_transforms.ipynb", "03_frames_chains_trees.ipynb"):
        md = _cells(name, "markdown")
        assert not any("don't call them" in m for m in md), name
        assert "CPU budget of 10 s" in md[0], name
        pictures = [m for m in md if m.startswith("### Picture")]
        assert pictures and all("CPU budget" in m for m in pictures), name


def test_the_stated_budget_is_the_grader_s():
    from autograder.launcher import Limits

    assert Limits().load_seconds == 10.0


# ----------------------------------------------------------------------------- through the sandbox


def _kinegrade(tmp_path, name, code):
    path = tmp_path / name
    path.write_text(textwrap.dedent(code))
    out = tmp_path / "out.json"
    proc = subprocess.run([sys.executable, "-m", "autograder", str(path), "--json", str(out), "--no-cache",
                           "--quiet", "--seed", "11"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(out.read_text())


def test_ex03_other_forms_through_the_sandbox(tmp_path):
    report = _kinegrade(tmp_path, "ex03_other.py", '''
        import numpy as np
        print("a print at the top level is fine")

        def standard_to_tree(table):
            rows = np.zeros((len(table) + 1, 4), dtype=np.float32).astype(float)
            rows[1:] = np.asarray(table, dtype=float)
            rows[0, 1], rows[1, 1] = rows[1, 1], 0.0   # the first offset in the zero row: the same chain
            return rows

        def frame_to_frame(parent, to_parent, i, j):
            def to_root(f):
                return np.eye(4) if parent[f] is None else to_root(parent[f]) @ np.asarray(to_parent[f])
            return np.linalg.solve(to_root(j), to_root(i))
        ''')
    tests = {t["name"]: t for t in report["tests"]}
    for name in ("standard_to_tree", "frame_to_frame"):
        assert tests[name]["score"] == tests[name]["max_score"], tests[name]["output"]


def test_ex02_a_list_of_expressions_through_the_sandbox(tmp_path):
    report = _kinegrade(tmp_path, "ex02_list.py", '''
        import sympy as sp

        def fk_2link_sym(theta0, theta1, L1, L2):
            return [L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1),
                    L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1)]

        def rotate_about_sym(px, py, theta):
            import math
            c = math.cos(theta)
            return sp.eye(4) * c
        ''')
    tests = {t["name"]: t for t in report["tests"]}
    assert tests["fk_2link_sym"]["score"] == tests["fk_2link_sym"]["max_score"], tests["fk_2link_sym"]["output"]
    assert tests["rotate_about_sym"]["score"] == 0 and "sympy.cos" in tests["rotate_about_sym"]["output"]
