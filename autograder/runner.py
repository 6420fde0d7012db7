"""Grading one submission: choose inputs, run the child, compare, score.

The trust boundary
------------------
This module is the *grader* (trusted).  It reads the student's file only as
data (``submission.py``), picks the inputs (``Spec.cases``), starts the
sandboxed child (``sandbox.py``) and reads back one JSON line per call
(``wire.py``).  The reference values, the comparisons, the scores and every
file written come from here alone.  The child can only send values for the
cases it was asked about; a value that is missing, late or malformed fails
that case and nothing else.

A child that hangs or dies is killed and restarted for the functions not yet
graded (so one bad function costs only its own cases); when the cells
themselves never finish loading, every function fails with that reason.
"""

from __future__ import annotations

import json
import os
import selectors
import shutil
import time
from dataclasses import dataclass, field

from . import sandbox, submission, wire
from .specs import base
from .specs.base import Outcome, Raised, Value, short

__all__ = ["grade", "grade_functions_in_process", "Report", "TestResult", "CaseResult"]

#: The most bytes read from a child in total before it is killed.
MAX_TOTAL_OUTPUT = 20_000_000


@dataclass
class CaseResult:
    """One call of one graded function."""

    args: tuple
    expected: object
    value: Value | None = None
    reason: str | None = None           # why there is no value (timeout, crash, ...)
    used: list = field(default_factory=list)
    outcome: Outcome | None = None


@dataclass
class TestResult:
    """One graded function: a test in the reports."""

    name: str
    score: float
    max_score: float
    passed: int
    total: int
    output: str
    mistake: str | None = None
    off_limits: list = field(default_factory=list)
    public: int = 0
    #: Up to 3 failing (args, expected, Value) for ``--html``'s pictures; not in --json/--gradescope.
    failing: list = field(default_factory=list, repr=False, compare=False)

    @property
    def status(self) -> str:
        return "passed" if self.passed == self.total and self.score >= self.max_score else "failed"


@dataclass
class Report:
    """Everything the reports need about one graded submission."""

    path: str
    exercise: str | None
    score: float = 0.0
    max_score: float = 0.0
    tests: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    isolation: str = ""
    seed: int = 0
    spec_version: str = ""
    execution_time: float = 0.0
    error: str | None = None
    stdout: str = ""
    sha256: str = ""

    def to_dict(self) -> dict:
        return {"submission": self.path, "exercise": self.exercise, "score": self.score,
                "max_score": self.max_score,
                "tests": [{"name": t.name, "score": t.score, "max_score": t.max_score, "status": t.status,
                           "passed_cases": t.passed, "cases": t.total, "mistake": t.mistake,
                           "output": t.output} for t in self.tests],
                "notes": self.notes, "isolation": self.isolation, "seed": self.seed,
                "spec_version": self.spec_version, "execution_time": round(self.execution_time, 3),
                "error": self.error, "sha256": self.sha256, "stdout": self.stdout}

    @classmethod
    def from_dict(cls, d: dict) -> "Report":
        tests = [TestResult(t["name"], t["score"], t["max_score"], t["passed_cases"], t["cases"],
                            t["output"], t.get("mistake")) for t in d["tests"]]
        return cls(path=d["submission"], exercise=d["exercise"], score=d["score"],
                   max_score=d["max_score"], tests=tests, notes=d["notes"], isolation=d["isolation"],
                   seed=d["seed"], spec_version=d["spec_version"], execution_time=d["execution_time"],
                   error=d["error"], stdout=d.get("stdout", ""), sha256=d.get("sha256", ""))


# ----------------------------------------------------------------------------- reading the child


class Channel:
    """Line-oriented reader of the child's result pipe, with deadlines and size caps."""

    def __init__(self, fd: int):
        self.fd = fd
        self.buffer = b""
        self.total = 0
        self.eof = False
        self.selector = selectors.DefaultSelector()
        self.selector.register(fd, selectors.EVENT_READ)

    def next_event(self, deadline: float):
        """The next JSON object, ``"timeout"`` or ``"eof"`` (malformed lines are skipped)."""
        while True:
            nl = self.buffer.find(b"\n")
            if nl >= 0:
                line, self.buffer = self.buffer[:nl], self.buffer[nl + 1:]
                obj = wire.parse_line(line)
                if obj is not None:
                    return obj
                continue
            if len(self.buffer) > wire.MAX_LINE:
                self.buffer = b""  # an endless line: drop it
            if self.eof:
                return "eof"
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return "timeout"
            if not self.selector.select(timeout=remaining):
                return "timeout"
            chunk = os.read(self.fd, 1 << 16)
            if not chunk:
                self.eof = True
                continue
            self.total += len(chunk)
            if self.total > MAX_TOTAL_OUTPUT:
                self.eof = True
                return "eof"
            self.buffer += chunk

    def close(self):
        self.selector.close()


