"""The picture toolkit of ``--html``: small PNG figures drawn from plain numbers.

Generic pieces only; what to draw for which exercise lives in the exercise's
spec (``Spec.draw``, in ``specs/exNN/answers.py``).  The inputs are the plain
case data of :meth:`autograder.results.FailingCase.to_dict`: lists of floats
and the wire's tagged arrays, never an object from the child.

matplotlib is imported only when a picture is drawn (inside :class:`Canvas`),
never by ``import autograder.drawing``; it draws on the Agg canvas, without
pyplot.
"""

from __future__ import annotations

import base64
import io
import math

import numpy as np

__all__ = [
    "DPI", "GREY", "COLOURS", "Canvas", "style", "arm_points", "draw_arm", "planar_finish",
    "solutions", "as_pose", "is_planar", "house_figure", "triads_figure", "decode_arg", "floats",
    "short_args",
]

#: Resolution of the pictures (a 3-inch figure is about 210 pixels wide).
DPI = 70
#: The colour of the expected answer.
GREY = "0.55"
#: The colours of the student's answers, in turn.
COLOURS = ("C0", "C1", "C2", "C4")


# ----------------------------------------------------------------------------- plain numbers


def decode_arg(x):
    """One argument of a plain case as a float, a float array, or the tagged data as is.

    Parameters
    ----------
    x : object
        A plain argument: a number, a nested list, a wire-tagged array
        (``{"__nd__": ...}``) or other tagged data.

    Returns
    -------
    object
        A float array for lists and tagged arrays of numbers, else ``x``
        unchanged (only numbers are used for drawing).
    """
    if isinstance(x, dict) and "__nd__" in x:
        return np.asarray(x["__nd__"], dtype=float)
    if isinstance(x, list):
        try:
            return np.asarray(x, dtype=float)
        except (TypeError, ValueError):
            return x
    return x


def floats(args, n):
    """The first ``n`` arguments as finite floats.

    Parameters
    ----------
    args : list
        The plain arguments of a case.
    n : int

    Returns
    -------
    list of float or None
        None when there are fewer than ``n``, or one is not a finite number.
    """
    if not isinstance(args, list) or len(args) < n:
        return None
    try:
        vals = [float(a) for a in args[:n]]
    except (TypeError, ValueError):
        return None
    return vals if all(math.isfinite(v) for v in vals) else None


def solutions(x, width):
    """Rows of ``width`` joint angles from a received or expected value.

    Parameters
    ----------
    x : array_like or None
    width : int
        The number of joints.

    Returns
    -------
    list of numpy.ndarray
        At most 4 finite rows; ``[]`` when ``x`` is None, empty or not a
        multiple of ``width``.
    """
    if x is None:
        return []
    arr = np.asarray(x, dtype=float)
    if arr.size == 0 or arr.size % width:
        return []
    rows = arr.reshape(-1, width)
    return [r for r in rows if np.all(np.isfinite(r))][:4]


def as_pose(x):
    """A 4x4 pose from a 4x4 or a 3x3 rotation block.

    Parameters
    ----------
    x : array_like or None

    Returns
    -------
    numpy.ndarray or None
        A finite 4x4 float array (a 3x3 is embedded in the identity), else None.
    """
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


def is_planar(T) -> bool:
    """True when the 4x4 ``T`` keeps the x-y plane (no z coupling).

    Parameters
    ----------
    T : numpy.ndarray
        A 4x4 pose.
    """
    return bool(np.allclose(T[2, :2], 0, atol=1e-9) and np.allclose(T[:2, 2], 0, atol=1e-9))


def short_args(name, args, limit=40):
    """A short call for a picture's title, e.g. ``"rot_z(1.57)"``.

    Parameters
    ----------
    name : str
        The function's name.
    args : list
        The plain arguments (numbers and small vectors are shown, the rest as ``…``).
    limit : int
        The most characters between the brackets.

    Returns
    -------
    str
    """
    parts = []
    for a in args if isinstance(args, list) else []:
        a = decode_arg(a)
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


# ----------------------------------------------------------------------------- the canvas


class Canvas:
    """A small matplotlib figure on the Agg canvas (no pyplot, no global backend switch).

    Parameters
    ----------
    three_d : bool
        A 3-D axes instead of a 2-D one.
    size : tuple of float
        The figure's size in inches.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
    ax : matplotlib.axes.Axes
    """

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
        """The figure as a base64 PNG, quantized to 64 colours when that is smaller."""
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


def style(ax, title):
    """The common look: a small title and small tick labels.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    title : str
    """
    ax.set_title(title, fontsize=8)
    ax.tick_params(labelsize=6)


# ----------------------------------------------------------------------------- planar arms


