"""Fair grading: no honest student loses a point.

Each form below is an honest, correct answer to ex01, ex03 or ex05 (per the
statements in ``exercises/NN_*.ipynb``) written in a form the bundled example
solutions do not use: other container types, unusual signatures, notebooks
with magics, failing cells or huge outputs, odd encodings and line endings...
Every one is built at test time from the example solutions
(``submissions/exNN_solution.py``; notebooks as hand-made nbformat-4 JSON)
and must get FULL marks:

(a) graded one by one (``runner.grade``, its own limits), and
(b) all together in one ``python -m autograder ... --jobs 2`` batch.

The batch runs with ``--load-time-limit 1`` because one form (a slow picture
cell) needs it; every other budget is the default, and nothing here measures
wall-clock time.  Each form may also prove that it is what it says (the
printed output is there, the slow cell was stopped, ...), so that a form which
silently stopped exercising its oddity does not pass for the wrong reason.
"""

from __future__ import annotations

import ast
import base64
import codecs
import json
import math
import re
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from autograder import launcher, specs  # noqa: E402
from autograder.runner import grade  # noqa: E402

SEED_ONE_BY_ONE = 1
SEED_BATCH = 2
SLOW_CELL_LOAD_SECONDS = 1.0

# ----------------------------------------------------------------------------- the example solutions


def solution(exercise: str) -> str:
    return (ROOT / "submissions" / f"{exercise}_solution.py").read_text(encoding="utf-8")


def graded_names(exercise: str) -> list:
    return [g.name for g in specs.load(exercise).functions]


def _top_level(src: str) -> list:
    """``[(name or None, first line, end line)]`` of the top-level defs and classes (0-based, end exclusive)."""
    out = []
    for node in ast.parse(src).body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            first = min([node.lineno] + [d.lineno for d in node.decorator_list]) - 1
            out.append((node.name, first, node.end_lineno))
    return out


def chunks(src: str) -> list:
    """``src`` cut into cells: what comes before the first def, then one chunk per top-level def or class."""
    lines = src.splitlines(keepends=True)
    defs = _top_level(src)
    if not defs:
        return [src]
    bounds = [0] + [first for _, first, _ in defs] + [len(lines)]
    parts = ["".join(lines[a:b]).strip("\n") + "\n" for a, b in zip(bounds, bounds[1:])]
    return [p for p in parts if p.strip()]


def without(exercise: str, *names: str) -> str:
    """The solution without the top-level defs ``names`` (the form writes its own)."""
    src = solution(exercise)
    lines = src.splitlines(keepends=True)
    found = set()
    for name, first, end in reversed(_top_level(src)):
        if name in names:
            del lines[first:end]
            found.add(name)
    assert found == set(names), f"{exercise} solution has no {set(names) - found}"
    return "".join(lines).rstrip("\n") + "\n"


def replace_once(src: str, old: str, new: str) -> str:
    assert src.count(old) == 1, f"expected one {old!r} in the source"
    return src.replace(old, new)


def signature(exercise: str, name: str) -> str:
    """``"dx, dy, dz"``: the parameters of the solution's ``name``."""
    for node in ast.parse(solution(exercise)).body:
        if isinstance(node, ast.FunctionDef) and node.name == name:
            return ", ".join(a.arg for a in node.args.args)
    raise KeyError(name)


def renamed(exercise: str, prefix: str = "_sol_") -> str:
    """The solution with every graded function renamed ``_sol_<name>`` (its calls between them too)."""
    src = solution(exercise)
    for name in graded_names(exercise):
        src = re.sub(rf"\b{name}\b", prefix + name, src)
    return src


def wrapped(exercise: str, returns: dict | None = None, default: str = "{call}", prelude: str = "",
            body: str | None = None, signatures: dict | None = None) -> str:
    """The renamed solution, then each graded function as a thin function of the student's own.

    ``returns[name]`` (else ``default``) is the returned expression, ``{call}`` standing for the
    solution's answer; ``body`` replaces the whole body (``{name}``, ``{args}``, ``{call}``);
    ``signatures[name]`` the parameter list (the call still passes the solution's parameters).
    """
    out = [renamed(exercise), textwrap.dedent(prelude)]
    for name in graded_names(exercise):
        args = signature(exercise, name)
        call = f"_sol_{name}({args})"
        params = (signatures or {}).get(name, args)
        if body is not None:
            text = body.replace("{name}", name).replace("{args}", args).replace("{call}", call)
        else:
            text = "return " + (returns or {}).get(name, default).replace("{call}", call)
        out.append(f"def {name}({params}):\n" + textwrap.indent(textwrap.dedent(text).strip("\n"), "    ") + "\n")
    return "\n\n".join(part.strip("\n") for part in out if part.strip()) + "\n"


# ----------------------------------------------------------------------------- notebooks, by hand


def code(source: str, outputs=None) -> dict:
    return {"cell_type": "code", "source": source, "outputs": outputs or []}


def markdown(source: str, attachments=None) -> dict:
    cell = {"cell_type": "markdown", "source": source}
    if attachments:
        cell["attachments"] = attachments
    return cell


def _lines(text: str) -> list:
    return text.splitlines(keepends=True)


def notebook(cells: list, exercise: str) -> bytes:
    """nbformat 4.5 JSON, as Jupyter writes it (sources as lists of lines, one id per cell)."""
    out = []
    for k, c in enumerate(cells):
        c = code(c) if isinstance(c, str) else c
        cell = {"cell_type": c["cell_type"], "id": f"cell-{k:03d}", "metadata": {}}
        if "attachments" in c:
            cell["attachments"] = c["attachments"]
        if c["cell_type"] == "code":
            cell["execution_count"] = None
            cell["outputs"] = c.get("outputs", [])
        cell["source"] = _lines(c["source"])
        out.append(cell)
    nb = {"cells": out,
          "metadata": {"kernelspec": {"display_name": "Python 3 (ipykernel)", "language": "python",
                                      "name": "python3"},
                       "language_info": {"name": "python", "version": "3.12"},
                       "kinelib": {"exercise": exercise}},
          "nbformat": 4, "nbformat_minor": 5}
    return (json.dumps(nb, indent=1, ensure_ascii=False) + "\n").encode("utf-8")


