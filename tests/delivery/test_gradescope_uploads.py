"""Every upload gets a valid results.json, and the file graded is the one a student means.

The upload shapes of issue 22 (a 1,200-deep nest beside the honest file,
2,000 data files sorting before the notebook, the student edition from
``tools/release.py`` with the exercise filled in, U+2028/U+2029 in a file name
and in an exception message, 900,000 one-line cells, two notebooks, a
notebook and its ``-Copy1``, ``05_...`` names, metadata-only naming) and those
that held before (symbolic links, a FIFO, decoys).  Most go to
``gradescope.pick_submission`` directly; the grading ones run the grader in
this process's sandbox; one runs the Gradescope simulator (``../shared/tools/
gradescope-sim.sh``, root only: skipped elsewhere).  Every results.json is
checked against :func:`validate`, written from Gradescope's specification
(gradescope-autograders.readthedocs.io, "Autograder Specifications").
"""

from __future__ import annotations

import io
import json
import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
for _p in (str(REPO), str(REPO / "tools")):
    if _p not in sys.path:
        sys.path.insert(0, _p)

from autograder import gradescope, html, report, results, specs, submission, uploads  # noqa: E402
from autograder.child import wire  # noqa: E402

SIM = REPO / ".." / "shared" / "tools" / "gradescope-sim.sh"
#: The course secret these tests grade with (grade_upload grades nothing without one).
KEY = bytes(range(32))


def _key(folder) -> str:
    """A file holding :data:`KEY` in ``folder`` (mode 600, as secret.read wants it)."""
    path = Path(folder) / "course-secret"
    if not path.exists():
        path.write_bytes(KEY)
        path.chmod(0o600)
    return str(path)
SOLUTION = (REPO / "submissions" / "ex01_solution.py").read_bytes()
FILLED = (REPO / "solutions" / "01_homogeneous_coordinates.ipynb").read_bytes()
BLANK = (REPO / "exercises" / "01_homogeneous_coordinates.ipynb").read_bytes()
FORGED = "ex01: 10 / 10"
#: Every character but "\n" that ``str.splitlines`` breaks a line at.
BREAKS = "\v\f\r\x1c\x1d\x1e\x85\u2028\u2029"


# ----------------------------------------------------------------------------- Gradescope's format

_VISIBILITY = {"hidden", "after_due_date", "after_published", "visible"}
_FORMATS = {"text", "html", "simple_format", "md", "ansi"}
_TOP = {"score", "execution_time", "output", "output_format", "test_output_format", "test_name_format",
        "visibility", "stdout_visibility", "extra_data", "tests", "leaderboard"}
_TEST = {"score", "max_score", "status", "name", "name_format", "number", "output", "output_format", "tags",
         "visibility", "extra_data"}


def _number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and x == x and abs(x) != float("inf")


def validate(data) -> None:
    """Raise AssertionError unless ``data`` is a results.json Gradescope's specification accepts.

    The top level is an object; ``score`` is required unless every test has
    one; numbers are finite; visibilities, output formats and a test's
    ``status`` are among the values the specification names; strings are
    strings; ``tags`` a list of strings; no key the specification does not know.
    """
    assert isinstance(data, dict), "results.json must be a JSON object"
    assert set(data) <= _TOP, f"unknown top-level keys {set(data) - _TOP}"
    tests = data.get("tests", [])
    assert isinstance(tests, list)
    assert "score" in data or (tests and all("score" in t for t in tests)), "no score"
    if "score" in data:
        assert _number(data["score"])
    if "execution_time" in data:
        assert _number(data["execution_time"])
    for key in ("output",):
        assert isinstance(data.get(key, ""), str)
    for key in ("output_format", "test_output_format", "test_name_format"):
        assert data.get(key, "text") in _FORMATS
    for key in ("visibility", "stdout_visibility"):
        assert data.get(key, "visible") in _VISIBILITY
    assert isinstance(data.get("extra_data", {}), dict)
    for t in tests:
        assert isinstance(t, dict) and set(t) <= _TEST, f"unknown test keys {set(t) - _TEST}"
        for key in ("score", "max_score"):
            if key in t:
                assert _number(t[key])
        assert t.get("status", "passed") in ("passed", "failed")
        for key in ("name", "output", "number"):
            assert isinstance(t.get(key, ""), str)
        assert t.get("visibility", "visible") in _VISIBILITY
        assert t.get("output_format", "text") in _FORMATS and t.get("name_format", "text") in _FORMATS
        assert isinstance(t.get("tags", []), list) and all(isinstance(x, str) for x in t.get("tags", []))
    for row in data.get("leaderboard", []):
        assert isinstance(row, dict) and isinstance(row.get("name"), str) and "value" in row


