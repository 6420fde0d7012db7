"""The report formats: readable text, JSON, Gradescope's results.json, a CSV gradebook."""

from __future__ import annotations

import csv
import io
import json


def text(report) -> str:
    """A readable report of one submission."""
    lines = [f"{report.path}  [{report.exercise}]  score {report.score:g} / {report.max_score:g}"]
    for t in report.tests:
        mark = "ok  " if t.status == "passed" else "FAIL"
        lines.append(f"  {mark} {t.name:<18} {t.score:g} / {t.max_score:g}")
        if t.status != "passed":
            lines += ["         " + line for line in t.output.splitlines()]
    for note in report.notes:
        lines.append(f"  note: {note}")
    lines.append(f"  isolation: {report.isolation}; seed {report.seed}; {report.execution_time:.2f} s")
    return "\n".join(lines)


def summary(reports) -> str:
    """One closing paragraph for a batch: how many, the mean and the range of the scores."""
    graded = [r for r in reports if r.max_score]
    if len(reports) < 2 or not graded:
        return ""
    fractions = [r.score / r.max_score for r in graded]
    full = sum(r.score == r.max_score for r in graded)
    return (f"{len(reports)} submissions: mean {100 * sum(fractions) / len(fractions):.0f}% of the points, "
            f"lowest {100 * min(fractions):.0f}%, highest {100 * max(fractions):.0f}%; "
            f"{full} with full marks")


def as_json(reports) -> str:
    """``--json``: one object per submission, a list when there are several."""
    data = [r.to_dict() for r in reports]
    return json.dumps(data[0] if len(data) == 1 else data, indent=2, allow_nan=False)


def gradescope(report, visibility: str = "visible") -> dict:
    """Gradescope's ``results.json`` for one submission.

    Top level: ``score``, ``execution_time`` (seconds, numeric), ``output``,
    ``visibility``, ``stdout_visibility``, ``tests``; each test: ``name``,
    ``score``, ``max_score``, ``status`` ("passed"/"failed"), ``output``,
    ``visibility``.
    """
    notes = "\n".join(f"- {n}" for n in report.notes)
    output = f"{report.exercise}: {report.score:g} / {report.max_score:g}"
    if notes:
        output += "\n" + notes
    return {
        "score": float(report.score),
        "execution_time": round(float(report.execution_time), 3),
        "output": output,
        "visibility": visibility,
        "stdout_visibility": "hidden",
        "tests": [{"name": t.name, "score": float(t.score), "max_score": float(t.max_score),
                   "status": t.status, "output": t.output, "visibility": visibility}
                  for t in report.tests],
    }


def as_gradescope(reports) -> str:
    """``--gradescope``: Gradescope grades one submission per run; several give a list."""
    data = [gradescope(r) for r in reports]
    return json.dumps(data[0] if len(data) == 1 else data, indent=2, allow_nan=False)


def as_csv(reports) -> str:
    """``--csv``: a gradebook, one row per submission, one column per graded function."""
    names = []
    for r in reports:
        for t in r.tests:
            if t.name not in names:
                names.append(t.name)
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["submission", "exercise", "score", "max_score", *names, "mistakes", "notes"])
    for r in reports:
        by_name = {t.name: t.score for t in r.tests}
        mistakes = "; ".join(f"{t.name}: {t.mistake}" for t in r.tests if t.mistake)
        w.writerow([r.path, r.exercise, r.score, r.max_score, *[by_name.get(n, "") for n in names],
                    mistakes, " | ".join(r.notes)[:500]])
    return buf.getvalue()
