"""The command line: exit codes, report formats (JSON, Gradescope, CSV), the journal; and check()."""

from __future__ import annotations

import csv
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from _ag_helpers import REPO, solution_path
from autograder import check
from autograder.cli import main


@pytest.fixture(autouse=True)
def private_cache(tmp_path, monkeypatch):
    """The journal's default place and its secret in this test's own folder, never the real user cache."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg-cache"))
    monkeypatch.setenv("HOME", str(tmp_path))


def run(*args, cwd=REPO):
    return subprocess.run([sys.executable, "-m", "autograder", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("args", [
    ["does-not-exist.py"],
    [solution_path("ex01"), "--exercise", "ex42"],
    [solution_path("ex01"), "--exercise", "nonsense"],
    [solution_path("ex01"), "--jobs", "0"],
    [],
    [solution_path("ex01"), "--bogus-option"],
    [solution_path("ex01"), "--time-limit", "0"],
    [solution_path("ex01"), "--load-time-limit", "-3"],
    [solution_path("ex01"), "--time-limit", "nan"],
])
def test_usage_errors_exit_2(args, capsys):
    assert main(args) == 2


def test_a_file_whose_exercise_nobody_says_gets_its_own_report(tmp_path):
    p = tmp_path / "answers.py"
    p.write_text("# exercise: ex01\ndef rot_z(t):\n    return t\n")   # the comment is not a source
    out = tmp_path / "r.json"
    proc = run(str(p), "--json", str(out), "--no-cache")
    assert proc.returncode == 0, proc.stderr
    r = json.loads(out.read_text())
    assert r["score"] == 0 and "which exercise" in r["error"] and "--exercise" in r["error"]
    assert "which exercise" in proc.stdout


def test_exercise_from_notebook_metadata_and_file_name(tmp_path):
    src = open(solution_path("ex01"), encoding="utf-8").read().replace("# exercise: ex01", "")
    nb = {"cells": [{"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None, "source": src}],
          "metadata": {"kinelib": {"exercise": "ex01"}}, "nbformat": 4, "nbformat_minor": 5}
    (tmp_path / "mine.ipynb").write_text(json.dumps(nb))
    (tmp_path / "ex01_alice.py").write_text(src)
    out = tmp_path / "r.json"
    proc = run(str(tmp_path / "mine.ipynb"), str(tmp_path / "ex01_alice.py"), "--json", str(out), "--no-cache")
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    assert isinstance(data, list) and [d["exercise"] for d in data] == ["ex01", "ex01"]
    assert all(d["score"] == d["max_score"] == 10 for d in data)


def test_exit_zero_and_json_for_one_submission(tmp_path):
    out = tmp_path / "r.json"
    proc = run(solution_path("ex03"), "--json", str(out), "--no-cache", "--seed", "5")
    assert proc.returncode == 0
    data = json.loads(out.read_text())
    assert set(data) >= {"score", "max_score", "tests"}
    assert all(set(t) >= {"name", "score", "max_score", "output"} for t in data["tests"])
    assert data["seed"] == 5 and "score 13 / 13" in proc.stdout


def test_gradescope_results_schema(tmp_path):
    broken = tmp_path / "ex01_broken.py"
    broken.write_text(open(solution_path("ex01"), encoding="utf-8").read()
                      + "\ndef rot_z(theta):\n    raise RuntimeError('oops')\n")
    out = tmp_path / "results.json"
    assert run(str(broken), "--gradescope", str(out), "--no-cache").returncode == 0
    data = json.loads(out.read_text())
    assert set(data) == {"score", "execution_time", "output", "visibility", "stdout_visibility", "tests"}
    assert isinstance(data["score"], float) and isinstance(data["execution_time"], (int, float))
    assert data["visibility"] in ("visible", "hidden", "after_due_date", "after_published")
    assert data["stdout_visibility"] in ("visible", "hidden", "after_due_date", "after_published")
    for t in data["tests"]:
        assert set(t) == {"name", "score", "max_score", "status", "output", "visibility"}
        assert t["status"] in ("passed", "failed")
        assert isinstance(t["score"], float) and isinstance(t["max_score"], float)
    statuses = {t["name"]: t["status"] for t in data["tests"]}
    assert statuses["rot_z"] == "failed" and statuses["translate"] == "passed"
    assert data["score"] == sum(t["score"] for t in data["tests"]) == 7.0


def test_memory_limit_is_each_sandboxed_process_address_space(tmp_path):
    """--memory-limit MB: 800 MB of address space fit in the default 1.5 GiB, not in 512 MiB; out of range is usage."""
    big = tmp_path / "ex01_big.py"
    big.write_text(open(solution_path("ex01"), encoding="utf-8").read()
                   + "\n\n_small_translate = translate\n\n\ndef translate(dx, dy, dz):\n"
                     "    np.empty(100_000_000)  # 800 MB of address space, never touched\n"
                     "    return _small_translate(dx, dy, dz)\n")
    scores = {}
    for limit in ([], ["--memory-limit", "512"]):
        out = tmp_path / f"r{len(limit)}.json"
        assert run(str(big), "--json", str(out), "--no-cache", *limit).returncode == 0
        scores[len(limit)] = {t["name"]: t["score"] for t in json.loads(out.read_text())["tests"]}
    assert scores[0]["translate"] == 1 and scores[2]["translate"] == 0
    assert scores[2]["rot_z"] == 1              # only the function that needs the memory fails
    for bad in ("100", "100000", "lots"):
        proc = run(str(big), "--memory-limit", bad, "--no-cache")
        assert proc.returncode == 2 and "--memory-limit" in proc.stderr


def test_gradescope_hidden_visibility_splits_each_function_in_two(tmp_path):
    """--gradescope-hidden-visibility V: per function a public test (visible) and a hidden one (V)."""
    out = tmp_path / "results.json"
    proc = run(solution_path("ex01"), "--gradescope", str(out), "--gradescope-hidden-visibility", "after_due_date",
               "--no-cache")
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    assert [t["name"] for t in data["tests"][:2]] == ["translate (public cases)", "translate (hidden cases)"]
    assert {t["visibility"] for t in data["tests"][0::2]} == {"visible"}
    assert {t["visibility"] for t in data["tests"][1::2]} == {"after_due_date"}
    assert sum(t["score"] for t in data["tests"]) == pytest.approx(data["score"]) and data["score"] == 10
    assert run(solution_path("ex01"), "--gradescope-hidden-visibility", "hidden").returncode == 2
    assert run(solution_path("ex01"), "--gradescope", str(out), "--gradescope-hidden-visibility", "soon",
               ).returncode == 2


def test_csv_gradebook_one_row_per_submission(tmp_path):
    out = tmp_path / "grades.csv"
    assert run(solution_path("ex01"), solution_path("ex05"), "--csv", str(out), "--no-cache").returncode == 0
    rows = list(csv.DictReader(io.StringIO(out.read_text())))
    assert len(rows) == 2 and float(rows[0]["score"]) == 10 and float(rows[1]["score"]) == 15


def test_journal_keeps_results_a_rerun_skips_them_and_a_tampered_entry_is_regraded(tmp_path):
    cache = tmp_path / "cache"
    subs = (solution_path("ex01"), solution_path("ex03"))
    first = run(*subs, "--cache-dir", str(cache), "--jobs", "2", "--json", str(tmp_path / "a.json"))
    assert first.returncode == 0 and len(os.listdir(cache)) == 2
    again = run(*subs, "--cache-dir", str(cache), "--json", str(tmp_path / "b.json"))
    a, b = (json.loads((tmp_path / f).read_text()) for f in ("a.json", "b.json"))
    assert [r["execution_time"] for r in a] == [r["execution_time"] for r in b]   # reused, not regraded
    for f in os.listdir(cache):   # tamper with the journal: an entry it did not write is not trusted
        p = cache / f
        d = json.loads(p.read_text())
        d["report"]["notes"] = ["from the journal"]
        p.write_text(json.dumps(d))
    tampered = run(*subs, "--cache-dir", str(cache))
    assert tampered.returncode == 0 and "from the journal" not in tampered.stdout
    assert tampered.stdout.count("score 10 / 10") == 1 and tampered.stdout.count("score 13 / 13") == 1
    other_seed = run(solution_path("ex01"), "--cache-dir", str(cache), "--seed", "9")
    assert other_seed.returncode == 0 and len(os.listdir(cache)) == 3


def test_check_one_function_prints_the_named_mistake(capsys):
    import numpy as np

    def rot_z(theta):
        c, s = np.cos(theta), np.sin(theta)
        return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])

    results = check("ex01", rot_z)
    out = capsys.readouterr().out
    assert "transpose of the active rotation" in out and "input: rot_z(" in out
    assert results["rot_z"].score == 0


def test_check_not_implemented_does_not_raise(capsys):
    def rot_x(theta):
        raise NotImplementedError

    assert check("ex01", rot_x) == {"rot_x": None}
    assert "rot_x: not implemented yet" in capsys.readouterr().out


def test_check_finds_functions_in_the_callers_globals(capsys):
    scope = {"check": check}
    exec(open(solution_path("ex05"), encoding="utf-8").read(), scope)
    exec("results = check('ex05')", scope)
    out = capsys.readouterr().out
    assert set(scope["results"]) == {"fk_2link", "ik_1link", "ik_2link", "ik_2link_closest", "ik_3link"}
    assert out.count("public cases pass") == 5


def test_check_says_kinelib_is_off_limits(capsys):
    import kinelib

    def translate(dx, dy, dz):
        return kinelib.translate(dx, dy, dz)

    results = check("ex01", translate)
    assert results["translate"].score == 0
    assert "off limits" in capsys.readouterr().out
    assert kinelib.translate(1, 2, 3)[0, 3] == 1   # kinelib itself is restored afterwards


def test_every_module_a_judge_imports_is_imported_before_the_job_threads():
    """``--jobs 2``: no judge's own ``import kinelib...`` is left for two job threads to race on.

    Two threads importing kinelib's modules at once can meet in its circular
    imports (``_DeadlockError``); ``cli._import_before_threads`` imports them
    first in one thread.  The truth: the imports written in the spec packages.
    """
    import re

    wanted = set()
    for path in (Path(REPO) / "autograder" / "specs").rglob("*.py"):
        for m in re.finditer(r"^\s*(?:import (kinelib[\w.]*)|from (kinelib[\w.]*) import)", path.read_text(), re.M):
            wanted.add(m.group(1) or m.group(2))
    assert "kinelib.ik" in wanted, wanted       # the scan finds what it looks for
    code = ("import sys; from autograder import cli, specs\n"
            "before = {m for m in sys.modules if m.startswith('kinelib')}\n"
            "cli._import_before_threads(set(specs.available()) | {None, 'ex99'})\n"
            f"missing = sorted(m for m in {sorted(wanted)!r} if m not in sys.modules)\n"
            "print(missing, 'kinelib.display' in sys.modules)")
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["[]", "False"], proc.stdout
