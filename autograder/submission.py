"""Reading a submission: a notebook or a ``.py`` file becomes a list of cells.

This runs in the grader and only *reads* the student's file (as bytes, as
JSON for a notebook); it never executes or compiles it.  Cells are plain
source strings; IPython magics (``%...``, ``%%...``) and shell lines
(``!...``) are removed here so the sandbox can run the cells with plain
``exec``.
"""

from __future__ import annotations

import json
import os
import re
from dataclasses import dataclass, field

#: Submissions larger than this are not graded (bytes).
MAX_BYTES = 5_000_000

_EXERCISE_COMMENT = re.compile(rb"^#\s*exercise\s*[:=]\s*(ex\d\d)\b", re.MULTILINE | re.IGNORECASE)
_EXERCISE_NAME = re.compile(r"^(ex\d\d)(?:[_\-.]|$)", re.IGNORECASE)
_SKIP_CELL_MAGICS = ("bash", "sh", "script", "writefile", "html", "javascript", "js", "latex",
                     "markdown", "svg", "perl", "ruby", "file", "system")
_MAGIC_LINE = re.compile(r"^(\s*)(?:[%!]|\w+\s*=\s*[%!])")


class SubmissionError(Exception):
    """The file cannot be read as a submission (reported, not raised to the user)."""


@dataclass
class Submission:
    """A submission ready for the sandbox.

    Attributes
    ----------
    path : str
    cells : list of dict
        ``{"name": "<cell 3>", "source": "..."}``, in order.
    exercise : str or None
        From the notebook metadata ``metadata.kinelib.exercise``, a
        ``# exercise: ex01`` comment, or the file name (``ex01_*.py``).
    notes : list of str
        Things the student should know (e.g. "not valid UTF-8").
    error : str or None
        Why nothing can be graded (corrupt notebook, too large).
    """

    path: str
    cells: list = field(default_factory=list)
    exercise: str | None = None
    notes: list = field(default_factory=list)
    error: str | None = None
    data: bytes = b""


def strip_magics(source: str) -> str | None:
    """Remove IPython-only lines from a cell; None when the whole cell is not Python.

    A cell magic that runs another language (``%%bash``, ``%%writefile``...)
    drops the cell; other cell magics (``%%time``) drop only their line.
    Line magics and shell lines become ``pass`` at the same indentation so
    blocks stay valid.
    """
    lines = source.splitlines()
    if lines and lines[0].lstrip().startswith("%%"):
        magic = lines[0].lstrip()[2:].split()[0] if lines[0].lstrip()[2:].split() else ""
        if magic in _SKIP_CELL_MAGICS:
            return None
        lines = lines[1:]
    out = []
    for line in lines:
        m = _MAGIC_LINE.match(line)
        out.append(f"{m.group(1)}pass  # (IPython line removed by the grader)" if m else line)
    return "\n".join(out) + "\n"


def _decode(data: bytes, notes: list) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        notes.append(f"the file is not valid UTF-8 (byte {exc.start}); undecodable bytes were replaced")
        return data.decode("utf-8", errors="replace")


def _notebook_cells(data: bytes, notes: list):
    try:
        nb = json.loads(_decode(data, notes))
    except (ValueError, RecursionError) as exc:
        raise SubmissionError(f"the notebook is not valid JSON ({str(exc)[:120]})") from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise SubmissionError("the notebook has no list of cells (is it a Jupyter notebook?)")
    meta = nb.get("metadata") if isinstance(nb.get("metadata"), dict) else {}
    kl = meta.get("kinelib") if isinstance(meta.get("kinelib"), dict) else {}
    exercise = kl.get("exercise") if isinstance(kl.get("exercise"), str) else None
    cells = []
    for k, cell in enumerate(nb["cells"]):
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        src = cell.get("source", "")
        if isinstance(src, list):
            src = "".join(s for s in src if isinstance(s, str))
        if not isinstance(src, str):
            continue
        src = strip_magics(src)
        if src is not None:
            cells.append({"name": f"<cell {k + 1}>", "source": src})
    return cells, exercise


def _python_cells(text: str, name: str):
    """A ``.py`` file: one cell per ``# %%`` block (the whole file when there are none)."""
    blocks, current = [], []
    for line in text.splitlines(keepends=True):
        if line.startswith("# %%") and current:
            blocks.append("".join(current))
            current = []
        current.append(line)
    blocks.append("".join(current))
    cells, offset = [], 0
    for k, block in enumerate(blocks):
        # pad with newlines so line numbers in errors match the file
        src = strip_magics("\n" * offset + block)
        if src is not None:
            label = name if len(blocks) == 1 else f"{name} block {k + 1}"
            cells.append({"name": label, "source": src, "split": True})
        offset += block.count("\n")
    return cells


def read(path: str) -> Submission:
    """Read ``path`` into a :class:`Submission` (errors are recorded in ``error``, never raised)."""
    sub = Submission(path=path)
    try:
        size = os.path.getsize(path)
        if size > MAX_BYTES:
            sub.error = f"the file is too large to grade ({size} bytes)"
            return sub
        with open(path, "rb") as f:
            sub.data = f.read()
    except OSError as exc:
        sub.error = f"cannot read the file: {exc.strerror}"
        return sub
    name = os.path.basename(path)
    try:
        if name.lower().endswith(".ipynb"):
            sub.cells, sub.exercise = _notebook_cells(sub.data, sub.notes)
        else:
            sub.cells = _python_cells(_decode(sub.data, sub.notes), name)
            m = _EXERCISE_COMMENT.search(sub.data)
            if m:
                sub.exercise = m.group(1).decode().lower()
    except SubmissionError as exc:
        sub.error = str(exc)
    if sub.exercise is None:
        m = _EXERCISE_NAME.match(name)
        if m:
            sub.exercise = m.group(1).lower()
    return sub
