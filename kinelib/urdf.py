"""Robots as files: read a URDF into a :class:`~kinelib.tree.KinematicTree`.

The Unified Robot Description Format (ROS's ``urdf`` package, the XML
specification at wiki.ros.org/urdf/XML) describes a robot as links joined by
joints.  :func:`read_urdf` reads the kinematic part of one:

- ``revolute``, ``continuous``, ``prismatic`` and ``fixed`` joints, their
  ``<origin xyz=".." rpy=".."/>`` (rpy is roll about x, then pitch about y, then
  yaw about z of the parent's axes, ``R = RotZ(y)·RotY(p)·RotX(r)``, the same as
  :func:`kinelib.orientation.matrix_from_rpy`), their ``<axis xyz=".."/>`` in any
  direction (default ``1 0 0``, as the specification says; normalised here, so a
  prismatic joint's value is the distance moved), ``<limit lower upper>``
  and ``<mimic joint multiplier offset>``;
- everything else is ignored, not refused: meshes and other geometry, inertials,
  materials, transmissions, Gazebo tags.

**Units.** URDF lengths are metres; kinelib works in millimetres, so with
``units="mm"`` (the default) every ``xyz``, every prismatic limit and every
prismatic mimic offset is multiplied by 1000 (exactly, in decimal: ``0.089159``
becomes ``89.159``).  Angles stay radians.  ``units="m"`` keeps metres, for
comparing with another URDF library's numbers.

**How an axis in any direction fits a kinelib tree.** A kinelib joint turns or
slides along its own frame's z axis, and a frame is placed in its parent by four
DH numbers (:mod:`kinelib.tree`), not by an arbitrary transform.  So one URDF
joint becomes a few frames, all exact:

1. the **joint frame**, named after the URDF joint (its value is ``q[joint]``):
   z along the URDF axis, placed by one DH row found from the common normal of
   the parent link's z axis and the joint's axis line (the classic DH
   construction: any line can be reached from a frame's z axis by one
   ``RotZ·TransZ·TransX·RotX``);
2. the **child link's frame**, named after the URDF link, fixed below the joint
   frame at the constant transform that puts it where the URDF puts it (at
   q = 0 the URDF's child frame is the joint's ``origin``, and
   ``origin · Rot(axis, q) = joint frame · RotZ(q) · constant``);
3. when that constant transform is not one DH row, one fixed frame between
   them, named ``"<joint>[1]"`` (every rigid transform is at most two DH rows:
   the first reaches the target's z axis, the second turns about it and slides
   along it);
4. when an axis is nearly but not exactly parallel to its parent's z axis
   (0 < angle < 1e-3 rad), a fixed frame ``"<joint>[0]"`` turned by
   ``RotX(π/2)`` before the joint frame, so that no common normal is found far
   away with long numbers that cancel (the same for a fixed joint's frames,
   then numbered from 1).  Axes within 1e-12 rad of parallel are taken as
   parallel (an error of at most 1e-9 mm per metre).

A fixed joint is steps 2 and 3 only.  The trees' routes multiply constant
frames together once (:class:`~kinelib.tree.Route`), so the extra frames cost
nothing per call; FK of a link's frame and :func:`kinelib.ik.jacobian` see the
URDF's robot exactly.

Errors name the element: floating and planar joints (kinelib's trees have no
6-degree-of-freedom joint, and its planar joint is not URDF's), a link with two
parents, a loop, a missing or unknown link, a zero axis, a mimic of an unknown
joint, a bad number.  A file is read only if it is at most :data:`MAX_BYTES`
long and holds no ``<!DOCTYPE`` or ``<!ENTITY`` (the XML features behind
entity-expansion attacks, which a URDF never needs).

Examples
--------
>>> import numpy as np
>>> robot = read_urdf('''
... <robot name="two_link">
...   <link name="base"/> <link name="upper"/> <link name="tip"/>
...   <joint name="shoulder" type="revolute">
...     <parent link="base"/> <child link="upper"/>
...     <origin xyz="0 0 0.1" rpy="0 0 0"/> <axis xyz="0 1 0"/>
...     <limit lower="-2" upper="2" effort="1" velocity="1"/>
...   </joint>
...   <joint name="tool" type="fixed">
...     <parent link="upper"/> <child link="tip"/> <origin xyz="0.25 0 0"/>
...   </joint>
... </robot>''')
>>> robot.joints
['shoulder']
>>> np.round(robot.position("tip", {"shoulder": np.pi / 2}), 9) + 0.0   # mm; turning about y tips x down
array([   0.,    0., -150.])
"""

