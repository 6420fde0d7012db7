"""Scoring one graded function from its case results, and the feedback that names the mistake.

Runs in the grader only, on plain data: the inputs it chose, the reference
values it computed and the values it read at the wire.
"""

from __future__ import annotations

import numpy as np

from .results import FailingCase, TestResult
from .specs.base import Outcome, Raised, Symbol, Value, short

__all__ = ["score_function", "describe_args", "match_mistake", "ignores_input"]


def match_mistake(g, failing):
    """The first known mistake that reproduces every failing case, or None."""
    with_values = [c for c in failing if c.value is not None]
    limit = getattr(g, "answer_limit", None)
    if limit and any(c.value.array is not None and c.value.array.size > limit(c.expected) for c in with_values):
        return None     # an answer judged by its size: no known mistake is that large
    if not with_values:
        return None
    for m in g.mistakes:
        ok = True
        for c in with_values:
            if m.detect is not None:
                try:   # the value came from the child: never let it crash the grader
                    hit = m.detect(c.args, c.expected, c.value)
                except Exception:  # noqa: BLE001
                    hit = False
            else:
                try:
                    wrong = m.wrong(*c.args)
                except Exception as exc:  # noqa: BLE001 - the wrong version may raise, like the student's
                    wrong = Raised(type(exc).__name__)
                try:
                    hit = g.matches(c.args, wrong, c.value)
                except Exception:  # noqa: BLE001
                    hit = False
            if not hit:
                ok = False
                break
        if ok:
            return m
    return None


def describe_args(name, args) -> str:
    """``rot_z(1.571)``, with long inputs summarised."""
    parts = []
    for a in args:
        if isinstance(a, dict):
            parts.append(f"{{{len(a)} entries}}" if len(a) > 3 or any(
                hasattr(v, "shape") for v in a.values()) else repr(a))
        elif isinstance(a, str):
            parts.append(repr(a))
        elif isinstance(a, Symbol):
            parts.append(a.name)
        else:
            parts.append(short(a, limit=90))
    return f"{name}({', '.join(parts)})"


def _judge(g, c) -> Outcome:
    """The outcome of one case: no answer, an answer too large to compare, or the spec's comparison."""
    if c.value is None:
        return Outcome(False, c.reason or "no answer")
    if c.value.array is not None and c.value.array.size > g.answer_limit(c.expected):
        # judged by its size first: a legal-looking answer of thousands of branches
        # would cost the grader many times an honest one's work to compare
        return Outcome(False, f"an answer of {c.value.array.size} numbers, far more than this task "
                              f"needs (at most {g.answer_limit(c.expected)})")
    try:
        return g.compare(c.args, c.expected, c.value)
    except Exception as exc:  # noqa: BLE001 - never let a comparison crash the grader
        return Outcome(False, f"could not compare the value ({type(exc).__name__})")


def _answer_key(value):
    """What an answer is, for telling whether two answers are the same one (rounded numbers)."""
    if isinstance(value, Raised):
        return ("raises", value.name)
    if isinstance(value, Value):   # an answer read at the wire (an expected value is plain data)
        if value.error:
            return ("raises", value.error[0])
        if value.is_none or value.unreadable or value.array is None:
            return ("none" if value.is_none else "unreadable",)
        value = value.array
    try:
        arr = np.round(np.asarray(value, dtype=float), 6) + 0.0
    except (TypeError, ValueError):
        return ("other", repr(value))
    return ("numbers", arr.shape, arr.tobytes())


def ignores_input(case_results) -> bool:
    """True when every answer is the same one while the expected answers differ.

    A function that returns one fixed value (``[]``, zero, a raise) whatever it is
    given must not collect the points of the cases where that value happens to
    be right.
    """
    answered = [c for c in case_results if c.value is not None]
    if len(answered) < 2:
        return False
    if len({_answer_key(c.value) for c in answered}) != 1:
        return False
    return len({_answer_key(c.expected) for c in answered}) > 1


def _no_credit_lines(g, used_own) -> list:
    """The off-limits kinelib functions it called (``used_own``, as recorded while it ran), by name.

    "kinelib's version of this very function" is said only of ``g.compare_with``,
    when that is the one called; any other is named as off limits in this exercise.
    """
    if not used_own:
        return []
    if g.compare_with and used_own == [g.compare_with]:
        return [f"no credit: your {g.name} calls {g.compare_with}, kinelib's version of this very "
                f"function, which is off limits here; write it yourself"]
    return [f"no credit: your {g.name} calls {', '.join(used_own)} from kinelib, which is off "
            f"limits in this exercise; write that part yourself"]


def shown_call(dotted: str) -> str:
    """``numpy.linalg.inv`` as ``np.linalg.inv``, ``sympy...MatrixBase.inv`` as ``Matrix.inv``."""
    if ".MatrixBase." in dotted:
        return "Matrix." + dotted.rpartition(".")[2]
    return "np." + dotted[len("numpy."):] if dotted.startswith("numpy.") else dotted