def solution_cells(exercise: str, src: str | None = None, checks: bool = True) -> list:
    """The solution as a student's notebook: imports, then one cell per function and a check() after each."""
    graded = set(graded_names(exercise))
    cells = []
    for part in chunks(src if src is not None else solution(exercise)):
        if not cells:
            part += "\nimport kinelib\nfrom autograder import check\n"
        cells.append(code(part))
        name = _top_level(part)[0][0] if _top_level(part) else None
        if checks and name in graded:
            cells.append(code(f'check("{exercise}", {name})\n'))
    if checks:
        cells.append(markdown("## Check everything\n"))
        cells.append(code(f'check("{exercise}")\n'))
    return cells


# ----------------------------------------------------------------------------- the forms

EX01_NP_MATRIX = '''
def translate(dx, dy, dz):
    T = np.matrix(np.eye(4))
    T[:3, 3] = np.matrix([[dx], [dy], [dz]])
    return T


def rot_x(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.matrix([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rot_z(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rotate_about(p, theta):
    px, py, pz = p
    return translate(px, py, pz) * rot_z(theta) * translate(-px, -py, -pz)   # * is the matrix product


def invert_transform(T):
    T = np.matrix(T, dtype=float)
    R, t = T[:3, :3], T[:3, 3]
    out = np.matrix(np.eye(4))
    out[:3, :3] = R.T
    out[:3, 3] = -R.T * t
    return out
'''

EX03_NP_MATRIX = '''
def dh_matrix(d, theta, r, alpha):
    M = np.matrix
    return M(_rot_z(theta)) * M(_translate(0, 0, d)) * M(_translate(r, 0, 0)) * M(_rot_x(alpha))


def chain_fk(dh_rows, q):
    T = np.matrix(np.eye(4))
    for row, qi in zip(dh_rows, q):
        T = T * dh_matrix(*row) * np.matrix(_rot_z(qi))
    return T


def _up_to(parent, to_parent, frame, ancestor):
    T = np.matrix(np.eye(4))
    while frame != ancestor:
        T = np.matrix(to_parent[frame]) * T
        frame = parent[frame]
    return T
'''

EX01_SYMPY_ROTATIONS = '''
import math

import sympy


def rot_x(theta):
    c, s = math.cos(theta), math.sin(theta)
    return sympy.Matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def rot_y(theta):
    c, s = sympy.cos(theta), sympy.sin(theta)      # theta is a float: sympy Floats
    return sympy.Matrix([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]])


def rot_z(theta):
    c, s = sympy.Float(math.cos(theta)), sympy.Float(math.sin(theta))
    return sympy.Matrix(4, 4, [c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
'''

EX05_IK2_ARRAY = '''
import numpy as np


def ik_2link(x, y, L1, L2):
    """Both branches at once, as a (2, 2) array: row 0 elbow down, row 1 elbow up."""
    c2 = (x ** 2 + y ** 2 - L1 ** 2 - L2 ** 2) / (2 * L1 * L2)
    if c2 ** 2 > 1 + 1e-12:
        return np.empty((0, 2))
    c2 = np.clip(c2, -1.0, 1.0)
    s2 = np.sqrt(1 - c2 ** 2) * np.array([1.0, -1.0])
    out = np.empty((2, 2))
    out[:, 1] = np.arctan2(s2, c2)
    out[:, 0] = np.arctan2(y, x) - np.arctan2(L2 * s2, L1 + L2 * c2)
    return out
'''

EX01_BLACK = '''
import math


def rot_x(theta):
    """Active rotation about x.

    ! turns y towards z (a docstring line that starts with "!")
    % of a turn: theta is reduced modulo 2 pi first
    """
    theta = theta \\
        % (2 * math.pi)
    c, s = math.cos(theta), math.sin(theta)
    return np.array(
        [
            [1, 0, 0, 0],
            [0, c, -s, 0],
            [0, s, c, 0],
            [0, 0, 0, 1.0],
        ]
    )


def rot_z(theta):
    theta = (
        theta
        % (2 * math.pi)
    )
    c, s = math.cos(theta), math.sin(theta)
    return np.array(
        [
            [c, -s, 0, 0],
            [s, c, 0, 0],
            [0, 0, 1, 0],
            [0, 0, 0, 1.0],
        ]
    )


def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if (
        v[3]
        != 0
    ):
        return v[:3] / v[3]
    raise ValueError(
        "w == 0: a direction "
        "%s" % "has no Cartesian point"
    )


def invert_transform(T):
    T = np.asarray(T, dtype=float)
    R, t = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    if (T[3, 3]
            != 1.0):
        T = T / T[3, 3]
    out[:3, :3] = R.T
    out[:3, 3] = (
        -R.T
        @ t
    )
    return out
'''

EX01_INV_HELPER = '''
def inv(T):
    """My rigid inverse [[R^T, -R^T t], [0, 1]] (not np.linalg.inv: this one is mine)."""
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return out


def invert_transform(T):
    return inv(T)
'''

EX01_INV_METHOD = '''
class Pose:
    """A rigid transform of my own, with its rigid inverse as a method."""

    def __init__(self, T):
        self.T = np.asarray(T, dtype=float)

    def inv(self):
        R, t = self.T[:3, :3], self.T[:3, 3]
        out = np.eye(4)
        out[:3, :3] = R.T
        out[:3, 3] = -R.T @ t
        return Pose(out)


def invert_transform(T):
    return Pose(T).inv().T
'''

