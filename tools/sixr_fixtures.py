"""Make the independent fixtures of kinelib.ik.sixr's tests (run by hand; no kinelib import).

Two sources, each in the interpreter that has it (neither is a kinelib dependency, see pyproject's
``bench`` extra):

- ``python tools/sixr_fixtures.py puma`` with Corke's Robotics Toolbox for Python installed
  (``roboticstoolbox-python``, 1.5): the Puma 560 (``models.DH.Puma560``, metres; the same numbers as
  kinelib.dh.PUMA560_STANDARD_DH in mm) at seeded random joint values, its ``fkine`` pose and its
  analytic ``ikine_a`` answer for each of the eight configurations "lun" .. "rdf";
- ``python tools/sixr_fixtures.py ur5`` with ``ur-analytic-ik`` installed (0.1.0.post3, C++): the
  UR5 of that package (its DH numbers, d1 = 89.159 mm, stored in the fixture), its
  ``forward_kinematics`` pose and every solution of its ``inverse_kinematics``.

Poses are stored in mm (metres × 1000), angles in rad.  Both sets include near-singular configurations
(θ5 within 1e-7 rad of 0, the elbow within 1e-7 rad of stretched).  Writes
``tests/kinelib/ik/data/sixr_<robot>.json``.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parents[1] / "tests" / "kinelib" / "ik" / "data"
CONFIGS = ["lun", "luf", "ldn", "ldf", "run", "ruf", "rdn", "rdf"]


def mm(T):
    T = np.array(T, dtype=float)
    T[:3, 3] *= 1000.0
    return T.tolist()


def puma(seed, n):
    import roboticstoolbox as rtb

    robot = rtb.models.DH.Puma560()
    rng = np.random.default_rng(seed)
    qs = list(rng.uniform(-math.pi, math.pi, (n, 6)))
    for k in range(4):  # near the wrist singularity, θ5 = ±1e-7, and exactly on it
        q = rng.uniform(-math.pi, math.pi, 6)
        q[4] = (1e-7, -1e-7, 1e-9, 0.0)[k]
        qs.append(q)
    # the elbow is stretched when the forearm (a3 along x3, d4 along z3 = −y2 turned by θ3) points along
    # the upper arm: a3 cos θ3 − d4 sin θ3 = √(a3² + d4²), θ3 = −atan2(d4, a3)
    a3, d4 = robot.links[2].a, robot.links[3].d
    stretched = -math.atan2(d4, a3)
    for k in range(2):
        q = rng.uniform(-math.pi, math.pi, 6)
        q[2] = stretched + (1e-7, -1e-7)[k]
        qs.append(q)
    cases = []
    for q in qs:
        T = robot.fkine(q).A
        sols = {}
        for c in CONFIGS:
            s = robot.ikine_a(T, config=c)
            sols[c] = {"q": [float(v) for v in s.q], "success": bool(s.success)}
        cases.append({"q": [float(v) for v in q], "T": mm(T), "ikine_a": sols})
    table = [[L.d * 1000, L.offset, L.a * 1000, L.alpha] for L in robot.links]
    return {"source": f"roboticstoolbox-python {rtb.__version__}: models.DH.Puma560().fkine / .ikine_a(T, config)",
            "seed": seed, "table_mm": table, "configs": CONFIGS, "cases": cases,
            "stretched_theta3": stretched}


def ur5(seed, n):
    import importlib.metadata

    import ur_analytic_ik as ur

    header = Path(ur.__file__).with_name("dh_parameters.hh").read_text()
    block = header[header.index("namespace ur5 {"):]
    block = block[:block.index("}")]
    nums = {k: float(block.split(f"{k} = ")[1].split(";")[0]) * 1000 for k in ("d1", "d4", "d5", "d6", "a2", "a3")}
    table = [[nums["d1"], 0, 0, math.pi / 2], [0, 0, nums["a2"], 0], [0, 0, nums["a3"], 0],
             [nums["d4"], 0, 0, math.pi / 2], [nums["d5"], 0, 0, -math.pi / 2], [nums["d6"], 0, 0, 0]]
    rng = np.random.default_rng(seed)
    qs = list(rng.uniform(-math.pi, math.pi, (n, 6)))
    for k in range(3):
        q = rng.uniform(-math.pi, math.pi, 6)
        q[4] = (1e-7, -1e-7, 1e-9)[k]
        qs.append(q)
    for k in range(2):
        q = rng.uniform(-math.pi, math.pi, 6)
        q[2] = (1e-7, -1e-7)[k]
        qs.append(q)
    cases = []
    for q in qs:
        T = ur.ur5.forward_kinematics(*q)
        sols = ur.ur5.inverse_kinematics(np.ascontiguousarray(T))
        cases.append({"q": [float(v) for v in q], "T": mm(T), "solutions": [[float(v) for v in s] for s in sols]})
    version = importlib.metadata.version("ur-analytic-ik")
    return {"source": f"ur-analytic-ik {version}: ur5.forward_kinematics / ur5.inverse_kinematics",
            "seed": seed, "table_mm": table, "cases": cases}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("robot", choices=["puma", "ur5"])
    ap.add_argument("--seed", type=int, default=19)
    ap.add_argument("--n", type=int, default=40, help="random configurations (plus the near-singular ones)")
    args = ap.parse_args(argv)
    data = puma(args.seed, args.n) if args.robot == "puma" else ur5(args.seed, args.n)
    OUT.mkdir(parents=True, exist_ok=True)
    path = OUT / f"sixr_{'puma560' if args.robot == 'puma' else 'ur5'}.json"
    path.write_text(json.dumps(data, indent=1) + "\n")
    print(f"wrote {path} ({len(data['cases'])} cases, {data['source']})")


if __name__ == "__main__":
    main()
