"""``course.py release DIR``: the student edition.

Built once into a tmp dir (as a git repository) and checked:

- nothing of the instructor's answers is in it: no solutions/ or submissions/ (by name or by
  content), no solution marker, no line of a solution block outside the folders copied as they
  are, every graded function of every exercise notebook still the blank stub, and specs that keep
  no answer (a package's __init__.py and public.py as they are, its answers.py recorded values);
- its ``check()`` gives the grader's verdict and text on every public case, for every solution and
  every named mistake pasted into it (the edition in a subprocess, the grader's grade_in_process
  here);
- its autograder is what ``check()`` imports and no more; its pyproject has the same dependencies;
- a fresh clone of it passes its own ``course.py test`` (run with this venv's Python:
  ``KINELIB_COURSE_ENV=system``, the hub's way, so no second venv is built);
- ``release`` refuses a non-empty folder and a folder inside the repository, and an answer the
  edition cannot record stops it, leaving nothing behind.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT))

import edition_specs  # noqa: E402
import release  # noqa: E402
from autograder import specs  # noqa: E402
from autograder.selfcheck import grade_in_process  # noqa: E402
from autograder.specs.base import wrong_source  # noqa: E402

PROBE = Path(__file__).with_name("_selfcheck_probe.py")
STUB = 'raise NotImplementedError("your code here")'


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """The edition, and its own ``course.py test`` already running in a fresh clone (the slowest part)."""
    where = tmp_path_factory.mktemp("release")
    edition = release.build(where / "kinematics-course", git=True)
    clone = where / "clone"
    subprocess.run(["git", "clone", "-q", str(edition), str(clone)], check=True, timeout=60)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MPLBACKEND")}
    env["KINELIB_COURSE_ENV"] = "system"   # this venv's Python, as on a hub: no second venv
    log = open(where / "clone-test.log", "w+", encoding="utf-8")
    proc = subprocess.Popen([sys.executable, "course.py", "test"], cwd=clone, env=env, stdout=log,
                            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, start_new_session=True)
    yield edition, clone, proc, log
    if proc.poll() is None:  # a test failed before waiting for it: end it and what it started
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    log.close()


@pytest.fixture(scope="module")
def edition(built) -> Path:
    return built[0]


def edition_files(edition: Path):
    return [p for p in edition.rglob("*") if p.is_file() and ".git" not in p.relative_to(edition).parts]


# ----------------------------------------------------------------------------- no answers in it


def test_no_solutions_folder_file_or_marker(edition):
    assert not any((edition / d).exists() for d in ("solutions", "submissions", ".venv", "bench", "docs"))
    private = [p for d in ("solutions", "submissions") for p in (ROOT / d).iterdir() if p.name != "README.md"]
    digests = {hashlib.sha256(p.read_bytes()).hexdigest() for p in private}
    for path in edition_files(edition):
        assert path.name not in {p.name for p in (ROOT / "submissions").iterdir()}, path
        assert hashlib.sha256(path.read_bytes()).hexdigest() not in digests, path
        text = path.read_bytes().decode("utf-8", errors="replace")
        assert "BEGIN SOLUTION" not in text and "END SOLUTION" not in text, path


def solution_block_lines() -> set[str]:
    """Distinctive lines of the solution notebooks' solution blocks (and of cells tagged ``solution``)."""
    lines = set()
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for cell in nbformat.read(path, 4).cells:
            if cell.cell_type != "code":
                continue
            inside = "solution" in cell.metadata.get("tags", [])
            for line in cell.source.splitlines():
                if "BEGIN SOLUTION" in line or "END SOLUTION" in line:
                    inside = "BEGIN" in line
                elif inside and len(line.strip()) >= 30 and not line.strip().startswith("#"):
                    lines.add(line.strip())
    return lines


def test_no_line_of_a_solution_block_outside_the_folders_copied_as_they_are(edition):
    answers = solution_block_lines()
    assert len(answers) > 50  # the solutions have that much code: the scan is real
    copied = release.COPIED
    for path in edition_files(edition):
        rel = path.relative_to(edition)
        if rel.parts[0] in copied:  # lectures, kinelib, reference, binder: the instructor's own files
            assert path.read_bytes() == (ROOT / rel).read_bytes(), rel
            continue
        text = path.read_bytes().decode("utf-8", errors="replace")
        leaked = [line for line in answers if line in text]
        assert not leaked, f"{rel}: {leaked[:3]}"


