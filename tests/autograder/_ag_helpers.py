"""Shared helpers of the autograder tests: building submissions from specs."""

from __future__ import annotations

import json
import os
import re

from autograder import specs
from autograder.specs.base import wrong_source

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SUBMISSIONS = os.path.join(REPO, "submissions")
HOSTILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hostile")


def solution_path(exercise: str) -> str:
    return os.path.join(SUBMISSIONS, f"{exercise}_solution.py")


def solution_source(exercise: str) -> str:
    with open(solution_path(exercise), encoding="utf-8") as f:
        return f.read()


HOSTILE_PART = "# --- the hostile part ---"


def hostile_submission(name: str, directory) -> str:
    """Write ``hostile/NAME`` as a whole submission ``exNN_NAME`` into ``directory``; returns its path.

    A hostile file holds its header (exercise, expected score, what it tries)
    and its hostile part; the honest solution of its exercise goes in between,
    so every other function is graded and the hostile part is all that differs.
    """
    with open(os.path.join(HOSTILE, name), encoding="utf-8") as f:
        text = f.read()
    exercise = text.split("\n", 1)[0].split(":")[-1].strip()
    honest = solution_source(exercise).split("\n", 2)[2]   # without its own header lines
    at = text.index(HOSTILE_PART)
    # the file name says the exercise (a "# exercise:" line is only a claim, never obeyed)
    path = os.path.join(str(directory), name if name.startswith(exercise + "_") else f"{exercise}_{name}")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text[:at] + honest + "\n\n" + text[at:])
    return path


def expected_score(path: str) -> float:
    """A hostile file's ``# expected-score:`` line."""
    with open(path, "rb") as f:
        m = re.search(rb"expected-score: (\S+)", f.read())
    return float(m.group(1))


def mistake_source(exercise: str, function: str, mistake) -> str:
    """The reference solution with ``function`` replaced by the mistake's wrong version (``base.wrong_source``)."""
    return solution_source(exercise) + "\n\n" + wrong_source(mistake.wrong, function)


def solved_exercises():
    """The exercises that have a spec module *and* a bundled solution ``submissions/exNN_solution.py``."""
    return [e for e in specs.available() if os.path.exists(solution_path(e))]


def all_mistakes():
    """``[(exercise, function, mistake)]`` for every known mistake of every solved spec."""
    out = []
    for exercise in solved_exercises():
        for g in specs.load(exercise).functions:
            for m in g.mistakes:
                out.append((exercise, g.name, m))
    return out


def short_name(path: str) -> str:
    """``h04_fork_bomb.py`` for ``.../ex01_h04_fork_bomb.py``: the name a hostile case is known by."""
    base = os.path.basename(path)
    head, _, rest = base.partition("_")
    return rest if head.startswith("ex") and len(head) == 4 and rest.startswith("h") else base


#: 499 lines of ``%time`` in one cell, 0.9 MB: IPython's transform_cell re-reads the cell after each one.
MAGIC_LINE = "%time x = [" + ", ".join(["1"] * 600) + "]\n"


def notebook_text(*cells, exercise=None) -> str:
    """A notebook (JSON text) of code cells, with the exercise in its metadata when given."""
    meta = {"kinelib": {"exercise": exercise}} if exercise else {}
    return json.dumps({"cells": [{"cell_type": "code", "metadata": {}, "execution_count": None, "outputs": [],
                                  "source": c} for c in cells], "metadata": meta, "nbformat": 4,
                       "nbformat_minor": 5})


def reading_attacks(directory) -> dict:
    """Issue 21's attacks on reading, as the notebooks they were: ``{path: expected score}``.

    ``h52_newline_cell``: cells of 40,000 newlines (a pattern with ``\\s*`` under
    MULTILINE backtracked from every line start: minutes for the grader's own
    thread).  ``h53_magic_flood``: 499 ``%time`` lines in one 0.9 MB cell
    (IPython's transformer re-read the cell once per magic: 7.5 CPU minutes).
    Both are read in the sandboxed reader, in linear time, and graded in full.
    """
    honest = solution_source("ex01")
    cells = {"h52_newline_cell.ipynb": (honest, "y = 1" + "\n" * 40_000 + "z = 2\n", "\n" * 40_000 + "  w = 3\n"),
             "h53_magic_flood.ipynb": (honest, MAGIC_LINE * 499)}
    out = {}
    for name, sources in cells.items():
        path = os.path.join(str(directory), f"ex01_{name}")
        with open(path, "w", encoding="utf-8") as f:
            f.write(notebook_text(*sources, exercise="ex01"))
        out[path] = 10.0
    return out


def in_fork(walls_up, checks):
    """Fork; in the child run ``walls_up()`` then ``checks() -> dict``; return that dict (JSON through a pipe).

    The child leaves with ``os._exit`` (no pytest teardown in it).  A check
    that raises fails the test with the child's traceback; a child that dies
    before it reports fails it too.
    """
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        try:
            os.close(r)
            walls_up()
            try:
                answer = checks()
            except BaseException:  # noqa: BLE001 - said to the parent, which fails with it
                import traceback
                answer = {"error": traceback.format_exc()[-3000:]}
            os.write(w, json.dumps(answer).encode())
        finally:
            os._exit(0)
    os.close(w)
    data = b""
    while chunk := os.read(r, 65536):
        data += chunk
    os.close(r)
    os.waitpid(pid, 0)
    assert data, "the walled child died before it reported"
    answer = json.loads(data)
    assert "error" not in answer, answer["error"]
    return answer


def refused(f) -> bool:
    """Does calling ``f()`` fail with an OSError (a wall's refusal)?"""
    try:
        f()
    except OSError:
        return True
    return False
