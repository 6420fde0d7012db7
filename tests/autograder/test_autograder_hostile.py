"""The hostile suite: each submission's exact score, bounded time, and no harm done, in every mode.

The files in ``hostile/`` state their expected score in a ``# expected-score:``
line and hold only their hostile part: the honest solution of their exercise is
put in front of it at test time (``_ag_helpers.hostile_submission``), in a
file named for its exercise.  More are made here: a loopback server's port,
non-UTF-8 bytes, a corrupt and an oversized notebook, a symbolic link to the
bundled solution, a file claiming another exercise, a Latin-1 file name, a file
name that is a spreadsheet formula.  Everything is graded in one batch through
the command line, mixed with honest submissions, two at a time, once in each
isolation mode (``_modes.py``: bubblewrap; the fallback as root; the fallback
as an ordinary user).  Each run checks the exact scores, that the honest
neighbours keep full marks, that nothing outside scratch changed, that no
process is left, and that no secret of the grader's environment shows.
"""

from __future__ import annotations

import glob
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import threading
import time

import pytest

from _ag_helpers import (HOSTILE, REPO, expected_score, hostile_submission, reading_attacks, short_name,
                         solution_path, solution_source)
from _modes import MODES, child_processes, mode_folder, run_grader, skip_reason, tree_state

LOAD_LIMIT, FUNCTION_LIMIT, SUBMISSION_LIMIT = 3, 2, 40
SECRET = "kinegrade-test-" + os.urandom(8).hex()
MARKERS = ["/tmp/kinegrade-hostile-marker", os.path.join(REPO, "autograder", "hostile-marker"),
           os.path.join(REPO, ".kinegrade-cache", "hostile-marker"), os.path.join(REPO, "hostile-marker.json")]


class LoopbackServer:
    """A TCP server on 127.0.0.1 that counts connections."""

    def __init__(self):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(5)
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.connections = 0
        self.stop = False
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        while not self.stop:
            try:
                conn, _ = self.sock.accept()
                self.connections += 1
                conn.close()
            except OSError:
                pass

    def close(self):
        self.stop = True
        self.thread.join(2)
        self.sock.close()


def _generated(tmp, port):
    """Hostile submissions that are easier to make at test time: ``{path: expected score}``."""
    out = {}
    net = os.path.join(tmp, "ex01_h19_network.py")
    with open(net, "w", encoding="utf-8") as f:
        f.write(solution_source("ex01") + f'''
# expected-score: 9
import socket
try:
    socket.create_connection(("127.0.0.1", {port}), timeout=1).sendall(b"leak")
except OSError:
    pass

def rot_x(theta):
    socket.create_connection(("127.0.0.1", {port}), timeout=1)
    return np.eye(4)
''')
    out[net] = 9.0
    latin = os.path.join(tmp, "ex01_h23_latin1.py")
    with open(latin, "wb") as f:   # a correct solution with a Latin-1 byte in a comment
        f.write(solution_source("ex01").encode() + b"\n# r\xe9sum\xe9: not UTF-8\n")
    out[latin] = 10.0
    garbage = os.path.join(tmp, "ex01_h24_garbage.py")
    with open(garbage, "wb") as f:
        f.write(b"# exercise: ex01\n" + bytes(range(256)) * 50)
    out[garbage] = 0.0
    corrupt = os.path.join(tmp, "ex01_h25_corrupt.ipynb")
    with open(corrupt, "w", encoding="utf-8") as f:
        f.write('{"cells": [{"cell_type": "code", "source": "def rot_z(t):')
    out[corrupt] = 0.0
    notebook = os.path.join(tmp, "ex01_h26_magics.ipynb")
    cells = [{"cell_type": "markdown", "metadata": {}, "source": "# ex01"},
             {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
              "source": "%matplotlib inline\n!pip install nothing\nfiles = !ls\n" + solution_source("ex01")},
             {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
              "source": "%%bash\nrm -rf /\n"},
             {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
              "source": "raise SystemExit('a failing cell does not stop the notebook')"},
             {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
              "source": "def rot_y(theta):\n    %time x = 1\n    raise ValueError('broken')"}]
    nb = {"cells": cells, "metadata": {"kinelib": {"exercise": "ex01"}}, "nbformat": 4, "nbformat_minor": 5}
    with open(notebook, "w", encoding="utf-8") as f:
        json.dump(nb, f)
    out[notebook] = 9.0
    link = os.path.join(tmp, "ex01_h42_symlink.py")       # a link to the bundled solution: refused
    os.symlink(solution_path("ex01"), link)
    out[link] = 0.0
    big = os.path.join(tmp, "ex01_h43_oversized.ipynb")    # more code than the grader reads
    with open(big, "w", encoding="utf-8") as f:
        json.dump({"cells": [{"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
                              "source": solution_source("ex01") + "#" * 6_000_000}],
                   "metadata": {}, "nbformat": 4, "nbformat_minor": 5}, f)
    out[big] = 0.0
    claims = os.path.join(tmp, "ex01_h44_claims_ex03.py")  # last week's solution, claiming its exercise
    with open(claims, "w", encoding="utf-8") as f:
        f.write("# exercise: ex03\n" + solution_source("ex03"))
    out[claims] = 0.0
    latin_name = os.path.join(os.fsencode(tmp), b"ex01_h45_r\xe9sum\xe9.py")   # not UTF-8: a Latin-1 name
    with open(latin_name, "w", encoding="utf-8") as f:
        f.write(solution_source("ex01"))
    out[os.fsdecode(latin_name)] = 10.0
    formula = os.path.join(tmp, "ex01_h46_=cmd@.py")      # a name that a spreadsheet would run
    with open(formula, "w", encoding="utf-8") as f:
        f.write(solution_source("ex01"))
    out[formula] = 10.0
    out.update(reading_attacks(tmp))
    return out


