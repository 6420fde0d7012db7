"""A solution notebook's code as the tests of ``tests/exercises`` use it: a submission's text, or its definitions.

A submission made from a solution keeps its code cells, but not the cells tagged ``solution`` (pictures,
the check-yourself answers and their checks), not a cell that draws (one naming matplotlib) and not the
self-check lines (``check(...)``); ``drop`` adds other line beginnings to leave out (``"from autograder"``:
the import of the self-check).
"""

from __future__ import annotations

from pathlib import Path

import nbformat

SOLUTIONS = Path(__file__).resolve().parents[2] / "solutions"


def cells(notebook, drop=()) -> list[str]:
    """The kept code cells of ``notebook`` (an absolute path, or a file name in ``solutions/``), in order."""
    path = SOLUTIONS / notebook  # (an absolute path stays itself)
    prefixes = ("check(", *drop)
    kept = []
    for cell in nbformat.read(path, 4).cells:
        if cell.cell_type != "code" or "solution" in cell.metadata.get("tags", []):
            continue
        source = "\n".join(line for line in cell.source.splitlines() if not line.startswith(prefixes))
        if "matplotlib" not in source:
            kept.append(source)
    return kept


def code(notebook, drop=()) -> str:
    """The kept cells as one ``.py`` submission."""
    return "\n\n\n".join(cells(notebook, drop))


def namespace(notebook, drop=()) -> dict:
    """The solution's definitions: the kept cells executed in order, in one namespace."""
    ns: dict = {}
    name = Path(notebook).name
    for source in cells(notebook, drop):
        exec(compile(source, name, "exec"), ns)
    return ns
