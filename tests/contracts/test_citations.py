"""The repository documents itself: every file the code, the docs and the notebooks cite is in it.

A reader of the project has only the project, so a citation such as ``reference/robots.md`` or
``docs/conventions.md`` must name a file that exists, and nothing may send the reader to the
developers' own notes (``COURSE.md``, ``../shared/``), which are not part of it.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
#: The folders whose files may cite one another.
FOLDERS = ("kinelib", "autograder", "tools", "bench", "docs", "reference", "lectures", "exercises", "solutions",
           "binder", "submissions")
CITED = re.compile(r"(?<![\w./-])((?:%s)/[\w./-]*?\.(?:md|py|ipynb|txt|toml|cfg|json))(?![\w/-])"
                   % "|".join(FOLDERS))
#: Paths that are examples of what a user types, or files the code writes (the student edition's
#: recorded spec data), not citations.
NOT_CITATIONS = re.compile(r"\*|NN|_alice|_bob|\bX\b|specs/_recorded\.py")


def _texts():
    files = [ROOT / "README.md", ROOT / "course.py", ROOT / "pyproject.toml"]
    for folder in FOLDERS:
        files += [p for p in (ROOT / folder).rglob("*") if p.suffix in (".py", ".md", ".ipynb")
                  and "__pycache__" not in p.parts]
    for path in sorted(files):
        text = path.read_text(encoding="utf-8")
        if path.suffix == ".ipynb":     # the cells, not the outputs
            text = "\n".join("".join(c["source"]) if isinstance(c["source"], list) else c["source"]
                             for c in json.loads(text)["cells"])
        yield path, text


TEXTS = list(_texts())


@pytest.mark.parametrize("path, text", TEXTS, ids=[str(p.relative_to(ROOT)) for p, _ in TEXTS])
def test_every_cited_file_is_in_the_repository(path, text):
    missing = sorted({m for m in CITED.findall(text) if not NOT_CITATIONS.search(m)
                      and not (ROOT / m).exists() and not (ROOT / m.rstrip(".")).exists()})
    assert not missing, f"{path.relative_to(ROOT)} cites files that are not in the repository: {missing}"


@pytest.mark.parametrize("path, text", TEXTS, ids=[str(p.relative_to(ROOT)) for p, _ in TEXTS])
def test_nothing_cites_the_developers_notes(path, text):
    assert "COURSE.md" not in text and "../shared" not in text, (
        f"{path.relative_to(ROOT)} cites the developers' notes; cite docs/ or reference/ instead")


def test_the_pattern_finds_a_citation_and_a_missing_one():
    assert CITED.findall("see reference/robots.md and docs/nowhere.md.") == ["reference/robots.md", "docs/nowhere.md"]
    assert not (ROOT / "docs/nowhere.md").exists()
