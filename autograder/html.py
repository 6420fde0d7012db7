"""``--html FILE``: one self-contained HTML page with the scores, the tests and pictures.

The page has inline CSS and PNG images embedded as base64 ``data:`` URLs: no
external asset, no JavaScript (a Content-Security-Policy forbids scripts).
Every string that reaches the page (paths, feedback, notes, the student's
printed output, exception messages) goes through :func:`html.escape`.

The pictures are drawn in the grader, from numbers only: the inputs the
grader chose, the reference values it computed, and the float arrays the
sandbox sent back (already read by ``wire.read_value``).  Nothing from the
child is evaluated or unpickled.  What to draw is the exercise's: its spec
module's ``Spec.draw`` (ex01, ex03 and ex05 have one), built from the toolkit
in :mod:`autograder.drawing`; any other exercise gets the table only.

matplotlib is imported only when a picture is drawn (never by ``import
autograder.cli``, this module or a spec module), and draws with the Agg
canvas, without pyplot.  Images are small (``DPI``) and capped per submission
(``MAX_FIGURES``).

The failing cases are plain data already (:class:`results.FailingCase`, made
when grading): JSON-safe numbers, which is also what the batch journal stores,
so a rerun that reuses the journal still draws them.
"""

from __future__ import annotations

import html as _html
import time

from .child.wire import clean_text
from .drawing import DPI
from .report import WEAK_ISOLATION

__all__ = ["render", "MAX_FIGURES", "DPI"]

#: The most pictures per submission.
MAX_FIGURES = 3


def _esc(x) -> str:
    # clean_text first: no lone surrogate (the page stays valid UTF-8), no control character
    return _html.escape(clean_text(x if isinstance(x, str) else str(x)), quote=True)


# ----------------------------------------------------------------------------- pictures


def _drawer(exercise):
    """The ``Spec.draw`` of ``exercise``, or None."""
    from . import specs

    try:
        return specs.load(exercise).draw
    except (KeyError, ValueError):  # no spec module for that id (or None)
        return None


def figures(report, limit: int = MAX_FIGURES) -> dict:
    """``{test name: [base64 png, ...]}``: at most ``limit`` pictures, one per failing test first.

    The pictures come from the exercise's ``Spec.draw``; an exercise without
    one (or without a spec) gets none.
    """
    draw = _drawer(report.exercise)
    out: dict = {}
    if draw is None or limit <= 0:
        return out
    queues = [(t.name, [c.to_dict() for c in t.failing]) for t in report.tests if t.status != "passed"]
    count = 0
    while count < limit and any(q for _, q in queues):
        for name, queue in queues:
            while queue and count < limit:
                case = queue.pop(0)
                try:
                    png = draw(name, case)
                except Exception:  # noqa: BLE001 - a picture is a courtesy, never a reason to fail
                    png = None
                if png:
                    out.setdefault(name, []).append(png)
                    count += 1
                    break
    return out


# ----------------------------------------------------------------------------- the page

_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:1.5em auto;max-width:70em;
color:#222;padding:0 1em}
h1{font-size:1.4em}h2{font-size:1.15em;margin:1.6em 0 .4em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;width:100%;margin:.4em 0}
th,td{border:1px solid #ddd;padding:.3em .5em;text-align:left;vertical-align:top}
th{background:#f3f3f3}td.num{text-align:right;white-space:nowrap}
pre{white-space:pre-wrap;word-break:break-word;margin:0;font-size:.85em}
.passed{color:#17702f;font-weight:600}.failed{color:#b3261e;font-weight:600}
.bar{display:inline-block;width:8em;height:.7em;background:#eee;border-radius:.35em;
vertical-align:middle;margin-left:.5em}.bar span{display:block;height:100%;background:#3a7;
border-radius:.35em}
.figs img{margin:.3em .4em 0 0;border:1px solid #eee}
.meta{color:#666;font-size:.85em}
"""


def _bar(score, max_score) -> str:
    frac = 0.0 if not max_score else max(0.0, min(1.0, float(score) / float(max_score)))
    return f'<span class="bar"><span style="width:{100 * frac:.0f}%"></span></span>'


def _submission(k, report) -> str:
    figs = figures(report)
    out = [f'<section id="s{k}">',
           f"<h2>{_esc(report.path)} <span class=\"meta\">[{_esc(report.exercise)}]</span> &mdash; "
           f"{_esc(f'{report.score:g}')} / {_esc(f'{report.max_score:g}')}"
           f"{_bar(report.score, report.max_score)}"
           f"</h2>"]
    if report.error:
        out.append(f"<p class=\"failed\">{_esc(report.error)}</p>")
    if report.weak_isolation:
        out.append(f"<p class=\"failed\">{_esc(WEAK_ISOLATION)}</p>")
    out.append("<table><tr><th>test</th><th>score</th><th>status</th><th>feedback</th></tr>")
    for t in report.tests:
        status = "passed" if t.status == "passed" else "failed"
        cell = f"<pre>{_esc(t.output)}</pre>"
        if t.name in figs:
            imgs = "".join(f'<img alt="{_esc(t.name)}: expected (grey) and yours (colour)" '
                           f'src="data:image/png;base64,{png}">' for png in figs[t.name])
            cell += f'<div class="figs">{imgs}</div>'
        out.append(f"<tr><td>{_esc(t.name)}</td><td class=\"num\">{_esc(f'{t.score:g}')} / "
                   f"{_esc(f'{t.max_score:g}')}</td><td class=\"{status}\">{status}</td><td>{cell}</td></tr>")
    out.append("</table>")
    if report.notes:
        out.append("<p>Notes:</p><ul>" + "".join(f"<li>{_esc(n)}</li>" for n in report.notes) + "</ul>")
    if report.stdout:
        out.append(f"<details><summary>printed output (first {len(report.stdout)} characters)</summary>"
                   f"<pre>{_esc(report.stdout)}</pre></details>")
    out.append(f'<p class="meta">isolation: {_esc(report.isolation)}; seed {_esc(report.seed)}; '
               f"{_esc(f'{report.execution_time:.2f}')} s</p></section>")
    return "\n".join(out)


def render(reports, title: str = "kinegrade report") -> str:
    """The whole page for a list of :class:`results.Report`."""
    reports = list(reports)
    rows = "".join(
        f'<tr><td><a href="#s{k}">{_esc(r.path)}</a></td><td>{_esc(r.exercise)}</td>'
        f"<td class=\"num\">{_esc(f'{r.score:g}')} / {_esc(f'{r.max_score:g}')}</td>"
        f"<td>{_bar(r.score, r.max_score)}</td></tr>"
        for k, r in enumerate(reports))
    body = "\n".join(_submission(k, r) for k, r in enumerate(reports))
    weak = sum(bool(r.weak_isolation) for r in reports)
    if weak:
        body = f'<p class="failed">weak isolation: {weak} submission(s) ran without a real confinement ' \
               f"of their files.</p>\n{body}"
    stamp = time.strftime("%Y-%m-%d %H:%M")
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
            "style-src 'unsafe-inline'\">\n"
            f"<title>{_esc(title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n"
            f"<h1>{_esc(title)}</h1>\n<p class=\"meta\">{len(reports)} submission(s), {_esc(stamp)}. "
            "Pictures: the expected answer in grey, yours in colour, targets as crosses.</p>\n"
            "<table><tr><th>submission</th><th>exercise</th><th>score</th><th></th></tr>"
            f"{rows}</table>\n{body}\n</body>\n</html>\n")