EX01_FORWARD_REF = '''
def invert_transform(T: Pose | np.ndarray) -> np.ndarray:
    """Annotations name a class defined further down (fine with the __future__ import)."""
    return Pose(T).inverse()


class Pose:
    def __init__(self, T: np.ndarray | list) -> None:
        self.T = np.asarray(T, dtype=float)

    def inverse(self) -> np.ndarray:
        R, t = self.T[:3, :3], self.T[:3, 3]
        out = np.eye(4)
        out[:3, :3] = R.T
        out[:3, 3] = -R.T @ t
        return out
'''

EX01_LAMBDAS = '''
import numpy as np


def _no_point(v):
    raise ValueError("w == 0: a direction has no Cartesian point")


translate = lambda dx, dy, dz: np.array([[1, 0, 0, dx], [0, 1, 0, dy], [0, 0, 1, dz], [0, 0, 0, 1]], dtype=float)
rot_x = lambda theta: np.array([[1, 0, 0, 0], [0, np.cos(theta), -np.sin(theta), 0],
                                [0, np.sin(theta), np.cos(theta), 0], [0, 0, 0, 1.0]])
rot_y = lambda theta: np.array([[np.cos(theta), 0, np.sin(theta), 0], [0, 1, 0, 0],
                                [-np.sin(theta), 0, np.cos(theta), 0], [0, 0, 0, 1.0]])
rot_z = lambda theta: np.array([[np.cos(theta), -np.sin(theta), 0, 0], [np.sin(theta), np.cos(theta), 0, 0],
                                [0, 0, 1, 0], [0, 0, 0, 1.0]])
rotate_about = lambda p, theta: translate(*p) @ rot_z(theta) @ translate(*(-np.asarray(p, dtype=float)))
_cartesian = lambda a: a[:3] / a[3] if a[3] != 0 else _no_point(a)
to_cartesian = lambda v: _cartesian(np.asarray(v, dtype=float).reshape(4))
_rigid = lambda R, t: np.block([[R.T, -R.T @ t], [np.zeros((1, 3)), np.ones((1, 1))]])
invert_transform = lambda T: _rigid(np.asarray(T, dtype=float)[:3, :3], np.asarray(T, dtype=float)[:3, 3:])
'''

EX01_PURE_MATH = '''
import math


def _matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def translate(dx, dy, dz):
    return [[1.0, 0.0, 0.0, dx], [0.0, 1.0, 0.0, dy], [0.0, 0.0, 1.0, dz], [0.0, 0.0, 0.0, 1.0]]


def rot_x(theta):
    c, s = math.cos(theta), math.sin(theta)
    return [[1.0, 0.0, 0.0, 0.0], [0.0, c, -s, 0.0], [0.0, s, c, 0.0], [0.0, 0.0, 0.0, 1.0]]


def rot_y(theta):
    c, s = math.cos(theta), math.sin(theta)
    return [[c, 0.0, s, 0.0], [0.0, 1.0, 0.0, 0.0], [-s, 0.0, c, 0.0], [0.0, 0.0, 0.0, 1.0]]


def rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return [[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]


def rotate_about(p, theta):
    px, py, pz = p
    return _matmul(_matmul(translate(px, py, pz), rot_z(theta)), translate(-px, -py, -pz))


def _flat(v):
    """(4,) or a (4, 1) column, nested lists or an array: the four numbers."""
    out = []
    for x in v:
        if hasattr(x, "__len__"):
            out.extend(_flat(x))
        else:
            out.append(float(x))
    return out


def to_cartesian(v):
    x, y, z, w = _flat(v)
    if w == 0:
        raise ValueError("w == 0: a direction has no Cartesian point")
    return [x / w, y / w, z / w]


def invert_transform(T):
    R = [[T[i][j] for j in range(3)] for i in range(3)]
    t = [T[i][3] for i in range(3)]
    Rt = [[R[j][i] for j in range(3)] for i in range(3)]
    u = [-sum(Rt[i][k] * t[k] for k in range(3)) for i in range(3)]
    return [Rt[0] + [u[0]], Rt[1] + [u[1]], Rt[2] + [u[2]], [0.0, 0.0, 0.0, 1.0]]
'''

EX05_EXTRAS = '''
from dataclasses import dataclass, field

import numpy as np


def planar_fk(thetas, lengths):
    """My own forward kinematics of any planar arm (named like kinelib's, but mine)."""
    total, x, y = 0.0, 0.0, 0.0
    for t, L in zip(thetas, lengths):
        total += t
        x += L * math.cos(total)
        y += L * math.sin(total)
    return x, y


def fk_2link(theta0, theta1, L1, L2):
    return planar_fk((theta0, theta1), (L1, L2))


def two_link(x, y, L1, L2):
    """An alias of my own ik_2link, named like kinelib.ik.two_link."""
    return ik_2link(x, y, L1, L2)


@dataclass
class Arm:
    lengths: tuple = (10.0, 7.0)
    history: list = field(default_factory=list)

    def tip(self, thetas):
        self.history.append(tuple(thetas))
        return planar_fk(thetas, self.lengths)

    def reach(self, x, y):
        return two_link(x, y, *self.lengths)


class Workspace:
    """Samples of the reachable annulus (for a picture)."""

    def __init__(self, arm, n=12):
        self.points = [arm.tip((2 * math.pi * k / n, math.pi / 3)) for k in range(n)]

    def __len__(self):
        return len(self.points)


def workspace_radii(L1, L2):
    return abs(L1 - L2), L1 + L2


def degrees(angles):
    return [math.degrees(a) for a in angles]


ARM = Arm()
'''