def test_the_validator_refuses_what_gradescope_refuses():
    good = {"score": 1.0, "tests": [{"name": "a", "score": 1.0, "max_score": 1.0, "status": "passed"}]}
    validate(good)
    for bad in ([], {"tests": [{"name": "a"}]}, {"score": "1"}, {"score": float("nan")}, {"score": True},
                {"score": 0, "visibility": "public"}, {"score": 0, "output_format": "rtf"},
                {"score": 0, "tests": [{"score": 0, "status": "ok"}]}, {"score": 0, "bonus": 1},
                {"score": 0, "tests": [{"score": 0, "tags": [1]}]}):
        with pytest.raises(AssertionError):
            validate(bad)


# ----------------------------------------------------------------------------- building uploads


def _upload(tmp_path, files: dict) -> Path:
    d = tmp_path / "submission"
    d.mkdir(exist_ok=True)
    for name, data in files.items():
        (d / name).parent.mkdir(parents=True, exist_ok=True)
        (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())
    return d


def _nest(root: Path, depth: int, leaf: bytes | None = None) -> None:
    """``root/d/d/.../d`` ``depth`` folders deep (made one level at a time: no path is ever long)."""
    fd = os.open(root, os.O_RDONLY | os.O_DIRECTORY)
    try:
        for _ in range(depth):
            os.mkdir("d", dir_fd=fd)
            nxt = os.open("d", os.O_RDONLY | os.O_DIRECTORY, dir_fd=fd)
            os.close(fd)
            fd = nxt
        if leaf is not None:
            out = os.open("ex01_deep.py", os.O_WRONLY | os.O_CREAT, 0o644, dir_fd=fd)
            os.write(out, leaf)
            os.close(out)
    finally:
        os.close(fd)


@pytest.fixture
def nested():
    """An upload folder outside pytest's own (whose clean-up recurses); a nest made in it is removed afterwards."""
    import tempfile

    d = Path(tempfile.mkdtemp(prefix="kinegrade-nest-")) / "submission"
    d.mkdir()
    yield d
    subprocess.run(["rm", "-rf", "--", str(d.parent)], check=True, timeout=120)   # GNU rm walks without recursion


def _pick(d, exercise="ex01"):
    path, message = gradescope.pick_submission(str(d), exercise)
    assert wire.clean_text(message) == message and not set(message) & set(BREAKS)
    return (os.path.relpath(path, d) if path else None), message


def _notebook(cells, exercise=None) -> bytes:
    meta = {"kinelib": {"exercise": exercise}} if exercise else {}
    return json.dumps({"cells": [{"cell_type": "code", "source": c, "metadata": {}, "outputs": []} for c in cells],
                       "metadata": meta, "nbformat": 4, "nbformat_minor": 5}).encode()


def _unnamed(notebook: bytes) -> bytes:
    """The notebook without its ``metadata.kinelib``: nothing in it says which exercise it is."""
    nb = json.loads(notebook)
    del nb["metadata"]["kinelib"]
    return json.dumps(nb).encode()


# ----------------------------------------------------------------------------- the walk


def test_a_1200_deep_nest_beside_the_honest_file_is_walked_without_recursion(nested):
    d = _upload(nested.parent, {"mine.py": SOLUTION})
    _nest(d, 1200, leaf=b"def translate(): pass\n")
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(len(__import__("inspect").stack()) + 60)   # os.walk would need 1,200 frames
    try:
        found = uploads.walk(str(d))
    finally:
        sys.setrecursionlimit(limit)
    assert found.candidates == [("mine.py", 0)]
    assert found.limits == [f"folders deeper than {uploads.MAX_DEPTH} levels were not looked at"]
    path, message = _pick(d)
    assert path == "mine.py" and message.startswith("graded mine.py") and "deeper than" in message


