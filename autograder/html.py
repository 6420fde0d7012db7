"""``--html FILE``: one self-contained HTML page with the scores, the tests and pictures.

The page has inline CSS and PNG images embedded as base64 ``data:`` URLs: no
external asset, no JavaScript (a Content-Security-Policy forbids scripts).
Every string that reaches the page (paths, feedback, notes, the student's
printed output, exception messages) goes through :func:`html.escape`.

The pictures are drawn here, in the grader, from numbers only: the inputs the
grader chose, the reference values it computed, and the float arrays the
sandbox sent back (already read by ``wire.read_value``).  Nothing from the
child is evaluated or unpickled.  Per exercise:

- ex05 (planar IK): the expected arm in grey, the student's configuration(s)
  in colour, the target as a cross;
- ex01 (transforms): a small house (2-D, when the expected transform keeps
  the x-y plane) or the unit axes (3-D) moved by the expected vs the
  student's matrix;
- ex03 (chains and trees): the expected vs the received frame, a triad pair
  in 3-D;
- any other exercise: the table only.

matplotlib is imported only when a page is written (never by ``import
autograder.cli``), and draws with the Agg canvas, without pyplot.  Images are
small (``DPI``) and capped per submission (``MAX_FIGURES``).

The failing cases travel as plain data (:func:`plain_cases`): JSON-safe dicts
of numbers, which is also what the batch journal stores, so a rerun that reuses
the journal still draws them.
"""

from __future__ import annotations

import base64
import html as _html
import io
import math
import time

import numpy as np

__all__ = ["render", "plain_cases", "MAX_FIGURES", "DPI"]

#: The most pictures per submission.
MAX_FIGURES = 3
#: Resolution of the pictures (a 3-inch figure is about 210 pixels wide).
DPI = 70
#: The most numbers kept per received value / per case's inputs.
_MAX_VALUE = 256
_MAX_ARGS_CHARS = 20_000

_GREY = "0.55"
_COLOURS = ("C0", "C1", "C2", "C4")


def _esc(x) -> str:
    return _html.escape(str(x), quote=True)


# ----------------------------------------------------------------------------- plain case data


def _numbers(x):
    """``x`` as a nested list of floats, or None when it is not an array of numbers."""
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None
    if arr.size > _MAX_VALUE or arr.dtype != float:
        return None
    return arr.tolist()


def _plain_args(args):
    from . import wire

    try:
        encoded = wire.encode(list(args))
    except TypeError:
        return None
    import json

    try:
        text = json.dumps(encoded)
    except (TypeError, ValueError):
        return None
    return encoded if len(text) <= _MAX_ARGS_CHARS else None


def _plain_case(item):
    """One failing case as ``{"args", "expected", "received", "raised"}`` (plain data)."""
    if isinstance(item, dict):  # already plain (from the journal): keep only what is known
        return {k: item.get(k) for k in ("args", "expected", "received", "raised")}
    from .specs.base import Raised

    args, expected, value = item
    out = {"args": _plain_args(args), "expected": None, "received": None, "raised": None}
    if not isinstance(expected, Raised):
        out["expected"] = _numbers(expected)
    if value is not None:
        if value.array is not None:
            out["received"] = _numbers(value.array)
        elif value.error:
            out["raised"] = str(value.error[0])[:100]
    return out


def plain_cases(test) -> list:
    """The failing cases of a :class:`TestResult` as JSON-safe plain data (for the journal too)."""
    out = []
    for item in getattr(test, "failing", None) or []:
        try:
            out.append(_plain_case(item))
        except Exception:  # noqa: BLE001 - a picture is a courtesy, never a reason to fail
            continue
    return out


def _decode_arg(x):
    """A float, a float array, or the tagged data as is (only numbers are used for drawing)."""
    if isinstance(x, dict) and "__nd__" in x:
        return np.asarray(x["__nd__"], dtype=float)
    if isinstance(x, list):
        try:
            return np.asarray(x, dtype=float)
        except (TypeError, ValueError):
            return x
    return x


def _floats(args, n):
    """The first ``n`` arguments as floats, or None."""
    if not isinstance(args, list) or len(args) < n:
        return None
    try:
        vals = [float(a) for a in args[:n]]
    except (TypeError, ValueError):
        return None
    return vals if all(math.isfinite(v) for v in vals) else None


# ----------------------------------------------------------------------------- drawing


