"""Benchmark of kinelib.ik's closed-form six-joint solvers (run by hand:
``python bench/ik_sixr.py [--single 200] [--n 20000] [--seed 0] [--repeat 3]``).

Targets: flange poses of random joint values (uniform in (−π, π]) by kinelib's tree FK of the DH
table (:func:`kinelib.ik.sixr_tree`).  Every answer is checked the same way: each returned branch's
FK within 1e-6 mm and 1e-9 rad of its target.

One target per call, all solutions (timings interleaved chunk by chunk, each chunk's best of
``--repeat`` rounds, ``_timing.interleaved``, so a busy moment slows both contenders alike):

- Puma 560: ``kinelib.ik.puma560(T)`` (all eight) against Robotics Toolbox's analytic
  ``Puma560().ikine_a(T, config)`` called for the eight configurations "lun" .. "rdf" (it solves one
  configuration per call and checks it by FK; metres, so the targets are divided by 1000);
- UR5: ``kinelib.ik.ur5(T, table=...)`` against ``ur-analytic-ik``'s ``ur5.inverse_kinematics``
  (C++, all solutions), on its UR5 (d1 = 89.159 mm), the same table passed to kinelib.

The goal (issue 19): one solve within 2x of the fastest anchor measured in the same run.

Batched (many targets in one call), per target against kinelib's other analytic solvers on the
same number of targets: ``calliope_arm`` (a fixed approach angle), ``three_link`` and
``two_link``; the goal: as fast per target.

The anchors are optional (pyproject's ``bench`` extra: ``roboticstoolbox-python``,
``ur-analytic-ik``); without them those rows are skipped, saying why.  Timings are wall-clock on
this machine; the ratios are what matter.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from _timing import best_of, interleaved  # noqa: E402  (bench/ is on sys.path when run as a script)

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kinelib import dh  # noqa: E402
from kinelib import ik  # noqa: E402
from kinelib.ik.sixr import JOINTS  # noqa: E402
from kinelib.robots import calliope  # noqa: E402

POS_TOL, ROT_TOL = 1e-6, 1e-9
RTB_CONFIGS = ["lun", "luf", "ldn", "ldf", "run", "ruf", "rdn", "rdf"]


def fk(table, q):
    """(N, 4, 4) flange poses of joint values q (N, 6) by kinelib's tree."""
    q = np.asarray(q, dtype=float).reshape(-1, 6)
    return ik.sixr_tree(table).transform("flange", "base", {j: q[:, i] for i, j in enumerate(JOINTS)},
                                         limits="ignore").reshape(-1, 4, 4)


def reached(table, targets, answers):
    """(solutions found, solutions reaching their target) over lists of branches per target."""
    qs, idx = [], []
    for i, branches in enumerate(answers):
        for b in branches:
            qs.append(b)
            idx.append(i)
    if not qs:
        return 0, 0
    F = fk(table, np.array(qs))
    T = targets[np.array(idx)]
    pos = np.linalg.norm(F[:, :3, 3] - T[:, :3, 3], axis=1)
    diff = np.linalg.norm((F[:, :3, :3] - T[:, :3, :3]).reshape(len(F), -1), axis=1)
    rot = 2 * np.arcsin(np.clip(diff / (2 * math.sqrt(2)), 0, 1))
    return len(qs), int(np.sum((pos <= POS_TOL) & (rot <= ROT_TOL)))


def rtb_puma():
    try:
        import roboticstoolbox as rtb
    except Exception as exc:  # noqa: BLE001 - optional extra: say why it is skipped
        print(f"  Robotics Toolbox not available ({type(exc).__name__}: {exc}); its rows are skipped")
        return None
    robot = rtb.models.DH.Puma560()
    table = [(L.d * 1000, L.offset, L.a * 1000, L.alpha) for L in robot.links]
    if not np.allclose(np.array(table), np.array(dh.PUMA560_STANDARD_DH, float), atol=1e-9):
        print("  Robotics Toolbox's Puma560 table differs from kinelib.dh's; its rows are skipped")
        return None
    return robot


def ur_package():
    try:
        import ur_analytic_ik as ur
    except Exception as exc:  # noqa: BLE001
        print(f"  ur-analytic-ik not available ({type(exc).__name__}: {exc}); its rows are skipped")
        return None, None
    header = Path(ur.__file__).with_name("dh_parameters.hh").read_text()
    block = header[header.index("namespace ur5 {"):]
    block = block[:block.index("}")]
    n = {k: float(block.split(f"{k} = ")[1].split(";")[0]) * 1000 for k in ("d1", "d4", "d5", "d6", "a2", "a3")}
    table = ((n["d1"], 0, 0, math.pi / 2), (0, 0, n["a2"], 0), (0, 0, n["a3"], 0), (n["d4"], 0, 0, math.pi / 2),
             (n["d5"], 0, 0, -math.pi / 2), (n["d6"], 0, 0, 0))
    return ur, table


def report(title, rows, base):
    print(f"\n{title}")
    print(f"{'solver':66s} {'solutions':>10s} {'reach':>7s} {'us/target':>10s} {'ratio':>7s}")
    t0 = rows[base][0]
    for name, (sec, found, good) in rows.items():
        print(f"{name:66s} {found:10d} {100 * good / max(found, 1):6.2f}% {1e6 * sec:10.2f} {sec / t0:7.2f}")