def graded_defs(nb_path: Path) -> dict:
    """``{function name: body statements}`` of the top-level functions of a notebook's code cells."""
    out = {}
    for cell in nbformat.read(nb_path, 4).cells:
        if cell.cell_type == "code":
            for node in ast.parse(cell.source).body:
                if isinstance(node, ast.FunctionDef):
                    out[node.name] = node.body
    return out


def test_every_graded_function_of_every_exercise_is_the_blank_stub(edition):
    notebooks = sorted((edition / "exercises").glob("*.ipynb"))
    assert len(notebooks) == len(specs.available())
    for nb in notebooks:
        exercise = nbformat.read(nb, 4).metadata["kinelib"]["exercise"]
        defs = graded_defs(nb)
        for g in specs.load(exercise).functions:
            body = [s for s in defs[g.name] if not (isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant))]
            assert [ast.unparse(s) for s in body] == [ast.unparse(ast.parse(STUB))], (nb.name, g.name)
        assert not any(c.get("outputs") for c in nbformat.read(nb, 4).cells if c.cell_type == "code"), nb.name


def test_edition_specs_keep_no_answer(edition):
    """A spec package ships its __init__.py and public.py as they are, and an answers.py of recorded values."""
    assert sorted(p.name for p in (edition / "autograder" / "specs").iterdir() if p.is_file()) == \
        ["__init__.py", "_recorded.py", "base.py"]   # no spec module: every spec is a package
    for exercise in specs.available():
        source, shipped = ROOT / "autograder" / "specs" / exercise, edition / "autograder" / "specs" / exercise
        assert sorted(p.name for p in shipped.iterdir() if p.suffix == ".py") == sorted(edition_specs.PACKAGE_FILES)
        for name in ("__init__.py", "public.py"):
            assert (shipped / name).read_bytes() == (source / name).read_bytes(), (exercise, name)
        tree = ast.parse((shipped / "answers.py").read_text(encoding="utf-8"))
        # no code: an import of the codec, the recorded data, and one look-up (or None) per name
        assert not [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.Lambda, ast.ClassDef))], exercise
        assert [ast.unparse(n) for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))] == \
            ["from .._recorded import Answers"], exercise
        names = edition_specs.answers_names((source / "__init__.py").read_text(encoding="utf-8"))
        assigned = [t.id for n in tree.body if isinstance(n, ast.Assign) for t in n.targets]
        assert assigned == ["_RECORDED", *names], exercise
    # the answers found in the instructor's specs are gone
    for exercise, names in {"ex05": ["fallback_two_link", "fallback_three_link", "_ik", "_two_link_branch"],
                            "ex08": ["expected_arm", "expected_head_angle", "_arm_variant"],
                            "ex09": ["expected_jacobian", "expected_gradient_descent", "expected_dls", "_J"],
                            "ex10": ["expected_arm", "expected_wrist_centre", "_arm", "_exp6", "_product"],
                            "ex03": ["_dh", "_rz"], "ex04": ["_frames", "_box", "expected_bounding_box"]}.items():
        shipped = edition / "autograder" / "specs"
        text = "".join(p.read_text(encoding="utf-8") for p in (shipped / exercise).glob("*.py"))
        for name in names:
            assert f"def {name}(" not in text, (exercise, name)


# ----------------------------------------------------------------------------- the same verdicts


def solution_source(path: Path) -> str:
    """The solution notebook's definitions (pictures and self-checks left out)."""
    chunks = []
    for cell in nbformat.read(path, 4).cells:
        if cell.cell_type != "code" or "solution" in cell.metadata.get("tags", []):
            continue
        source = "\n".join(line for line in cell.source.splitlines() if not line.startswith("check("))
        if "matplotlib" not in source:
            chunks.append(source)
    return "\n\n".join(chunks)


def equivalence_jobs() -> dict:
    """Per exercise: the solution, and the solution with each named mistake pasted in (``base.wrong_source``)."""
    jobs = {}
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        exercise = nbformat.read(path, 4).metadata["kinelib"]["exercise"]
        solution = solution_source(path)
        sources, candidates = {"solution": solution}, []
        for g in specs.load(exercise).functions:
            candidates.append([g.name, "solution"])
            for m in g.mistakes:
                label = f"mistake {m.name}"
                sources[f"{g.name}: {label}"] = (f"{solution}\n\n\n# the known mistake, overriding the solution\n"
                                                 f"{wrong_source(m.wrong, g.name)}")
                candidates.append([g.name, f"{g.name}: {label}"])
        jobs[exercise] = {"sources": sources, "candidates": candidates}
    return jobs