# ----------------------------------------------------------------------------- running


def _request(spec, sub, functions, cases, scratch_inside):
    off = sorted({n for g in spec.functions for n in (g.reference, *g.off_limits)})
    fns = []
    for name in functions:
        g = spec.function(name)
        req = {"name": name, "cases": [wire.encode(list(a)) for a in cases[name]]}
        if g.points_at is not None:
            req["points"] = [g.points_at(a) for a in cases[name]]
        fns.append(req)
    # what the child imports before it locks itself down (sympy and pyplot start subprocess
    # machinery that the locked-down child refuses): sympy for symbolic answers, pyplot for
    # submissions that draw
    preload = ["sympy"] if any(spec.function(n).points_at is not None for n in functions) else []
    if any("matplotlib" in cell["source"] or "plt." in cell["source"] for cell in sub.cells):
        preload.append("matplotlib.pyplot")
    return {"exercise": spec.exercise, "cells": sub.cells, "functions": fns, "off_limits": off,
            "scratch": scratch_inside, "preload": preload}


def _read_output_head(scratch: str, limit: int = 2000) -> str:
    try:
        with open(os.path.join(scratch, "output.txt"), "rb") as f:
            return f.read(limit).decode("utf-8", errors="replace")
    except OSError:
        return ""


def _run_child(spec, sub, cases, limits, results, notes, mode):
    """Run the submission in the sandbox until every function has results or a reason.

    A child that dies or hangs is replaced by a fresh one for the functions
    not yet graded.  The function that was running when it hung or died loses
    its missing cases; if the child died before that function sent anything,
    it gets one more try in the next child.
    """
    remaining = [g.name for g in spec.functions]
    retried: set = set()
    first = True
    stdout = ""
    for _session in range(2 * len(remaining) + 1):
        if not remaining:
            break
        uid = sandbox.child_uid(mode)
        scratch = sandbox.new_scratch(uid)
        inside = sandbox.SANDBOX_DIR if mode == "bwrap" else scratch
        request_file = os.path.join(scratch, "request.json")
        with open(request_file, "w", encoding="utf-8") as f:
            json.dump(_request(spec, sub, remaining, cases, inside), f)
        try:
            child = sandbox.start(scratch, request_file, limits, uid, mode)
        except BaseException:
            shutil.rmtree(scratch, ignore_errors=True)
            raise
        channel = Channel(child.result_fd)
        try:
            loaded = _wait_loaded(channel, time.monotonic() + limits.load_seconds)
            if not isinstance(loaded, dict):
                why = (f"the submission did not finish running its cells within {limits.load_seconds:g} s"
                       if loaded == "timeout" else "the submission's process ended while running its cells")
                for name in remaining:
                    _fail_missing(results[name], why)
                notes.append(why)
                remaining = []
                break
            if first:
                notes.extend(_cell_notes(loaded))
                first = False
            remaining = _collect(channel, remaining, results, limits, loaded, retried)
        finally:
            child.close()
            channel.close()
            stdout = stdout or _read_output_head(scratch)
            shutil.rmtree(scratch, ignore_errors=True)
    for name in remaining:
        _fail_missing(results[name], "not graded: the submission's process kept dying")
    return stdout


def _wait_loaded(channel, deadline):
    while True:
        ev = channel.next_event(deadline)
        if not isinstance(ev, dict) or ev.get("event") == "loaded":
            return ev


def _cell_notes(loaded: dict) -> list:
    notes = []
    errors = loaded.get("cell_errors")
    for err in errors if isinstance(errors, list) else []:
        if not isinstance(err, dict):
            continue
        v = wire.read_value(err)
        where = err.get("name") if isinstance(err.get("name"), str) else "a cell"
        line = err.get("line") if type(err.get("line")) is int else None
        kind = v.error[0] if v.error else "an error"
        notes.append(f"{where[:60]}{f' line {line}' if line else ''} raised {kind}: {v.message[:200]}")
    return notes[:20]


def _fail_missing(case_results, why):
    for c in case_results:
        if c.value is None and c.reason is None:
            c.reason = why