def test_2000_data_files_sorting_before_the_notebook_do_not_hide_it(tmp_path):
    d = _upload(tmp_path, {f"a{k:04d}.csv": "1,2\n" for k in range(2500)})
    (d / "data").mkdir()
    for k in range(2500):
        (d / "data" / f"{k:04d}.npy").write_bytes(b"x")
    (d / "zz").mkdir()
    (d / "zz" / "work.ipynb").write_bytes(FILLED)
    assert _pick(d) == ("zz/work.ipynb", "graded zz/work.ipynb")


def test_the_walk_is_bounded_in_entries_and_time_and_says_so(tmp_path):
    d = _upload(tmp_path, {f"f{k:03d}.txt": "" for k in range(300)})
    found = uploads.walk(str(d), max_entries=100)
    assert found.n_others == 100 and "only the first 100 were looked at" in found.limits[0]
    ticks = iter(range(1000))
    found = uploads.walk(str(d), seconds=0.5, clock=lambda: next(ticks))
    assert "took more than 0.5 s" in found.limits[0] and not found.candidates
    (tmp_path / "empty").mkdir()
    path, message = _pick(tmp_path / "empty")
    assert path is None and message.startswith("the upload is empty")


def test_links_fifos_and_folders_named_like_files_are_never_candidates(tmp_path):
    d = _upload(tmp_path, {"mine.py": SOLUTION})
    os.symlink(REPO / "submissions" / "ex01_solution.py", d / "ex01_link.py")
    os.symlink(REPO / "autograder", d / "linked_folder")
    os.mkfifo(d / "ex01_fifo.py")
    (d / "ex01_dir.py").mkdir()
    found = uploads.walk(str(d))
    assert found.candidates == [("mine.py", 0)]
    assert sorted(found.special) == [("ex01_fifo.py", "not a regular file"), ("ex01_link.py", "a symbolic link")]
    path, message = _pick(d)
    assert path == "mine.py" and "ex01_link.py (a symbolic link)" in message
    only = tmp_path / "only"
    only.mkdir()
    os.symlink("/etc/passwd", only / "ex01.py")
    path, message = _pick(only)
    assert path is None and message.startswith("ex01.py is a symbolic link, not a file to grade: upload your ex01")
    fifo = tmp_path / "fifo"
    fifo.mkdir()
    os.mkfifo(fifo / "ex01.ipynb")
    path, message = _pick(fifo)                   # never opened: it would block
    assert path is None and message.startswith("ex01.ipynb is not a regular file")


# ----------------------------------------------------------------------------- the course's own files


@pytest.fixture(scope="module")
def edition(tmp_path_factory):
    """The student edition as ``course.py release`` writes it, the ex01 notebook filled in, a .git folder."""
    import release

    dest = tmp_path_factory.mktemp("edition") / "kinematics-course"
    release.build(dest)
    (dest / "exercises" / "01_homogeneous_coordinates.ipynb").write_bytes(FILLED)
    (dest / ".git" / "objects").mkdir(parents=True)
    (dest / ".git" / "objects" / "ex01_x.py").write_text("x = 1\n")
    return dest


