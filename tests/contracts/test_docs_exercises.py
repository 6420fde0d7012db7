"""docs/exercises.md lists exactly what the grader grades: each exercise's functions, in order, with
their points and the signatures the solution notebooks define."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import nbformat
import pytest

from autograder import specs

ROOT = Path(__file__).resolve().parents[2]
SECTION = re.compile(r"^## (ex\d\d): .* \((\d+(?:\.\d+)?) points\)$", re.M)
ROW = re.compile(r"^\| `(\w+)\(([^)]*)\)` \| (\d+(?:\.\d+)?) \|", re.M)


def _documented() -> dict:
    text = (ROOT / "docs" / "exercises.md").read_text(encoding="utf-8")
    marks = list(SECTION.finditer(text))
    out = {}
    for m, nxt in zip(marks, marks[1:] + [None]):
        body = text[m.end(): nxt.start() if nxt else len(text)]
        out[m.group(1)] = (float(m.group(2)), [(r.group(1), r.group(2), float(r.group(3))) for r in ROW.finditer(body)])
    return out


def _solution_signatures(exercise: str) -> dict:
    (path,) = [p for p in (ROOT / "solutions").glob("*.ipynb")
               if nbformat.read(p, 4).metadata["kinelib"]["exercise"] == exercise]
    sigs = {}
    for cell in nbformat.read(path, 4).cells:
        if cell.cell_type == "code":
            for node in ast.parse(cell.source).body:
                if isinstance(node, ast.FunctionDef):
                    sigs[node.name] = ", ".join(a.arg for a in node.args.args)
    return sigs


DOCUMENTED = _documented()


def test_every_exercise_is_documented():
    assert sorted(DOCUMENTED) == specs.available()


@pytest.mark.parametrize("exercise", specs.available())
def test_the_page_lists_the_specs_functions_points_and_signatures(exercise):
    spec = specs.load(exercise)
    total, rows = DOCUMENTED[exercise]
    assert total == spec.max_score
    assert [(name, points) for name, _, points in rows] == [(g.name, float(g.points)) for g in spec.functions]
    sigs = _solution_signatures(exercise)
    for name, args, _ in rows:
        assert sigs[name] == args, f"{exercise}.{name}: the solution defines ({sigs[name]})"
