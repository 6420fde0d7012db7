"""Grading one submission: choose inputs, run the child, compare, score.

The trust boundary
------------------
This module is the *grader* (trusted).  It reads the student's file only as
data (``submission.py``), picks the inputs (``Spec.cases``), runs the
sandboxed child (``supervisor.py`` over ``launcher.py``) and reads back plain
values (``child/wire.py``).  The reference values, the comparisons
(``scoring.py``), the rules read from the source (``source_rules.py``), the
scores and every file written come from the grader alone.

``grade_in_process`` is the same scoring on live functions in the caller's
own process: the notebook's ``check()`` (a help for honest students, not a
sandbox).
"""

from __future__ import annotations

import hashlib
import time

from . import launcher, submission, supervisor
from .child import wire
from .child.codeswap import forwarding_code, python_function
from .results import CaseResult, Report, TestResult
from .scoring import score_function
from .source_rules import point_at_failing_helpers

__all__ = ["grade", "grade_in_process", "not_graded", "Report", "TestResult", "CaseResult"]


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
    sub = sub or submission.read(path)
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
        point_at_failing_helpers(report.tests, sub.cells)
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


def grade_in_process(spec, functions: dict, public_only: bool = True, seed: int = 0) -> dict:
    """Grade live function objects in this process (the notebook's ``check()``; no sandbox).

    Parameters
    ----------
    spec : specs.base.Spec
    functions : dict
        ``{graded name: callable}``; other graded functions are skipped.

    Returns
    -------
    dict
        ``{name: TestResult, or None when it raised NotImplementedError}``.
    """
    cases = spec.cases(seed, public_only=public_only)
    out = {}
    for g in spec.functions:
        if g.name not in functions:
            continue
        fn = functions[g.name]
        results = []
        for a in cases[g.name]:
            c = CaseResult(args=tuple(a), expected=g.expected_value(a))
            try:
                with _InProcessTripwires({g.reference, *g.off_limits, *g.forbidden_calls}) as used:
                    value = fn(*wire.decode(wire.encode(list(a))))
                    if g.points_at is not None:  # symbolic answers are judged at numeric points
                        value = wire.evaluate_symbolic(value, g.points_at(a))
                c.used = sorted(used)
                c.value = wire.read_value(wire.parse_line(wire.to_line(wire.encode_value(value))))
            except NotImplementedError:
                out[g.name] = None
                break
            except Exception as exc:  # noqa: BLE001 - the student's error is feedback
                c.value = wire.read_value(wire.error_value(exc))
            results.append(c)
        else:
            out[g.name] = score_function(g, results, len(g.public))
    return out


class _InProcessTripwires:
    """While active, calls of the given kinelib functions are recorded (the real code still runs).

    The notebook self-check is the student's own kernel, so this is a
    courtesy warning, not a defence: the grader's sandbox is the defence.
    """

    def __init__(self, dotted_names):
        self.names = dotted_names
        self.used: set = set()
        self.saved = []

    def __enter__(self):
        for dotted in self.names:
            fn = python_function(dotted)
            if fn is None:
                continue
            original = type(fn)(fn.__code__, fn.__globals__, fn.__name__, fn.__defaults__, fn.__closure__)
            original.__kwdefaults__ = fn.__kwdefaults__
            used = self.used

            def spy(*args, _original=original, _name=dotted, **kwargs):
                used.add(_name)
                return _original(*args, **kwargs)
            self.saved.append((fn, fn.__code__))
            try:
                global_name = f"__kinegrade_spy_{fn.__name__}__"
                fn.__globals__[global_name] = spy
                fn.__code__ = forwarding_code(f"{global_name}(*args, **kwargs)", len(fn.__code__.co_freevars),
                                              "<kinegrade spy>")
            except ValueError:
                self.saved.pop()
        return self.used

    def __exit__(self, *exc):
        for fn, code in self.saved:
            fn.__code__ = code
        return False