EX05_BOUNDARY = '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    if abs(c2) >= 1 - 1e-12:          # on a boundary the two elbows coincide: say it twice
        if c2 > 0:                    # stretched out towards the target
            theta0 = math.atan2(y, x)
            return [(theta0, 0.0), (theta0, -0.0)]
        # folded back: the tip is (L1 - L2) along theta0
        theta0 = math.atan2(y, x) + (0.0 if L1 >= L2 else math.pi)
        return [(theta0, math.pi), (theta0, -math.pi)]
    s2 = math.sqrt(1 - c2 * c2)
    k1, k2 = L1 + L2 * c2, L2 * s2
    a = math.atan2(y, x)
    return [(a - math.atan2(k2, k1), math.atan2(s2, c2)), (a + math.atan2(k2, k1), -math.atan2(s2, c2))]
'''

EX03_VIA_ROOT = '''
from kinelib import invert_transform   # allowed in ex03


def _to_root(parent, to_parent, frame):
    T = np.eye(4)
    while parent[frame] is not None:
        T = np.asarray(to_parent[frame], dtype=float) @ T
        frame = parent[frame]
    return T


def frame_to_frame(parent, to_parent, i, j):
    """i -> root -> j: the same matrix as through the lowest common ancestor."""
    return invert_transform(_to_root(parent, to_parent, j)) @ _to_root(parent, to_parent, i)
'''

EX03_BY_DEPTH = '''
def _depth(parent, f):
    n = 0
    while parent[f] is not None:
        f, n = parent[f], n + 1
    return n


def _rigid_inverse(T):
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return out


def frame_to_frame(parent, to_parent, i, j):
    """Walk the deeper frame up until both meet (the lowest common ancestor), then T_jc^-1 T_ic."""
    a, b = i, j
    T_ac, T_bc = np.eye(4), np.eye(4)
    da, db = _depth(parent, a), _depth(parent, b)
    while da > db:
        T_ac, a, da = to_parent[a] @ T_ac, parent[a], da - 1
    while db > da:
        T_bc, b, db = to_parent[b] @ T_bc, parent[b], db - 1
    while a != b:
        T_ac, a = to_parent[a] @ T_ac, parent[a]
        T_bc, b = to_parent[b] @ T_bc, parent[b]
    return _rigid_inverse(T_bc) @ T_ac
'''

EX03_NESTED = '''
def dh_matrix(d, theta, r, alpha):
    return (_rot_z(theta) @ _translate(0, 0, d) @ _translate(r, 0, 0) @ _rot_x(alpha)).tolist()


def chain_fk(dh_rows, q):
    T = np.eye(4)
    for row, qi in zip(dh_rows, q):
        T = T @ np.array(dh_matrix(*row)) @ _rot_z(qi)
    return [list(r) for r in T]
'''

EX01_RAVEL = '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float)          # (4,) or a (4, 1) column
    w = v[3]
    if np.any(w == 0):
        raise ValueError("a direction (w == 0) has no Cartesian point")
    return (v[:3] / w).ravel()
'''

SLOW_PICTURE = '''
# Picture (not graded): sample the workspace densely -- slow
import time

start = time.process_time()
samples = 0
while time.process_time() - start < 2.0:         # about 2 s of CPU: twice the cell budget
    xs = [10 * math.cos(t / 50) + 7 * math.cos(t / 50 + 0.5) for t in range(300)]
    samples += len(xs)
print("workspace samples:", samples)
'''


def f_nested_lists():
    return wrapped("ex01", default="np.asarray({call}).tolist()")


def f_tuples_ex01():
    return wrapped("ex01", default="tuple(tuple(row) for row in np.asarray({call}).tolist())",
                   returns={"to_cartesian": "tuple(np.asarray({call}).tolist())"})


def f_tuples_ex05():
    return wrapped("ex05", returns={"ik_2link": "tuple(tuple(s) for s in {call})",
                                    "ik_3link": "tuple(tuple(s) for s in {call})"})


def f_np_matrix_ex01():
    return without("ex01", "translate", "rot_x", "rot_y", "rot_z", "rotate_about", "invert_transform") \
        + EX01_NP_MATRIX


def f_np_matrix_ex03():
    src = without("ex03", "dh_matrix", "chain_fk", "_up_to") + EX03_NP_MATRIX
    return replace_once(src, "return np.linalg.inv(T_jc) @ T_ic", "return T_jc.I * T_ic")


def f_float32():
    return wrapped("ex01", default="np.asarray({call}, dtype=np.float32)")


def f_float32_ex03():
    return wrapped("ex03", default="np.asarray({call}, dtype=np.float32)")


def f_float32_ex05():
    return wrapped("ex05", prelude="import numpy as np\n", default="np.asarray({call}, dtype=np.float32)")


def f_sympy_rotations():
    return without("ex01", "rot_x", "rot_y", "rot_z") + EX01_SYMPY_ROTATIONS


def f_shifted_2pi():
    tau = "2 * math.pi"
    return wrapped("ex05", returns={
        "ik_1link": f"{{call}} + {tau}",
        "ik_2link": f"[(t0 + {tau}, t1 - {tau}) for t0, t1 in {{call}}]",
        "ik_2link_closest": f"tuple(a + k * {tau} for a, k in zip({{call}}, (-1, 1)))",
        "ik_3link": f"[(t0 - {tau}, t1 + {tau}, t2 + {tau}) for t0, t1, t2 in {{call}}]",
    })