def _collect(channel, remaining, results, limits, loaded, retried):
    """Read the cases of each remaining function in turn; return what still needs a (new) child."""
    defined = loaded.get("defined") if isinstance(loaded.get("defined"), list) else []
    for k, name in enumerate(remaining):
        deadline = time.monotonic() + limits.function_seconds
        started = False
        while True:
            ev = channel.next_event(deadline)
            if ev == "timeout":
                _fail_missing(results[name], f"timed out (no answer within {limits.function_seconds:g} s)")
                return remaining[k + 1:]
            if ev == "eof":
                if not started and name not in retried:
                    retried.add(name)           # the child died before this function began
                    return remaining[k:]
                _fail_missing(results[name], "the process running it died")
                return remaining[k + 1:]
            if ev.get("fn") != name:
                continue
            if ev.get("event") == "case":
                started = True
                _store_case(results[name], ev, name in defined)
            elif ev.get("event") == "done":
                _fail_missing(results[name], "no answer for this case")
                break
            elif ev.get("event") == "exited":
                _fail_missing(results[name], _exit_reason(ev.get("status")))
                break
    return []


def _exit_reason(status) -> str:
    if type(status) is not int or status < 0:
        return "the grader could not start it"
    try:
        code = os.waitstatus_to_exitcode(status)
    except (ValueError, OverflowError):   # a forged "exited" line with a status beyond a C int
        return "its process ended unexpectedly"
    if code < 0:
        return f"its process was killed by signal {-code} (a crash, or the memory limit)"
    return f"its process exited (status {code}) during this call (os._exit?)"


def _store_case(case_results, ev, defined):
    k = ev.get("case")
    if type(k) is not int or not 0 <= k < len(case_results) or case_results[k].value is not None:
        return
    c = case_results[k]
    raw = ev.get("value")
    if isinstance(raw, dict) and raw.get("kind") == "missing" or not defined:
        c.reason = "not defined: the submission has no top-level function with this name"
        return
    c.value = wire.read_value(raw)
    used = ev.get("used")
    c.used = [u[:80] for u in used if isinstance(u, str)][:10] if isinstance(used, list) else []


# ----------------------------------------------------------------------------- scoring and feedback


def _match_mistake(g, failing):
    """The first known mistake that reproduces every failing case, or None."""
    with_values = [c for c in failing if c.value is not None]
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
        else:
            parts.append(short(a, limit=90))
    return f"{name}({', '.join(parts)})"


def _frame_context(name, args) -> str:
    if name == "frame_to_frame" and isinstance(args[0], dict):
        tree = ", ".join(f"{k}->{v}" for k, v in args[0].items() if v is not None)
        return f"  tree (frame->parent): {tree[:200]}\n"
    return ""


def score_function(g, case_results, public_count: int, max_shown: int = 3) -> TestResult:
    """Score one function from its case results and write its feedback."""
    for c in case_results:
        if c.value is None:
            c.outcome = Outcome(False, c.reason or "no answer")
        else:
            try:
                c.outcome = g.compare(c.args, c.expected, c.value)
            except Exception as exc:  # noqa: BLE001 - never let a comparison crash the grader
                c.outcome = Outcome(False, f"could not compare the value ({type(exc).__name__})")
    own = {g.reference, *g.off_limits}
    used_own = sorted({u for c in case_results for u in c.used if u in own})
    passed = sum(c.outcome.ok for c in case_results)
    total = len(case_results)
    score = round(g.points * passed / total, 2) if total else 0.0
    lines = [f"{passed}/{total} cases passed"]
    mistake = None
    if used_own:
        score = 0.0
        if used_own == [g.reference]:
            lines.append(f"no credit: your {g.name} calls {g.reference}, kinelib's version of this very "
                         f"function, which is off limits here; write it yourself")
        else:
            lines.append(f"no credit: your {g.name} calls {', '.join(used_own)} from kinelib, which is off "
                         f"limits in this exercise; write that part yourself")
    failing = [c for c in case_results if not c.outcome.ok]
    reasons = {c.outcome.detail for c in failing if c.value is None}
    stubbed = [c for c in failing if c.value is not None and c.value.error and c.value.error[0] == "NotImplementedError"]
    if failing and not passed and len(stubbed) == len(failing):
        lines.append("not implemented yet (it raises NotImplementedError)")
    elif failing and not passed and len(reasons) == 1 and all(c.value is None for c in failing):
        # one cause for every case (not defined, a crash while loading): say it once
        c = failing[0]
        lines.append(f"no case got an answer: {reasons.pop()}")
        lines.append(f"- for example: {describe_args(g.name, c.args)}, expected {short(c.expected)}")
    elif failing:
        m = _match_mistake(g, failing)
        if m is not None:
            mistake = m.name
            lines.append(f"known mistake: {m.hint}")
        for c in failing[:max_shown]:
            lines.append(f"- input: {describe_args(g.name, c.args)}")
            ctx = _frame_context(g.name, c.args)
            if ctx:
                lines.append(ctx.rstrip("\n"))
            lines.append(f"  expected: {short(c.expected)}")
            lines.append(f"  received: {c.value.describe() if c.value is not None else c.outcome.detail}")
            if c.value is not None and c.outcome.detail:
                lines.append(f"  ({c.outcome.detail})")
        if len(failing) > max_shown:
            lines.append(f"- ... and {len(failing) - max_shown} more failing case(s)")
    return TestResult(g.name, score, float(g.points), passed, total, "\n".join(lines), mistake,
                      used_own, public_count,
                      [(c.args, c.expected, c.value) for c in failing[:max_shown]])


