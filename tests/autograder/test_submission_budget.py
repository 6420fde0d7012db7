"""A submission's total budget (``Limits.submission_*``): cells that take long cost it once, not once per function.

Every graded function's worker runs the cells again (``child/harness.py``), so
four cells that each sleep 25 s cost ex01's seven workers 700 s and
Gradescope's 10-minute limit passes with no results.json.  The budget ends
the submission instead: what is graded by then keeps its score, the rest is
"not graded" with the reason.  Truth here: the budget's arithmetic with a made
clock, and real grades whose budgets cannot hold every worker (the cells'
CPU alone is more than the budget), never a wall-clock assertion.
"""

from __future__ import annotations

import os

import pytest

from autograder import launcher, runner, specs
from autograder.supervisor import Budget

from _ag_helpers import solution_source

EXERCISE = "ex01"


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


# ----------------------------------------------------------------------------- the arithmetic


def test_budget_is_spent_by_wall_clock_or_cpu_whichever_comes_first():
    clock = Clock()
    budget = Budget(launcher.Limits(submission_seconds=30, submission_cpu_seconds=10), clock=clock)
    assert not budget.spent()
    clock.now += 29.9
    assert not budget.spent()
    clock.now += 0.1
    assert budget.spent()

    budget = Budget(launcher.Limits(submission_seconds=30, submission_cpu_seconds=10), clock=Clock())
    budget.spend_cpu(6)
    assert not budget.spent() and budget.cpu_left == pytest.approx(4)
    budget.spend_cpu(-3)                      # a nonsense report never gives time back
    assert budget.cpu_left == pytest.approx(4)
    budget.spend_cpu(4)
    assert budget.spent()


def test_no_read_deadline_reaches_past_the_submission_end():
    clock = Clock()
    budget = Budget(launcher.Limits(submission_seconds=30), clock=clock)
    assert budget.deadline(clock.now + 5) == clock.now + 5
    assert budget.deadline(clock.now + 500) == clock.now + 30


def test_the_default_budget_ends_well_inside_gradescopes_ten_minutes():
    lim = launcher.Limits()
    assert lim.submission_seconds <= 600 / 2
    assert lim.submission_cpu_seconds <= lim.submission_seconds
    # one worker's own caps still fit: the budget cuts only submissions that repeat long cells
    assert lim.cpu_seconds < lim.submission_cpu_seconds


# ----------------------------------------------------------------------------- real grades


def _spinning_cells(n: int, seconds: float) -> str:
    """``n`` top-level statements (each a unit of its own in a .py file) that each burn ``seconds`` of CPU."""
    spin = f"_t0 = time.process_time()\nwhile time.process_time() - _t0 < {seconds}:\n    pass\n"
    return "import time\n" + spin * n


def _write(tmp_path, text: str) -> str:
    path = os.path.join(str(tmp_path), f"{EXERCISE}_budget.py")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def _by_function(report):
    return {t.name: t for t in report.tests}


@pytest.mark.parametrize("mode", ["fallback", "bwrap"])
def test_cells_that_burn_the_cpu_budget_leave_the_rest_not_graded(tmp_path, mode):
    if mode == "bwrap" and not launcher.bwrap_available():
        pytest.skip("bubblewrap is not usable here")
    # each worker burns 4 x 0.5 s in the cells: the first fits in 3 s, the second cannot
    path = _write(tmp_path, solution_source(EXERCISE) + "\n\n" + _spinning_cells(4, 0.5))
    limits = launcher.Limits(load_seconds=3, submission_cpu_seconds=3)
    report = runner.grade(path, exercise=EXERCISE, limits=limits, mode=mode)
    spec = specs.load(EXERCISE)
    tests = _by_function(report)
    first = spec.functions[0].name
    assert tests[first].score == tests[first].max_score, tests[first].output
    for g in spec.functions[1:]:
        assert tests[g.name].score == 0, (g.name, tests[g.name].output)
        assert "time budget" in tests[g.name].output, tests[g.name].output
    assert any("time budget ran out" in n for n in report.notes), report.notes
    assert report.score < report.max_score


def test_a_submission_within_its_budget_is_graded_in_full(tmp_path):
    path = _write(tmp_path, solution_source(EXERCISE) + "\n\n" + _spinning_cells(1, 0.05))
    report = runner.grade(path, exercise=EXERCISE, limits=launcher.Limits(submission_cpu_seconds=60),
                          mode="fallback")
    assert report.score == report.max_score
    assert not any("time budget" in n for n in report.notes)


def test_cells_that_idle_end_at_the_wall_clock_budget(tmp_path):
    # every worker idles 4 x 1 s in its cells (no CPU): seven workers would take 28 s; the budget is 6 s
    cells = "import time\n" + "time.sleep(1.0)\n" * 4
    path = _write(tmp_path, solution_source(EXERCISE) + "\n\n" + cells)
    limits = launcher.Limits(load_seconds=2, submission_seconds=6)
    report = runner.grade(path, exercise=EXERCISE, limits=limits, mode="fallback")
    tests = _by_function(report)
    not_graded = [n for n, t in tests.items() if "time budget" in t.output]
    assert not_graded, "seven workers of 4 s each cannot fit in 6 s"
    for name, t in tests.items():    # nothing is half-judged: graded in full, or not graded with the reason
        assert t.score == t.max_score or name in not_graded, (name, t.output)
    assert any("time budget ran out" in n for n in report.notes), report.notes
