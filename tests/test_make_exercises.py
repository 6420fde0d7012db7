"""exercises/ is generated from solutions/ and must not drift."""

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import make_exercises as mx  # noqa: E402


def _nb(*cells, exercise="ex01"):
    return {"cells": list(cells), "metadata": {"kinelib": {"exercise": exercise}}, "nbformat": 4,
            "nbformat_minor": 5}


def _code(src, tags=None):
    return {"cell_type": "code", "source": src, "metadata": {"tags": tags or []}, "outputs": [
        {"output_type": "stream", "name": "stdout", "text": "42\n"}], "execution_count": 3}


def test_solution_block_becomes_stub_at_its_indentation():
    src = "def f(x):\n    '''Doc.'''\n    # BEGIN SOLUTION\n    y = x + 1\n    return y\n    # END SOLUTION\n"
    out = mx.strip_code(src, "t")
    assert out == "def f(x):\n    '''Doc.'''\n    raise NotImplementedError(\"your code here\")\n"
    namespace = {}
    exec(out, namespace)
    with pytest.raises(NotImplementedError):
        namespace["f"](1)


def test_exercise_drops_outputs_solution_cells_and_markdown_answers_keeps_metadata():
    sol = _nb(_code("x = 1\n### BEGIN SOLUTION\nx = 2\n### END SOLUTION\nprint(x)\n"),
              _code("plt.plot([1, 2])\n", tags=["solution"]),
              {"cell_type": "markdown", "metadata": {},
               "source": "Why?\n<!-- BEGIN SOLUTION -->\nBecause.\n<!-- END SOLUTION -->\n"})
    ex = mx.make_exercise(sol)
    assert ex["metadata"]["kinelib"]["exercise"] == "ex01"
    assert ex["cells"][0]["source"] == 'x = 1\nraise NotImplementedError("your code here")\nprint(x)\n'
    assert all(c.get("outputs", []) == [] for c in ex["cells"])
    assert ex["cells"][0]["execution_count"] is None
    assert "plt.plot" not in ex["cells"][1]["source"]
    assert ex["cells"][2]["source"] == "Why?\n*Your answer here.*\n"
    assert sol["cells"][0]["outputs"], "the solution notebook itself is untouched"


@pytest.mark.parametrize("src, message", [
    ("# BEGIN SOLUTION\nx = 1\n", "never closed"),
    ("x = 1\n# END SOLUTION\n", "without BEGIN"),
    ("# BEGIN SOLUTION\n# BEGIN SOLUTION\n# END SOLUTION\n", "inside another"),
])
def test_unpaired_markers_are_errors(src, message):
    with pytest.raises(mx.MarkerError, match=message):
        mx.strip_code(src, "cell 0")


def test_missing_exercise_id_is_an_error(tmp_path):
    (tmp_path / "solutions").mkdir()
    (tmp_path / "exercises").mkdir()
    nb = _nb(_code("x = 1\n"))
    del nb["metadata"]["kinelib"]
    (tmp_path / "solutions" / "01_x.ipynb").write_text(json.dumps(nb))
    with pytest.raises(mx.MarkerError, match="metadata.kinelib.exercise"):
        mx.plan(tmp_path)


def test_stale_detects_edits_and_orphans(tmp_path):
    (tmp_path / "solutions").mkdir()
    (tmp_path / "exercises").mkdir()
    (tmp_path / "solutions" / "01_x.ipynb").write_text(json.dumps(_nb(_code("x = 1\n"))))
    assert mx.stale(tmp_path) == ["01_x.ipynb: out of date"]
    for path, text in mx.plan(tmp_path).items():
        path.write_text(text)
    assert mx.stale(tmp_path) == []
    (tmp_path / "exercises" / "01_x.ipynb").write_text("{}")
    (tmp_path / "exercises" / "02_y.ipynb").write_text("{}")
    assert mx.stale(tmp_path) == ["01_x.ipynb: out of date", "02_y.ipynb: has no solution notebook"]


def test_repository_exercises_are_fresh():
    assert mx.stale() == [], "exercises/ is stale: run python3 tools/make_exercises.py"


