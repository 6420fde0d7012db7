"""Scoring one graded function from its case results, and the feedback that names the mistake.

Runs in the grader only, on plain data: the inputs it chose, the reference
values it computed and the values it read at the wire.
"""

from __future__ import annotations

import math

import numpy as np

from .results import FailingCase, TestResult
from .specs.base import Mistake, Outcome, Raised, Symbol, Value, short

__all__ = ["score_function", "describe_args", "exact_number", "match_mistake", "match_mistakes", "ignores_input",
           "ARGUMENT_CHANGED", "MAX_MISTAKES"]

#: The name of the one mistake every graded function can make: it changed an argument it was given.
ARGUMENT_CHANGED = "argument changed in place"
#: The most mistakes named for one function when no single one explains every failing case.
MAX_MISTAKES = 3


def _reproduces(g, m, c, cache=None) -> bool:
    """True when mistake ``m`` reproduces what case ``c`` received (its detect, else its wrong version)."""
    key = (id(m), id(c))
    if cache is not None and key in cache:
        return cache[key]
    if m.detect is not None:
        try:   # the value came from the child: never let it crash the grader
            hit = bool(m.detect(c.args, c.expected, c.value))
        except Exception:  # noqa: BLE001
            hit = False
    else:
        try:
            wrong = m.wrong(*c.args)
        except Exception as exc:  # noqa: BLE001 - the wrong version may raise, like the student's
            wrong = Raised(type(exc).__name__)
        try:
            hit = bool(g.matches(c.args, wrong, c.value))
        except Exception:  # noqa: BLE001
            hit = False
    if cache is not None:
        cache[key] = hit
    return hit


def _answered(g, failing):
    """The failing cases with a value, or None when one is judged by its size (no known mistake is that large)."""
    with_values = [c for c in failing if c.value is not None]
    limit = getattr(g, "answer_limit", None)
    if limit and any(c.value.array is not None and c.value.array.size > limit(c.expected) for c in with_values):
        return None
    return with_values


def match_mistake(g, failing, cache=None):
    """The first known mistake that reproduces every failing case, or None."""
    with_values = _answered(g, failing)
    if not with_values:
        return None
    for m in g.mistakes:
        if all(_reproduces(g, m, c, cache) for c in with_values):
            return m
    return None


def _cover(g, failing, cache=None) -> list:
    """``[(mistake, cases it reproduces), ...]``: a few known mistakes that together explain every failing case.

    Greedy: the mistake that reproduces the most cases not yet explained (the
    spec's order breaks ties), until every case is; at least two and at most
    :data:`MAX_MISTAKES`, each reproducing every case it is credited with.
    ``[]`` when no such set exists.
    """
    with_values = _answered(g, failing)
    if not with_values or len(with_values) < 2:
        return []
    hits = [(m, [c for c in with_values if _reproduces(g, m, c, cache)]) for m in g.mistakes]
    left, chosen = list(with_values), []
    while left and len(chosen) < MAX_MISTAKES:
        left_ids = {id(c) for c in left}
        m, cases = max(hits, key=lambda h: sum(id(c) in left_ids for c in h[1]), default=(None, []))
        if not any(id(c) in left_ids for c in cases):
            break
        chosen.append((m, cases))
        done = {id(c) for c in cases}
        left = [c for c in left if id(c) not in done]
    return chosen if not left and len(chosen) >= 2 else []


def _value_mistakes(g, failing, cache=None) -> list:
    """``[(mistake, cases)]``: the one known mistake that explains every case of ``failing``, else a cover."""
    m = match_mistake(g, failing, cache)
    if m is not None:
        return [(m, [c for c in failing if c.value is not None])]
    return _cover(g, failing, cache)


def parameter_names(g) -> list:
    """The names of ``g``'s positional parameters (its reference's signature), or ``[]`` when unknown."""
    import inspect

    from .specs.base import resolve

    try:
        fn = g.expected or resolve(g.compare_with)
        params = inspect.signature(fn).parameters.values()
    except Exception:  # noqa: BLE001 - a name is a courtesy
        return []
    names = []
    for p in params:
        if p.kind not in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD):
            break
        names.append(p.name)
    return names


def _ordinal(k: int) -> str:
    return {1: "1st", 2: "2nd", 3: "3rd"}.get(k, f"{k}th")


def _argument_name(names, k: int) -> str:
    """``T`` for a parameter whose name is known, else ``its 2nd argument``."""
    return f"`{names[k]}`" if k < len(names) else f"its {_ordinal(k + 1)} argument"