def _spec_or_error(exercise):
    from . import specs

    return specs.load(exercise)


def grade(path: str, exercise: str | None = None, seed: int = 0, limits: sandbox.Limits | None = None,
          mode: str | None = None) -> Report:
    """Grade one submission file; never raises for anything the submission does.

    Parameters
    ----------
    path : str
        A ``.ipynb`` or ``.py`` file.
    exercise : str, optional
        ``"ex01"`` ...; by default from the notebook metadata / file.
    seed : int
        Seeds the hidden cases.
    limits : sandbox.Limits, optional
    mode : {"bwrap", "fallback"}, optional
        The isolation; by default the best available.

    Raises
    ------
    KeyError
        When the exercise is unknown (a usage error, not the student's).
    """
    t0 = time.monotonic()
    limits = limits or sandbox.Limits()
    sub = submission.read(path)
    exercise = exercise or sub.exercise
    spec = _spec_or_error(exercise)
    import hashlib

    report = Report(path=path, exercise=exercise, max_score=spec.max_score, seed=seed,
                    spec_version=spec.version, sha256=hashlib.sha256(sub.data).hexdigest())
    report.notes.extend(sub.notes)
    mode = mode or sandbox.mode()
    report.isolation = sandbox.describe(mode)
    cases = spec.cases(seed)
    results = {g.name: [CaseResult(tuple(a), g.expected_value(a)) for a in cases[g.name]]
               for g in spec.functions}
    if sub.error:
        report.error = sub.error
        report.notes.append(sub.error)
        for name in results:
            _fail_missing(results[name], f"not graded: {sub.error}")
    else:
        try:
            report.stdout = _run_child(spec, sub, cases, limits, results, report.notes, mode)
        except Exception as exc:  # noqa: BLE001 - a last line of defence: one submission never stops a batch
            why = f"the grader could not read the submission's answers ({type(exc).__name__})"
            report.notes.append(why)
            for name in results:
                _fail_missing(results[name], why)
    for g in spec.functions:
        try:
            report.tests.append(score_function(g, results[g.name], len(g.public)))
        except Exception as exc:  # noqa: BLE001 - the values came from the child: never crash on them
            report.tests.append(TestResult(g.name, 0.0, float(g.points), 0, len(results[g.name]),
                                           f"the grader could not score this function ({type(exc).__name__})"))
    _refuse_forbidden_calls(spec, report.tests, sub.cells)
    try:
        _point_at_failing_helpers(report.tests, sub.cells)
    except Exception:  # noqa: BLE001 - a hint is not worth a crash
        pass
    report.score = round(sum(t.score for t in report.tests), 2)
    report.execution_time = time.monotonic() - t0
    return report


def _called_names(cells) -> dict:
    """``{top-level function: the last names of everything its body calls}`` (``np.linalg.inv`` -> ``inv``).

    Read from the source: parsed, never run; a cell that does not parse is skipped.
    """
    import ast

    calls = {}
    for cell in cells:
        try:
            tree = ast.parse(cell["source"])
        except (SyntaxError, ValueError, TypeError, KeyError, RecursionError, MemoryError):
            continue
        for node in tree.body:
            if isinstance(node, ast.FunctionDef):
                calls[node.name] = {n.func.id if isinstance(n.func, ast.Name) else n.func.attr
                                    for n in ast.walk(node)
                                    if isinstance(n, ast.Call) and isinstance(n.func, (ast.Name, ast.Attribute))}
    return calls


