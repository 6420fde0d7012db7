"""Rules read from the submission's source (parsed, never run): forbidden calls, helpers that fail.

Used by the grader and, on the notebook's own function sources, by the
self-check, so both apply the same rule.
"""

from __future__ import annotations

import ast

__all__ = ["calls_between", "point_at_failing_helpers"]


def _called_names(cells) -> dict:
    """``{top-level function: the last names of everything its body calls}`` (``np.linalg.inv`` -> ``inv``).

    Read from the source: parsed, never run; a cell that does not parse is skipped.
    """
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


def calls_between(cells, names, called=None) -> dict:
    """``{function: graded functions its body calls}``, read from the source (parsed, never run).

    ``called`` is that reading done already (``{function: set of names}``): the
    grader's comes from the sandboxed reader (``Submission.calls``), so that it
    never parses student text itself.
    """
    called = _called_names(cells) if called is None else called
    return {f: sorted((set(c) & names) - {f}) for f, c in called.items() if f in names}


def point_at_failing_helpers(tests, cells, called=None):
    """A failing function that calls another failing graded function is told to fix that one first."""
    # only a function that ran and gave wrong answers is a culprit: when nothing ran (the cells
    # never finished, the function is a stub), "it fails its own test" would not be the truth
    ran = {t.name for t in tests if not any(k in t.output for k in ("no case got an answer",
                                                                    "not implemented yet"))}
    failed = {t.name for t in tests if t.status != "passed" and t.name in ran}
    if len(failed) < 2:
        return
    calls = calls_between(cells, {t.name for t in tests}, called)
    for t in tests:
        culprits = [n for n in calls.get(t.name, []) if n in failed]
        if t.name in failed and culprits:
            names = " and ".join(f"your {n}" for n in culprits)
            t.add_feedback(f"it calls {names}, which fails its own test: fix "
                           f"{'that' if len(culprits) == 1 else 'those'} first")