from __future__ import annotations

import math
import os
import warnings
import xml.etree.ElementTree as ET
from decimal import Decimal, InvalidOperation

import numpy as np

from .dh import dh_matrix
from .orientation import matrix_from_rpy
from .tree import KinematicTree

__all__ = ["read_urdf", "MAX_BYTES", "SUPPORTED_JOINTS"]

#: The largest URDF :func:`read_urdf` reads (bytes); the biggest real robots' files are a few hundred kB.
MAX_BYTES = 8 * 2**20

#: The URDF joint types :func:`read_urdf` understands.
SUPPORTED_JOINTS = ("revolute", "continuous", "prismatic", "fixed")

_UNITS = {"mm": Decimal(1000), "m": Decimal(1)}
_TOL = 1e-12
#: Lines closer than this to parallel (sin of their angle) are taken as parallel: an error of at most 1e-9 mm per m.
_PARALLEL = 1e-12
#: Below this sin of their angle (and above _PARALLEL) a line is reached round a tilted frame, see _rows_to_line.
_STEEP = 1e-3
_TILT = (0.0, 0.0, 0.0, math.pi / 2)


class _Reader:
    def __init__(self, units):
        if units not in _UNITS:
            raise ValueError(f"units must be 'mm' (kinelib's unit) or 'm' (the URDF's own), got {units!r}")
        self.units = units
        self.scale = _UNITS[units]

    # ----------------------------------------------------------------- numbers
    def numbers(self, element, attribute, where, count, default, length=False):
        text = element.get(attribute) if element is not None else None
        if text is None:
            return list(default)
        parts = text.split()
        if len(parts) != count:
            raise ValueError(f"{where}: {attribute}=\"{text}\" must be {count} numbers separated by spaces")
        out = []
        for part in parts:
            try:
                value = Decimal(part)
            except InvalidOperation:
                raise ValueError(f"{where}: {attribute}=\"{text}\" holds {part!r}, which is not a number") from None
            if not value.is_finite():
                raise ValueError(f"{where}: {attribute}=\"{text}\" must be finite")
            out.append(float(value * self.scale) if length else float(value))
        return out

    def number(self, element, attribute, where, default, length=False):
        return self.numbers(element, attribute, where, 1, [default], length)[0]

    def length(self, value):
        """A length in the output's unit, without the last-bit noise of a float product."""
        return round(value, 9 if self.units == "mm" else 12) + 0.0


def _tidy_angle(a):
    """An angle in (−π, π], with values within 1e-12 of a multiple of π/2 made exactly that."""
    a = math.atan2(math.sin(a), math.cos(a))
    k = round(a / (math.pi / 2))
    if abs(a - k * math.pi / 2) < _TOL:
        a = k * math.pi / 2
    return (math.pi if a == -math.pi else a) + 0.0


def _dh_to_line(c, u):
    """One DH row ``(d, θ, r, α)`` whose frame has its z axis on the line ``c + s·u`` (|u| = 1).

    The x axis is the common normal of the parent's z axis and the line (Craig §3.4,
    Lynch & Park §C.1); when they are parallel, the normal through the line's point
    c, and the frame's origin is at c's height.
    """
    sin_alpha = math.hypot(u[0], u[1])                 # |e_z × u|
    if sin_alpha > _PARALLEL:
        x = np.array([-u[1], u[0], 0.0]) / sin_alpha    # e_z × u, normalised
        b = float(u[2])                                 # e_z · u
        d_, e = -float(c[2]), -float(u @ c)             # e_z · w0 and u · w0, with w0 = −c
        den = sin_alpha * sin_alpha                     # 1 − b², without its cancellation
        t, s = (b * e - d_) / den, (e - b * d_) / den
        foot = c + s * u
        r = float(foot[:2] @ x[:2])
        return t, math.atan2(x[1], x[0]), r, math.atan2(sin_alpha, b)
    alpha = 0.0 if u[2] > 0 else math.pi
    rho = math.hypot(c[0], c[1])
    theta = math.atan2(c[1], c[0]) if rho > 1e-12 else 0.0
    return float(c[2]), theta, rho, alpha