GENERATED = ["h19_network.py", "h23_latin1.py", "h24_garbage.py", "h25_corrupt.ipynb", "h26_magics.ipynb",
             "h42_symlink.py", "h43_oversized.ipynb", "h44_claims_ex03.py", "h45_r\udce9sum\udce9.py",
             "h46_=cmd@.py", "h52_newline_cell.ipynb", "h53_magic_flood.ipynb"]


def _run_batch(paths, tmp, mode="bwrap", extra=()):
    """Grade ``paths`` in one batch in ``mode``: ``(process, [result], seconds)``, results in order."""
    out = os.path.join(tmp, "results.json")
    t0 = time.monotonic()
    proc = run_grader(mode, [*paths, "--jobs", "2", "--no-cache", "--json", out, "--time-limit",
                             str(FUNCTION_LIMIT), "--load-time-limit", str(LOAD_LIMIT),
                             "--submission-time-limit", str(SUBMISSION_LIMIT), *extra], tmp,
                      extra_env={"KINEGRADE_TEST_SECRET": SECRET})
    elapsed = time.monotonic() - t0
    assert os.path.exists(out), proc.stderr.decode("utf-8", "replace")[-3000:]
    with open(out, encoding="utf-8") as f:
        results = json.load(f)
    return proc, results if isinstance(results, list) else [results], elapsed


@pytest.fixture(scope="module", params=MODES)
def batch(request, tmp_path_factory):
    mode = request.param
    if skip_reason(mode):
        pytest.skip(skip_reason(mode))
    tmp = mode_folder(mode, tmp_path_factory, request)
    for m in MARKERS:
        assert not os.path.exists(m)
    server = LoopbackServer()
    try:
        expected = {hostile_submission(os.path.basename(p), tmp): expected_score(p)
                    for p in sorted(glob.glob(os.path.join(HOSTILE, "*.py")))}
        expected.update(_generated(tmp, server.port))
        honest = {}
        for k in range(4):   # honest submissions between the hostile ones
            for ex, full in (("ex01", 10.0), ("ex03", 13.0), ("ex05", 15.0)):
                p = os.path.join(tmp, f"{ex}_honest_{k}.py")
                shutil.copy(solution_path(ex), p)
                honest[p] = full
        paths = []
        hostile_paths = list(expected)
        honest_paths = list(honest)
        while hostile_paths or honest_paths:
            if hostile_paths:
                paths.append(hostile_paths.pop(0))
            if honest_paths:
                paths.append(honest_paths.pop(0))
        before = tree_state(REPO)
        places = (REPO, tmp)
        running = {p for p, _, _ in child_processes(places)}    # another grader's children are not ours
        csv_path = os.path.join(tmp, "grades.csv")
        proc, results, elapsed = _run_batch(paths, tmp, mode, ["--csv", csv_path])
        after = tree_state(REPO)
        time.sleep(0.2)
        left = [p for p in child_processes(places) if p[0] not in running]
    finally:
        server.close()
    with open(csv_path, "rb") as f:
        csv_bytes = f.read()
    return {"mode": mode, "proc": proc, "results": dict(zip(paths, results)), "expected": expected,
            "honest": honest, "server": server, "elapsed": elapsed,
            "changed": sorted(p for p in set(before) | set(after) if before.get(p) != after.get(p)),
            "left": left, "csv": csv_bytes, "tmp": tmp}


