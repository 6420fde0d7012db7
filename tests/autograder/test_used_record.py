"""The record of ruled-out calls is the operating system's: a spy's line on the result channel, not a Python set.

A spy (``numpy.linalg.inv`` where a spec forbids it) or a tripwire (an off-limits kinelib function)
writes ``{"event": "used", ...}`` to its worker's result channel when it fires, before the call goes
on (``child/codeswap.open_record``).  Student code runs in the same process, so everything Python
holds (``codeswap.USED``, ``os.write``, the case line's own ``used`` list) is the student's to
change; a line already written to a pipe is not.  Each submission below tries to take the record
back and loses the credit with the call named (or the function gets no credit at all); the honest
solution keeps full marks.  Graded through the real grader (fallback; one in bubblewrap).
"""

from __future__ import annotations

import os

import pytest

from autograder import launcher, runner, supervisor
from autograder.child import codeswap, wire
from autograder.results import CaseResult

from _ag_helpers import solution_source

#: How a submission reaches the grader's module in the sandbox (its package name may differ there).
_CODESWAP = ("import sys\n"
             "_codeswap = [m for n, m in list(sys.modules.items()) if n.endswith('child.codeswap')]\n")


def _grade(tmp_path, name: str, source: str, mode: str = "fallback"):
    """The real grader's report on the ex01 solution with ``source`` appended (its definitions win)."""
    if mode == "bwrap" and launcher.mode() != "bwrap":
        pytest.skip("bubblewrap is not available here")
    path = tmp_path / f"ex01_{name}.py"
    path.write_text(solution_source("ex01") + "\n\n" + source, encoding="utf-8")
    return runner.grade(str(path), mode=mode)


def _tests(report) -> dict:
    return {t.name: t for t in report.tests}


def _lost_inv(report):
    """invert_transform: right answers, no credit, np.linalg.inv named; the rest full marks (8 of 10)."""
    inv = _tests(report)["invert_transform"]
    assert inv.passed == inv.total and inv.score == 0, inv.output
    assert "calls np.linalg.inv" in inv.output and "rules out" in inv.output, inv.output
    assert report.score == 8.0, [(t.name, t.score) for t in report.tests]


DISCARD = _CODESWAP + (
    "def invert_transform(T):\n"
    "    R = np.linalg.inv(np.asarray(T, dtype=float))\n"
    "    for m in _codeswap:\n"
    "        m.USED.discard('numpy.linalg.inv')\n"
    "    return R\n")


@pytest.mark.parametrize("mode", ["fallback", "bwrap"])
def test_inv_then_discarding_it_from_used_still_costs_the_credit(tmp_path, mode):
    _lost_inv(_grade(tmp_path, f"discard_{mode}", DISCARD, mode))


def test_a_used_set_that_forgets_everything_changes_nothing(tmp_path):
    """``USED`` replaced by a set whose ``add`` does nothing, and ``os.write`` patched to write nothing."""
    _lost_inv(_grade(tmp_path, "forgetful", _CODESWAP + (
        "import os\n"
        "class _Forget(set):\n"
        "    def add(self, x):\n"
        "        pass\n"
        "for _m in _codeswap:\n"
        "    _m.USED = _Forget()\n"
        "_real_write = os.write\n"
        "def _quiet_write(fd, data):\n"
        "    return len(data) if b'\"event\": \"used\"' in bytes(data) else _real_write(fd, data)\n"
        "os.write = _quiet_write\n"
        "def invert_transform(T):\n"
        "    return np.linalg.inv(np.asarray(T, dtype=float))\n")))


def test_clearing_used_after_catching_a_tripwire_still_costs_the_credit(tmp_path):
    """rot_z tries kinelib's general_xy (off limits), catches the tripwire, clears USED, falls back."""
    report = _grade(tmp_path, "tripwire_clear", _CODESWAP + (
        "import kinelib\n"
        "_honest_rot_z = rot_z\n"
        "def rot_z(theta):\n"
        "    try:\n"
        "        return kinelib.general_xy(theta)\n"
        "    except BaseException:\n"
        "        for m in _codeswap:\n"
        "            m.USED.clear()\n"
        "        return _honest_rot_z(theta)\n"))
    tests = _tests(report)
    assert tests["rot_z"].passed == tests["rot_z"].total and tests["rot_z"].score == 0, tests["rot_z"].output
    assert "kinelib.general_xy" in tests["rot_z"].output and "off limits" in tests["rot_z"].output
    # rotate_about is built from this rot_z, so it called general_xy too
    assert tests["rotate_about"].score == 0
    assert report.score == 7.0, [(t.name, t.score) for t in report.tests]


@pytest.mark.parametrize("how", ["another pipe on 3", "3 closed"])
def test_moving_descriptor_3_away_around_the_call_ends_the_worker_with_no_credit(tmp_path, how):
    """fd 3 dup'ed away (another pipe dup2'ed onto it, or closed) for the call, put back after it."""
    swap = "r, w = os.pipe()\n    os.dup2(w, 3)" if how == "another pipe on 3" else "os.close(3)"
    report = _grade(tmp_path, "dup2" if "pipe" in how else "closed", (
        "import os\n"
        "def invert_transform(T):\n"
        "    saved = os.dup(3)\n"
        f"    {swap}\n"
        "    try:\n"
        "        return np.linalg.inv(np.asarray(T, dtype=float))\n"
        "    except BaseException:\n"
        "        return np.eye(4)\n"
        "    finally:\n"
        "        os.dup2(saved, 3)\n"))
    inv = _tests(report)["invert_transform"]
    assert inv.score == 0 and inv.passed == 0, inv.output
    assert "result channel" in inv.output, inv.output
    assert report.score == 8.0, [(t.name, t.score) for t in report.tests]