def _copy_advice(name: str, arg) -> str:
    """How to work on a copy of ``arg`` (called ``name``)."""
    plain = name.strip("`") if name.startswith("`") else "x"
    if isinstance(arg, dict):
        return (f"work on a copy: build a new dict rather than writing into the caller's "
                f"(`{plain} = {{k: np.array(v, dtype=float) for k, v in {plain}.items()}}` first)")
    if isinstance(arg, (list, tuple)):
        return f"copy it first (`{plain} = copy.deepcopy({plain})`, or build a new list)"
    return (f"copy it first: `{plain} = np.array({plain}, dtype=float)` makes a new array "
            f"(`np.asarray` does not: it returns the caller's own array)")


def changed_text(g, c) -> str:
    """The outcome detail of a case whose call changed its arguments: ``it changed `T` in place``."""
    names = parameter_names(g)
    shown = [_argument_name(names, k) for k in c.changed]
    return f"it changed {' and '.join(shown)} in place"


def changed_mistake(g, changed) -> Mistake:
    """The generic mistake :data:`ARGUMENT_CHANGED` for the cases ``changed`` (each changed an argument)."""
    names = parameter_names(g)
    positions = sorted({k for c in changed for k in c.changed})
    shown = [_argument_name(names, k) for k in positions]
    first = positions[0]
    arg = next(c.args[first] for c in changed if first in c.changed)
    hint = (f"your {g.name} changes {' and '.join(shown)} in place, which the caller still uses "
            f"(a function must leave its arguments as it found them): {_copy_advice(shown[0], arg)}")
    return Mistake(ARGUMENT_CHANGED, hint, wrong=None)


def match_mistakes(g, failing, cache=None) -> list:
    """``[(mistake, cases it explains), ...]``: every known mistake named for ``failing``, first the main one.

    The first mistake that reproduces every failing value when there is one
    (:func:`match_mistake`), else a small set that together does
    (:func:`_cover`); then :data:`ARGUMENT_CHANGED` for the cases that changed
    an argument (a fact, not a guess: always named).  The values of the cases
    that changed an argument may be wrong because of that: when no known
    mistake explains the failing values, the others are tried alone.
    """
    value_wrong = [c for c in failing if not getattr(c, "value_ok", False)]
    changed = [c for c in failing if getattr(c, "changed", None)]
    found = _value_mistakes(g, value_wrong, cache)
    if not found and changed:
        found = _value_mistakes(g, [c for c in value_wrong if not c.changed], cache)
    if changed:
        found.append((changed_mistake(g, changed), changed))
    return found


def exact_number(v) -> str:
    """``v`` as the shortest text that reads back as the same float: ``8``, ``0.5``, ``0.3703230542683139``."""
    v = float(v)
    if math.isfinite(v) and v.is_integer() and abs(v) < 1e15 and (v != 0 or math.copysign(1.0, v) > 0):
        return str(int(v))          # 8, not 8.0; -0.0 stays -0.0
    return repr(v)


def _exact_array(a) -> str:
    """An array (or nested list) of numbers in full, each by :func:`exact_number`: it reads back exactly."""
    def text(x):
        return "[" + ", ".join(text(v) for v in x) + "]" if isinstance(x, list) else exact_number(x)
    return text(np.asarray(a, dtype=float).tolist())


def _is_number(a) -> bool:
    return type(a) in (int, float) or isinstance(a, (np.floating, np.integer))


def describe_args(name, args, exact: bool = False) -> str:
    """``rot_z(1.5707963267948966)``: the call as a student can paste it, long inputs summarised.

    A number is shown in full (the shortest text that reads back as the same
    float, so a case on a boundary reproduces: ``ik_2link(0.3703230542683139,
    -15.995713827006202, 8, 8)`` is not the point inside the work space that
    four decimals would show); an array rounded to four decimals, or in full
    with ``exact`` (``Graded.exact_inputs``, for a function whose arrays sit on
    a boundary); a dict of arrays by its size.
    """
    parts = []
    for a in args:
        if isinstance(a, dict):
            parts.append(f"{{{len(a)} entries}}" if len(a) > 3 or any(
                hasattr(v, "shape") for v in a.values()) else repr(a))
        elif isinstance(a, (str, bool)) or a is None:
            parts.append(repr(a))
        elif isinstance(a, Symbol):
            parts.append(a.name)
        elif _is_number(a):
            parts.append(exact_number(a))
        elif exact:
            try:
                parts.append(_exact_array(a))
            except (TypeError, ValueError):
                parts.append(short(a, limit=90))
        else:
            parts.append(short(a, limit=90))
    return f"{name}({', '.join(parts)})"


def _shown_call(g, args) -> str:
    """:func:`describe_args` as ``g`` asks (in full where its spec says ``exact_inputs``)."""
    return describe_args(g.name, args, exact=getattr(g, "exact_inputs", False))


