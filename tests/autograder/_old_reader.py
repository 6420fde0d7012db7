"""The grader's own reading of a submission as it was before the reader moved into the sandbox.

The parsing of ``autograder/submission.py`` at 40e4d43 (the notebook's JSON,
IPython's transformer, a ``.py`` file's blocks, the exercise claims), kept as
the reference ``test_reader_sandbox.py`` compares ``child/reader.py`` with.
What the move left as it was (reading the file's bytes, choosing the
exercise) is the live code, imported from ``autograder.submission``.
"""

from __future__ import annotations

import codecs
import functools
import json
import os
import re
from dataclasses import dataclass, field

from autograder.child.wire import clean_text
# what the move left as it was (reading the bytes, choosing the exercise): the live code
from autograder.submission import (MAX_BYTES, MAX_NOTEBOOK_BYTES, _UPLOAD, SubmissionError, _read_bytes,
                                   choose_exercise)

_EXERCISE_ID = re.compile(r"^ex\d\d$", re.IGNORECASE)
_EXERCISE_COMMENT = re.compile(r"^#\s*exercise\s*[:=]\s*(ex\d\d)\b", re.MULTILINE | re.IGNORECASE)
_SURROGATE = re.compile("[\ud800-\udfff]")


@dataclass
class Submission:
    """A submission ready for the sandbox.

    Attributes
    ----------
    path : str
    cells : list of dict
        ``{"name": "<cell 3>", "source": "..."}``, in order.
    exercise : str or None
        What the file itself says when the caller says nothing: its name
        (``ex01_*.py``), else the notebook's ``metadata.kinelib.exercise``.
        The grader goes by :func:`choose_exercise`, not by this field.
    meta_exercise : str or None
        The exercise the notebook's metadata claims (lower case), if any.
    comment_exercise : str or None
        The exercise a ``# exercise: exNN`` line claims, if any (a claim only).
    notes : list of str
        Things the student should know (e.g. "not valid UTF-8").
    error : str or None
        Why nothing can be graded (corrupt notebook, too large, not a file),
        and what to submit instead.
    data : bytes
        The file's bytes as read (its SHA-256 identifies the submission).
    """

    path: str
    cells: list = field(default_factory=list)
    exercise: str | None = None
    meta_exercise: str | None = None
    comment_exercise: str | None = None
    notes: list = field(default_factory=list)
    error: str | None = None
    data: bytes = b""


def _meta_exercise(nb: dict, notes: list) -> str | None:
    meta = nb.get("metadata") if isinstance(nb.get("metadata"), dict) else {}
    kl = meta.get("kinelib") if isinstance(meta.get("kinelib"), dict) else {}
    value = kl.get("exercise")
    if value is None:
        return None
    if isinstance(value, str) and _EXERCISE_ID.match(value):
        return value.lower()
    shown = clean_text(value if isinstance(value, str) else repr(value)[:60], limit=60, newlines=False)
    notes.append(f"metadata.kinelib.exercise is '{shown}', not an exercise id like ex01; ignored")
    return None


def _comment_exercise(sources) -> str | None:
    for src in sources:
        m = _EXERCISE_COMMENT.search(src)
        if m:
            return m.group(1).lower()
    return None


# ----------------------------------------------------------------------------- magics


def _scan_line(line: str, depth: int, quote: str | None) -> tuple:
    """Bracket depth, open string and backslash continuation after ``line`` (a simple tokenizer).

    Good enough for the one question asked of it: does the next line start a
    new statement?  Comments, strings (with their escapes, triple quotes
    across lines) and brackets are followed.
    """
    i, n, continued = 0, len(line), False
    while i < n:
        c = line[i]
        if quote:
            if c == "\\":
                i += 2
            elif line.startswith(quote, i):
                i, quote = i + len(quote), None
            else:
                i += 1
            continue
        if c == "#":
            break
        if c in "\"'":
            quote = line[i:i + 3] if line[i:i + 3] in ('"""', "'''") else c
            i += len(quote)
            continue
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth = max(0, depth - 1)
        elif c == "\\" and not line[i + 1:].strip():
            continued = True
        i += 1
    escaped_newline = line.endswith("\\") and (len(line) - len(line.rstrip("\\"))) % 2 == 1
    if quote in ("'", '"') and not escaped_newline:
        quote = None    # a one-line string left open: a syntax error either way
    return depth, quote, continued


def statement_starts(lines) -> list:
    """For each line, True when it begins a statement (not inside brackets, a string or a continuation)."""
    out, depth, quote, continued = [], 0, None, False
    for line in lines:
        out.append(depth == 0 and quote is None and not continued)
        depth, quote, continued = _scan_line(line.rstrip("\r"), depth, quote)
    return out


#: Cell magics whose body IPython runs as Python in the notebook's own namespace: the body is graded.
#: Every other cell magic (``%%bash``, ``%%writefile``, ``%%timeit``, whose body runs in a function of
#: its own, an unknown one) leaves nothing defined in the notebook, so the cell is dropped.
_PYTHON_CELL_MAGICS = ("time", "capture", "prun")
#: What can make IPython's reading differ from Python's: magics, shell and help lines, the autocall
#: escapes (``/f x``, ``,f a b``, ``;f a b``), pasted prompts (``>>>``, ``...``, ``In [3]:``), an indented
#: first line (IPython dedents the cell).  A cell with none of them is Python as it stands, and the
#: transformer is not run on it.
_IPYTHON_SIGNS = re.compile(r"[%!?]|^\s*([,;/]|>>>|\.\.\.|In \[\d*\]:)|\A\n*[ \t]", re.MULTILINE)


