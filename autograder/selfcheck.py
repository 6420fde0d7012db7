"""The notebook self-check: ``check("ex01", rot_z)`` or ``check("ex01")``.

It runs in the student's own kernel, on the public cases only, and prints the
same feedback as the grader (known mistakes included).  It is a help, not a
grade: the real grading runs the whole notebook in the sandbox on hidden
cases too.

What it imports is all the student edition ships of the grader: this module,
``specs``, ``scoring``, ``results`` and, from ``child/``, ``wire`` (values
cross it as they do from the sandbox) and ``codeswap`` (the sandbox's own
spies, put on for each call and taken off after).  Nothing here launches a
sandbox.
"""

from __future__ import annotations

import inspect

from . import specs
from .child import codeswap, wire
from .results import CaseResult
from .scoring import score_function

__all__ = ["check", "grade_in_process"]


def grade_in_process(spec, functions: dict, public_only: bool = True, seed: int = 0) -> dict:
    """Grade live function objects in this process (the notebook's ``check()``; no sandbox).

    Each value crosses the wire's format as it would from the sandbox, and
    while a function runs every off-limits and ruled-out call is recorded by
    the sandbox's spies (:class:`child.codeswap.Spies`; the real code still
    runs, and the kernel is left as it was found).  Each call gets its own
    copy of the inputs, compared after the call as in the sandbox
    (:func:`child.wire.changed_arguments`): an argument changed in place fails
    the case.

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
        watched = (*g.off_limits, *g.forbidden_calls)
        results = []
        for a in cases[g.name]:
            c = CaseResult(args=tuple(a), expected=g.expected_value(a))
            args = wire.decode(wire.encode(list(a)))    # its own copy, as the sandbox's call gets
            before = wire.snapshot(args)
            try:
                with codeswap.Spies(watched) as used:
                    value = fn(*args)
                    if g.points_at is not None:  # symbolic answers are judged at numeric points
                        value = wire.evaluate_symbolic(value, g.points_at(a))
                c.used = sorted(used)
                c.value = wire.read_value(wire.parse_line(wire.to_line(wire.encode_value(value))))
            except NotImplementedError:
                out[g.name] = None
                break
            except Exception as exc:  # noqa: BLE001 - the student's error is feedback
                c.value = wire.read_value(wire.error_value(exc))
            finally:
                c.changed = wire.changed_arguments(before, args)   # raise or not, as in the sandbox
            results.append(c)
        else:
            out[g.name] = score_function(g, results, len(g.public))
    return out


def _caller_globals(depth: int) -> dict:
    frame = inspect.currentframe()
    try:
        for _ in range(depth + 1):
            frame = frame.f_back
        return frame.f_globals if frame is not None else {}
    finally:
        del frame


def check(exercise: str, *functions, verbose: bool = True, _depth: int = 1) -> dict:
    """Check graded functions of ``exercise`` on its public cases and print the feedback.

    Parameters
    ----------
    exercise : str
        ``"ex01"``, ``"ex03"``, ...
    *functions : callable
        The functions to check, found by their ``__name__`` (``check("ex01",
        rot_z)``).  With none, every graded function defined in the caller's
        globals (the notebook) is checked.
    verbose : bool
        Print the feedback (default).

    Returns
    -------
    dict
        ``{name: TestResult or None}``; None means "not implemented yet" (the
        function raised ``NotImplementedError``).

    Examples
    --------
    >>> from autograder import check
    >>> def rot_z(theta):
    ...     raise NotImplementedError
    >>> _ = check("ex01", rot_z)
    rot_z: not implemented yet
    """
    spec = specs.load(exercise)
    graded = [g.name for g in spec.functions]
    if functions:
        chosen = {}
        for fn in functions:
            name = getattr(fn, "__name__", None)
            if name not in graded:
                raise ValueError(f"{name!r} is not a graded function of {exercise} "
                                 f"(graded: {', '.join(graded)})")
            chosen[name] = fn
    else:
        scope = _caller_globals(_depth)
        chosen = {n: scope[n] for n in graded if callable(scope.get(n))}
        if verbose and not chosen:
            print(f"{exercise}: none of {', '.join(graded)} is defined yet")
    results = grade_in_process(spec, chosen)
    if verbose:
        for name in graded:
            if name not in results:
                continue
            r = results[name]
            if r is None:
                print(f"{name}: not implemented yet")
            elif r.status == "passed":
                print(f"{name}: " + ("the public case passes" if r.total == 1 else
                                     f"all {r.total} public cases pass"))
            else:
                print(f"{name}: " + r.output.replace("\n", "\n    "))
    return CheckResults(results)


class CheckResults(dict):
    """``{function name: TestResult or None}``; shows nothing in a notebook (the feedback is printed)."""

    def _ipython_display_(self):
        pass
