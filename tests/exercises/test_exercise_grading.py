"""The exercise notebooks through the grader (kinegrade, in its sandbox).

- every solution notebook scores full marks, every blank exercise notebook scores 0, without a crash;
- every known mistake of every graded function is named by the grader's feedback for that function,
  with its hint and the input that shows it, and costs points: each in process on the public and
  hidden cases (``selfcheck.grade_in_process``, the grader's own scoring), and a sample in the
  sandbox (the first and the last mistake of each function, pasted into the solution: a ``.py``
  submission made of the solution's code cells with the wrong version appended, overriding the
  right one), so that the pasted chunk and the wire say the same as the process.

All submissions of a kind are graded in one ``kinegrade --jobs 2`` batch (module-scoped fixtures),
so that the sandbox starts once per batch.
"""

from __future__ import annotations

import inspect
import json
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import _solution  # noqa: E402
from autograder import specs  # noqa: E402
from autograder.specs.base import wrong_source  # noqa: E402

SOLUTIONS = sorted((ROOT / "solutions").glob("[0-9][0-9]_*.ipynb"))
EXERCISE_OF = {p.name: nbformat.read(p, 4).metadata["kinelib"]["exercise"] for p in SOLUTIONS}


def kinegrade(paths, out: Path, *extra) -> list[dict]:
    """Grade ``paths`` in one batch; the parsed JSON reports, in order."""
    cmd = [sys.executable, "-m", "autograder", "--seed", "0", *map(str, paths), "--json", str(out), "--jobs", "2",
           "--no-cache", "--quiet", *extra]
    # a time limit that follows the batch: each sampled named mistake is a submission (a few CPU
    # seconds each in the sandbox), so a fixed 600 s ran out on a shared machine as the mistakes grew
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=max(600, 6 * len(paths)))
    assert proc.returncode == 0, proc.stderr[-2000:]
    data = json.loads(out.read_text())
    return data if isinstance(data, list) else [data]


# ----------------------------------------------------------------------------- solutions and blanks


@pytest.fixture(scope="module")
def solution_reports(tmp_path_factory):
    reports = kinegrade(SOLUTIONS, tmp_path_factory.mktemp("solutions") / "out.json")
    return {Path(r["submission"]).name: r for r in reports}


@pytest.fixture(scope="module")
def blank_reports(tmp_path_factory):
    paths = [ROOT / "exercises" / p.name for p in SOLUTIONS]
    reports = kinegrade(paths, tmp_path_factory.mktemp("blanks") / "out.json")
    return {Path(r["submission"]).name: r for r in reports}


def test_there_are_the_course_s_exercises():
    assert sorted(EXERCISE_OF.values()) == [f"ex{k:02d}" for k in range(1, 11)]
    assert all(e in specs.available() for e in EXERCISE_OF.values())


@pytest.mark.parametrize("name", [p.name for p in SOLUTIONS])
def test_solution_scores_full_marks(solution_reports, name):
    report = solution_reports[name]
    assert report["error"] is None
    assert report["exercise"] == EXERCISE_OF[name]
    spec = specs.load(report["exercise"])
    assert {t["name"] for t in report["tests"]} == {g.name for g in spec.functions}
    failing = {t["name"]: t["output"] for t in report["tests"] if t["score"] != t["max_score"]}
    assert not failing, failing
    assert report["score"] == report["max_score"] == spec.max_score


@pytest.mark.parametrize("name", [p.name for p in SOLUTIONS])
def test_blank_exercise_scores_zero(blank_reports, name):
    report = blank_reports[name]
    assert report["error"] is None
    spec = specs.load(EXERCISE_OF[name])
    assert {t["name"] for t in report["tests"]} == {g.name for g in spec.functions}
    assert report["score"] == 0
    # the blank functions exist and raise NotImplementedError: the feedback says so
    for t in report["tests"]:
        assert "NotImplementedError" in t["output"], t


# ----------------------------------------------------------------------------- known mistakes


def _solution_code(path: Path) -> str:
    """The solution's code cells as a .py file: no pictures (cells tagged solution), no self-checks."""
    return _solution.code(path)


def _mistake_cases():
    out = []
    for path in SOLUTIONS:
        spec = specs.load(EXERCISE_OF[path.name])
        for g in spec.functions:
            for k, m in enumerate(g.mistakes):
                out.append((path.name, spec.exercise, g.name, k, m.name))
    return out


MISTAKES = _mistake_cases()


def _sandbox_sample(mistakes):
    """The first and the last known mistake of each function (one when it has one)."""
    by_function: dict = {}
    for case in mistakes:
        by_function.setdefault((case[1], case[2]), []).append(case)
    return [c for cases in by_function.values() for c in dict.fromkeys([cases[0], cases[-1]])]


SANDBOXED = _sandbox_sample(MISTAKES)


@pytest.mark.parametrize("nb_name, exercise, fn_name, k, mistake", MISTAKES,
                         ids=[f"{e}-{f}-{m}" for _, e, f, _, m in MISTAKES])
def test_known_mistake_is_named_in_process(nb_name, exercise, fn_name, k, mistake):
    from autograder import selfcheck

    spec = specs.load(exercise)
    m = spec.function(fn_name).mistakes[k]
    wrong = inspect.unwrap(m.wrong)     # a symbolic one as written, not its wrapper at numeric points
    test = selfcheck.grade_in_process(spec, {fn_name: wrong}, public_only=False, seed=3)[fn_name]
    assert test.mistake == mistake, test.output
    assert test.score < test.max_score and test.passed < test.total
    assert m.hint in test.output
    assert "input:" in test.output and "expected:" in test.output and "received:" in test.output


@pytest.fixture(scope="module")
def mistake_reports(tmp_path_factory):
    folder = tmp_path_factory.mktemp("mistakes")
    paths = []
    for nb_name, exercise, fn_name, k, _ in SANDBOXED:
        spec = specs.load(exercise)
        m = spec.function(fn_name).mistakes[k]
        code = _solution_code(ROOT / "solutions" / nb_name)
        path = folder / f"{exercise}_{fn_name}_{k}.py"
        path.write_text(f"# exercise: {exercise}\n{code}\n\n\n# the known mistake, overriding the solution\n"
                        f"{wrong_source(m.wrong, fn_name)}")
        paths.append(path)
    reports = kinegrade(paths, folder / "out.json")
    return {Path(r["submission"]).stem: r for r in reports}


@pytest.mark.parametrize("nb_name, exercise, fn_name, k, mistake", SANDBOXED,
                         ids=[f"{e}-{f}-{m}" for _, e, f, _, m in SANDBOXED])
def test_known_mistake_is_named(mistake_reports, nb_name, exercise, fn_name, k, mistake):
    report = mistake_reports[f"{exercise}_{fn_name}_{k}"]
    assert report["error"] is None
    tests = {t["name"]: t for t in report["tests"]}
    assert tests[fn_name]["mistake"] == mistake, tests[fn_name]["output"]
    assert tests[fn_name]["score"] < tests[fn_name]["max_score"]
    hint = specs.load(exercise).function(fn_name).mistakes[k].hint
    assert hint in tests[fn_name]["output"]