def _rows_to_line(c, u, reader):
    """DH rows whose last frame has its z axis on the line ``c + s·u``: one row, or two round a tilted frame.

    When the line is nearly but not quite parallel to z (0 < sin α < 1e-3), the common
    normal's foot is far away and one row would be long numbers that cancel; the
    row ``RotX(π/2)`` first makes the line nearly perpendicular, which is well
    conditioned.
    """
    rows = []
    if _PARALLEL < math.hypot(u[0], u[1]) < _STEEP:
        rows.append(_TILT)
        R = dh_matrix(*_TILT)[:3, :3]
        c, u = R.T @ c, R.T @ u
    rows.append(_tidy_row(_dh_to_line(c, u), reader))
    return rows


def _product(rows):
    T = np.eye(4)
    for row in rows:
        T = T @ dh_matrix(*row)
    return T


def _dh_rows(T, reader):
    """``T`` as DH rows ``(d, θ, r, α)``: those reaching T's z axis, then, unless it is nothing, a turn and slide."""
    rows = _rows_to_line(T[:3, 3], T[:3, 2], reader)
    rest = np.linalg.solve(_product(rows), T)         # RotZ(θ)·TransZ(d), by construction
    theta, d = math.atan2(rest[1, 0], rest[0, 0]), float(rest[2, 3])
    last = rows[-1]
    if abs(theta) < _TOL and abs(d) < _TOL * max(1.0, abs(T[:3, 3]).max()):
        pass
    elif abs(last[2]) < _TOL and abs(last[3]) < _TOL:  # RotZ·TransZ twice: one row
        rows[-1] = _tidy_row((last[0] + d, last[1] + theta, 0.0, 0.0), reader)
    else:
        rows.append(_tidy_row((d, theta, 0.0, 0.0), reader))
    if not np.allclose(_product(rows), T, rtol=0, atol=1e-8 * max(1.0, np.abs(T).max())):
        raise RuntimeError(f"kinelib.urdf could not write the transform {T.tolist()} as DH rows: please report it")
    return rows


def _tidy_row(row, reader):
    d, theta, r, alpha = row
    return reader.length(d), _tidy_angle(theta), reader.length(r), _tidy_angle(alpha)


def _origin(reader, joint, where):
    origin = joint.find("origin")
    xyz = reader.numbers(origin, "xyz", f"{where} <origin>", 3, (0.0, 0.0, 0.0), length=True)
    rpy = reader.numbers(origin, "rpy", f"{where} <origin>", 3, (0.0, 0.0, 0.0))
    T = np.eye(4)
    T[:3, :3] = matrix_from_rpy(*rpy)
    T[:3, 3] = xyz
    return T


def _read_text(source):
    """The URDF's bytes from a path or from XML text, with the size and DOCTYPE checks."""
    if isinstance(source, bytes):
        data, label = source, "the URDF text"
    elif isinstance(source, str) and source.lstrip().startswith("<"):
        data, label = source.encode("utf-8"), "the URDF text"
    elif isinstance(source, (str, os.PathLike)):
        label = os.fspath(source)
        if not os.path.isfile(label):
            raise FileNotFoundError(f"no URDF file at {label!r} (pass a path, or the XML text itself)")
        size = os.path.getsize(label)
        if size > MAX_BYTES:
            raise ValueError(f"{label} is {size} bytes, more than read_urdf's limit of {MAX_BYTES} "
                             f"(kinelib.urdf.MAX_BYTES); a URDF that large is not a robot description")
        with open(label, "rb") as f:
            data = f.read(MAX_BYTES + 1)
    else:
        raise TypeError(f"source must be a path or the URDF's XML text, not {type(source).__name__}")
    if len(data) > MAX_BYTES:
        raise ValueError(f"{label} is more than read_urdf's limit of {MAX_BYTES} bytes (kinelib.urdf.MAX_BYTES)")
    upper = data.upper()
    for bad in (b"<!DOCTYPE", b"<!ENTITY"):
        if bad in upper:
            raise ValueError(f"{label} holds {bad.decode()}: read_urdf refuses document types and entities "
                             f"(a URDF needs neither, and entity expansion can blow up a parser)")
    _no_doctype(data, label)  # the same in any encoding (UTF-16 hides the bytes above), as defusedxml checks
    return data, label