def _ruled_out_lines(g, ruled_out) -> list:
    """Calls the task rules out, seen while the function ran (``Graded.forbidden_calls``)."""
    if not ruled_out:
        return []
    why = "; ".join(dict.fromkeys(g.forbidden_calls[u] for u in ruled_out))
    return [f"no credit: your {g.name} calls {', '.join(shown_call(u) for u in ruled_out)} while it runs, "
            f"which this part rules out ({why})"]


def _expected(g, c) -> str:
    """What the feedback says was expected (the spec's own words where it judges by a property)."""
    describe = getattr(g, "describe_expected", None)
    return describe(c.args, c.expected) if describe is not None else short(c.expected)


def _case_lines(g, cases, max_shown: int):
    """The feedback on ``cases`` (judged): what fails, on which inputs, and the known mistake.

    Returns
    -------
    lines : list of str
    mistake : specs.base.Mistake or None
        The known mistake that reproduces every failing case of ``cases``.
    """
    failing = [c for c in cases if not c.outcome.ok]
    passed = len(cases) - len(failing)
    if not failing:
        return [], None
    reasons = {c.outcome.detail for c in failing if c.value is None}
    stubbed = [c for c in failing if c.value is not None and c.value.error and c.value.error[0] == "NotImplementedError"]
    if not passed and len(stubbed) == len(failing):
        return ["not implemented yet (it raises NotImplementedError)"], None
    if not passed and len(reasons) == 1 and all(c.value is None for c in failing):
        # one cause for every case (not defined, a crash while loading): say it once
        c = failing[0]
        return [f"no case got an answer: {reasons.pop()}",
                f"- for example: {describe_args(g.name, c.args)}, expected {_expected(g, c)}"], None
    lines = []
    m = match_mistake(g, failing)
    if m is not None:
        lines.append(f"known mistake: {m.hint}")
    for c in failing[:max_shown]:
        lines.append(f"- input: {describe_args(g.name, c.args)}")
        ctx = g.context(c.args) if g.context is not None else ""
        if ctx:
            lines.append("  " + ctx.rstrip("\n"))
        lines.append(f"  expected: {_expected(g, c)}")
        lines.append(f"  received: {c.value.describe() if c.value is not None else c.outcome.detail}")
        if c.value is not None and c.outcome.detail:
            lines.append(f"  ({c.outcome.detail})")
    if len(failing) > max_shown:
        lines.append(f"- ... and {len(failing) - max_shown} more failing case(s)")
    return lines, m


def _feedback(g, cases, kind: str, no_credit: list, max_shown: int):
    """``(text, mistake)``: a count line (``kind`` is "", "public " or "hidden "), then what fails."""
    passed = sum(c.outcome.ok for c in cases)
    head = f"{passed}/{len(cases)} {kind}cases passed" if cases or not kind else f"no {kind}cases"
    lines, mistake = _case_lines(g, cases, max_shown)
    return "\n".join([head, *no_credit, *lines]), mistake


def score_function(g, case_results, public_count: int, max_shown: int = 3) -> TestResult:
    """Score one function from its case results and write its feedback.

    Parameters
    ----------
    g : specs.base.Graded
    case_results : list of CaseResult
        The public cases first (``public_count`` of them), then the hidden ones.
    public_count : int
    max_shown : int
        How many failing inputs each feedback text shows.

    Returns
    -------
    TestResult
        Its ``output`` is the feedback on every case; ``public_output`` and
        ``hidden_output`` are the feedback on the public cases alone (it
        never shows a hidden input) and on the hidden cases alone.
    """
    for c in case_results:
        c.outcome = _judge(g, c)
    own = set(g.off_limits)
    used_own = sorted({u for c in case_results for u in c.used if u in own})
    ruled_out = sorted({u for c in case_results for u in c.used if u in g.forbidden_calls})
    passed = sum(c.outcome.ok for c in case_results)
    total = len(case_results)
    constant = 0 < passed < total and ignores_input(case_results)
    score = 0.0 if used_own or ruled_out or constant or not total else round(g.points * passed / total, 2)
    no_credit = _no_credit_lines(g, used_own) + _ruled_out_lines(g, ruled_out)
    if constant:
        no_credit.append(f"no credit: your {g.name} gives the same answer whatever its input, so the "
                         f"cases where that answer happens to be right do not count")
    output, mistake = _feedback(g, case_results, "", no_credit, max_shown)
    public, hidden = case_results[:public_count], case_results[public_count:]
    failing = [c for c in case_results if not c.outcome.ok]
    return TestResult(name=g.name, score=score, max_score=float(g.points), passed=passed, total=total,
                      output=output, mistake=mistake.name if mistake else None, off_limits=used_own,
                      public=public_count, failing=_failing_cases(failing[:max_shown]),
                      public_passed=sum(c.outcome.ok for c in public),
                      public_output=_feedback(g, public, "public ", no_credit, max_shown)[0],
                      hidden_output=_feedback(g, hidden, "hidden ", no_credit, max_shown)[0])


def _failing_cases(cases) -> list:
    """The failing cases as plain data (:class:`FailingCase`) for ``--html``; one that cannot be is left out."""
    out = []
    for c in cases:
        try:
            out.append(FailingCase.of(c.args, c.expected, c.value))
        except Exception:  # noqa: BLE001 - a picture is a courtesy, never a reason to fail
            continue
    return out
