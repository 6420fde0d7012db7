"""The wrong-version corpus: plausible student slips, written from the exercise statements.

A slip is one graded function written the way a student might get it wrong
(an order, a sign, a convention, units, a missing branch or clip, a limit
ignored, a boundary case, a hard-coded public case).  It is written from the
exercise notebook's statement, not from the spec's own list of wrong versions
(``autograder/specs/exNN/answers.py``), so the share of slips the feedback names
measures the grader's hints instead of restating them.

Each slip is graded in this process (``selfcheck.grade_in_process``: the
grader's own scoring and wire, public and hidden cases) with the rest of the
example solution around it, so a slip in one function is graded alone.
"""

from __future__ import annotations

import functools
import textwrap
from dataclasses import dataclass
from pathlib import Path

import nbformat

from autograder import specs
from autograder.selfcheck import grade_in_process

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = {nbformat.read(p, 4).metadata["kinelib"]["exercise"]: p
             for p in sorted((ROOT / "solutions").glob("[0-9][0-9]_*.ipynb"))}


@dataclass(frozen=True)
class Slip:
    """One wrong version of one graded function.

    Parameters
    ----------
    function : str
        The graded function it defines (the source's ``def`` of that name).
    slip : str
        What is wrong, in a few words (the test id).
    source : str
        The code: ``def function(...)`` and any helper it needs; the example
        solution's other definitions (and its imports) are in scope.
    named : str or None
        The spec's mistake name the feedback should give, or None where no
        hint names it (it then counts against the named share).
    passes_public : bool
        True for a slip the public cases cannot show (a hard-coded public
        case): it must lose points on the hidden cases alone.
    """

    function: str
    slip: str
    source: str
    named: str | None = None
    passes_public: bool = False


@functools.lru_cache(maxsize=None)
def solution_source(exercise: str) -> str:
    """The solution notebook's code cells (no pictures, no self-checks), as one module's text."""
    nb = nbformat.read(NOTEBOOKS[exercise], 4)
    cells = []
    for cell in nb.cells:
        if cell.cell_type != "code" or "solution" in cell.metadata.get("tags", []):
            continue
        source = "\n".join(line for line in cell.source.splitlines() if not line.startswith("check("))
        if "matplotlib" not in source:
            cells.append(source)
    return "\n\n\n".join(cells)


def grade(exercise: str, s: Slip, seed: int = 0):
    """The grader's TestResult for ``s`` (public and hidden cases), the solution around it."""
    namespace: dict = {"__name__": f"corpus_{exercise}"}
    exec(compile(solution_source(exercise), f"<{exercise} solution>", "exec"), namespace)
    exec(compile(textwrap.dedent(s.source), f"<{exercise} {s.function}: {s.slip}>", "exec"), namespace)
    spec = specs.load(exercise)
    return grade_in_process(spec, {s.function: namespace[s.function]}, public_only=False, seed=seed)[s.function]


def names_given(result) -> list:
    """Every mistake the feedback names (the first one alone where only one is recorded)."""
    many = getattr(result, "mistakes", None)
    return list(many) if many else ([result.mistake] if result.mistake else [])