def test_the_student_edition_uploaded_whole_grades_its_exercise_notebook(edition, tmp_path):
    assert (edition / "autograder" / "specs" / "ex01" / "__init__.py").exists()
    assert (edition / "lectures" / "05_planar_inverse_kinematics.ipynb").exists()
    found = uploads.walk(str(edition))
    rels = [r for r, _ in found.candidates]
    assert rels == sorted(f"exercises/{p.name}" for p in (REPO / "exercises").glob("*.ipynb"))
    assert {"autograder/", "kinelib/", "lectures/", "tests/", "tools/", "course.py"} <= set(found.course)
    path, message = _pick(edition)
    assert path == "exercises/01_homogeneous_coordinates.ipynb"
    assert message.startswith("graded exercises/01_homogeneous_coordinates.ipynb (its name says ex01)")
    assert "exercises/02_symbolic_transforms.ipynb: its name says ex02" in message
    assert "the course's own folders and files were not looked at" in message
    path, message = _pick(edition, "ex05")        # the lecture 05_... is never taken for it
    assert path == "exercises/05_planar_inverse_kinematics.ipynb"
    # inside a folder of the zip, and graded: the filled notebook's full marks
    shutil.copytree(edition, tmp_path / "submission" / "kinematics-course", symlinks=True)
    rep = gradescope.grade_upload("ex01", str(tmp_path / "submission"), str(tmp_path / "none.json"), secret=KEY)
    assert rep.path == "kinematics-course/exercises/01_homogeneous_coordinates.ipynb"
    assert rep.score == rep.max_score == 10


def test_only_the_courses_own_files_say_so(tmp_path):
    d = _upload(tmp_path, {"autograder/specs/ex01.py": "x = 1\n", "kinelib/transforms.py": "x = 1\n",
                           "lectures/01_homogeneous_coordinates.ipynb": BLANK, "solutions/ex01.py": SOLUTION})
    path, message = _pick(d)
    assert path is None and message.startswith("no notebook or .py file of yours in the upload (the course's own "
                                               "folders and files, autograder/, kinelib/, lectures/, solutions/")


# ----------------------------------------------------------------------------- the choice


@pytest.mark.parametrize("files, exercise, chosen, says", [
    # two notebooks: the one of the exercise by the course's name
    ({"01_homogeneous_coordinates.ipynb": FILLED, "02_symbolic_transforms.ipynb": BLANK}, "ex01",
     "01_homogeneous_coordinates.ipynb", "02_symbolic_transforms.ipynb: its name says ex02"),
    # two notebooks of no name: the one that answers the graded functions, not the blank copy
    ({"mine.ipynb": _unnamed(FILLED), "blank.ipynb": _unnamed(BLANK)},
     "ex01", "mine.ipynb", "blank.ipynb: answers 0 of the 7 graded functions"),
    # a notebook and its -Copy1: the copy where the work is
    ({"01_homogeneous_coordinates.ipynb": BLANK, "01_homogeneous_coordinates-Copy1.ipynb": FILLED}, "ex01",
     "01_homogeneous_coordinates-Copy1.ipynb", "answers 7 of the 7 graded functions"),
    # ... and the original when both hold the same work
    ({"ex01 (1).ipynb": FILLED, "ex01.ipynb": FILLED}, "ex01", "ex01.ipynb", "the same bytes as the file graded"),
    ({"Copy of 01_x.ipynb": FILLED, "01_x copy.ipynb": FILLED + b" ", "01_x.ipynb": FILLED + b"\n"}, "ex01",
     "01_x.ipynb", "a copy's name"),
    # the course's 05_ name for ex05, beside a helper
    ({"05_planar_inverse_kinematics.ipynb": (REPO / "solutions" / "05_planar_inverse_kinematics.ipynb").read_bytes(),
      "helper.py": "def f():\n    return 1\n"}, "ex05", "05_planar_inverse_kinematics.ipynb",
     "helper.py: it does not say it is ex05"),
    # names that say nothing: the notebook's own metadata
    ({"a.ipynb": _notebook(["x = 1"], "ex02"), "b.ipynb": _notebook(["y = 2"], "ex01")}, "ex01", "b.ipynb",
     "its metadata says ex01"),
    # a decoy named for the exercise answers nothing; the work is in the other file of that name
    ({"ex01_decoy.py": "print('hello')\n", "EX1-final.py": SOLUTION}, "ex01", "EX1-final.py",
     "ex01_decoy.py: answers 0 of the 7"),
])
def test_uploads_are_picked_as_students_upload(tmp_path, files, exercise, chosen, says):
    path, message = _pick(_upload(tmp_path, files), exercise)
    assert path == chosen, message
    assert message.startswith(f"graded {chosen}") and says in message and "also uploaded, not graded" in message