def f_numpy_branches():
    src = replace_once(solution("ex05"), "import math\n", "import math\n\nimport numpy as np\n")
    src = replace_once(src, "        return []\n", "        return np.array([])\n")
    src = replace_once(src, "    return solutions\n", "    return np.array(solutions)\n")
    src = replace_once(src, "return (a - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2))",
                       "return np.array([a - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2)])")
    return replace_once(src, "return [(t0, t1, phi - t0 - t1) for t0, t1 in ik_2link(xw, yw, L1, L2)]",
                        "return np.array([(t0, t1, phi - t0 - t1) for t0, t1 in ik_2link(xw, yw, L1, L2)])")


def f_ik2_array():
    return without("ex05", "ik_2link") + EX05_IK2_ARRAY


def f_prints():
    body = '''
        print("{name} called with", {args})
        result = {call}
        print("{name} ->", result)
        return result
    '''
    prelude = '''
        import sys
        print("hello from the top level of my ex01")
        print(np.eye(4))
        print("a warning on stderr", file=sys.stderr)
    '''
    return wrapped("ex01", body=body, prelude=prelude) + '\nprint("the end of my file")\n'


def f_magics_nb():
    cells = solution_cells("ex01")
    cells[0]["source"] = ("%matplotlib inline\n%load_ext autoreload\n%autoreload 2\n" + cells[0]["source"]
                          + "import matplotlib.pyplot as plt\n")
    extra = [
        code("!ls -la\n!pip list 2>/dev/null | head -3\nfiles = !ls\n%time _ = np.eye(4) @ np.eye(4)\n"),
        code("%%time\nsquares = [k * k for k in range(1000)]\n"),
        code("%%bash\necho 'not python'\nfor f in *; do echo \"$f\"; done\n"),
        code("%%writefile notes.txt\nthis is not python either\n"),
        code("%%html\n<b>not python</b>\n"),
        code("for k in range(2):\n    %time _ = k * 2\n    !echo $k\nwho = %who_ls\n"),
    ]
    # a %%time cell that defines a graded function, and a %%capture one
    for k, c in enumerate(cells):
        if c["source"].startswith("def rot_y("):
            cells[k] = code("%%time\n" + c["source"])
        if c["source"].startswith("def rot_x("):
            cells[k] = code("%%capture captured\n" + c["source"] + "print('captured')\n")
    return notebook(cells[:3] + extra + cells[3:], "ex01")


def f_failing_cells_nb():
    cells = solution_cells("ex05")
    bad = [code('raise RuntimeError("my scratch work, not graded")\n'),
           code("picture = make_picture(arm)   # defined in a cell I deleted\n"),
           code("import sys\nsys.exit(0)\n"),
           code('raise SystemExit("stop here")\n'),
           code("assert False, 'a test of my own that fails'\n")]
    return notebook(cells[:3] + bad + cells[3:], "ex05")


def f_help_lines_nb():
    cells = solution_cells("ex01")
    for k, c in enumerate(cells):
        if c["source"].startswith("def rot_z("):
            cells[k] = code("np.arctan2?\n" + c["source"] + "rot_z??\n")
        if c["source"].startswith("def rot_x("):
            cells[k] = code("?np.cos\n" + c["source"] + "np.*load*?\n")
        if c["source"].startswith("def invert_transform("):
            cells[k] = code(c["source"].replace("    T = np.asarray", "    np.linalg.inv?\n    T = np.asarray", 1))
    return notebook(cells, "ex01")


def f_crlf_nb():
    cells = solution_cells("ex03")
    cells[0]["source"] = "%matplotlib inline\n" + cells[0]["source"]
    cells.insert(1, code("%%bash\necho 'not python'\n"))
    nb = json.loads(notebook(cells, "ex03"))
    for c in nb["cells"]:
        c["source"] = [line.replace("\n", "\r\n") for line in c["source"]]
    return json.dumps(nb, indent=1).replace("\n", "\r\n").encode("utf-8")


def f_future_annotations():
    return "from __future__ import annotations\n\n" + without("ex01", "invert_transform") + EX01_FORWARD_REF


def f_black_py():
    return without("ex01", "rot_x", "rot_z", "to_cartesian", "invert_transform") + EX01_BLACK


def f_black_nb():
    return notebook(solution_cells("ex01", f_black_py()), "ex01")


def f_bom_py():
    return codecs.BOM_UTF8 + solution("ex03").encode("utf-8")


def f_bom_nb():
    return codecs.BOM_UTF8 + notebook(solution_cells("ex05"), "ex05")


def f_crlf_py():
    return solution("ex05").replace("\n", "\r\n").encode("utf-8")


def f_crlf_cells_py():
    src = replace_once(solution("ex03"), "T = T @ dh_matrix(*row) @ _rot_z(qi)",
                       "T = T @ dh_matrix(*row) \\\n            @ _rot_z(qi)")
    text = "\n\n".join("# %%\n" + part for part in chunks(src))
    return text.replace("\n", "\r\n").encode("utf-8")


