"""Grading one submission: choose inputs, run the child, compare, score.

The trust boundary
------------------
This module is the *grader* (trusted).  It reads the student's file only as
data (``submission.py``), picks the inputs (``Spec.cases``), runs the
sandboxed child (``supervisor.py`` over ``launcher.py``) and reads back plain
values (``child/wire.py``).  The reference values, the comparisons
(``scoring.py``), the rules read from the source (``source_rules.py``), the
scores and every file written come from the grader alone.

The same scoring on live functions in the caller's own process (the
notebook's ``check()``, no sandbox) is ``selfcheck.grade_in_process``.
"""

from __future__ import annotations

import hashlib
import time

from . import launcher, submission, supervisor
from .child import wire
from .results import CaseResult, Report, TestResult
from .scoring import score_function
# re-exported for the callers in tests/exercises that still take it from here; its home is selfcheck
from .source_rules import point_at_failing_helpers

__all__ = ["grade", "not_graded", "Report", "TestResult", "CaseResult"]


def _spec(exercise):
    from . import specs

    return specs.load(exercise)


def grade(path: str, exercise: str | None = None, seed: int = 0, limits: launcher.Limits | None = None,
          mode: str | None = None, sub: submission.Submission | None = None) -> Report:
    """Grade one submission file; never raises for anything the submission does.

    Parameters
    ----------
    path : str
        A ``.ipynb`` or ``.py`` file.
    exercise : str, optional
        ``"ex01"`` ...; by default the file name's (``ex01_*.py``), else the
        notebook's metadata (see ``submission.choose_exercise``).
    seed : int
        Seeds the hidden cases.
    limits : launcher.Limits, optional
    mode : {"bwrap", "fallback"}, optional
        The isolation; by default the best available.
    sub : submission.Submission, optional
        The file already read (the command reads it once).

    Raises
    ------
    KeyError
        When the exercise is unknown (a usage error, not the student's).
    """
    t0 = time.monotonic()
    limits = limits or launcher.Limits()
    sub = sub or submission.read(path, limits, mode)
    exercise, claim_notes = submission.choose_exercise(sub, exercise)
    mode = mode or launcher.mode()
    report = Report(path=path, exercise=exercise, seed=seed, sha256=hashlib.sha256(sub.data).hexdigest())
    report.notes.extend(sub.notes)
    report.notes.extend(claim_notes)
    if exercise is None:
        report.error = sub.error or ("which exercise? name the file exNN_....py / .ipynb or pass --exercise")
        report.notes.append(report.error)
        report.isolation = launcher.describe(mode)
        report.execution_time = time.monotonic() - t0
        return report
    spec = _spec(exercise)
    report.max_score, report.spec_version = spec.max_score, spec.version
    cases = spec.cases(seed)
    results = {g.name: [CaseResult(args=tuple(a), expected=g.expected_value(a)) for a in cases[g.name]]
               for g in spec.functions}
    walls = None
    if sub.error:
        report.error = sub.error
        report.notes.append(sub.error)
        report.grader_trouble = sub.trouble
        for name in results:
            supervisor.fail_missing(results[name], f"not graded: {sub.error}")
    else:
        try:
            info = supervisor.run(spec, sub, cases, limits, mode, results)
            report.stdout = wire.clean_text(info.stdout)
            report.notes.extend(info.notes)
            report.grader_trouble = info.trouble
            walls = info.walls
        except Exception as exc:  # noqa: BLE001 - a last line of defence: one submission never stops a batch
            why = f"the grader could not read the submission's answers ({type(exc).__name__})"
            report.notes.append(why)
            report.grader_trouble = True
            for name in results:
                supervisor.fail_missing(results[name], why)
    report.isolation = launcher.describe(mode, walls)
    report.weak_isolation = launcher.is_weak(mode, walls)
    for g in spec.functions:
        try:
            report.tests.append(score_function(g, results[g.name], len(g.public)))
        except Exception as exc:  # noqa: BLE001 - the values came from the child: never crash on them
            report.grader_trouble = True
            report.tests.append(TestResult(
                name=g.name, score=0.0, max_score=float(g.points), passed=0, total=len(results[g.name]),
                output=f"the grader could not score this function ({type(exc).__name__})", public=len(g.public)))
    try:
        point_at_failing_helpers(report.tests, sub.cells, sub.calls)   # read in the sandboxed reader
    except Exception:  # noqa: BLE001 - a hint is not worth a crash
        pass
    report.score = round(sum(t.score for t in report.tests), 2)
    report.execution_time = time.monotonic() - t0
    return report


def not_graded(spec, why: str, seed: int = 0) -> list:
    """The tests of a file that was not graded: each graded function, score 0, ``why`` as its feedback.

    Each test keeps the function's case counts (public and all), so that
    reports which share its points between public and hidden cases
    (Gradescope's) share them as for a graded file.

    Parameters
    ----------
    spec : specs.base.Spec
    why : str
        One line, e.g. ``"not graded: the upload is empty; ..."``.
    seed : int
        The seed the file would have been graded with (it fixes the number of hidden cases).
    """
    cases = spec.cases(seed)
    return [TestResult(name=g.name, score=0.0, max_score=float(g.points), passed=0, total=len(cases[g.name]),
                       output=why, public=len(g.public))
            for g in spec.functions]