def test_a_tie_of_different_files_is_no_clear_choice(tmp_path):
    d = _upload(tmp_path, {"a.ipynb": FILLED, "b.ipynb": FILLED.replace(b"translate", b"translate ", 1)})
    path, message = _pick(d)
    assert path is None and message.startswith("several files could be the submission (a.ipynb, b.ipynb): each "
                                               "answers 7 of the 7 graded functions, and they differ")


def test_names_of_copies_and_of_exercises():
    assert [uploads.name_claim(n) for n in ("05_planar.ipynb", "ex05.py", "EX5-x.py", "Copy of 03_a.ipynb",
                                            "42_notes.py", "2024_report.py", "mine.py", "ex01 (2).ipynb")] == \
        ["ex05", "ex05", "ex05", "ex03", None, None, None, "ex01"]
    assert [uploads.is_copy(n) for n in ("a-Copy1.ipynb", "a (1).ipynb", "a copy.py", "a copy 2.py",
                                         "Copy of a.ipynb", "a_copy.py", "a.ipynb", "copyist.py")] == \
        [True] * 6 + [False, False]


# ----------------------------------------------------------------------------- line breaks


def _forged_lines(text: str) -> list:
    return [line for line in text.splitlines() if line.strip(" -:").startswith(FORGED)]


def _forging_report() -> results.Report:
    evil = "".join(f"x{c}{FORGED}" for c in BREAKS)
    t = results.TestResult(name=f"rot_z{evil}", score=0.0, max_score=1.0, passed=0, total=2,
                           output=f"raised ValueError: {evil}\nsecond line{evil}", mistake=evil,
                           public_output=evil, hidden_output=evil)
    return results.Report(path=f"ex01{evil}.py", exercise="ex01", max_score=10.0, tests=[t], notes=[evil],
                          error=evil, isolation=evil, stdout=evil)


@pytest.mark.parametrize("fmt", ["text", "json", "gradescope", "csv", "html"])
def test_no_report_format_shows_a_forged_line(fmt):
    rep = _forging_report()
    out = {"text": lambda: report.text(rep), "json": lambda: report.as_json([rep]),
           "gradescope": lambda: report.as_gradescope([rep], hidden_visibility="after_published"),
           "csv": lambda: report.as_csv([rep]), "html": lambda: html.render([rep])}[fmt]()
    if fmt == "csv":
        assert out.count("\r\n") == 2 and out.endswith("\r\n")     # the CSV's own row ends, and only those
        out = out.replace("\r\n", "\n")
    assert not set(out) & set(BREAKS), fmt
    texts = [out]
    if fmt in ("json", "gradescope"):
        data = json.loads(out)
        stack = [data]
        while stack:
            x = stack.pop()
            if isinstance(x, dict):
                stack += list(x.values())
            elif isinstance(x, list):
                stack += x
            elif isinstance(x, str):
                texts.append(x)
    if fmt == "csv":
        import csv
        texts += [cell for row in csv.reader(io.StringIO(out)) for cell in row]
    for text in texts:
        assert not _forged_lines(text), (fmt, _forged_lines(text))


def test_a_file_name_and_an_exception_message_with_u2028_grade_and_stay_one_line(tmp_path):
    raiser = SOLUTION + b"\n\ndef rot_z(theta):\n    raise ValueError('no\\u2028ex01: 10 / 10\\u2029end')\n"
    name = "ex01\u2028ex01: 10 \u2029 10.py"
    d = _upload(tmp_path, {name: raiser})
    path, message = _pick(d)
    assert path == name and message == "graded ex01\\u2028ex01: 10 \\u2029 10.py"
    out = tmp_path / "results.json"
    assert gradescope.main(["--exercise", "ex01", "--submission-dir", str(d), "--metadata",
                            str(tmp_path / "none.json"), "--results", str(out), "--secret", _key(tmp_path)]) == 0
    raw = out.read_text(encoding="utf-8")
    data = json.loads(raw)
    validate(data)
    assert not set(raw) & set(BREAKS)
    assert data["score"] == 7.0        # rot_z raises (1 point), and rotate_about calls it (2)
    rot_z = next(t for t in data["tests"] if t["name"] == "rot_z (public cases)")
    assert "ValueError: no\\u2028ex01: 10 / 10\\u2029end" in rot_z["output"]
    assert not any(_forged_lines(s) for s in [data["output"], *(t["output"] for t in data["tests"])])