def grader_verdicts(jobs: dict) -> dict:
    """The grader's own grading of the public cases (``grade_in_process``, this process), as the probe reports it."""
    sys.path.insert(0, str(PROBE.parent))
    try:
        from _selfcheck_probe import namespace, verdict
    finally:
        sys.path.remove(str(PROBE.parent))
    out = {}
    for exercise, job in jobs.items():
        spec = specs.load(exercise)
        spaces = {label: namespace(src) for label, src in job["sources"].items()}
        out[exercise] = {}
        for graded, label in job["candidates"]:
            fn = spaces[label].get(graded)
            out[exercise][f"{graded} {label}"] = (verdict(grade_in_process(spec, {graded: fn})[graded])
                                                  if callable(fn) else "missing")
    return out


def test_the_edition_s_check_gives_the_grader_s_verdict_and_text_on_every_public_case(edition, tmp_path):
    """For every solution and every named mistake pasted into it: the same status, counts, score, mistake, text."""
    jobs = equivalence_jobs()
    jobs_file, out = tmp_path / "jobs.json", tmp_path / "edition.json"
    jobs_file.write_text(json.dumps(jobs), encoding="utf-8")
    env = {key: v for key, v in os.environ.items() if key != "PYTHONPATH"}
    env.update(PYTHONPATH=str(edition), MPLBACKEND="Agg")
    proc = subprocess.Popen([sys.executable, str(PROBE), str(jobs_file), str(out)], cwd=edition, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        ours = grader_verdicts(jobs)
    finally:
        _, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err[-3000:]
    theirs = json.loads(out.read_text(encoding="utf-8"))
    assert Path(theirs.pop("autograder")).parent == edition / "autograder"   # the edition's own, not the venv's
    assert sorted(theirs) == sorted(ours) == sorted(specs.available())
    for exercise in ours:
        assert set(theirs[exercise]) == set(ours[exercise]), exercise
        different = {k: (theirs[exercise][k], v) for k, v in ours[exercise].items() if theirs[exercise][k] != v}
        assert not different, (exercise, list(different.items())[:3])
    results = [(k, v) for r in ours.values() for k, v in r.items()]
    assert all(v != "missing" for _, v in results)
    for key, (status, passed, total, score, max_score, mistake, _) in results:
        if key.endswith(" solution"):
            assert status == "passed" and passed == total and score == max_score, key
    named = [k for k, v in results if ": mistake " in k and v[5] == k.split(": mistake ", 1)[1]]
    assert len(named) > 100  # the known mistakes are named on the public cases, by both
    for exercise in ours:
        for g in specs.load(exercise).functions:   # every public case is judged, by both
            assert ours[exercise][f"{g.name} solution"][2] == len(g.public)


# ----------------------------------------------------------------------------- its parts


def test_its_autograder_is_what_check_imports_and_no_more(edition):
    package = edition / "autograder"
    roots = list(release.CHECK_ROOTS) + [str(p.relative_to(package)) for p in (package / "specs").rglob("*.py")]
    assert {str(p.relative_to(package)) for p in package.rglob("*.py")} == \
        {str(p) for p in release.check_closure(package, roots)}
    for absent in ("cli.py", "__main__.py", "html.py", "journal.py", "report.py", "drawing.py", "README.md"):
        assert not (package / absent).exists(), absent


def test_its_pyproject_has_the_same_dependencies_and_no_grader_command(edition):
    import tomllib

    mine = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    theirs = tomllib.loads((edition / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert theirs["dependencies"] == mine["dependencies"]
    assert theirs["optional-dependencies"] == {"course": mine["optional-dependencies"]["course"]}
    assert "scripts" not in theirs and theirs["requires-python"] == mine["requires-python"]


def test_its_readme_tells_a_student_the_two_commands_the_self_check_and_how_to_submit(edition):
    text = (edition / "README.md").read_text(encoding="utf-8")
    for needle in ("python3 course.py lab", "python3 course.py test", 'check("ex05"', "## Submit"):
        assert needle in text, needle
    assert "solutions/" not in text and "submissions/" not in text


def test_it_has_the_licence_and_names_its_lectures_as_they_are(edition):
    assert (edition / "LICENSE").read_bytes() == (ROOT / "LICENSE").read_bytes()
    import tomllib

    assert "MIT" in str(tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["license"])
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")
    numbers = sorted(p.name[:2] for p in (ROOT / "lectures").glob("[0-9][0-9]_*.ipynb"))
    assert len(numbers) >= 8
    assert f"| `lectures/` | lectures {numbers[0]} to {numbers[-1]}, " in (edition / "README.md").read_text()
    assert "{lectures}" not in (edition / "README.md").read_text()


def test_it_carries_the_hub_recipe_that_updates(edition):
    """The edition's binder/ is the instructor's: dependencies only, and the path hook (tests/delivery/test_hub.py)."""
    for name in ("requirements.txt", "postBuild", "course_path.py", "kinelib_course_path.py"):
        assert (edition / "binder" / name).read_bytes() == (ROOT / "binder" / name).read_bytes(), name
    assert not any(line.strip().startswith(".") for line in (edition / "binder" / "requirements.txt").read_text().splitlines())


def test_it_has_the_binder_files_and_a_git_history(edition):
    assert (edition / "binder" / "requirements.txt").read_text() == (ROOT / "binder" / "requirements.txt").read_text()
    assert os.access(edition / "binder" / "postBuild", os.X_OK)
    log = subprocess.run(["git", "log", "--format=%s"], cwd=edition, capture_output=True, text=True, check=True)
    assert log.stdout.startswith("Student edition of the course")
    status = subprocess.run(["git", "status", "--porcelain"], cwd=edition, capture_output=True, text=True, check=True)
    assert status.stdout == ""


def test_a_fresh_clone_passes_its_own_test_command(built):
    _, clone, proc, log = built
    code = proc.wait(timeout=600)
    log.seek(0)
    out = log.read()
    assert code == 0, out[-5000:]
    assert "[course] all tests passed" in out and "exercises/09_numerical_ik.ipynb" in out
    assert "tests/test_selfcheck.py" in out and " failed" not in out
    assert not (clone / ".venv").exists()


# ----------------------------------------------------------------------------- refusals


def test_release_refuses_a_folder_that_is_not_empty_or_is_inside_the_repository(tmp_path):
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "notes.txt").write_text("mine")
    for where in (tmp_path / "full", ROOT / "student-edition", ROOT):
        with pytest.raises(release.ReleaseError):
            release.check_destination(where)
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "release.py"), str(tmp_path / "full")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "not an empty folder" in proc.stderr
    assert (tmp_path / "full" / "notes.txt").read_text() == "mine"
    assert not (ROOT / "student-edition").exists()


def test_an_empty_folder_is_fine(tmp_path):
    (tmp_path / "empty").mkdir()
    assert release.check_destination(tmp_path / "empty") == (tmp_path / "empty").resolve()


def test_an_answer_the_edition_cannot_record_stops_the_release_and_leaves_nothing(tmp_path, monkeypatch):
    """__init__.py may take from answers.py only generators, expected= callables, the WrongVersions and draw."""
    names = edition_specs.answers_names
    monkeypatch.setattr(edition_specs, "answers_names", lambda text, exercise="": names(text, exercise) + (
        ["random_pose"] if exercise == "ex01" else []))
    (tmp_path / "empty").mkdir()
    with pytest.raises(release.ReleaseError, match=r"ex01: __init__.py takes answers.random_pose"):
        release.build(tmp_path / "empty")
    assert list((tmp_path / "empty").iterdir()) == []   # the folder that was there stays, empty


def test_answers_names_are_what_init_takes_from_answers():
    text = "from . import answers, public\nfrom .answers import WRONG\nX = f(answers.gen, answers.WRONG, public.P)\n"
    assert edition_specs.answers_names(text) == ["WRONG", "gen"]
    for bad in ("from . import answers\nX = answers\n", "import autograder.specs.ex01.answers\n",
                "from .answers import gen as g\n"):
        with pytest.raises(edition_specs.SpecError):
            edition_specs.answers_names(bad)


def test_a_public_part_that_imports_the_answers_or_a_spec_that_is_not_a_package_stops_it(tmp_path):
    package = tmp_path / "ex99"
    package.mkdir()
    for name in edition_specs.PACKAGE_FILES:
        (package / name).write_text("", encoding="utf-8")
    (package / "public.py").write_text("from .answers import WRONG\n", encoding="utf-8")
    with pytest.raises(edition_specs.SpecError, match="public.py imports answers"):
        edition_specs.write_package("ex99", package, tmp_path / "out")
    (package / "helpers.py").write_text("", encoding="utf-8")
    with pytest.raises(edition_specs.SpecError, match="helpers.py too"):
        edition_specs.write_package("ex99", package, tmp_path / "out")
    assert not (tmp_path / "out").exists()


# ----------------------------------------------------------------------------- an update


def _tiny_edition(version: str, lectures=("01_a.ipynb",)):
    """A stand-in for :func:`release._write` (the real one is run by tests/contracts/test_docs_commands.py)."""
    def write(dest, notebooks):
        (dest / "lectures").mkdir()
        for name in lectures:
            (dest / "lectures" / name).write_text(version)
        (dest / "kinelib").mkdir()
        (dest / "kinelib" / "__init__.py").write_text(f"VERSION = {version!r}\n")
        (dest / "course.py").write_text("# course.py\n")
        (dest / "pyproject.toml").write_text('[project]\nname = "kinelib-course-student"\n')
        (dest / "LICENSE").write_text("MIT License\n")
    return write


def test_a_second_release_into_an_edition_replaces_its_parts_keeps_the_rest_and_commits(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(release, "check_exercises", lambda: [])
    monkeypatch.setattr(release, "_write", _tiny_edition("1", ("01_a.ipynb", "02_gone.ipynb")))
    dest = tmp_path / "kinematics-student"
    assert release.main([str(dest), "--git"]) == 0
    (dest / "NOTES.txt").write_text("the instructor's own")
    (dest / "lectures" / "stray.txt").write_text("inside a part: goes")
    monkeypatch.setattr(release, "_write", _tiny_edition("2"))
    assert release.main([str(dest), "--git"]) == 0
    out = capsys.readouterr().out
    assert "updated the student edition" in out and "committed the update" in out
    assert (dest / "kinelib" / "__init__.py").read_text() == "VERSION = '2'\n"
    assert sorted(p.name for p in (dest / "lectures").iterdir()) == ["01_a.ipynb"]   # the course no longer has 02
    assert (dest / "NOTES.txt").read_text() == "the instructor's own"
    git = lambda *a: subprocess.run(["git", *a], cwd=dest, capture_output=True, text=True, check=True).stdout  # noqa: E731
    assert git("log", "--format=%s").splitlines()[0].startswith("Student edition update")
    assert git("status", "--porcelain").strip() == "?? NOTES.txt"          # committed: the parts only
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".kinematics-student.release-")]
    # the same edition again: nothing to commit
    head = git("rev-parse", "HEAD")
    assert release.main([str(dest), "--git"]) == 0
    assert "nothing changed: no commit" in capsys.readouterr().out and git("rev-parse", "HEAD") == head