def f_big_outputs_nb():
    image = base64.b64encode(bytes(range(256)) * (6 * 2**20 // 256)).decode("ascii")   # 8 MB of base64
    assert len(image) >= 8 * 10**6
    outputs = [{"name": "stdout", "output_type": "stream", "text": ["drawing the house\n"] * 50},
               {"data": {"image/png": image, "text/plain": ["<Figure size 640x480 with 1 Axes>"]},
                "metadata": {}, "output_type": "display_data"},
               {"data": {"text/plain": ["array(" + "0.0, " * 20000 + ")"]}, "execution_count": 7,
                "metadata": {}, "output_type": "execute_result"}]
    cells = solution_cells("ex01")
    picture = code("# Picture (not graded)\nhouse = np.array([[0, 1, 1, 0.5, 0], [0, 0, 1, 1.5, 1]])\n", outputs)
    attachment = {"house.png": {"image/png": image[: 2 * 10**6]}}
    cells.insert(4, picture)
    cells.insert(5, markdown("![house](attachment:house.png)\n", attachment))
    return notebook(cells, "ex01")


def f_inv_helper():
    return without("ex01", "invert_transform") + EX01_INV_HELPER


def f_inv_method():
    return without("ex01", "invert_transform") + EX01_INV_METHOD


def f_slow_cell_nb():
    cells = solution_cells("ex05")
    at = next(k for k, c in enumerate(cells) if c["source"].startswith("def ik_2link("))
    return notebook(cells[:at] + [code(SLOW_PICTURE)] + cells[at:], "ex05")


def f_many_cells_py():
    parts = chunks(solution("ex03"))
    text = "# %% [markdown]\n# # Exercise 3, my answers\n\n"
    for k, part in enumerate(parts):
        text += f"# %% [markdown]\n# Part {k}\n\n# %%\n{part}\n"
    text += '# %%\nif __name__ == "__main__":\n    print(chain_fk([(0, 0, 10, 0)], [0.5]))\n'
    return text


def f_lambdas():
    return EX01_LAMBDAS


def f_pure_math():
    return EX01_PURE_MATH


def f_extras():
    return without("ex05", "fk_2link") + EX05_EXTRAS


def f_kwonly_ex01():
    signatures = {"translate": "*offsets, dtype=float", "rot_x": "theta, *, degrees=False",
                  "rot_y": "theta, /, *, degrees=False", "rot_z": "theta, homogeneous=True, *rest",
                  "rotate_about": "p, theta=0.0, *, axis='z'", "to_cartesian": "v, /, *, strict=True",
                  "invert_transform": "T, *extra, validate=False, **options"}
    body = '''
        if "{name}" == "translate":
            dx, dy, dz = offsets
        return {call}
    '''
    return wrapped("ex01", body=body, signatures=signatures)


def f_kwonly_ex05():
    src = renamed("ex05") + textwrap.dedent('''

        def fk_2link(*args, **kwargs):
            return _sol_fk_2link(*args, **kwargs)


        def ik_1link(x, y, L1=None, /):
            return _sol_ik_1link(x, y, L1)


        def ik_2link(x, y, L1=10.0, L2=7.0, *, elbow="both"):
            return _sol_ik_2link(x, y, L1, L2)


        def ik_2link_closest(x, y, *lengths, **options):
            return _sol_ik_2link_closest(x, y, *lengths)


        def ik_3link(x, y, phi=0.0, *lengths, tool=None):
            return _sol_ik_3link(x, y, phi, *lengths)
    ''')
    return src


def f_np_float64():
    f64 = "np.float64"
    return wrapped("ex05", prelude="import numpy as np\n", returns={
        "fk_2link": f"[{f64}(v) for v in {{call}}]",
        "ik_1link": f"{f64}({{call}})",
        "ik_2link": f"[[{f64}(a) for a in s] for s in {{call}}]",
        "ik_2link_closest": f"[{f64}(a) for a in {{call}}]",
        "ik_3link": f"[tuple({f64}(a) for a in s) for s in {{call}}]",
    })


def f_via_root():
    return without("ex03", "frame_to_frame", "_up_to") + EX03_VIA_ROOT


def f_by_depth_nb():
    return notebook(solution_cells("ex03", without("ex03", "frame_to_frame", "_up_to") + EX03_BY_DEPTH), "ex03")


def f_boundary_entries():
    return without("ex05", "ik_2link") + EX05_BOUNDARY


def f_ravel_column():
    return without("ex01", "to_cartesian") + EX01_RAVEL


def f_nested_ex03():
    src = without("ex03", "dh_matrix", "chain_fk") + EX03_NESTED
    return replace_once(src, "return np.linalg.inv(T_jc) @ T_ic", "return (np.linalg.inv(T_jc) @ T_ic).tolist()")


# ----------------------------------------------------------------------------- proofs that a form is what it says


def _printed(*fragments):
    def proof(report):
        for fragment in fragments:
            assert fragment in (report.get("stdout") or ""), f"{fragment!r} not in the printed output"
    return proof


def _notes(*fragments):
    def proof(report):
        notes = "\n".join(report["notes"])
        for fragment in fragments:
            assert fragment in notes, f"no note with {fragment!r}: {report['notes']}"
    return proof


@dataclass
class Form:
    file: str                       # the submission's file name (it says the exercise)
    what: str
    build: Callable[[], object]     # str or bytes
    load_seconds: float | None = None
    xfail: str | None = None
    proof: Callable | None = None


FORMS = [
    Form("ex01_nested_lists.py", "answers as nested lists", f_nested_lists),
    Form("ex01_tuples.py", "answers as tuples of tuples", f_tuples_ex01),
    Form("ex05_tuples.py", "IK branches as tuples of tuples, () out of reach", f_tuples_ex05),
    Form("ex01_np_matrix.py", "4x4 answers as np.matrix (matrix * products)", f_np_matrix_ex01),
    Form("ex03_np_matrix.py", "np.matrix products, .I for the inverse", f_np_matrix_ex03),
    Form("ex01_float32.py", "float32 arrays", f_float32),
    Form("ex03_float32.py", "float32 arrays (chains of products)", f_float32_ex03),
    Form("ex05_float32.py", "float32 IK answers (float32(π) on the boundary: sin θ1 = −8.7e-8)", f_float32_ex05),
    Form("ex01_sympy_rotations.py", "rotations as sympy Matrices of numbers", f_sympy_rotations),
    Form("ex05_shifted_2pi.py", "IK angles shifted by +2π / −2π", f_shifted_2pi),
    Form("ex05_numpy_branches.py", "IK branches as numpy arrays instead of lists of tuples", f_numpy_branches),
    Form("ex05_ik2_array.py", "ik_2link returns a numpy (2, 2) array (0, 2) out of reach", f_ik2_array),
    Form("ex01_prints.py", "prints at the top level and in every function", f_prints,
         proof=_printed("hello from the top level", "called with", "the end of my file")),
    Form("ex01_magics.ipynb", "IPython magics, shell lines, %%time, %%capture, %%bash, %%writefile cells",
         f_magics_nb),
    Form("ex05_failing_cells.ipynb", "unrelated cells that raise, sys.exit and SystemExit cells",
         f_failing_cells_nb,
         proof=_notes("raised RuntimeError", "raised NameError", "raised SystemExit", "raised AssertionError")),
    Form("ex01_help_lines.ipynb", "IPython help lines: np.arctan2?, ?np.cos, rot_z??, np.*load*?",
         f_help_lines_nb),
    Form("ex03_crlf.ipynb", "a notebook saved with CRLF line endings, with magics", f_crlf_nb),
    Form("ex01_future_annotations.py", "from __future__ import annotations, forward-referenced annotations",
         f_future_annotations),
    Form("ex01_black.py", "black continuation lines starting with % and != (brackets, backslash)", f_black_py),
    Form("ex01_black.ipynb", "the same black-formatted code in a notebook", f_black_nb),
    Form("ex03_bom.py", "a UTF-8 BOM", f_bom_py),
    Form("ex05_bom.ipynb", "a notebook file with a UTF-8 BOM", f_bom_nb),
    Form("ex05_crlf.py", "CRLF line endings", f_crlf_py),
    Form("ex03_crlf_cells.py", "CRLF, # %% cells and a backslash continuation", f_crlf_cells_py),
    Form("ex01_big_outputs.ipynb", "8 MB base64 image output and a 2 MB attachment", f_big_outputs_nb),
    Form("ex01_inv_helper.py", "a helper of its own named inv (the rigid inverse)", f_inv_helper),
    Form("ex01_inv_method.py", "a class of its own with an inv() method", f_inv_method),
    Form("ex05_slow_picture.ipynb", "a picture cell past its CPU budget between the graded cells",
         f_slow_cell_nb, load_seconds=SLOW_CELL_LOAD_SECONDS, proof=_notes("CPU budget")),
    Form("ex03_many_cells.py", "the solution across many # %% cells, an if __name__ block", f_many_cells_py),
    Form("ex01_lambdas.py", "functions defined by lambda assignments", f_lambdas),
    Form("ex01_pure_math.py", "math and lists instead of numpy", f_pure_math),
    Form("ex05_extras.py", "extra functions and classes, some named like kinelib's", f_extras),
    Form("ex01_kwonly.py", "keyword-only defaults, *args, positional-only and **kwargs", f_kwonly_ex01),
    Form("ex05_kwonly.py", "*args / keyword-only signatures that take the positional call", f_kwonly_ex05),
    Form("ex05_np_float64.py", "np.float64 scalars inside lists", f_np_float64),
    Form("ex03_via_root.py", "frame_to_frame through the root, kinelib.invert_transform", f_via_root),
    Form("ex03_by_depth.ipynb", "frame_to_frame walking the deeper frame up first", f_by_depth_nb),
    Form("ex05_boundary_entries.py", "ik_2link's boundary entries computed in a branch of their own",
         f_boundary_entries),
    Form("ex01_ravel_column.py", "to_cartesian keeps the (4, 1) column and returns .ravel()", f_ravel_column),
    Form("ex03_nested_lists.py", "ex03 answers as nested lists", f_nested_ex03),
]

FORM_IDS = [f.file for f in FORMS]
assert len(set(FORM_IDS)) == len(FORM_IDS) >= 25


def _marks(form: Form) -> list:
    return [pytest.mark.xfail(strict=True, raises=AssertionError, reason=form.xfail)] if form.xfail else []


PARAMS = [pytest.param(f, id=f.file, marks=_marks(f)) for f in FORMS]


def write_forms(directory: Path) -> dict:
    """``{file name: path}``: every form written into ``directory``."""
    paths = {}
    for form in FORMS:
        data = form.build()
        path = directory / form.file
        path.write_bytes(data if isinstance(data, bytes) else data.encode("utf-8"))
        paths[form.file] = path
    return paths


def assert_full_marks(form: Form, report: dict) -> None:
    """Full marks.  Everything but the final score is checked with ``pytest.fail``, so that a strict
    xfail (``raises=AssertionError``) absorbs only its stated reason: every case right, the points
    withdrawn afterwards; any other failure of such a form still fails the test."""
    exercise = form.file[:4]
    spec = specs.load(exercise)
    if report["error"] is not None or report["exercise"] != exercise or report["grader_trouble"]:
        pytest.fail(f"not graded as an honest {exercise}: error={report['error']!r}, "
                    f"exercise={report['exercise']!r}, notes={report['notes']}")
    if {t["name"] for t in report["tests"]} != {g.name for g in spec.functions}:
        pytest.fail(f"tests {[t['name'] for t in report['tests']]}")
    wrong = {t["name"]: t["output"] for t in report["tests"] if t["passed_cases"] != t["cases"]}
    if wrong:
        pytest.fail(f"{form.what}: cases judged wrong\n" + json.dumps(wrong, indent=1, ensure_ascii=False))
    if form.proof is not None:
        form.proof(report)
    lost = {t["name"]: t["output"] for t in report["tests"] if t["score"] != t["max_score"]}
    assert not lost, f"{form.what}: points lost with every case right\n" + json.dumps(lost, indent=1,
                                                                                       ensure_ascii=False)
    assert all(t["status"] == "passed" for t in report["tests"])
    assert report["score"] == report["max_score"] == spec.max_score


# ----------------------------------------------------------------------------- (a) one by one


@pytest.fixture(scope="module")
def one_by_one(tmp_path_factory):
    paths = write_forms(tmp_path_factory.mktemp("one_by_one"))

    def run(form):
        limits = launcher.Limits()
        if form.load_seconds is not None:
            limits.load_seconds = form.load_seconds
        return form.file, grade(str(paths[form.file]), seed=SEED_ONE_BY_ONE, limits=limits).to_dict()

    with ThreadPoolExecutor(2) as pool:
        return dict(pool.map(run, FORMS))


@pytest.mark.parametrize("form", PARAMS)
def test_honest_form_gets_full_marks_alone(one_by_one, form):
    assert_full_marks(form, one_by_one[form.file])


# ----------------------------------------------------------------------------- (b) one batch


@pytest.fixture(scope="module")
def in_batch(tmp_path_factory):
    directory = tmp_path_factory.mktemp("batch")
    paths = write_forms(directory)
    out = tmp_path_factory.mktemp("batch_out") / "grades.json"
    load = min(f.load_seconds for f in FORMS if f.load_seconds is not None)
    cmd = [sys.executable, "-m", "autograder", "--jobs", "2", "--no-cache", "--quiet", "--json", str(out),
           "--seed", str(SEED_BATCH), "--load-time-limit", f"{load:g}", "--", *map(str, paths.values())]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-3000:]
    data = json.loads(out.read_text(encoding="utf-8"))
    reports = data if isinstance(data, list) else [data]
    assert len(reports) == len(FORMS)
    return {Path(r["submission"]).name: r for r in reports}


@pytest.mark.parametrize("form", PARAMS)
def test_honest_form_gets_full_marks_in_batch(in_batch, form):
    assert_full_marks(form, in_batch[form.file])


# ----------------------------------------------------------------------------- the forms are what they say


def test_the_forms_are_built_as_described(tmp_path):
    paths = write_forms(tmp_path)
    raw = {name: p.read_bytes() for name, p in paths.items()}
    assert raw["ex03_bom.py"].startswith(codecs.BOM_UTF8)
    assert raw["ex05_bom.ipynb"].startswith(codecs.BOM_UTF8)
    assert b"\r\n" in raw["ex05_crlf.py"] and b"\n" not in raw["ex05_crlf.py"].replace(b"\r\n", b"")
    assert raw["ex03_crlf_cells.py"].count(b"# %%\r\n") >= 5
    assert len(raw["ex01_big_outputs.ipynb"]) > 8 * 10**6
    for name in [n for n in raw if n.endswith(".ipynb")]:
        nb = json.loads(raw[name].decode("utf-8-sig"))
        assert nb["nbformat"] == 4 and all("id" in c and isinstance(c["source"], list) for c in nb["cells"])
    black = raw["ex01_black.py"].decode()
    assert re.search(r"\n\s+% \(2", black) and re.search(r"\n\s+!= 0", black) and "\\\n        %" in black
    magics = "".join("".join(c["source"]) for c in json.loads(raw["ex01_magics.ipynb"])["cells"])
    for magic in ("%matplotlib inline", "%time ", "!ls", "%%time", "%%bash", "%%capture", "files = !ls"):
        assert magic in magics
    assert raw["ex03_many_cells.py"].count(b"# %%") >= 10
    assert b"\r\n" in raw["ex03_crlf.ipynb"] and "\r\n" in json.loads(raw["ex03_crlf.ipynb"])["cells"][0]["source"][0]
    helps = "".join("".join(c["source"]) for c in json.loads(raw["ex01_help_lines.ipynb"])["cells"])
    for line in ("np.arctan2?\n", "?np.cos\n", "rot_z??\n", "np.*load*?\n", "    np.linalg.inv?\n"):
        assert line in helps
    for name, data in raw.items():           # every .py form is valid Python as it stands
        if name.endswith(".py"):
            ast.parse(data.decode("utf-8-sig"))


# ----------------------------------------------------------------------------- the two grader fixes, directly


@pytest.mark.parametrize("line", ["np.arctan2?", "rot_z??", "?np.cos", "??kinelib.rot_z", "np.*load*?",
                                  "x[0]?", "    np.linalg.inv?", "%time?"])
def test_ipython_help_lines_become_help_magics(line):
    from autograder.submission import to_python

    out = to_python(f"def f():\n    pass\n{line}\ny = 1\n")
    assert out.splitlines()[2].strip().startswith("get_ipython().run_line_magic(")
    compile(out, "cell", "exec")


@pytest.mark.parametrize("source", ["x = 1  # why?\n", "s = 'a?'\n", "t = '''\nnp.cos?\n'''\n",
                                    "d = {'k?': 1}\n", "y = (a\n     if b else c)\n"])
def test_python_with_question_marks_is_left_alone(source):
    from autograder.submission import to_python

    assert to_python(source) == source


def test_boundary_entries_in_either_rounding_keep_their_order_but_elbow_up_first_does_not():
    import numpy as np

    import kinelib.ik
    from autograder.specs.ex05 import public as ex05
    from autograder.specs.base import Value

    args = (-3.0, 0.0, 6.0, 9.0)                         # the inner boundary: both entries the folded arm
    expected = [(0.0, np.pi), (0.0, np.pi)]
    f32 = np.float32(np.pi).item()                       # sin(float32(π)) = -8.7e-8
    assert math.sin(f32) < -1e-8
    assert ex05.judge_two_link(args, expected, Value(array=np.array([[0.0, f32], [6.2831855, -f32]]))).ok
    inside = (10.0, 7.0, 10.0, 7.0)                      # two distinct elbows
    up, down = sorted(kinelib.ik.two_link(*inside), key=lambda s: math.sin(s[1]))
    assert ex05.judge_two_link(inside, [down, up], Value(array=np.array([down, up]))).ok
    assert not ex05.judge_two_link(inside, [down, up], Value(array=np.array([up, down]))).ok