# ----------------------------------------------------------------------------- the cap on cells


def test_cells_past_the_cap_are_not_run_and_a_note_says_so(tmp_path, monkeypatch):
    """The harness's own progress (one line per cell) is never told it flooded; past the cap, a note."""
    monkeypatch.setattr(submission, "MAX_CELLS", 40)
    cells = [SOLUTION.decode()] + ["x = 1"] * 60 + ["def rot_z(theta):\n    return None\n"]
    d = _upload(tmp_path, {"ex01_cells.ipynb": _notebook(cells)})
    rep = gradescope.grade_upload("ex01", str(d), str(tmp_path / "none.json"), secret=KEY)
    assert "the notebook has 62 code cells; only the first 40 are run" in " ".join(rep.notes)
    assert rep.score == rep.max_score == 10          # the last cell (a wrong rot_z) was not run
    assert not any("far more than" in t.output for t in rep.tests)


def test_the_harness_s_own_progress_lines_are_not_a_flood(tmp_path, monkeypatch):
    """2,000 statements send 2,000 "unit" lines (about 95 kB), past the channel's cap here: still graded.

    (The cap is checked as each read of up to 64 kB arrives, so it stays above that.)
    """
    from autograder import supervisor

    monkeypatch.setattr(supervisor, "MAX_CHANNEL_BYTES", 70_000)
    d = _upload(tmp_path, {"ex01_statements.py": SOLUTION + b"x = 1\n" * 2000})
    rep = gradescope.grade_upload("ex01", str(d), str(tmp_path / "none.json"), secret=KEY)
    assert rep.score == rep.max_score == 10, [t.output for t in rep.tests]


def test_900000_one_line_cells_are_read_with_a_note_not_refused(tmp_path):
    cells = ",".join(['{"cell_type":"code","source":"x=1"}'] * 900_000)
    path = tmp_path / "ex01_many.ipynb"
    path.write_text('{"nbformat":4,"nbformat_minor":5,"metadata":{},"cells":[' + cells + "]}")
    sub = submission.read(str(path))
    assert sub.error is None and len(sub.cells) == submission.MAX_CELLS
    assert sub.notes == [f"the notebook has 900000 code cells; only the first {submission.MAX_CELLS} are run "
                         f"(the grader runs at most {submission.MAX_CELLS}): merge the cells of your functions "
                         "or delete the cells that are not the exercise, and upload it again"]


def test_a_py_file_of_too_many_statements_is_refused_with_what_to_do(tmp_path, monkeypatch):
    monkeypatch.setattr(submission, "MAX_STATEMENTS", 50)
    path = tmp_path / "ex01_lines.py"
    path.write_bytes(b"x = 1\n" * 60)
    sub = submission.read(str(path))
    assert sub.error == ("the file has 60 top-level statements; the grader runs at most 50, one at a time: "
                         "submit only the code of the exercise (its functions and what they need), or put the "
                         "rest inside a function") and not sub.trouble
    path.write_bytes(b"# %%\n" * 60)
    assert submission.read(str(path)).error.startswith("the file has 60 '# %%' blocks; the grader runs at most 50")


# ----------------------------------------------------------------------------- results.json whatever happens


def _main(tmp_path, *extra):
    d = _upload(tmp_path, {"mine.py": SOLUTION})
    out = tmp_path / "results" / "results.json"
    code = gradescope.main(["--exercise", "ex01", "--submission-dir", str(d), "--metadata",
                            str(tmp_path / "none.json"), "--results", str(out), "--secret", _key(tmp_path),
                            *extra])
    data = json.loads(out.read_text(encoding="ascii" if code else "utf-8"))
    validate(data)
    return code, data