def calls_between(cells, names) -> dict:
    """``{function: graded functions its body calls}``, read from the source (parsed, never run)."""
    return {f: sorted((called & names) - {f}) for f, called in _called_names(cells).items() if f in names}


def _reachable_calls(calls, start) -> set:
    """The outside names called by ``start`` or by the submission's own functions it calls, transitively.

    A function of the submission's own is followed, not counted (a student's own ``inv`` is fine).
    """
    seen, todo, names = {start}, [start], set()
    while todo:
        for name in calls.get(todo.pop(), ()):
            if name not in calls:
                names.add(name)
            elif name not in seen:
                seen.add(name)
                todo.append(name)
    return names


def _refuse_forbidden_calls(spec, tests, cells):
    """No credit for a function whose code calls what its task rules out (``Graded.forbidden_calls``)."""
    rules = {g.name: g.forbidden_calls for g in spec.functions if g.forbidden_calls}
    if not rules:
        return
    calls = _called_names(cells)
    for t in tests:
        hits = sorted(set(rules.get(t.name, {})) & _reachable_calls(calls, t.name))
        if hits:
            t.score = 0.0
            why = "; ".join(rules[t.name][h] for h in hits)
            t.output = (f"no credit: your {t.name} calls {', '.join(hits)}, which this part rules out ({why})\n"
                        + t.output)


def _point_at_failing_helpers(tests, cells):
    """A failing function that calls another failing graded function is told to fix that one first."""
    failed = {t.name for t in tests if t.status != "passed"}
    if len(failed) < 2:
        return
    calls = calls_between(cells, {t.name for t in tests})
    for t in tests:
        culprits = [n for n in calls.get(t.name, []) if n in failed]
        if t.name in failed and culprits:
            names = " and ".join(f"your {n}" for n in culprits)
            t.output += (f"\nit calls {names}, which fails its own test: fix "
                         f"{'that' if len(culprits) == 1 else 'those'} first")


def grade_functions_in_process(spec, functions: dict, public_only: bool = True, seed: int = 0):
    """Grade live function objects in this process (the notebook's ``check()``; no sandbox).

    ``functions`` maps graded names to callables; the others are skipped.
    Returns ``{name: TestResult}``.
    """
    from . import _child
    import numpy as np

    cases = spec.cases(seed, public_only=public_only)
    out = {}
    for g in spec.functions:
        if g.name not in functions:
            continue
        fn = functions[g.name]
        results = []
        for a in cases[g.name]:
            c = CaseResult(tuple(a), g.expected_value(a))
            try:
                with _InProcessTripwires({g.reference, *g.off_limits}) as used:
                    value = fn(*_child.decode(wire.encode(list(a)), np))
                    if g.points_at is not None:  # symbolic answers are judged at numeric points
                        value = _child.evaluate_symbolic(value, g.points_at(a), np)
                c.used = sorted(used)
                c.value = wire.read_value(json.loads(json.dumps(_child.encode_value(value, np))))
            except NotImplementedError:
                out[g.name] = None
                break
            except Exception as exc:  # noqa: BLE001 - the student's error is feedback
                c.value = wire.read_value(_child._error(exc))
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
            try:
                fn = base.resolve(dotted)
            except Exception:  # noqa: BLE001 - kinelib.ik may be missing
                continue
            if not hasattr(fn, "__code__"):
                continue
            original = type(fn)(fn.__code__, fn.__globals__, fn.__name__, fn.__defaults__, fn.__closure__)
            original.__kwdefaults__ = fn.__kwdefaults__
            used = self.used

            def spy(*args, _original=original, _name=dotted, **kwargs):
                used.add(_name)
                return _original(*args, **kwargs)
            module = __import__(dotted.rpartition(".")[0], fromlist=["_"])
            self.saved.append((fn, fn.__code__, module, dotted.rpartition(".")[2]))
            try:
                fn.__globals__[f"__kinegrade_spy_{fn.__name__}__"] = spy
                fn.__code__ = _spy_code(fn, f"__kinegrade_spy_{fn.__name__}__")
            except ValueError:
                self.saved.pop()
        return self.used

    def __exit__(self, *exc):
        for fn, code, _module, _attr in self.saved:
            fn.__code__ = code
        return False


def _spy_code(fn, global_name):
    """A code object for ``fn`` that forwards every call to the global ``global_name``."""
    from ._child import forwarding_code

    return forwarding_code(f"{global_name}(*args, **kwargs)", len(fn.__code__.co_freevars), "<kinegrade spy>")