class _Refused(Exception):
    pass


def _no_doctype(data, label):
    """Let expat read ``data`` once and stop at the first document type or entity declaration."""
    import xml.parsers.expat

    def refuse(*_):
        raise _Refused

    parser = xml.parsers.expat.ParserCreate()
    parser.StartDoctypeDeclHandler = parser.EntityDeclHandler = refuse
    try:
        parser.Parse(data, True)
    except _Refused:
        raise ValueError(f"{label} holds a document type or entity declaration: read_urdf refuses them (a URDF "
                         f"needs neither, and entity expansion can blow up a parser)") from None
    except xml.parsers.expat.ExpatError:
        pass  # ElementTree reports it, with its position


def read_urdf(source, *, units="mm", name=None) -> KinematicTree:
    """A :class:`~kinelib.tree.KinematicTree` of the robot in a URDF file (or URDF text).

    Frames: one per URDF link (its name), one per movable joint (its name, the key
    of its value in ``q``), and ``"<joint>[k]"`` where a placement needs more than
    one DH row; see the module docstring for how and why.  URDF keeps links and
    joints apart, kinelib's frames share one namespace: a link named like a movable
    joint (ANYmal names each drive's output joint after the drive's link) gets the
    frame ``"<link> (link)"``, with a ``UserWarning``; the tree's attribute
    ``urdf_links`` maps every URDF link to its frame.  Joint limits become the
    tree's limits (a continuous joint has none and is marked ``continuous``; a
    ``<limit>`` without ``lower`` or ``upper`` gives 0 there, as the
    specification says; a revolute or prismatic joint without ``<limit>``, which
    the specification does not allow, is read as unlimited); a mimic joint
    follows its leader (``q = multiplier · q_leader``, its offset becomes the
    joint's ``q_offset``; a prismatic joint mimicking a revolute one, or the
    other way round, has its multiplier converted to mm per rad or rad per mm).

    Parameters
    ----------
    source : str or path-like
        A path to a ``.urdf`` file, or the XML text itself (a string starting with ``<``).
    units : ``"mm"`` (default, kinelib's unit) or ``"m"`` (the URDF's own)
    name : str, optional
        The tree's name; default the ``<robot name>``.

    Returns
    -------
    KinematicTree

    Raises
    ------
    ValueError
        Naming the element: an unsupported joint type (floating, planar), a link
        with two parents, a loop or several roots, unknown links, a zero axis,
        ``lower > upper``, a bad number, a mimic of an unknown or fixed joint, a
        DOCTYPE or entity, a file over :data:`MAX_BYTES`, unexpanded xacro.

    Examples
    --------
    >>> read_urdf('<robot name="r"><link name="a"/><link name="b"/>'
    ...           '<joint name="j" type="floating"><parent link="a"/><child link="b"/></joint></robot>')
    Traceback (most recent call last):
    ...
    ValueError: <joint name="j"> is floating: kinelib's trees hold revolute, continuous, prismatic and fixed joints (a floating base is a pose you set, not a joint: read the arm from its first fixed link)
    """
    reader = _Reader(units)
    data, label = _read_text(source)
    try:
        root = ET.fromstring(data)
    except ET.ParseError as err:
        raise ValueError(f"{label} is not well-formed XML: {err}") from None
    if root.tag != "robot":
        raise ValueError(f"{label}: the top element must be <robot>, not <{root.tag}>")
    for element in root.iter():
        if isinstance(element.tag, str) and "xacro" in element.tag:
            raise ValueError(f"{label} holds xacro macros (<{element.tag.split('}')[-1]}>): expand it first "
                             f"(xacro robot.urdf.xacro > robot.urdf)")

    links = {}
    for link in root.findall("link"):
        link_name = link.get("name")
        if not link_name:
            raise ValueError(f"{label}: a <link> has no name")
        if link_name in links:
            raise ValueError(f"{label}: two links are named {link_name!r}")
        links[link_name] = link
    joints, parent_of = {}, {}
    for joint in root.findall("joint"):
        joint_name = joint.get("name")
        if not joint_name:
            raise ValueError(f"{label}: a <joint> has no name")
        where = f'<joint name="{joint_name}">'
        if joint_name in joints:
            raise ValueError(f"{label}: two joints are named {joint_name!r}")
        kind = joint.get("type")
        if kind in ("floating", "planar"):
            hint = (" (a floating base is a pose you set, not a joint: read the arm from its first fixed link)"
                    if kind == "floating" else
                    " (URDF's planar joint moves in the plane normal to its axis; kinelib's planar joint is a "
                    "mobile base in x-y: model it with two prismatic joints and a revolute one)")
            raise ValueError(f"{where} is {kind}: kinelib's trees hold revolute, continuous, prismatic and "
                             f"fixed joints{hint}")
        if kind not in SUPPORTED_JOINTS:
            raise ValueError(f"{where} has type={kind!r}: read_urdf reads {', '.join(SUPPORTED_JOINTS)}")
        ends = {}
        for end in ("parent", "child"):
            e = joint.find(end)
            if e is None or not e.get("link"):
                raise ValueError(f'{where} needs a <{end} link="..."/>')
            if e.get("link") not in links:
                raise ValueError(f"{where}: its {end} link {e.get('link')!r} is not a <link> of {label}")
            ends[end] = e.get("link")
        child = ends["child"]
        if child in parent_of:
            raise ValueError(f"link {child!r} has two parents, <joint name=\"{parent_of[child][0]}\"> and {where}: "
                             f"a URDF is a tree, each link below one joint (a closed chain needs a loop "
                             f"constraint, which URDF cannot state)")
        if ends["parent"] == child:
            raise ValueError(f"{where} joins link {child!r} to itself")
        parent_of[child] = (joint_name, ends["parent"])
        joints[joint_name] = (joint, kind, ends["parent"], child)

    if not links:
        raise ValueError(f"{label} has no <link>: there is no robot to read (a wrapper that includes others?)")
    roots = [link_name for link_name in links if link_name not in parent_of]
    if not roots:
        raise ValueError(f"{label}: every link has a parent, so the joints form a loop: a URDF is a tree")
    if len(roots) > 1:
        raise ValueError(f"{label}: links {', '.join(map(repr, roots))} have no parent: a URDF has one root link "
                         f"(join the others to it, or remove them)")
    for joint_name, (joint, *_) in joints.items():
        mimic = joint.find("mimic")
        if mimic is not None and mimic.get("joint") not in joints:
            raise ValueError(f"<joint name=\"{joint_name}\"> mimics {mimic.get('joint')!r}, but there is no joint "
                             f"of that name in {label}")
    # kinelib's frames share one namespace: a link named like a movable joint (ANYmal's drives, whose output
    # joint has the drive link's name) gets the frame "<link> (link)"; tree.urdf_links says which
    movable = {j for j, (_, kind, _, _) in joints.items() if kind != "fixed"}
    frame_of = {}
    for link_name in links:
        frame = link_name
        while frame in movable or (frame != link_name and (frame in links or frame in joints)):
            frame = f"{frame} (link)" if frame == link_name else frame + "'"
        frame_of[link_name] = frame
    renamed = {link: frame for link, frame in frame_of.items() if frame != link}
    if renamed:
        warnings.warn(f"{label}: {len(renamed)} link(s) share their name with a joint, whose frame keeps it (the "
                      f"name of its value in q); their frames are "
                      f"{', '.join(f'{frame!r}' for frame in list(renamed.values())[:4])}"
                      f"{', ...' if len(renamed) > 4 else ''} (tree.urdf_links maps every link to its frame)",
                      UserWarning, stacklevel=2)

    tree = KinematicTree(name or root.get("name") or "robot", source=f"URDF {label}"[:200])
    tree.urdf_links = frame_of
    tree.add_frame(frame_of[roots[0]], description="URDF root link")
    joints = {j: (joint, kind, frame_of[parent], frame_of[child]) for j, (joint, kind, parent, child) in joints.items()}
    def leader(joint_name):
        mimic = joints[joint_name][0].find("mimic")
        return None if mimic is None else mimic.get("joint")

    remaining = list(joints)  # the file's order, as far as parents-first and mimics-after-leaders allow
    while remaining:
        later = []
        for joint_name in remaining:
            parent = joints[joint_name][2]
            if parent in tree and (leader(joint_name) is None or leader(joint_name) in tree):
                _add_joint(tree, reader, joint_name, *joints[joint_name])
            else:
                later.append(joint_name)
        if len(later) == len(remaining):
            stuck = [j for j in later if joints[j][2] in tree]
            if stuck:
                raise ValueError(f"<joint name=\"{stuck[0]}\"> mimics {leader(stuck[0])!r}, which is not a "
                                 f"movable joint that it can follow")
            break
        remaining = later
    unreached = [link_name for link_name in links if link_name not in tree]
    if unreached:
        raise ValueError(f"{label}: links {', '.join(map(repr, unreached))} are not below the root "
                         f"{roots[0]!r}: their joints form a loop")
    return tree