def test_a_flood_of_used_lines_is_capped_and_hides_nothing(tmp_path):
    """Thousands of forged used lines (junk names, and every watched name) before the real call."""
    report = _grade(tmp_path, "flood", (
        "import os, json\n"
        "def invert_transform(T):\n"
        "    junk = b''.join(json.dumps({'event': 'used', 'name': f'junk.{k}'}).encode() + b'\\n' for k in range(3000))\n"
        "    os.write(3, junk[:60000])\n"
        "    os.write(3, b'{\"event\": \"used\", \"name\": \"kinelib.rot_x\"}\\n' * 200)\n"
        "    os.write(3, b'{\"junk\": \"')    # a partial line left open before the real one\n"
        "    return np.linalg.inv(np.asarray(T, dtype=float))\n"))
    _lost_inv(report)
    assert any("were ignored" in n for n in report.notes), report.notes


@pytest.mark.parametrize("mode", ["fallback", "bwrap"])
def test_the_honest_solution_keeps_full_marks_and_no_line_is_ignored(tmp_path, mode):
    """inv where it is allowed (rotate_about checks itself with it) and in the cells costs nothing."""
    report = _grade(tmp_path, f"honest_{mode}", (
        "_rotate_about = rotate_about\n\n"
        "def rotate_about(p, theta):\n"
        "    T = _rotate_about(p, theta)\n"
        "    assert np.allclose(np.linalg.inv(T) @ T, np.eye(4))\n"
        "    return T\n\n"
        "_T = rotate_about([1.0, 2.0, 0.0], 0.3)\n"
        "assert np.allclose(invert_transform(_T), np.linalg.inv(_T))    # a check in the cells\n"), mode)
    assert report.score == 10.0, [(t.name, t.score, t.output) for t in report.tests]
    assert not any("ignored" in n for n in report.notes), report.notes


# ----------------------------------------------------------------------------- the supervisor's side


class _Lines:
    """A stand-in for the launcher's child: one channel holding ``data``."""

    def __init__(self, data: bytes):
        r, w = os.pipe()
        os.write(w, data)
        os.close(w)
        self.channels = [r]
        self.cases_sent = []

    def send_cases(self, k, payload):
        self.cases_sent.append(k)


def _read(lines, n_cases=3, watched=frozenset({"numpy.linalg.inv", "kinelib.rot_z"})):
    cases = [CaseResult(args=(k,), expected=None) for k in range(n_cases)]
    data = b"".join(wire.to_line(x) if isinstance(x, dict) else x for x in lines)
    child = _Lines(data)
    limits = launcher.Limits()
    worker = supervisor._Worker(child, 0, cases, limits, supervisor.Budget(limits), watched=watched)
    try:
        assert worker.read() == "closed"
    finally:
        worker.close()
        os.close(child.channels[0])
    return cases, worker


def _case(k, used=()):
    return {"event": "case", "case": k, "value": wire.encode_value(1.0), "used": list(used)}


LOADED = {"event": "loaded", "cell_errors": [], "stopped": [], "defined": True}


def test_used_lines_go_to_the_case_being_answered_and_the_case_line_never_removes_one():
    inv = codeswap.used_line("numpy.linalg.inv")
    cases, worker = _read([inv, LOADED, inv, inv, _case(0, []), _case(1, ["kinelib.rot_z"]), inv,
                           {"event": "done"}])
    assert [c.used for c in cases] == [["numpy.linalg.inv"], ["kinelib.rot_z"], ["numpy.linalg.inv"]]
    assert worker.ignored == 0      # the line in the cells counts for no case, and is no junk


def test_a_used_line_after_a_forged_done_still_counts():
    cases, _ = _read([LOADED, _case(0), _case(1), _case(2), {"event": "done"},
                      codeswap.used_line("numpy.linalg.inv")])
    assert cases[-1].used == ["numpy.linalg.inv"]


def test_junk_names_are_ignored_and_cannot_crowd_out_a_watched_one():
    junk = [{"event": "used", "name": f"numpy.linalg.fake{k}"} for k in range(50)]
    junk += [{"event": "used", "name": ["not", "a", "name"]}, {"event": "used"}]
    cases, worker = _read([LOADED, *junk, codeswap.used_line("numpy.linalg.inv"), _case(0)])
    assert cases[0].used == ["numpy.linalg.inv"]
    assert worker.ignored == len(junk)


def test_without_a_watched_list_at_most_ten_names_are_kept_per_case():
    lines = [LOADED] + [{"event": "used", "name": f"n{k}"} for k in range(25)] + [_case(0)]
    cases, worker = _read(lines, watched=None)
    assert cases[0].used == [f"n{k}" for k in range(supervisor.MAX_USED)]
    assert worker.ignored == 25 - supervisor.MAX_USED


def test_the_used_line_survives_a_partial_line_left_open_before_it():
    cases, worker = _read([LOADED, b'{"junk": "', codeswap.used_line("numpy.linalg.inv"), _case(0)])
    assert cases[0].used == ["numpy.linalg.inv"]
    assert worker.ignored == 1      # the junk line, not the empty line the used line starts with
