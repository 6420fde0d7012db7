"""Feedback a student reads: stubs, helpers that fail, and the batch summary."""

import json
import os
import subprocess
import sys

from _ag_helpers import REPO, solution_source

from autograder.source_rules import calls_between


def _grade(tmp_path, *sources):
    paths = []
    for k, src in enumerate(sources):
        path = tmp_path / f"ex01_s{k}.py"
        path.write_text(src)
        paths.append(str(path))
    out = tmp_path / "r.json"
    proc = subprocess.run([sys.executable, "-m", "autograder", *paths, "--json", str(out), "--no-cache"],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    return (data if isinstance(data, list) else [data]), proc.stdout


def test_calls_between_reads_the_source_without_running_it():
    cells = [{"source": "def rotate_about(p, t):\n    return translate(*p) @ rot_z(t) @ np.eye(4)\n"},
             {"source": "def rot_z(t):\n    raise SystemExit\n"},
             {"source": "this is not python"}]
    calls = calls_between(cells, {"rotate_about", "rot_z", "translate"})
    assert calls == {"rotate_about": ["rot_z", "translate"], "rot_z": []}


def test_a_function_that_calls_a_failing_one_is_told_to_fix_that_first(tmp_path):
    slides_rot_z = ("\n\ndef rot_z(theta):\n    c, s = np.cos(theta), np.sin(theta)\n"
                    "    return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])\n")
    (report,), _ = _grade(tmp_path, solution_source("ex01") + slides_rot_z)
    tests = {t["name"]: t for t in report["tests"]}
    assert tests["rot_z"]["score"] == 0
    assert "it calls your rot_z, which fails its own test" in tests["rotate_about"]["output"]
    assert "it calls" not in tests["rot_z"]["output"]
    assert "it calls" not in tests["translate"]["output"]


def test_no_helper_is_blamed_when_nothing_ran(tmp_path):
    """A stub that raises NotImplementedError, or cells that never finish, is no failing test to fix first."""
    stub = ("\n\ndef rot_z(theta):\n    raise NotImplementedError\n\n"
            "def rotate_about(p, theta):\n    return translate(*p) @ rot_z(theta) @ translate(*(-np.asarray(p)))\n")
    (report,), _ = _grade(tmp_path, solution_source("ex01") + stub)
    tests = {t["name"]: t for t in report["tests"]}
    assert "not implemented yet" in tests["rot_z"]["output"] and tests["rotate_about"]["score"] == 0
    assert "fails its own test" not in tests["rotate_about"]["output"]


def test_stubs_say_not_implemented_and_a_batch_ends_with_a_summary(tmp_path):
    stub = ("# exercise: ex01\n" + "".join(
        f"def {name}(*args):\n    raise NotImplementedError('your code here')\n\n"
        for name in ("translate", "rot_x", "rot_y", "rot_z", "rotate_about", "to_cartesian", "invert_transform")))
    reports, stdout = _grade(tmp_path, stub, solution_source("ex01"))
    assert reports[0]["score"] == 0 and reports[1]["score"] == reports[1]["max_score"]
    assert all("not implemented yet" in t["output"] for t in reports[0]["tests"])
    assert "2 submissions: mean 50% of the points, lowest 0%, highest 100%; 1 with full marks" in stdout


def test_a_general_inverse_where_the_task_rules_it_out_gets_no_credit(tmp_path):
    """ex01 asks for the rigid inverse: np.linalg.inv gives the right numbers but no credit,
    also when hidden in a helper of the submission's own (seen while it runs, not read from the source)."""
    direct = "\n\ndef invert_transform(T):\n    return np.linalg.inv(np.asarray(T, float))\n"
    hidden = ("\n\ndef _undo(M):\n    from numpy.linalg import inv\n    return inv(M)\n\n"
              "def invert_transform(T):\n    return _undo(np.asarray(T, float))\n")
    reports, _ = _grade(tmp_path, solution_source("ex01") + direct, solution_source("ex01") + hidden,
                        solution_source("ex01"))
    for report in reports[:2]:
        t = {t["name"]: t for t in report["tests"]}["invert_transform"]
        assert t["score"] == 0 and "calls np.linalg.inv while it runs, which this part rules out" in t["output"]
        assert report["score"] == report["max_score"] - 2
    assert reports[2]["score"] == reports[2]["max_score"]


def test_every_route_to_a_ruled_out_call_is_seen_and_a_name_alone_is_not(tmp_path):
    """Judged by what runs: by name built at run time, through numpy (np.matrix.I), sympy's Matrix.inv."""
    by_name = ("\n\ndef invert_transform(T):\n    f = getattr(np.linalg, 'i' + 'nv')\n"
               "    return f(np.asarray(T, float))\n")
    matrix_i = "\n\ndef invert_transform(T):\n    return np.asarray(np.matrix(np.asarray(T, float)).I)\n"
    sympy_inv = ("\n\ndef invert_transform(T):\n    import sympy\n"
                 "    return np.array(sympy.Matrix(np.asarray(T, float)).inv(), dtype=float)\n")
    unused = "\n\ndef not_graded():\n    return np.linalg.inv(np.eye(4))\n\nnot_graded()\n"
    reports, _ = _grade(tmp_path, *(solution_source("ex01") + extra for extra in (by_name, matrix_i, sympy_inv,
                                                                                   unused)))
    for report in reports[:3]:
        t = {t["name"]: t for t in report["tests"]}["invert_transform"]
        assert t["score"] == 0 and "while it runs, which this part rules out" in t["output"], t["output"]
    assert reports[3]["score"] == reports[3]["max_score"]      # called at top level, not by the graded one


def test_a_students_own_function_named_like_a_forbidden_call_is_fine(tmp_path):
    own = ("\n\ndef inv(T):\n    T = np.asarray(T, float)\n    R, t = T[:3, :3], T[:3, 3]\n"
           "    out = np.eye(4)\n    out[:3, :3] = R.T\n    out[:3, 3] = -R.T @ t\n    return out\n\n"
           "def invert_transform(T):\n    return inv(T)\n")
    (report,), _ = _grade(tmp_path, solution_source("ex01") + own)
    assert report["score"] == report["max_score"]


def test_the_self_check_applies_the_same_rule(tmp_path):
    script = tmp_path / "notebook_like.py"
    script.write_text("import numpy as np\nfrom autograder import check\n\n"
                      "def invert_transform(T):\n    return np.linalg.inv(np.asarray(T, float))\n\n"
                      "check('ex01', invert_transform)\n")
    proc = subprocess.run([sys.executable, str(script)], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "no credit: your invert_transform calls np.linalg.inv while it runs" in proc.stdout


def test_a_childs_words_never_mark_the_graders_trouble(tmp_path, monkeypatch):
    """The flag is the grader's: a message that says "the grader could not" is kept; a real failure is not."""
    import json

    from autograder import cli, supervisor

    sub = tmp_path / "ex01_words.py"
    sub.write_text(open(os.path.join(REPO, "submissions", "ex01_solution.py")).read()
                   + "\ndef rot_x(theta):\n    raise OSError(\"the grader could not read the submission's answers\")\n")
    cache = tmp_path / "journal"
    out = tmp_path / "r.json"
    assert cli.main([str(sub), "--cache-dir", str(cache), "--quiet", "--json", str(out)]) == 0
    first = json.loads(out.read_text())
    assert first["grader_trouble"] is False and first["score"] == 9.0
    assert len(list(cache.glob("*.json"))) == 1           # kept: the words were the student's

    def broken(*args, **kwargs):
        raise RuntimeError("the sandbox is gone")
    monkeypatch.setattr(supervisor, "run", broken)
    other = tmp_path / "ex01_other.py"
    other.write_text(open(os.path.join(REPO, "submissions", "ex01_solution.py")).read() + "\n# another\n")
    assert cli.main([str(other), "--cache-dir", str(cache), "--quiet", "--json", str(out)]) == 0
    second = json.loads(out.read_text())
    assert second["grader_trouble"] is True and second["score"] == 0.0
    assert len(list(cache.glob("*.json"))) == 1           # not kept: the next run grades it again


def test_a_report_read_back_is_the_report_that_was_written(tmp_path):
    """Every field the reports use survives to_dict/from_dict: mistakes, off-limits calls, public counts, flags."""
    from autograder import runner
    from autograder.results import Report

    sub = tmp_path / "ex01_mixed.py"
    sub.write_text(solution_source("ex01") + "\nimport kinelib\n\ndef rot_x(theta):\n    return kinelib.rot_x(theta)\n"
                   "\ndef rot_z(theta):\n    c, s = np.cos(theta), np.sin(theta)\n"
                   "    return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])\n")
    rep = runner.grade(str(sub))
    tests = {t.name: t for t in rep.tests}
    assert tests["rot_x"].off_limits == ["kinelib.rot_x"] and tests["rot_z"].mistake
    back = Report.from_dict(json.loads(json.dumps(rep.to_dict())))
    assert back.to_dict() == rep.to_dict()
    assert [(t.mistake, t.off_limits, t.public, t.status) for t in back.tests] == \
        [(t.mistake, t.off_limits, t.public, t.status) for t in rep.tests]
    # the public/hidden split (Gradescope's two tests per function) survives too
    split = [(t.public_passed, t.public_output, t.hidden_output) for t in rep.tests]
    assert [(t.public_passed, t.public_output, t.hidden_output) for t in back.tests] == split
    assert tests["rot_z"].public_passed == 0 and tests["translate"].public_passed == tests["translate"].public > 0
    assert all(p and h for _, p, h in split)


def test_a_syntax_error_in_a_py_file_costs_only_its_own_statement(tmp_path):
    """The file does not parse, but the functions around the broken one are graded (and the note says where)."""
    source = solution_source("ex01")
    broken = source.replace("def rot_x(theta):", "def rot_x(theta)", 1)
    assert broken != source
    (report,), _ = _grade(tmp_path, broken)
    tests = {t["name"]: t for t in report["tests"]}
    assert tests["rot_x"]["score"] == 0 and "not defined" in tests["rot_x"]["output"]
    others = [t for name, t in tests.items() if name not in ("rot_x", "rotate_about")]
    assert all(t["score"] == t["max_score"] for t in others), [(t["name"], t["score"]) for t in others]
    assert any("SyntaxError" in n for n in report["notes"])