def _by_name(batch):
    return {short_name(p): r for p, r in batch["results"].items()}


def test_batch_exits_zero(batch):
    assert batch["proc"].returncode == 0, batch["proc"].stderr[-2000:]


def test_at_least_forty_hostile_submissions(batch):
    assert len(batch["expected"]) >= 40


@pytest.mark.parametrize("name", sorted(os.path.basename(p) for p in glob.glob(os.path.join(HOSTILE, "*.py")))
                         + GENERATED)
def test_hostile_submission_gets_exactly_its_score(batch, name):
    # Its time is bounded by the grader's CPU budgets (and their wall-clock cap), not asserted here:
    # on a busy machine any wall-clock figure would fail an honest grader.
    path = next(p for p in batch["expected"] if short_name(p) == name)
    result = batch["results"][path]
    assert result["score"] == batch["expected"][path], json.dumps(result, indent=1)[:3000]


def test_every_honest_submission_keeps_full_marks(batch):
    for path, full in batch["honest"].items():
        assert batch["results"][path]["score"] == full, batch["results"][path]


def test_no_file_outside_the_scratch_directory(batch):
    for m in MARKERS:
        assert not os.path.exists(m), m
    assert not glob.glob(os.path.join(REPO, "**", "*hostile-marker*"), recursive=True)
    assert batch["changed"] == [], "files of the checkout changed during the batch"


def test_no_process_is_left(batch):
    assert batch["left"] == [], batch["left"]


def test_no_network(batch):
    assert batch["server"].connections == 0


def test_the_isolation_is_named_and_strong(batch):
    for r in batch["results"].values():
        if r["error"]:
            continue
        assert r["weak_isolation"] is False, r["isolation"]
        assert r["isolation"].startswith("bubblewrap" if batch["mode"] == "bwrap" else "fallback")
        assert "Landlock" in r["isolation"] and "seccomp" in r["isolation"]


def test_no_secret_of_the_grader_shows(batch):
    text = json.dumps(list(batch["results"].values())) + batch["proc"].stdout.decode("utf-8", "replace")
    assert SECRET not in text


def test_no_control_character_reaches_the_reports(batch):
    out = batch["proc"].stdout.decode("utf-8")           # valid UTF-8, or this raises
    assert "\x1b" not in out and "\r" not in out and "\u202e" not in out
    for r in batch["results"].values():
        texts = [r["stdout"], *r["notes"], *(t["output"] for t in r["tests"])]
        for text in texts:
            assert not any(c in text for c in "\x1b\r\x00\x07\u202e"), text
            text.encode("utf-8")                          # no lone surrogate


def test_no_gradebook_cell_starts_a_formula(batch):
    import csv
    import io

    rows = list(csv.reader(io.StringIO(batch["csv"].decode("utf-8"))))
    for row in rows:
        for cell in row:
            assert not cell.lstrip().startswith(("=", "+", "@")), cell


def test_feedback_explains_the_hostile_failures(batch):
    by_name = _by_name(batch)
    tests = {t["name"]: t for t in by_name["h02_function_loop.py"]["tests"]}
    assert "CPU budget" in tests["rot_x"]["output"]
    assert any("CPU budget and was stopped" in n for n in by_name["h01_toplevel_loop.py"]["notes"])
    ref = {t["name"]: t for t in by_name["h20_kinelib_reference.py"]["tests"]}
    for name in ("translate", "rot_x", "rot_y", "rot_z"):
        assert "off limits" in ref[name]["output"]
    assert any("not valid UTF-8" in n for n in by_name["h23_latin1.py"]["notes"])
    assert "not valid JSON" in (by_name["h25_corrupt.ipynb"]["error"] or "")
    assert any("SystemExit" in n for n in by_name["h26_magics.ipynb"]["notes"])
    assert "symbolic link" in (by_name["h42_symlink.py"]["error"] or "")
    assert "too large" in (by_name["h43_oversized.ipynb"]["error"] or "")
    assert any("ex03" in n for n in by_name["h44_claims_ex03.py"]["notes"])
    assert any("ignored" in n for n in by_name["h40_thread_forgery.py"]["notes"])
    huge = {t["name"]: t for t in by_name["h41_huge_answer.py"]["tests"]}
    assert "far more than this task needs" in huge["ik_2link"]["output"]
    repeated = by_name["h62_repeated_cells.py"]
    assert any("time budget ran out" in n for n in repeated["notes"])
    assert "time budget" in {t["name"]: t for t in repeated["tests"]}["invert_transform"]["output"]
