"""Write ``tests/kinelib/data/calliope.urdf`` from ``reference/robots.md``'s Calliope5KP table.

The table (Tekkotsu's ``project/ms/config/Calliope5KP.kin``: θ, d, α, r, qOffset, min .. max per
frame, mm and degrees) is read from the markdown itself, not from kinelib, so that
``tests/kinelib/test_kinelib_urdf.py`` compares two independent routes to the same robot:
``kinelib.robots.calliope()`` (the table retyped in ``kinelib/robots.py``) and ``kinelib.urdf.read_urdf``
of this file.

Each row places its frame by ``RotZ(θ)·TransZ(d)·TransX(r)·RotX(α)`` in its parent's frame, then a movable
joint turns about the new z by ``q + qOffset`` (``reference/robots.md``).  As a URDF joint: ``<origin>`` is
that placement times ``RotZ(qOffset)`` (xyz = (r cos θ, r sin θ, d), rpy read off the rotation), the axis
is z, the limits are min .. max in radians.  Naming: a movable frame ``X`` becomes the joint ``X`` with the
child link ``X_link`` (URDF keeps joints and links apart; kinelib's frames share one namespace), a fixed
frame ``X`` becomes the link ``X`` below the fixed joint ``X_fixed``.  The wheels are ``continuous`` (the
.kin file's −100 .. 100 are not angles).  Lengths are written in metres, as URDF wants them.

Run: ``python tools/calliope_urdf.py`` (plain Python, numpy only); it rewrites the file.
"""

from __future__ import annotations

import math
import pathlib
import re
from decimal import Decimal

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SOURCE = ROOT / "reference" / "robots.md"
TARGET = ROOT / "tests" / "kinelib" / "data" / "calliope.urdf"


def _number(text):
    text = text.replace("−", "-").replace("°", "").strip()
    return Decimal(text) if text else Decimal(0)


def _name(text):
    text = text.strip()
    match = re.fullmatch(r"\((.*?)(,\s*unnamed)?\)", text)
    if match:
        text = match.group(1)
    return text.replace(" ", "_")


def rows():
    """The Calliope5KP table of reference/robots.md, one dict per frame, parents first."""
    lines = SOURCE.read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("## Calliope5KP"))
    out = []
    for line in lines[start:]:
        if out and not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 9 or cells[0] in ("frame", "---") or set(cells[0]) <= {"-"}:
            continue
        frame, parent, kind, theta, d, alpha, r, offset, limits = cells
        lo = hi = None
        if ".." in limits:
            lo, hi = (_number(v) for v in limits.split(".."))
        out.append(dict(frame=_name(frame), parent=None if parent == "-" else _name(parent),
                        kind=kind.split()[0], theta=_number(theta), d=_number(d), alpha=_number(alpha),
                        r=_number(r), offset=_number(offset), lo=lo, hi=hi))
    return out


def _rpy(R):
    """roll, pitch, yaw with R = RotZ(yaw)·RotY(pitch)·RotX(roll) (URDF's rpy)."""
    yaw = math.atan2(R[1, 0], R[0, 0])
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    roll = math.atan2(R[2, 1], R[2, 2])
    return roll, pitch, yaw


def _rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    if axis == "z":
        return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _g(x):
    x = 0.0 if abs(x) < 1e-15 else x
    return repr(float(x))  # the shortest text that reads back as the same float


def urdf():
    table = rows()
    kinds = {row["frame"]: row["kind"] for row in table}

    def link_of(frame):
        return frame if kinds[frame] == "fixed" else f"{frame}_link"

    out = ['<?xml version="1.0"?>',
           "<!-- Calliope5KP (Tekkotsu, project/ms/config/Calliope5KP.kin) from reference/robots.md's table,",
           "     written by tools/calliope_urdf.py: lengths in metres, angles in radians.  A movable frame X of the",
           "     table is joint X with child link X_link; a fixed frame X is link X below joint X_fixed. -->",
           '<robot name="Calliope5KP">']
    for row in table:
        out.append(f'  <link name="{link_of(row["frame"])}"/>')
    for row in table:
        if row["parent"] is None:
            continue
        theta, alpha, offset = (math.radians(float(row[k])) for k in ("theta", "alpha", "offset"))
        R = _rot("z", theta) @ _rot("x", alpha) @ _rot("z", offset)
        xyz = [float(row["r"]) * math.cos(theta), float(row["r"]) * math.sin(theta), float(row["d"])]
        xyz = " ".join(_g(v / 1000) for v in xyz)
        rpy = " ".join(_g(v) for v in _rpy(R))
        frame = row["frame"]
        if row["kind"] == "fixed":
            name, kind = f"{frame}_fixed", "fixed"
        else:
            name, kind = frame, ("continuous" if frame.startswith("WHEEL") else "revolute")
        out.append(f'  <joint name="{name}" type="{kind}">')
        out.append(f'    <parent link="{link_of(row["parent"])}"/>')
        out.append(f'    <child link="{link_of(frame)}"/>')
        out.append(f'    <origin xyz="{xyz}" rpy="{rpy}"/>')
        if kind != "fixed":
            out.append('    <axis xyz="0 0 1"/>')
        if kind == "revolute":
            lo, hi = (_g(math.radians(float(v))) for v in (row["lo"], row["hi"]))
            out.append(f'    <limit lower="{lo}" upper="{hi}" effort="1" velocity="1"/>')
        out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    TARGET.parent.mkdir(parents=True, exist_ok=True)
    TARGET.write_text(urdf(), encoding="utf-8")
    print(f"wrote {TARGET.relative_to(ROOT)} ({len(rows())} frames)")