@pytest.mark.parametrize("src", ["x = 1\n# BEGIN SOLUTION:\ny = 2\n", "x = 1\n    #BEGIN  solution here\n"])
def test_a_near_miss_marker_is_an_error_not_a_leak(src):
    with pytest.raises(mx.MarkerError, match="exactly"):
        mx.strip_code(src, "cell 0")


def test_an_unpaired_markdown_marker_is_an_error_and_answers_lose_their_attachments():
    leak = _nb({"cell_type": "markdown", "metadata": {}, "source": "Why?\n<!-- BEGIN SOLUTION -->\nBecause.\n"})
    with pytest.raises(mx.MarkerError, match="incomplete"):
        mx.make_exercise(leak)
    pic = {"cell_type": "markdown", "metadata": {}, "attachments": {"a.png": {"image/png": "AAAA"}},
           "source": "<!-- BEGIN SOLUTION -->\n![](attachment:a.png)\n<!-- END SOLUTION -->\n"}
    assert "attachments" not in mx.make_exercise(_nb(pic))["cells"][0]


def test_writing_removes_exercises_whose_solution_is_gone(tmp_path, monkeypatch):
    (tmp_path / "solutions").mkdir()
    (tmp_path / "exercises").mkdir()
    (tmp_path / "solutions" / "01_x.ipynb").write_text(json.dumps(_nb(_code("x = 1\n"))))
    (tmp_path / "exercises" / "02_gone.ipynb").write_text("{}")
    monkeypatch.setattr(mx, "ROOT", tmp_path)
    assert mx.main(["--no-execute"]) == 0
    assert sorted(p.name for p in (tmp_path / "exercises").iterdir()) == ["01_x.ipynb"]
    assert mx.stale(tmp_path) == []


def _kernel_nb(*cells, exercise="ex01"):
    nb = _nb(*cells, exercise=exercise)
    nb["metadata"]["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return nb


def test_one_command_reexecutes_the_solution_then_regenerates_its_exercise(tmp_path, monkeypatch):
    (tmp_path / "solutions").mkdir()
    (tmp_path / "exercises").mkdir()
    sol = tmp_path / "solutions" / "01_x.ipynb"
    sol.write_text(json.dumps(_kernel_nb(_code("import os\nprint(6 * 7, os.path.basename(os.getcwd()))\n"))))
    monkeypatch.setattr(mx, "ROOT", tmp_path)
    assert mx.main(["01"]) == 0
    cell = json.loads(sol.read_text())["cells"][0]
    assert "".join(cell["outputs"][0]["text"]) == "42 solutions\n"     # run afresh, in the solution's own folder
    assert "execution" not in cell["metadata"] and cell["execution_count"] == 1
    assert mx.stale(tmp_path) == []
    assert json.loads((tmp_path / "exercises" / "01_x.ipynb").read_text())["cells"][0]["outputs"] == []


def test_a_solution_that_fails_to_run_stops_the_command_and_is_left_as_it_was(tmp_path, monkeypatch, capsys):
    (tmp_path / "solutions").mkdir()
    (tmp_path / "exercises").mkdir()
    sol = tmp_path / "solutions" / "01_x.ipynb"
    sol.write_text(json.dumps(_kernel_nb(_code("raise RuntimeError('broken solution')\n"))))
    before = sol.read_text()
    monkeypatch.setattr(mx, "ROOT", tmp_path)
    assert mx.main([]) == 1
    assert sol.read_text() == before and not list((tmp_path / "exercises").iterdir())
    assert "broken solution" in capsys.readouterr().err


def test_solutions_are_chosen_by_number_name_or_path(tmp_path):
    (tmp_path / "solutions").mkdir()
    for name in ("01_a.ipynb", "02_b.ipynb"):
        (tmp_path / "solutions" / name).write_text("{}")
    assert [p.name for p in mx.chosen(["02", "solutions/01_a.ipynb"], tmp_path)] == ["02_b.ipynb", "01_a.ipynb"]
    assert [p.name for p in mx.chosen([], tmp_path)] == ["01_a.ipynb", "02_b.ipynb"]
    with pytest.raises(SystemExit, match="names 0 solution notebooks"):
        mx.chosen(["03"], tmp_path)