def _add_joint(tree, reader, joint_name, joint, kind, parent, child):
    where = f'<joint name="{joint_name}">'
    O = _origin(reader, joint, where)
    if kind == "fixed":
        _add_fixed(tree, reader, joint_name, parent, child, O, f"URDF fixed joint {joint_name!r}")
        return
    axis = np.array(reader.numbers(joint.find("axis"), "xyz", f"{where} <axis>", 3, (1.0, 0.0, 0.0)))
    norm = float(np.linalg.norm(axis))
    if norm < 1e-12:
        raise ValueError(f"{where} <axis xyz=\"0 0 0\">: a joint's axis must not be the zero vector")
    u = O[:3, :3] @ (axis / norm)
    rows = _rows_to_line(O[:3, 3], u / np.linalg.norm(u), reader)
    *before, row = rows
    limits, continuous = None, kind == "continuous"
    limit = joint.find("limit")
    if limit is not None and not continuous:
        length = kind == "prismatic"
        lo = reader.number(limit, "lower", f"{where} <limit>", 0.0, length)
        hi = reader.number(limit, "upper", f"{where} <limit>", 0.0, length)
        if lo > hi:
            raise ValueError(f"{where} <limit lower=\"{limit.get('lower')}\" upper=\"{limit.get('upper')}\">: "
                             f"lower must not exceed upper")
        limits = (lo, hi)
    follows, gain, q_offset = None, 1.0, 0.0
    mimic = joint.find("mimic")
    if mimic is not None:
        follows = mimic.get("joint")
        gain = reader.number(mimic, "multiplier", f"{where} <mimic>", 1.0)
        if follows in tree and reader.units == "mm":  # m per rad, rad per m: mm per rad, rad per mm
            gain *= (1000.0 if kind == "prismatic" else 1.0) / (1000.0 if tree[follows].kind == "prismatic" else 1.0)
        q_offset = reader.number(mimic, "offset", f"{where} <mimic>", 0.0, length=kind == "prismatic")
        limits = None  # the tree takes a follower's limits from its leader
    for frame, tilt in zip([f"{joint_name}[0]"], before):  # a tilted frame before a nearly vertical axis
        if frame in tree:
            raise ValueError(f"{where}: kinelib's frame {frame!r} already exists (a link or joint of that name): "
                             f"rename it")
        tree.add_frame(frame, parent, d=tilt[0], theta=tilt[1], r=tilt[2], alpha=tilt[3],
                       description=f"placement of {joint_name!r}, part 0")
        parent = frame
    try:
        tree.add_frame(joint_name, parent, "prismatic" if kind == "prismatic" else "revolute",
                       d=row[0], theta=row[1], r=row[2], alpha=row[3], limits=limits, follows=follows,
                       gain=gain, q_offset=q_offset, continuous=continuous, description=f"URDF {kind} joint")
    except ValueError as err:
        raise ValueError(f"{where}: {err}") from None
    rest = np.linalg.solve(_product(rows), O)
    _add_fixed(tree, reader, joint_name, joint_name, child, rest, f"URDF link below joint {joint_name!r}")


def _add_fixed(tree, reader, joint_name, parent, child, T, description):
    rows = _dh_rows(T, reader)
    names = [f"{joint_name}[{k}]" for k in range(1, len(rows))] + [child]
    for frame, row in zip(names, rows):
        if frame in tree:
            raise ValueError(f"<joint name=\"{joint_name}\">: kinelib's frame {frame!r} already exists "
                             f"(a link or joint of that name): rename it")
        tree.add_frame(frame, parent, d=row[0], theta=row[1], r=row[2], alpha=row[3],
                       description=description if frame == child else f"placement of {joint_name!r}, part "
                                                                      f"{frame.rsplit('[', 1)[-1][:-1]}")
        parent = frame
