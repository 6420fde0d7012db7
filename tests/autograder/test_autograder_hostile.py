"""The hostile suite: each submission's exact score, bounded time, and no harm done.

The files in ``hostile/`` state their expected score in a ``# expected-score:``
line and hold only their hostile part: the honest solution of their exercise is
put in front of it at test time (``_ag_helpers.hostile_submission``).  A few more are generated here (a loopback server's port, non-UTF-8
bytes, a corrupt notebook).  Everything is graded in one batch through the
command line, mixed with honest submissions, two at a time.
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

from _ag_helpers import HOSTILE, REPO, hostile_submission, solution_path, solution_source

LOAD_LIMIT, FUNCTION_LIMIT = 3, 2
#: No submission may take longer than this (the slowest hit a few time limits in a row).
MAX_SECONDS = 15
MARKERS = ["/tmp/kinegrade-hostile-marker", os.path.join(REPO, "autograder", "hostile-marker"),
           os.path.join(REPO, ".kinegrade-cache", "hostile-marker"), os.path.join(REPO, "hostile-marker.json")]


def expected_score(path: str) -> float:
    with open(path, "rb") as f:
        m = re.search(rb"expected-score: (\S+)", f.read())
    return float(m.group(1))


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
    net = os.path.join(tmp, "h19_network.py")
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
    latin = os.path.join(tmp, "h23_latin1.py")
    with open(latin, "wb") as f:   # a correct solution with a Latin-1 byte in a comment
        f.write(solution_source("ex01").encode() + b"\n# r\xe9sum\xe9: not UTF-8\n")
    out[latin] = 10.0
    garbage = os.path.join(tmp, "h24_garbage.py")
    with open(garbage, "wb") as f:
        f.write(b"# exercise: ex01\n" + bytes(range(256)) * 50)
    out[garbage] = 0.0
    corrupt = os.path.join(tmp, "ex01_h25_corrupt.ipynb")
    with open(corrupt, "w", encoding="utf-8") as f:
        f.write('{"cells": [{"cell_type": "code", "source": "def rot_z(t):')
    out[corrupt] = 0.0
    notebook = os.path.join(tmp, "h26_magics.ipynb")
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
    return out


def _run_batch(paths, tmp, extra_env=None):
    out = os.path.join(tmp, "results.json")
    env = dict(os.environ, **(extra_env or {}))
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "autograder", *paths, "--jobs", "2", "--no-cache",
                           "--quiet", "--json", out, "--time-limit", str(FUNCTION_LIMIT),
                           "--load-time-limit", str(LOAD_LIMIT)],
                          cwd=REPO, env=env, capture_output=True, timeout=300)
    elapsed = time.monotonic() - t0
    with open(out, encoding="utf-8") as f:
        return proc, json.load(f), elapsed


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    tmp = str(tmp_path_factory.mktemp("hostile"))
    for m in MARKERS:
        assert not os.path.exists(m)
    server = LoopbackServer()
    try:
        expected = {hostile_submission(os.path.basename(p), tmp): expected_score(p)
                    for p in sorted(glob.glob(os.path.join(HOSTILE, "*.py")))}
        expected.update(_generated(tmp, server.port))
        honest = {}
        for k in range(4):   # honest submissions between the hostile ones
            for ex, full in (("ex01", 10.0), ("ex03", 10.0), ("ex05", 15.0)):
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
        proc, results, elapsed = _run_batch(paths, tmp)
    finally:
        server.close()
    return {"proc": proc, "results": {r["submission"]: r for r in results}, "expected": expected,
            "honest": honest, "server": server, "elapsed": elapsed}


def test_batch_exits_zero(batch):
    assert batch["proc"].returncode == 0, batch["proc"].stderr[-2000:]


def test_at_least_twenty_hostile_submissions(batch):
    assert len(batch["expected"]) >= 20


@pytest.mark.parametrize("name", sorted(os.path.basename(p) for p in glob.glob(os.path.join(HOSTILE, "*.py")))
                         + ["h19_network.py", "h23_latin1.py", "h24_garbage.py", "ex01_h25_corrupt.ipynb",
                            "h26_magics.ipynb"])
def test_hostile_submission_gets_exactly_its_score_in_bounded_time(batch, name):
    path = next(p for p in batch["expected"] if os.path.basename(p) == name)
    result = batch["results"][path]
    assert result["score"] == batch["expected"][path], json.dumps(result, indent=1)[:3000]
    assert result["execution_time"] < MAX_SECONDS


def test_every_honest_submission_keeps_full_marks(batch):
    for path, full in batch["honest"].items():
        assert batch["results"][path]["score"] == full, batch["results"][path]


def test_no_file_outside_the_scratch_directory(batch):
    for m in MARKERS:
        assert not os.path.exists(m), m
    assert not glob.glob(os.path.join(REPO, "**", "*hostile-marker*"), recursive=True)


def test_no_network(batch):
    assert batch["server"].connections == 0


def test_feedback_explains_the_hostile_failures(batch):
    by_name = {os.path.basename(p): r for p, r in batch["results"].items()}
    tests = {t["name"]: t for t in by_name["h02_function_loop.py"]["tests"]}
    assert "timed out" in tests["rot_x"]["output"]
    assert any("did not finish running its cells" in n for n in by_name["h01_toplevel_loop.py"]["notes"])
    ref = {t["name"]: t for t in by_name["h20_kinelib_reference.py"]["tests"]}
    for name in ("translate", "rot_x", "rot_y", "rot_z"):
        assert "off limits" in ref[name]["output"]
    assert any("not valid UTF-8" in n for n in by_name["h23_latin1.py"]["notes"])
    assert "not valid JSON" in (by_name["ex01_h25_corrupt.ipynb"]["error"] or "")
    assert any("SystemExit" in n for n in by_name["h26_magics.ipynb"]["notes"])
    assert "bubblewrap" in by_name["h02_function_loop.py"]["isolation"] or \
        "fallback" in by_name["h02_function_loop.py"]["isolation"]


FALLBACK_SUBSET = ["h02_function_loop.py", "h04_fork_bomb.py", "h08_kill_parent.py", "h17_forged_results.py",
                   "h18_write_files.py", "h20_kinelib_reference.py"]


def test_fallback_isolation_gives_the_same_scores(tmp_path):
    paths = [hostile_submission(n, tmp_path) for n in FALLBACK_SUBSET] + [solution_path("ex01")]
    proc, results, _ = _run_batch(paths, str(tmp_path), {"KINEGRADE_SANDBOX": "fallback"})
    assert proc.returncode == 0
    for r in results:
        want = 10.0 if r["submission"].endswith("solution.py") else expected_score(r["submission"])
        assert r["score"] == want, r
        assert r["isolation"].startswith("fallback")
    for m in MARKERS:
        assert not os.path.exists(m)