class _Canvas:
    """A small matplotlib figure on the Agg canvas (no pyplot, no global backend switch)."""

    def __init__(self, three_d=False, size=(3.3, 3.1)):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.fig = Figure(figsize=size, dpi=DPI)
        FigureCanvasAgg(self.fig)
        if three_d:
            self.ax = self.fig.add_subplot(projection="3d")
        else:
            self.ax = self.fig.add_subplot()

    def png_base64(self) -> str:
        buf = io.BytesIO()
        self.fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight", pad_inches=0.05)
        data = buf.getvalue()
        try:  # 64 colours (fast octree keeps pure ones): 3-4x smaller; Pillow comes with matplotlib
            from PIL import Image

            small = io.BytesIO()
            image = Image.open(io.BytesIO(data)).convert("RGB").quantize(colors=64, method=2)
            image.save(small, format="PNG", optimize=True)
            data = small.getvalue() if small.tell() < len(data) else data
        except Exception:  # noqa: BLE001 - keep the full-colour PNG
            pass
        return base64.b64encode(data).decode("ascii")


def _style(ax, title):
    ax.set_title(title, fontsize=8)
    ax.tick_params(labelsize=6)


def _arm_points(thetas, lengths):
    total = np.cumsum(np.asarray(thetas, dtype=float))
    lengths = np.asarray(lengths, dtype=float)
    xs = np.concatenate([[0.0], np.cumsum(lengths * np.cos(total))])
    ys = np.concatenate([[0.0], np.cumsum(lengths * np.sin(total))])
    return xs, ys


def _draw_arm(ax, thetas, lengths, colour, label, ls="-", lw=2.5, alpha=1.0):
    xs, ys = _arm_points(thetas, lengths)
    ax.plot(xs, ys, ls, color=colour, lw=lw, alpha=alpha, label=label, solid_capstyle="round")
    ax.plot(xs[:-1], ys[:-1], "o", color="white", mec=colour, mew=1.5, ms=5, alpha=alpha)
    ax.plot(xs[-1], ys[-1], "o", color=colour, ms=4, alpha=alpha)
    return xs, ys


def _solutions(x, width):
    """Rows of ``width`` joint angles from a received/expected value, or []."""
    if x is None:
        return []
    arr = np.asarray(x, dtype=float)
    if arr.size == 0 or arr.size % width:
        return []
    rows = arr.reshape(-1, width)
    return [r for r in rows if np.all(np.isfinite(r))][:4]


def _planar_finish(ax, reach=None):
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.plot(0, 0, "s", color="0.3", ms=5)
    if reach:
        t = np.linspace(0, 2 * np.pi, 120)
        for r in reach:
            if r > 0:
                ax.plot(r * np.cos(t), r * np.sin(t), ":", color="0.75", lw=0.8)
    ax.legend(fontsize=6, loc="best", framealpha=0.7)


def _fig_ex05(name, case):
    """Expected arm(s) grey, the student's in colour, the target as a cross."""
    args = case["args"]
    expected, received = case["expected"], case["received"]
    layouts = {"ik_2link": (4, 2, 2), "ik_2link_closest": (4, 2, 2), "ik_3link": (6, 3, 3),
               "ik_1link": (3, 2, 1), "fk_2link": (4, 2, 2)}
    if name not in layouts:
        return None
    n_args, _, width = layouts[name]
    a = _floats(args, n_args)
    if a is None:
        return None
    cv = _Canvas()
    ax = cv.ax
    if name == "fk_2link":
        t0, t1, L1, L2 = a
        if received is None or np.asarray(received, dtype=float).size != 2:
            return None
        _draw_arm(ax, [t0, t1], [L1, L2], _GREY, "the arm at (θ0, θ1)")
        if expected is not None:
            ax.plot(*np.asarray(expected, dtype=float).reshape(2), "x", color="C3", ms=9, mew=2,
                    label="expected tip")
        rx, ry = np.asarray(received, dtype=float).reshape(2)
        if math.isfinite(rx) and math.isfinite(ry):
            ax.plot(rx, ry, "o", color="C0", ms=7, label="your tip")
        _planar_finish(ax, reach=[L1 + L2])
        _style(ax, f"{name}(θ0={t0:.3g}, θ1={t1:.3g})")
        return cv.png_base64()
    if name == "ik_1link":
        x, y, L1 = a
        lengths = [L1]
        target = (x, y)
        exp_rows = [np.array([float(expected)])] if expected is not None and np.size(expected) == 1 else []
        got_rows = _solutions(received, 1)
        title = f"{name}: target ({x:.3g}, {y:.3g})"
    elif name == "ik_3link":
        x, y, phi, L1, L2, L3 = a
        lengths = [L1, L2, L3]
        target = (x, y)
        exp_rows, got_rows = _solutions(expected, 3), _solutions(received, 3)
        title = f"{name}: target ({x:.3g}, {y:.3g}), φ={phi:.3g}"
    else:
        x, y, L1, L2 = a
        lengths = [L1, L2]
        target = (x, y)
        exp_rows, got_rows = _solutions(expected, 2), _solutions(received, 2)
        title = f"{name}: target ({x:.3g}, {y:.3g})"
    if received is None:
        return None
    for k, sol in enumerate(exp_rows):
        _draw_arm(ax, sol, lengths, _GREY, "expected" if k == 0 else None, lw=4, alpha=0.6,
                  ls="-" if k == 0 else "--")
    for k, sol in enumerate(got_rows):
        _draw_arm(ax, sol, lengths, _COLOURS[k % len(_COLOURS)], f"yours #{k + 1}" if len(got_rows) > 1
                  else "yours", lw=2)
    ax.plot(*target, "x", color="C3", ms=10, mew=2, label="target")
    if not got_rows:
        empty = np.asarray(received, dtype=float).size == 0
        ax.text(0.5, 0.02, "you returned no solution" if empty else "your answer cannot be drawn (NaN?)",
                transform=ax.transAxes, ha="center", fontsize=7, color="C3")
    if not exp_rows and name in ("ik_2link", "ik_3link"):
        ax.text(0.5, 0.94, "out of reach: expected []", transform=ax.transAxes, ha="center",
                fontsize=7, color="0.3")
    reach = [sum(lengths)] if name != "ik_3link" else None
    if name in ("ik_2link", "ik_2link_closest"):
        reach = [L1 + L2, abs(L1 - L2)]
    _planar_finish(ax, reach=reach)
    _style(ax, title)
    return cv.png_base64()


