"""Contracts of the notebooks (static checks): acceptance checks written from the course's design
(docs/conventions.md).

Every expected value here is derived independently of kinelib: from the
formulas and tables of the design and the robot reference, or from tiny
submissions written from the contract text alone.  Nothing is compared with
the repository's own outputs or solutions.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


# --------------------------------------------------------------------------- notebooks (static checks)
def _nb(path):
    return json.loads(path.read_text(encoding="utf-8"))


@pytest.mark.parametrize("k", range(1, 11))
def test_lecture_has_a_picture_and_ends_with_check_yourself(k):
    (path,) = sorted((ROOT / "lectures").glob(f"{k:02d}_*.ipynb"))
    nb = _nb(path)
    images = [o for c in nb["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])
              if any(key.startswith("image/") for key in o.get("data", {}))]
    assert images, f"{path.name}: no image in the committed output"
    headings = [line for c in nb["cells"] if c["cell_type"] == "markdown"
                for line in "".join(c["source"]).splitlines() if line.lstrip().startswith("#")]
    assert "check yourself" in headings[-1].lower(), (path.name, headings[-1])


@pytest.mark.parametrize("k", range(1, 11))
def test_exercise_and_solution_notebooks_carry_their_exercise(k):
    for folder in ("exercises", "solutions"):
        (path,) = sorted((ROOT / folder).glob(f"{k:02d}_*.ipynb"))
        assert _nb(path)["metadata"]["kinelib"]["exercise"] == f"ex{k:02d}", path


# --------------------------------------------------------------------------- notebooks read as notes
NOTEBOOKS = sorted(p for folder in ("lectures", "exercises", "solutions") for p in (ROOT / folder).glob("*.ipynb"))


@pytest.mark.parametrize("path", sorted((ROOT / "lectures").glob("*.ipynb")), ids=lambda p: p.name)
def test_lecture_code_cells_are_short(path):
    """Drawing code lives in kinelib.display; a lecture's cells are what a student reads (under 25 lines)."""
    long = [(k, len("".join(c["source"]).rstrip("\n").splitlines())) for k, c in enumerate(_nb(path)["cells"])
            if c["cell_type"] == "code" and len("".join(c["source"]).rstrip("\n").splitlines()) >= 25]
    assert not long, f"{path.name}: cells (index, lines) of 25 lines or more: {long}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_nbval_markers_are_tags_not_comments(path):
    comments = [k for k, c in enumerate(_nb(path)["cells"]) if c["cell_type"] == "code"
                and any(line.lstrip().startswith("# NBVAL") for line in "".join(c["source"]).splitlines())]
    assert not comments, f"{path.name}: cells {comments} carry '# NBVAL_...' comments; use nbval's cell tags"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_no_volatile_execution_metadata_is_committed(path):
    """Execution timestamps change on every run: a re-executed notebook must differ only where its outputs do."""
    stamped = [k for k, c in enumerate(_nb(path)["cells"]) if "execution" in c.get("metadata", {})]
    assert not stamped, f"{path.name}: cells {stamped} carry execution timestamps (python3 course.py exercises " \
                        f"and tools/execute_notebooks.py leave none)"


_CLOCKS = ("perf_counter", "time.time(", "process_time", "timeit", "datetime.now")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_no_checked_output_depends_on_a_clock(path):
    """A cell that reads a clock prints what the machine's load decides; nbval must not compare it.

    Lecture 10 once printed whether the closed form took under a tenth of the numerical solver's
    time: true on an idle machine, false in CI with pytest busy on the other core.  Work that does
    not depend on the machine (iterations, counts) can be checked; timings belong in ``bench/``.
    """
    timed = [k for k, c in enumerate(_nb(path)["cells"]) if c["cell_type"] == "code"
             and any(clock in "".join(c["source"]) for clock in _CLOCKS)
             and not {"nbval-ignore-output", "nbval-skip"} & set(c.get("metadata", {}).get("tags", []))]
    assert not timed, f"{path.name}: cells {timed} read a clock and nbval compares their output; " \
                      f"print counts instead, or tag the cell nbval-ignore-output"