def one_call_each(title, anchor_label, table, targets, runs, items, ours, anchor, repeat):
    """Time each contender on one target per call (interleaved), report the rows and the 2x goal.

    ``runs`` maps a name to a function of a chunk of ``items`` (the targets, or their indices)
    returning each target's branches; ``anchor`` is None when its package is not installed.
    """
    rows = {}
    for name, (sec, parts) in interleaved(repeat, runs, items).items():
        answers = [a for part in parts for a in part]
        rows[name] = (sec / len(targets), *reached(table, targets, answers))
    report(f"{title}, one target per call ({len(targets)} targets; ratio: time / "
           f"{anchor_label if anchor is not None else 'kinelib'})", rows, anchor if anchor is not None else ours)
    if anchor is not None:
        r = rows[ours][0] / rows[anchor][0]
        print(f"  kinelib / fastest anchor: {r:.2f}x the time (goal <= 2x: {'met' if r <= 2 else 'NOT met'})")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--single", type=int, default=200, help="targets solved one call each")
    ap.add_argument("--n", type=int, default=20000, help="targets of the batched solves")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    print(f"closed-form 6R IK: {args.single} targets one call each, {args.n} batched (seed {args.seed}), "
          f"numpy {np.__version__}")

    # ------------------------------------------------------------------ one target per call: Puma 560
    table = dh.PUMA560_STANDARD_DH
    targets = fk(table, rng.uniform(-math.pi, math.pi, (args.single, 6)))
    robot = rtb_puma()
    ours = "kinelib ik.puma560(T): all eight, one call"
    runs = {ours: lambda part: [list(ik.puma560(T)) for T in part]}
    anchor = None
    if robot is not None:
        anchor = "RTB Puma560().ikine_a(T, config) x 8 configurations"

        def rtb_all(part):
            out = []
            for T in part:
                Tm = T.copy()
                Tm[:3, 3] /= 1000.0
                sols = [robot.ikine_a(Tm, config=c) for c in RTB_CONFIGS]
                out.append([tuple(s.q) for s in sols if s.success])
            return out
        runs[anchor] = rtb_all
    one_call_each("Puma 560", "RTB ikine_a x 8", table, targets, runs, targets, ours, anchor, args.repeat)

    # ------------------------------------------------------------------ one target per call: UR5
    ur, ur_table = ur_package()
    table = ur_table if ur is not None else dh.UR5_STANDARD_DH
    targets = fk(table, rng.uniform(-math.pi, math.pi, (args.single, 6)))
    ours = "kinelib ik.ur5(T, table): all solutions, one call"
    runs = {ours: lambda part: [list(ik.ur5(targets[k], table=table)) for k in part]}
    anchor = None
    if ur is not None:
        anchor = "ur-analytic-ik ur5.inverse_kinematics(T) (C++)"
        metres = targets.copy()
        metres[:, :3, 3] /= 1000.0  # the package works in metres
        metres = [np.ascontiguousarray(T) for T in metres]
        runs[anchor] = lambda part: [[tuple(s) for s in ur.ur5.inverse_kinematics(metres[k])] for k in part]
    one_call_each("UR5", "ur-analytic-ik", table, targets, runs, list(range(len(targets))), ours, anchor, args.repeat)

    # ------------------------------------------------------------------ batches, per target
    N = args.n
    rows = {}
    puma_T = fk(dh.PUMA560_STANDARD_DH, rng.uniform(-math.pi, math.pi, (N, 6)))
    ur_T = fk(dh.UR5_STANDARD_DH, rng.uniform(-math.pi, math.pi, (N, 6)))
    t, r = best_of(args.repeat, lambda: ik.puma560(puma_T))
    rows["kinelib ik.puma560, batched (8 branches per target)"] = (t / N, int(r.valid.sum()), int(r.valid.sum()))
    t, r = best_of(args.repeat, lambda: ik.ur5(ur_T))
    rows["kinelib ik.ur5, batched (8 branches per target)"] = (t / N, int(r.valid.sum()), int(r.valid.sum()))
    tree = calliope()
    arm = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]
    qs = {n: rng.uniform(*tree[n].limits, N) for n in arm}
    points = tree.position("GripperFrame", qs)
    t, r = best_of(args.repeat, lambda: ik.calliope_arm(points, phi=-math.pi / 2))
    rows["kinelib ik.calliope_arm, batched, fixed approach angle (4 branches)"] = (t / N, int(r.valid.sum()),
                                                                                  int(r.valid.sum()))
    x, y, phi = rng.uniform(-2, 2, N), rng.uniform(-2, 2, N), rng.uniform(-math.pi, math.pi, N)
    t, r = best_of(args.repeat, lambda: ik.three_link(x, y, phi, 1.0, 0.8, 0.3))
    rows["kinelib ik.three_link, batched (2 branches)"] = (t / N, int(r.valid.sum()), int(r.valid.sum()))
    t, r = best_of(args.repeat, lambda: ik.two_link(x, y, 1.2, 0.8))
    rows["kinelib ik.two_link, batched (2 branches)"] = (t / N, int(r.valid.sum()), int(r.valid.sum()))
    # batch answers were checked by the tests; here the 'reach' column is not measured
    print(f"\nbatched, {N} targets per call (ratio: time per target / calliope_arm's)")
    print(f"{'solver':72s} {'us/target':>10s} {'ratio':>7s}")
    base = rows["kinelib ik.calliope_arm, batched, fixed approach angle (4 branches)"][0]
    for name, (sec, _, _) in rows.items():
        print(f"{name:72s} {1e6 * sec:10.3f} {sec / base:7.2f}")
    sample = ik.puma560(puma_T[:500])
    found, good = reached(dh.PUMA560_STANDARD_DH, puma_T[:500],
                          [[tuple(v[i] for v in b) for b, ok in zip(sample, sample.valid[:, i]) if ok]
                           for i in range(500)])
    print(f"  check: {good}/{found} batched Puma solutions of the first 500 targets reach them by FK")


if __name__ == "__main__":
    main()
