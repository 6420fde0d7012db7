"""Make ``tests/kinelib/data/urdf_fixtures.json``: an independent reader's FK and Jacobians of the test URDFs.

For each URDF under ``tests/kinelib/data`` (the UR5 and Panda of ``example-robot-data``, Calliope written
from ``reference/robots.md``, the made-up ``skew_axes.urdf``) this loads the file with **Pinocchio**
(``pin`` on PyPI) and, as a second opinion, **yourdfpy**; draws seeded random configurations within the
joint limits (continuous joints in −π .. π); and stores, in the URDF's own units (metres, radians):

- ``configurations``: the value of every joint that is set (a mimic joint is not: it follows its leader);
- ``frames``: each link's pose in the root link's frame, 4x4, by Pinocchio (``framesForwardKinematics``);
  the script checks that yourdfpy's ``get_transform`` agrees within 1e-9 m and stores the largest
  difference it saw;
- ``jacobians``: for the tip links, Pinocchio's ``computeFrameJacobian`` in ``LOCAL_WORLD_ALIGNED``
  (origin velocity, then angular velocity, in the root frame's axes), one 6-vector per Pinocchio joint.
  Pinocchio is built without its mimic option, so a mimic joint has its own column; the test adds it
  to its leader's times the multiplier, which is what the chain rule (and kinelib) does.

No kinelib here: the numbers are the other libraries'.  Run in a venv with the ``bench`` extra's readers::

    python -m venv /tmp/venv && /tmp/venv/bin/pip install pin yourdfpy numpy
    /tmp/venv/bin/python tools/urdf_fixtures.py
"""

from __future__ import annotations

import json
import math
import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import yourdfpy

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "kinelib" / "data"
TARGET = DATA / "urdf_fixtures.json"
SEED = 19
N_CONFIGURATIONS = 6
#: file -> the links whose Jacobians are stored
ROBOTS = {
    "ur5_robot.urdf": ["tool0", "wrist_2_link"],
    "panda.urdf": ["panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"],
    "calliope.urdf": ["GripperFrame", "CameraFrame", "LeftFingerFrame"],
    "skew_axes.urdf": ["tip", "side_tip"],
}


def _mimics(path):
    out = {}
    for joint in ET.parse(path).getroot().findall("joint"):
        mimic = joint.find("mimic")
        if mimic is not None:
            out[joint.get("name")] = (mimic.get("joint"), float(mimic.get("multiplier", 1)),
                                      float(mimic.get("offset", 0)))
    return out


def robot(path, tips, rng):
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    urdf = yourdfpy.URDF.load(str(path), load_meshes=False, build_collision_scene_graph=False,
                              load_collision_meshes=False)
    mimics = _mimics(path)
    names = list(model.names)[1:]
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    out = {"pinocchio": pin.__version__, "yourdfpy": getattr(yourdfpy, "__version__", "?"),
           "root": urdf.base_link, "configurations": [], "frames": {name: [] for name in links},
           "jacobians": {tip: [] for tip in tips}, "jacobian_joints": names, "mimic": mimics}
    worst = 0.0
    for _ in range(N_CONFIGURATIONS):
        values = {}
        for k, name in enumerate(names, start=1):
            if name in mimics:
                continue
            j = model.joints[k]
            if j.nq == 2:                                  # continuous: (cos, sin)
                values[name] = float(rng.uniform(-math.pi, math.pi))
            else:
                lo, hi = model.lowerPositionLimit[j.idx_q], model.upperPositionLimit[j.idx_q]
                values[name] = float(rng.uniform(max(lo, -math.pi), min(hi, math.pi)))
        full = dict(values)
        for name, (leader, gain, offset) in mimics.items():
            full[name] = gain * values[leader] + offset
        q = np.zeros(model.nq)
        for k, name in enumerate(names, start=1):
            j = model.joints[k]
            if j.nq == 2:
                q[j.idx_q:j.idx_q + 2] = math.cos(full[name]), math.sin(full[name])
            else:
                q[j.idx_q] = full[name]
        pin.framesForwardKinematics(model, data, q)
        urdf.update_cfg({name: v for name, v in values.items() if name in urdf.actuated_joint_names})
        out["configurations"].append(values)
        for name in links:
            T = data.oMf[model.getFrameId(name, pin.FrameType.BODY)].homogeneous
            other = urdf.get_transform(name, urdf.base_link)
            worst = max(worst, float(np.abs(T - other).max()))
            out["frames"][name].append(np.round(T, 15).tolist())
        pin.computeJointJacobians(model, data, q)
        for tip in tips:
            J = pin.computeFrameJacobian(model, data, q, model.getFrameId(tip, pin.FrameType.BODY),
                                         pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            out["jacobians"][tip].append({name: np.round(J[:, model.joints[k].idx_v], 15).tolist()
                                          for k, name in enumerate(names, start=1)})
    if worst > 1e-9:
        raise SystemExit(f"{path.name}: Pinocchio and yourdfpy disagree by {worst:g} m")
    out["pinocchio_vs_yourdfpy"] = worst
    return out


def main():
    rng = np.random.default_rng(SEED)
    fixtures = {"made_by": "tools/urdf_fixtures.py", "seed": SEED, "units": "m, rad",
                "robots": {name: robot(DATA / name, tips, rng) for name, tips in ROBOTS.items()}}
    TARGET.write_text(json.dumps(fixtures, separators=(",", ":")) + "\n", encoding="utf-8")
    for name, r in fixtures["robots"].items():
        print(f"{name}: {len(r['frames'])} links, {len(r['configurations'])} configurations, "
              f"Pinocchio vs yourdfpy {r['pinocchio_vs_yourdfpy']:.2g} m")
    print(f"wrote {TARGET.relative_to(ROOT)}, {TARGET.stat().st_size} bytes")


if __name__ == "__main__":
    main()
