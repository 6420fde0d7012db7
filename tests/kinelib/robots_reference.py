"""The robots' tables read straight from ``reference/robots.md``: the tests' independent truth.

kinelib keeps every robot number once (``kinelib.robots.CALLIOPE_TABLE``, ``COZMO_TABLE``);
the tests do not copy them again, nor read them back from kinelib: they read the reference
document those numbers were copied from, so a slip in either shows.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

REFERENCE = Path(__file__).resolve().parents[2] / "reference" / "robots.md"


@dataclass(frozen=True)
class Row:
    """One frame of a table: kinelib's name for it, its parent, the type's first word, the DH numbers
    (mm, radians), and the q range when the row gives one (radians, or plain numbers as printed)."""

    name: str
    parent: str | None
    kind: str
    theta: float
    d: float
    alpha: float
    r: float
    q_offset: float
    limits: tuple[float, float] | None


def _frame(cell):
    """kinelib's name for a frame cell: ``cor (centre of rotation)`` is ``cor``; the frames the .kin file
    leaves unnamed, ``(axle, unnamed)`` and ``(camera mount, unnamed)``, are ``axle`` and ``camera_mount``."""
    cell = cell.strip()
    if cell in ("-", ""):
        return None
    if cell.startswith("("):
        cell = cell[1:].split(",")[0]
    return cell.split(" (")[0].replace(" ", "_")


def _number(cell):
    """A cell as a number in mm or radians: ``−45.613°`` in degrees, ``π/2``, a plain ``130.5``; blank is 0."""
    text = cell.strip().replace("−", "-")
    if not text:
        return 0.0
    if "π" in text:
        sign = -1.0 if text.startswith("-") else 1.0
        return sign * math.pi / float(text.lstrip("-").replace("π/", "") or 1)
    if text.endswith("°"):
        return math.radians(float(text[:-1]))
    return float(text)


def _range(cell):
    """``−150° .. 75°`` (radians), ``−100 .. 100`` or ``-0.19827 .. 0.79252 (...)`` (as printed); else None."""
    m = re.match(r"\s*([-−\d.]+°?)\s*\.\.\s*([-−\d.]+°?)", cell)
    return None if m is None else (_number(m.group(1)), _number(m.group(2)))


def reference_table(robot):
    """The first table after the heading that starts with ``## <robot>``: frame name -> :class:`Row`."""
    lines = REFERENCE.read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(f"## {robot}"))
    table = []
    for line in lines[start + 1:]:
        if line.startswith("|"):
            table.append([c.strip() for c in line.strip().strip("|").split("|")])
        elif table:
            break
    header, rows = table[0], table[2:]  # table[1] is the |---| line
    out = {}
    for cells in rows:
        c = dict(zip(header, cells))
        name = _frame(c["frame"])
        out[name] = Row(name, _frame(c["parent"]), c["type"].split()[0], _number(c["θ"]), _number(c["d"]),
                        _number(c["α"]), _number(c["r"]), _number(c.get("qOffset", "")),
                        _range(c.get("min .. max", c.get("q range / value", ""))))
    return out