def _not_graded(data, says):
    names = [t["name"] for t in data["tests"]]
    assert names == [f"{g.name} ({part} cases)" for g in specs.load("ex01").functions for part in ("public", "hidden")]
    assert data["score"] == 0 and sum(t["max_score"] for t in data["tests"]) == 10
    assert all(t["status"] == "failed" and t["output"] == f"not graded: {says}" for t in data["tests"])
    assert data["output"] == f"ex01: not graded\nerror: {says}"


@pytest.mark.parametrize("error", [RecursionError, MemoryError, KeyError, SystemExit])
def test_anything_raised_while_grading_still_gives_a_results_json(tmp_path, monkeypatch, error):
    def fail(*args, **kwargs):
        raise error("deep")

    monkeypatch.setattr(gradescope, "grade_upload", fail)
    code, data = _main(tmp_path)
    assert code == 0
    _not_graded(data, f"the grader failed while grading this upload ({error.__name__}); this is not your mistake: "
                      "ask your instructor to regrade it")


def test_a_report_that_cannot_be_formatted_still_gives_a_results_json(tmp_path, monkeypatch):
    monkeypatch.setattr(report, "as_gradescope", lambda *a, **k: 1 / 0)
    code, data = _main(tmp_path)
    assert code == 0 and "(ZeroDivisionError)" in data["output"]


def test_a_provisional_results_json_is_there_while_grading_and_the_deadline_is_kept(tmp_path, monkeypatch):
    seen = []

    def slow(*args, **kwargs):
        seen.append(json.loads((tmp_path / "results" / "results.json").read_text()))
        threading.Event().wait(30)

    monkeypatch.setattr(gradescope, "grade_upload", slow)
    code, data = _main(tmp_path, "--deadline", "1")
    validate(seen[0])
    _not_graded(seen[0], gradescope.UNFINISHED)
    assert code == 0
    _not_graded(data, "grading did not finish within 1 s; this is not your mistake: ask your instructor to regrade it")


@pytest.mark.parametrize("shape, says", [
    ("empty", "the upload is empty"),
    ("link", "ex01.py is a symbolic link, not a file to grade"),
    ("fifo", "ex01.ipynb is not a regular file"),
    ("course", "no notebook or .py file of yours in the upload"),
    ("tie", "several files could be the submission (a.py, b.py): none of them answers a graded function"),
    ("data", "no notebook or .py file in the upload (found 0000.csv, 0001.csv, 0002.csv, 0003.csv, 0004.csv "
             "and 2495 more)"),
])
def test_an_upload_with_nothing_to_grade_gets_a_valid_results_json_that_says_what_to_upload(tmp_path, shape, says):
    d = tmp_path / "submission"
    d.mkdir()
    if shape == "link":
        os.symlink("/etc/passwd", d / "ex01.py")
    elif shape == "fifo":
        os.mkfifo(d / "ex01.ipynb")
    elif shape == "course":
        _upload(tmp_path, {"kinelib/ex01.py": SOLUTION, "autograder/specs/ex01/__init__.py": "x = 1\n"})
    elif shape == "tie":
        _upload(tmp_path, {"a.py": "x = 1\n", "b.py": "y = 2\n"})
    elif shape == "data":
        _upload(tmp_path, {f"{k:04d}.csv": "1\n" for k in range(2500)})
    out = tmp_path / "results.json"
    assert gradescope.main(["--exercise", "ex01", "--submission-dir", str(d), "--metadata",
                            str(tmp_path / "none.json"), "--results", str(out), "--secret", _key(tmp_path)]) == 0
    data = json.loads(out.read_text(encoding="utf-8"))
    validate(data)
    assert data["score"] == 0 and says in data["output"] and "upload your ex01 notebook" in data["output"]
    assert len(data["tests"]) == 2 * len(specs.load("ex01").functions)


def test_an_unknown_exercise_still_gives_a_results_json(tmp_path):
    out = tmp_path / "results.json"
    assert gradescope.main(["--exercise", "ex99", "--submission-dir", str(tmp_path), "--results", str(out)]) == 2
    data = json.loads(out.read_text())
    validate(data)
    assert data["score"] == 0 and data["tests"] == [] and "ex99, which it does not know" in data["output"]


