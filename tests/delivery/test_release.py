"""``course.py release DIR``: the student edition.

Built once into a tmp dir (as a git repository) and checked:

- nothing of the instructor's answers is in it: no solutions/ or submissions/ (by name or by
  content), no solution marker, no line of a solution block outside the folders copied as they
  are, every graded function of every exercise notebook still the blank stub, and spec modules
  that keep no answer (the expected values and the known mistakes are recorded, not code);
- its self-check says exactly what the instructor's says, for the solutions and for every known
  mistake of every graded function (of a symbolic one: the first and the last), a probe run
  under both autograders;
- its autograder is what ``check()`` imports and no more; its pyproject has the same dependencies;
- a fresh clone of it passes its own ``course.py test`` (run with this venv's Python:
  ``KINELIB_COURSE_ENV=system``, the hub's way, so no second venv is built);
- ``release`` refuses a non-empty folder and a folder inside the repository, and a spec module
  that keeps code nobody reviewed for the edition stops it, leaving nothing behind.
"""

from __future__ import annotations

import ast
import hashlib
import inspect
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
    for exercise in specs.available():
        tree = ast.parse((edition / "autograder" / "specs" / f"{exercise}.py").read_text(encoding="utf-8"))
        module = __import__(f"autograder.specs.{exercise}", fromlist=["SPEC"])
        wrongs = edition_specs.wrong_functions(module.SPEC, module)
        defined = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
        assert not defined & set(wrongs), exercise           # every known mistake is recorded, not code
        assert defined <= edition_specs.KEPT[exercise], exercise
        for call in (n for n in ast.walk(tree) if isinstance(n, ast.Call)):
            for kw in call.keywords:
                if kw.arg == "expected":
                    assert ast.unparse(kw.value) == "_REC.recorded_below", exercise  # a placeholder, no code
    # the answers found in the instructor's modules are gone
    for exercise, names in {"ex05": ["fallback_two_link", "fallback_three_link", "_ik", "_two_link_branch"],
                            "ex06": ["expected_arm", "expected_head_angle", "_arm_variant"],
                            "ex07": ["expected_jacobian", "expected_gradient_descent", "expected_dls", "_J"],
                            "ex03": ["_dh", "_rz"], "ex04": ["_frames", "_box", "expected_bounding_box"]}.items():
        text = (edition / "autograder" / "specs" / f"{exercise}.py").read_text(encoding="utf-8")
        for name in names:
            assert f"def {name}(" not in text, (exercise, name)


# ----------------------------------------------------------------------------- the same self-check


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


def mistakes_source(module) -> str:
    """Every top-level function of a spec module (the known mistakes and the helpers they call)."""
    source = inspect.getsource(module)
    tree = ast.parse(source)
    return "from __future__ import annotations\n\n" + "\n\n".join(
        ast.get_source_segment(source, n) for n in tree.body if isinstance(n, ast.FunctionDef))


def probe_jobs() -> dict:
    jobs = {}
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        exercise = nbformat.read(path, 4).metadata["kinelib"]["exercise"]
        module = __import__(f"autograder.specs.{exercise}", fromlist=["SPEC"])
        candidates = []
        for g in module.SPEC.functions:
            candidates.append([g.name, "solution", g.name])
            # every known mistake; for a symbolic answer (sympy is slow) the first and the last, which
            # goes through every detector before it
            mistakes = g.mistakes if g.points_at is None else [g.mistakes[0], g.mistakes[-1]]
            candidates += [[g.name, "mistakes", m.wrong.__name__] for m in mistakes]
        jobs[exercise] = {"namespaces": {"solution": solution_source(path), "mistakes": mistakes_source(module)},
                          "candidates": candidates}
    return jobs


def run_probes(places, jobs_file: Path, tmp_path: Path) -> list[dict]:
    """The probe under the autograder of each of ``places``, all at once; their results."""
    procs = []
    for k, where in enumerate(places):
        env = {key: v for key, v in os.environ.items() if key != "PYTHONPATH"}
        env.update(PYTHONPATH=str(where), MPLBACKEND="Agg")
        out = tmp_path / f"probe-{k}.json"
        procs.append((out, subprocess.Popen([sys.executable, str(PROBE), str(jobs_file), str(out)], cwd=where,
                                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)))
    results = []
    for out, proc in procs:
        _, err = proc.communicate(timeout=300)
        assert proc.returncode == 0, err[-3000:]
        results.append(json.loads(out.read_text(encoding="utf-8")))
    return results


def test_the_edition_s_self_check_says_what_the_instructor_s_says(edition, tmp_path):
    jobs_file = tmp_path / "jobs.json"
    jobs_file.write_text(json.dumps(probe_jobs()), encoding="utf-8")
    theirs, ours = run_probes([ROOT, edition], jobs_file, tmp_path)
    assert Path(theirs.pop("autograder")).parent == ROOT / "autograder"
    assert Path(ours.pop("autograder")).parent == edition / "autograder"   # the edition's own, not the venv's
    assert ours == theirs
    named = [k for r in ours.values() for k, v in r.items() if " mistakes " in k and v and v[4]]
    assert len(named) > 40  # the known mistakes are still recognised on the public cases
    for exercise, results in ours.items():
        for key, (score, max_score, *_rest) in ((k, v) for k, v in results.items() if " solution " in k):
            assert score == max_score, (exercise, key)


# ----------------------------------------------------------------------------- its parts


def test_its_autograder_is_what_check_imports_and_no_more(edition):
    package = edition / "autograder"
    roots = list(release.CHECK_ROOTS) + [str(p.relative_to(package)) for p in (package / "specs").glob("*.py")]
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
    assert "[course] all tests passed" in out and "exercises/07_numerical_ik.ipynb" in out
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


def test_an_unreviewed_spec_change_stops_the_release_and_leaves_nothing(tmp_path, monkeypatch):
    monkeypatch.setitem(edition_specs.KEPT, "ex05", edition_specs.KEPT["ex05"] - {"judge_closest"})
    (tmp_path / "empty").mkdir()
    with pytest.raises(release.ReleaseError, match=r"ex05: the student edition would keep \['judge_closest'\]"):
        release.build(tmp_path / "empty")
    assert list((tmp_path / "empty").iterdir()) == []   # the folder that was there stays, empty