def arm_points(thetas, lengths):
    """The joint positions of a planar serial arm, base at the origin.

    Parameters
    ----------
    thetas : array_like
        Relative joint angles (radians).
    lengths : array_like
        Link lengths.

    Returns
    -------
    xs, ys : numpy.ndarray
        ``len(lengths) + 1`` points, from the base to the tip.
    """
    total = np.cumsum(np.asarray(thetas, dtype=float))
    lengths = np.asarray(lengths, dtype=float)
    xs = np.concatenate([[0.0], np.cumsum(lengths * np.cos(total))])
    ys = np.concatenate([[0.0], np.cumsum(lengths * np.sin(total))])
    return xs, ys


def draw_arm(ax, thetas, lengths, colour, label, ls="-", lw=2.5, alpha=1.0):
    """Draw a planar arm: links, hollow joints and a filled tip.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    thetas, lengths : array_like
        As in :func:`arm_points`.
    colour : str
    label : str or None
        The legend entry (None: none).
    ls, lw, alpha
        Line style, width and opacity of the links.

    Returns
    -------
    xs, ys : numpy.ndarray
        The points drawn (see :func:`arm_points`).
    """
    xs, ys = arm_points(thetas, lengths)
    ax.plot(xs, ys, ls, color=colour, lw=lw, alpha=alpha, label=label, solid_capstyle="round")
    ax.plot(xs[:-1], ys[:-1], "o", color="white", mec=colour, mew=1.5, ms=5, alpha=alpha)
    ax.plot(xs[-1], ys[-1], "o", color=colour, ms=4, alpha=alpha)
    return xs, ys


def planar_finish(ax, reach=None):
    """Finish a planar picture: equal aspect, grid, the base, reach circles, the legend.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    reach : list of float, optional
        Radii of dotted circles around the base (non-positive ones are skipped).
    """
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.plot(0, 0, "s", color="0.3", ms=5)
    if reach:
        t = np.linspace(0, 2 * np.pi, 120)
        for r in reach:
            if r > 0:
                ax.plot(r * np.cos(t), r * np.sin(t), ":", color="0.75", lw=0.8)
    ax.legend(fontsize=6, loc="best", framealpha=0.7)


# ----------------------------------------------------------------------------- poses

#: A house in the x-y plane with a chimney on the right (so that mirror images show).
_HOUSE = np.array([[0, 0], [1, 0], [1, 0.6], [0.8, 0.76], [0.8, 0.95], [0.68, 0.95], [0.68, 0.86],
                   [0.5, 1.0], [0, 0.6], [0, 0]], dtype=float)


def _scale(*vectors):
    m = max([float(np.linalg.norm(v)) for v in vectors if v is not None] + [0.0])
    return max(1.0, 0.35 * m)


def house_figure(title, Te, Tr, pivot=None) -> str:
    """A small house in the x-y plane moved by the expected and by the received pose.

    Parameters
    ----------
    title : str
    Te, Tr : numpy.ndarray
        The expected and the received 4x4 pose (see :func:`as_pose`).
    pivot : numpy.ndarray, optional
        A point to mark with a cross (e.g. the pivot of a rotation about a point).

    Returns
    -------
    str
        The base64 PNG.
    """
    cv = Canvas()
    ax = cv.ax
    s = _scale(Te[:3, 3], Tr[:3, 3], pivot)
    pts = np.c_[_HOUSE * s, np.zeros(len(_HOUSE)), np.ones(len(_HOUSE))].T
    ax.plot(pts[0], pts[1], ":", color="0.7", lw=1, label="before")
    e, r = Te @ pts, Tr @ pts
    ax.fill(e[0], e[1], color=GREY, alpha=0.35, lw=0)
    ax.plot(e[0], e[1], "-", color=GREY, lw=3, label="expected")
    ax.plot(r[0], r[1], "-", color="C0", lw=1.8, label="yours")
    if pivot is not None:
        ax.plot(pivot[0], pivot[1], "+", color="C3", ms=9, mew=2, label="p")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.plot(0, 0, "s", color="0.3", ms=4)
    ax.legend(fontsize=6, loc="best", framealpha=0.7)
    style(ax, title)
    return cv.png_base64()


def triads_figure(title, Te, Tr, base=True) -> str:
    """The expected frame (grey) and the received one (x red, y green, z blue) in 3-D.

    Parameters
    ----------
    title : str
    Te, Tr : numpy.ndarray
        The expected and the received 4x4 pose (see :func:`as_pose`).
    base : bool
        Also draw the base frame's axes, faintly.

    Returns
    -------
    str
        The base64 PNG.
    """
    cv = Canvas(three_d=True, size=(3.5, 3.3))
    ax = cv.ax
    origins = [np.zeros(3), Te[:3, 3], Tr[:3, 3]]
    span = float(np.ptp(np.array(origins), axis=0).max())
    length = max(0.4 * span, 1.0)
    if base:
        for k in range(3):
            ax.plot(*zip(np.zeros(3), length * 0.5 * np.eye(3)[k]), color="0.75", lw=1)
    for T, colours, lw, label in ((Te, (GREY,) * 3, 4.5, "expected"),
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