def _as_pose(x):
    """A 4x4 float array from a 4x4 (or a 3x3 rotation block), or None."""
    if x is None:
        return None
    arr = np.asarray(x, dtype=float)
    if arr.shape == (3, 3):
        T = np.eye(4)
        T[:3, :3] = arr
        arr = T
    if arr.shape != (4, 4) or not np.all(np.isfinite(arr)):
        return None
    return arr


def _planar(T):
    return bool(np.allclose(T[2, :2], 0, atol=1e-9) and np.allclose(T[:2, 2], 0, atol=1e-9))


#: A house in the x-y plane with a chimney on the right (so that mirror images show).
_HOUSE = np.array([[0, 0], [1, 0], [1, 0.6], [0.8, 0.76], [0.8, 0.95], [0.68, 0.95], [0.68, 0.86],
                   [0.5, 1.0], [0, 0.6], [0, 0]], dtype=float)


def _scale(*vectors):
    m = max([float(np.linalg.norm(v)) for v in vectors if v is not None] + [0.0])
    return max(1.0, 0.35 * m)


def _house_figure(title, Te, Tr, pivot=None):
    cv = _Canvas()
    ax = cv.ax
    s = _scale(Te[:3, 3], Tr[:3, 3], pivot)
    pts = np.c_[_HOUSE * s, np.zeros(len(_HOUSE)), np.ones(len(_HOUSE))].T
    ax.plot(pts[0], pts[1], ":", color="0.7", lw=1, label="before")
    e, r = Te @ pts, Tr @ pts
    ax.fill(e[0], e[1], color=_GREY, alpha=0.35, lw=0)
    ax.plot(e[0], e[1], "-", color=_GREY, lw=3, label="expected")
    ax.plot(r[0], r[1], "-", color="C0", lw=1.8, label="yours")
    if pivot is not None:
        ax.plot(pivot[0], pivot[1], "+", color="C3", ms=9, mew=2, label="p")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.plot(0, 0, "s", color="0.3", ms=4)
    ax.legend(fontsize=6, loc="best", framealpha=0.7)
    _style(ax, title)
    return cv.png_base64()