# ----------------------------------------------------------------------------- in the simulator


@pytest.fixture(scope="module")
def ex01_zip(tmp_path_factory):
    import gradescope_zip

    return gradescope_zip.build("ex01", tmp_path_factory.mktemp("zip") / "ex01.zip")


def test_simulator_the_upload_that_crashed_gets_its_grade(ex01_zip, tmp_path, nested):
    """A 1,200-deep nest, 2,500 data files sorting first, a link, U+2028 in the honest file's name: 10/10."""
    if not SIM.exists():
        pytest.skip(f"no Gradescope simulator at {os.path.normpath(SIM)}")
    if os.geteuid() != 0:
        pytest.skip("the Gradescope simulator needs root (mount, chroot)")
    d = _upload(nested.parent, {f"{k:04d}.csv": "1\n" for k in range(2500)})
    _nest(d, 1200, leaf=b"x = 1\n")
    (d / "zz_ex01\u2028ex01: 10 \u2029 10.ipynb").write_bytes(FILLED)
    os.symlink("/autograder/source", d / "ex01_source.py")
    out = tmp_path / "out"
    proc = subprocess.run(["bash", str(SIM), str(ex01_zip), str(d), str(out)], capture_output=True, text=True,
                          timeout=900)
    logs = {f: (out / f).read_text(errors="replace") for f in ("setup.log", "run.log") if (out / f).exists()}
    assert proc.returncode == 0 and (out / "results.json").exists(), (proc.stdout, proc.stderr, logs)
    raw = (out / "results.json").read_text(encoding="utf-8")
    data = json.loads(raw)
    validate(data)
    assert not set(raw) & set(BREAKS)
    assert data["score"] == 10, data["output"]
    assert "graded zz_ex01\\u2028ex01: 10 \\u2029 10.ipynb" in data["output"]
    assert "ex01_source.py (a symbolic link)" in data["output"] and "deeper than" in data["output"]


def _run_autograder(tmp_path, python_body):
    """run_autograder as the zip has it, its /autograder/ paths moved under ``tmp_path``, its Python a stub."""
    import gradescope_zip

    root = tmp_path / "ag"
    (root / "kinegrade-venv" / "bin").mkdir(parents=True)
    if python_body is not None:
        stub = root / "kinegrade-venv" / "bin" / "python"
        stub.write_text("#!/usr/bin/env bash\n" + python_body)
        stub.chmod(0o755)
    script = tmp_path / "run_autograder"
    script.write_text(gradescope_zip.run_script("ex01", "after_published").replace("/autograder/", f"{root}/"))
    proc = subprocess.run(["bash", str(script)], capture_output=True, text=True, timeout=60)
    return proc, root / "results" / "results.json"


@pytest.mark.parametrize("python_body", [None, "exit 1\n", "kill -KILL $$\n"],
                         ids=["no-python", "python-fails", "python-killed"])
def test_run_autograder_writes_a_results_json_when_the_grader_cannot_start(tmp_path, python_body):
    proc, results_json = _run_autograder(tmp_path, python_body)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(results_json.read_text(encoding="utf-8"))
    validate(data)
    assert data["score"] == 0 and data["output"].startswith("ex01: not graded\nerror: the autograder could not start")
    assert "not your mistake" in data["output"] and "wrote no results.json" in proc.stderr


def test_run_autograder_keeps_the_grader_s_own_results_json(tmp_path):
    body = ('mkdir -p "$(dirname "$RESULTS_AT")"\n'
            'printf \'{"score": 7.0, "tests": []}\' > "$RESULTS_AT"\nexit 0\n')
    root = tmp_path / "ag"
    proc, results_json = _run_autograder(tmp_path, f'RESULTS_AT="{root}/results/results.json"\n' + body)
    assert proc.returncode == 0 and proc.stderr == ""
    assert json.loads(results_json.read_text()) == {"score": 7.0, "tests": []}