def test_a_failed_update_leaves_the_edition_as_it_was(tmp_path, monkeypatch):
    monkeypatch.setattr(release, "check_exercises", lambda: [])
    monkeypatch.setattr(release, "_write", _tiny_edition("1"))
    dest = release.build(tmp_path / "ed")
    before = {p.relative_to(dest): p.read_bytes() for p in dest.rglob("*") if p.is_file()}

    def leaks(dest, notebooks):
        _tiny_edition("2")(dest, notebooks)
        raise release.ReleaseError("kinelib/x.py: a solution marker")

    monkeypatch.setattr(release, "_write", leaks)
    with pytest.raises(release.ReleaseError, match="solution marker"):
        release.build(dest)
    assert {p.relative_to(dest): p.read_bytes() for p in dest.rglob("*") if p.is_file()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ed"]


def test_an_update_needs_an_edition_there(tmp_path):
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "course.py").write_text("")
    (tmp_path / "other" / "pyproject.toml").write_text('[project]\nname = "kinelib-course"\n')   # the instructor's
    with pytest.raises(release.ReleaseError, match="nor a student edition"):
        release.check_destination(tmp_path / "other")
    (tmp_path / "other" / "pyproject.toml").write_text('[project]\nname = "kinelib-course-student"\n')
    assert release.check_destination(tmp_path / "other") == (tmp_path / "other").resolve()