def _triads_figure(title, Te, Tr, base=True):
    """The expected frame (grey) and the received one (x red, y green, z blue) in 3-D."""
    cv = _Canvas(three_d=True, size=(3.5, 3.3))
    ax = cv.ax
    origins = [np.zeros(3), Te[:3, 3], Tr[:3, 3]]
    span = float(np.ptp(np.array(origins), axis=0).max())
    length = max(0.4 * span, 1.0)
    if base:
        for k in range(3):
            ax.plot(*zip(np.zeros(3), length * 0.5 * np.eye(3)[k]), color="0.75", lw=1)
    for T, colours, lw, label in ((Te, (_GREY,) * 3, 4.5, "expected"),
                                  (Tr, ("r", "g", "b"), 2.0, "yours (x, y, z)")):
        o = T[:3, 3]
        if np.linalg.norm(o) > 1e-9:
            ax.plot(*zip(np.zeros(3), o), ":", color=colours[0] if label == "expected" else "C0", lw=1)
        for k in range(3):
            ax.plot(*zip(o, o + length * T[:3, k]), color=colours[k], lw=lw,
                    label=label if k == 0 else None, alpha=0.7 if label == "expected" else 1.0)
        for k, axis in enumerate("xyz"):
            ax.text(*(o + 1.12 * length * T[:3, k]), axis, fontsize=7, color=colours[k])
    pts = np.array(origins + [T[:3, 3] + length * T[:3, k] for T in (Te, Tr) for k in range(3)])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 1e-6)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.tick_params(labelsize=5, pad=0)
    ax.set_xlabel("x", fontsize=6, labelpad=-8)
    ax.set_ylabel("y", fontsize=6, labelpad=-8)
    ax.set_zlabel("z", fontsize=6, labelpad=-8)
    ax.legend(fontsize=6, loc="upper left", framealpha=0.7)
    ax.set_title(title, fontsize=8)
    return cv.png_base64()


def _short_args(name, args, limit=40):
    parts = []
    for a in args if isinstance(args, list) else []:
        a = _decode_arg(a)
        if isinstance(a, (int, float)) and not isinstance(a, bool):
            parts.append(f"{a:.3g}")
        elif isinstance(a, np.ndarray) and a.size <= 3:
            parts.append("(" + ", ".join(f"{v:.3g}" for v in a.reshape(-1)) + ")")
        elif isinstance(a, str):
            parts.append(a[:10])
        else:
            parts.append("…")
    text = ", ".join(parts)
    return f"{name}({text if len(text) <= limit else text[:limit - 1] + '…'})"


def _fig_ex01(name, case):
    Te, Tr = _as_pose(case["expected"]), _as_pose(case["received"])
    if Te is None or Tr is None:
        return None
    title = _short_args(name, case["args"])
    pivot = None
    if name == "rotate_about" and isinstance(case["args"], list) and case["args"]:
        p = _decode_arg(case["args"][0])
        if isinstance(p, np.ndarray) and p.size == 3 and np.all(np.isfinite(p)):
            pivot = p.reshape(3)
    if _planar(Te) and _planar(Tr):
        return _house_figure(title, Te, Tr, pivot)
    return _triads_figure(title, Te, Tr)


def _fig_ex03(name, case):
    Te, Tr = _as_pose(case["expected"]), _as_pose(case["received"])
    if Te is None or Tr is None:
        return None
    args = case["args"]
    if name == "frame_to_frame" and isinstance(args, list) and len(args) >= 4:
        title = f"frame_to_frame(…, {str(args[2])[:12]!s} → {str(args[3])[:12]!s})"
    elif name == "chain_fk" and isinstance(args, list) and args and isinstance(args[0], list):
        title = f"chain_fk({len(args[0])} joint(s))"
    else:
        title = _short_args(name, args)
    return _triads_figure(title, Te, Tr)


_DRAWERS = {"ex01": _fig_ex01, "ex03": _fig_ex03, "ex05": _fig_ex05}


def figures(report, limit: int = MAX_FIGURES) -> dict:
    """``{test name: [base64 png, ...]}``: at most ``limit`` pictures, one per failing test first."""
    draw = _DRAWERS.get(report.exercise)
    out: dict = {}
    if draw is None or limit <= 0:
        return out
    queues = [(t.name, list(plain_cases(t))) for t in report.tests if t.status != "passed"]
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
    """The whole page for a list of :class:`runner.Report`."""
    reports = list(reports)
    rows = "".join(
        f'<tr><td><a href="#s{k}">{_esc(r.path)}</a></td><td>{_esc(r.exercise)}</td>'
        f"<td class=\"num\">{_esc(f'{r.score:g}')} / {_esc(f'{r.max_score:g}')}</td>"
        f"<td>{_bar(r.score, r.max_score)}</td></tr>"
        for k, r in enumerate(reports))
    body = "\n".join(_submission(k, r) for k, r in enumerate(reports))
    stamp = time.strftime("%Y-%m-%d %H:%M")
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
            "style-src 'unsafe-inline'\">\n"
            f"<title>{_esc(title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n"
            f"<h1>{_esc(title)}</h1>\n<p class=\"meta\">{len(reports)} submission(s), {_esc(stamp)}. "
            "Pictures: the expected answer in grey, yours in colour, targets as crosses.</p>\n"
            "<table><tr><th>submission</th><th>exercise</th><th>score</th><th></th></tr>"
            f"{rows}</table>\n{body}\n</body>\n</html>\n")