def _judge(g, c) -> Outcome:
    """The outcome of one case: its value's (:func:`_judge_value`), failed when the call changed an argument."""
    outcome = _judge_value(g, c)
    c.value_ok = outcome.ok
    if not getattr(c, "changed", None):
        return outcome
    why = changed_text(g, c)
    return Outcome(False, why if outcome.ok else f"{outcome.detail}; and {why}")


def _judge_value(g, c) -> Outcome:
    """The outcome of one case's value: no answer, an answer too large to compare, or the spec's comparison."""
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


def _mistake_lines(g, named, failing) -> list:
    """One ``known mistake:`` line per mistake; with several, each says which of the failing cases it explains."""
    lines = []
    for m, cases in named:
        if len(named) == 1 and len(cases) == len(failing):
            lines.append(f"known mistake: {m.hint}")
        else:
            which = "the failing case" if len(failing) == 1 else f"{len(cases)} of the {len(failing)} failing cases"
            example = ": " if len(cases) == 1 else ", e.g. "
            lines.append(f"known mistake: {m.hint} ({which}{example}{_shown_call(g, cases[0].args)})")
    return lines


def _case_lines(g, cases, max_shown: int, cache=None):
    """The feedback on ``cases`` (judged): what fails, on which inputs, and the known mistakes.

    Returns
    -------
    lines : list of str
    mistakes : list of specs.base.Mistake
        The known mistakes named (:func:`match_mistakes`), the main one first.
    """
    failing = [c for c in cases if not c.outcome.ok]
    passed = len(cases) - len(failing)
    if not failing:
        return [], []
    reasons = {c.outcome.detail for c in failing if c.value is None}
    stubbed = [c for c in failing if c.value is not None and c.value.error and c.value.error[0] == "NotImplementedError"]
    if not passed and len(stubbed) == len(failing):
        return ["not implemented yet (it raises NotImplementedError)"], []
    if not passed and len(reasons) == 1 and all(c.value is None for c in failing):
        # one cause for every case (not defined, a crash while loading): say it once
        c = failing[0]
        return [f"no case got an answer: {reasons.pop()}",
                f"- for example: {_shown_call(g, c.args)}, expected {_expected(g, c)}"], []
    named = match_mistakes(g, failing, cache)
    lines = _mistake_lines(g, named, failing)
    for c in failing[:max_shown]:
        lines.append(f"- input: {_shown_call(g, c.args)}")
        ctx = g.context(c.args) if g.context is not None else ""
        if ctx:
            lines.append("  " + ctx.rstrip("\n"))
        lines.append(f"  expected: {_expected(g, c)}")
        lines.append(f"  received: {c.value.describe() if c.value is not None else c.outcome.detail}")
        if c.value is not None and c.outcome.detail:
            lines.append(f"  ({c.outcome.detail})")
    if len(failing) > max_shown:
        lines.append(f"- ... and {len(failing) - max_shown} more failing case(s)")
    return lines, [m for m, _ in named]


def _feedback(g, cases, kind: str, no_credit: list, max_shown: int, cache=None):
    """``(text, mistakes)``: a count line (``kind`` is "", "public " or "hidden "), then what fails."""
    passed = sum(c.outcome.ok for c in cases)
    head = f"{passed}/{len(cases)} {kind}cases passed" if cases or not kind else f"no {kind}cases"
    lines, mistakes = _case_lines(g, cases, max_shown, cache)
    return "\n".join([head, *no_credit, *lines]), mistakes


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
    cache = {}      # each mistake is run once per case, for the three feedback texts
    output, mistakes = _feedback(g, case_results, "", no_credit, max_shown, cache)
    public, hidden = case_results[:public_count], case_results[public_count:]
    failing = [c for c in case_results if not c.outcome.ok]
    names = list(dict.fromkeys(m.name for m in mistakes))
    return TestResult(name=g.name, score=score, max_score=float(g.points), passed=passed, total=total,
                      output=output, mistake=names[0] if names else None, mistakes=names, off_limits=used_own,
                      public=public_count, failing=_failing_cases(failing[:max_shown]),
                      public_passed=sum(c.outcome.ok for c in public),
                      public_output=_feedback(g, public, "public ", no_credit, max_shown, cache)[0],
                      hidden_output=_feedback(g, hidden, "hidden ", no_credit, max_shown, cache)[0])


def _failing_cases(cases) -> list:
    """The failing cases as plain data (:class:`FailingCase`) for ``--html``; one that cannot be is left out."""
    out = []
    for c in cases:
        try:
            out.append(FailingCase.of(c.args, c.expected, c.value))
        except Exception:  # noqa: BLE001 - a picture is a courtesy, never a reason to fail
            continue
    return out