@functools.lru_cache(maxsize=1)
def _ipython_transformer():
    """IPython's input transformer, made once (it keeps no state between cells)."""
    try:
        from IPython.core.inputtransformer2 import TransformerManager
    except ImportError as exc:     # a grader installed without its dependencies: never guess
        raise RuntimeError("the grader reads notebooks with IPython's input transformer, and IPython is not "
                           "installed in its Python: pip install ipython") from exc
    return TransformerManager()


def to_python(source: str) -> str | None:
    """A notebook cell's source as the Python IPython runs; None when IPython runs no Python of it.

    The cell is turned into Python by IPython's own input transformer
    (``IPython.core.inputtransformer2``), the code a Jupyter kernel uses, so a
    cell means here what it meant in the student's notebook: a line magic
    becomes ``get_ipython().run_line_magic(...)``, a shell line
    ``get_ipython().system(...)``, a help line ``obj?`` a ``pinfo`` magic, an
    indented cell is dedented, ``>>>`` prompts go.  The sandbox provides a
    ``get_ipython()`` that runs ``%time``'s statement and does nothing for the
    rest.  Cell magics are read first: ``%%time`` and the others of
    ``_PYTHON_CELL_MAGICS`` keep their body (its line numbers too), any other
    one drops the cell.  A cell that is not valid IPython either is left as it
    is, for the sandbox to report its SyntaxError.
    """
    lines = source.split("\n")
    first = lines[0].lstrip()
    if first.startswith("%%"):
        words = first[2:].split()
        if not words or words[0] not in _PYTHON_CELL_MAGICS:
            return None
        source = "\n" + "\n".join(lines[1:])   # keeps the line numbers
    if not _IPYTHON_SIGNS.search(source):
        return source if source.endswith("\n") else source + "\n"
    transformer = _ipython_transformer()
    try:
        out = transformer.transform_cell(source)
    except Exception:  # noqa: BLE001 - IPython could not read it either: the sandbox reports the error
        out = source
    if source.startswith("\n") and not out.startswith("\n"):
        out = "\n" * (len(source) - len(source.lstrip("\n"))) + out   # IPython drops leading blank lines
    return out if out.endswith("\n") else out + "\n"


# ----------------------------------------------------------------------------- cells


def _decode(data: bytes, notes: list) -> str:
    if data.startswith(codecs.BOM_UTF8):    # Python and Jupyter both accept a leading BOM
        data = data[len(codecs.BOM_UTF8):]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        notes.append(f"the file is not valid UTF-8 (byte {exc.start}); undecodable bytes were replaced")
        return data.decode("utf-8", errors="replace")


def _cell_source(cell) -> str | None:
    if not isinstance(cell, dict) or cell.get("cell_type") != "code":
        return None
    src = cell.get("source", "")
    if isinstance(src, list):
        src = "".join(s for s in src if isinstance(s, str))
    return _SURROGATE.sub("\ufffd", src) if isinstance(src, str) else None


def _notebook_cells(data: bytes, sub: Submission) -> list:
    try:
        nb = json.loads(_decode(data, sub.notes))
    except (ValueError, RecursionError) as exc:
        raise SubmissionError(f"the notebook is not valid JSON ({clean_text(str(exc), 120, newlines=False)}): "
                              "upload the .ipynb file as Jupyter saved it") from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise SubmissionError("the notebook has no list of cells: upload the .ipynb file as Jupyter saved it")
    sub.meta_exercise = _meta_exercise(nb, sub.notes)
    sources = [(k, _cell_source(c)) for k, c in enumerate(nb["cells"])]
    sources = [(k, s) for k, s in sources if s is not None]
    code = sum(len(s.encode("utf-8")) for _, s in sources)
    if code > MAX_BYTES:
        raise SubmissionError(f"the notebook's code is too large to grade ({code} bytes of code; the limit "
                              f"is {MAX_BYTES}): submit only the code of the exercise")
    sub.comment_exercise = _comment_exercise(s for _, s in sources)
    cells = []
    for k, src in sources:
        src = to_python(src)
        if src is not None:
            cells.append({"name": f"<cell {k + 1}>", "source": src})
    return cells


def _python_cells(text: str, name: str) -> list:
    """A ``.py`` file: one cell per top-level ``# %%`` block (the whole file when there are none)."""
    lines = text.splitlines(keepends=True)
    blocks, current = [], []
    for line, starts in zip(lines, statement_starts(line.rstrip("\r\n") for line in lines)):
        if starts and line.startswith("# %%") and current:
            blocks.append("".join(current))
            current = []
        current.append(line)
    blocks.append("".join(current))
    cells, offset = [], 0
    for k, block in enumerate(blocks):
        label = name if len(blocks) == 1 else f"{name} block {k + 1}"
        # pad with newlines so line numbers in errors match the file
        cells.append({"name": label, "source": "\n" * offset + block, "split": True})
        offset += block.count("\n")
    return cells


def read(path: str) -> Submission:
    """Read ``path`` into a :class:`Submission` (errors are recorded in ``error``, never raised)."""
    sub = Submission(path=path)
    name = os.path.basename(path)
    notebook = name.lower().endswith(".ipynb")
    try:
        sub.data = _read_bytes(path, MAX_NOTEBOOK_BYTES if notebook else MAX_BYTES, notebook)
        if notebook:
            sub.cells = _notebook_cells(sub.data, sub)
        else:
            text = _decode(sub.data, sub.notes)
            sub.cells = _python_cells(text, clean_text(name, newlines=False))
            sub.comment_exercise = _comment_exercise([text])
    except SubmissionError as exc:
        sub.error = str(exc)
    except (MemoryError, RecursionError):
        sub.error = f"the file is too complex to read; {_UPLOAD}"
    sub.exercise = choose_exercise(sub)[0]
    return sub
