"""Benchmark of kinelib.ik (run by hand: ``python bench/ik.py [--n 2000] [--single 500] [--seed 0]``).

Targets: random reachable Calliope GripperFrame positions, made by forward
kinematics from random joint values inside the limits; success for every
solver is measured the same way (:func:`check`: forward kinematics of the
answer within 1e-5 mm of the target, every joint inside its limits).  Ratios
are against baselines measured in the same run.

Batched (many targets in one call):

- kinelib batched, generic (the headline): ``solve(tree, "GripperFrame",
  targets)`` with no q0 and no analytic help: the default start (the
  nearest of a table of random configurations) and restarts, as for any tree;
- kinelib batched, analytic seed: the analytic arm solver (``calliope_arm``,
  φ searched) as the initial guess, then the batched LM (``solve``);
- ``two_link`` over 10⁶ targets.

One target per call (a student's loop, a slider, a control loop), on the
same ``--single`` targets for both libraries, timings interleaved chunk by
chunk (each chunk's best of ``--repeat`` rounds, see ``_timing.interleaved``):

- kinelib ``solve(tree, "GripperFrame", p)`` (default start, restarts);
- Robotics Toolbox (optional, ``pip install roboticstoolbox-python``):
  ``ik_LM`` (C++) from q0 = 0 with joint limits and its own restarts, on an
  ERobot built from the same DH numbers (its FK is checked against kinelib's
  first); the goal is kinelib within 4x of it at the same success rate;
- for comparison: RTB's Python ``ikine_LM``, and kinelib started from the
  analytic solution (``calliope_arm`` then ``solve`` from it), on fewer targets.

Timings are wall-clock on this machine; ratios are what matter.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from _timing import best_of, interleaved  # noqa: E402  (bench/ is on sys.path when run as a script)

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kinelib import ik  # noqa: E402
from kinelib.robots import calliope  # noqa: E402

ARM = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]
TOL = 1e-6  # mm
CPP = "RTB ik_LM (C++), one call per target, joint limits"
OURS = "kinelib solve(tree, frame, p), one call per target"


def in_limits(tree, q):
    return all(np.all((np.asarray(q[n]) >= tree[n].limits[0] - 1e-12) &
                      (np.asarray(q[n]) <= tree[n].limits[1] + 1e-12)) for n in ARM)


def check(tree, q, targets):
    """Success measured independently: FK of the answer, and the limits."""
    reached = tree.position("GripperFrame", {n: q[n] for n in ARM}, limits="ignore").reshape(-1, 3)
    err = np.linalg.norm(reached - targets, axis=1)
    return err <= TOL * 10, in_limits(tree, q)


def rtb_model(tree):
    """Calliope's arm as a Robotics Toolbox ERobot, from the same DH numbers."""
    from roboticstoolbox import ET, Robot

    ets = ET.tx(0)  # identity start
    for name in ARM + ["GripperFrame"]:
        j = tree[name]
        for et in (ET.Rz(j.theta), ET.tz(j.d), ET.tx(j.r), ET.Rx(j.alpha)):
            ets = ets * et
        if j.kind == "revolute":
            if j.q_offset:
                ets = ets * ET.Rz(j.q_offset)
            ets = ets * ET.Rz(qlim=list(j.limits))
    robot = Robot(ets, name="Calliope arm")
    robot.qlim = np.array([tree[n].limits for n in ARM]).T
    return robot


RTB_OPTIONS = dict(mask=np.array([1, 1, 1, 0, 0, 0], dtype=float), joint_limits=True, tol=1e-12,
                   ilimit=30, slimit=100)  # position only, with joint limits


def rtb_robot(tree, qs):
    """The RTB model, checked against kinelib's FK, or None (saying why) when it is not available."""
    try:
        robot = rtb_model(tree)
    except Exception as exc:  # noqa: BLE001 - optional extra: report why it is skipped
        print(f"  Robotics Toolbox not available ({type(exc).__name__}: {exc}); skipped")
        return None
    qm = np.column_stack([qs[n] for n in ARM])[:200]
    T_k = tree.transform("GripperFrame", "BaseFrame", {n: qm[:, i] for i, n in enumerate(ARM)})
    fk_err = np.abs(np.array([robot.fkine(q).A for q in qm]) - T_k).max()
    print(f"  RTB FK vs kinelib on 200 configurations: max |ΔT| = {fk_err:.2e}")
    if fk_err > 1e-6:
        print("  RTB model disagrees with kinelib; skipped")
        return None
    return robot


def as_poses(targets):
    poses = np.tile(np.eye(4), (len(targets), 1, 1))
    poses[:, :3, 3] = targets
    return poses


def rtb_cpp(robot, targets):
    """``ik_LM`` once per target (C++), from q0 = 0: the joint values (N, 5)."""
    q0 = np.zeros(5)
    return np.array([robot.ik_LM(P, q0=q0, **RTB_OPTIONS)[0] for P in as_poses(targets)])


def rtb_python(robot, targets):
    """``ikine_LM`` once per target (Python), from q0 = 0: the joint values (N, 5)."""
    o = RTB_OPTIONS
    return np.array([robot.ikine_LM(P, q0=np.zeros(5), mask=o["mask"], joint_limits=True, tol=o["tol"], seed=0).q
                     for P in as_poses(targets)])


def kinelib_single(tree, targets):
    """``ik.solve`` once per target (default start): the joint values as a dict of arrays."""
    rs = [ik.solve(tree, "GripperFrame", p, tol=TOL) for p in targets]
    return {n: np.array([r.q[n] for r in rs]) for n in ARM}


def kinelib_analytic_single(tree, targets):
    """The analytic solution (``calliope_arm``, φ searched) as the start of ``ik.solve``, once per target."""
    out = []
    for p in targets:
        seed = ik.calliope_arm(p)
        out.append(ik.solve(tree, "GripperFrame", p, q0={n: seed.q[n] for n in ARM}, tol=TOL))
    return {n: np.array([r.q[n] for r in out]) for n in ARM}


def report(rows, base_name, title):
    base = rows[base_name][0]
    print(f"\n{title}")
    print(f"{'solver':62s} {'success':>8s} {'limits':>7s} {'ms/target':>10s} {'ratio':>7s}")
    for name, (sec, rate, lim) in rows.items():
        print(f"{name:62s} {100 * rate:7.2f}% {'ok' if lim else 'BROKEN':>7s} {1e3 * sec:10.4f} {sec / base:7.2f}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000, help="targets for the batched solves")
    ap.add_argument("--single", type=int, default=500, help="targets solved one call each (both libraries)")
    ap.add_argument("--few", type=int, default=100, help="targets for RTB's Python ikine_LM and the analytic start")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)

    tree = calliope()
    rng = np.random.default_rng(args.seed)
    qs = {n: rng.uniform(*tree[n].limits, args.n) for n in ARM}
    targets = tree.position("GripperFrame", qs)
    N = len(targets)
    print(f"Calliope GripperFrame position IK: {N} random reachable targets (seed {args.seed}), "
          f"numpy {np.__version__}")
    robot = rtb_robot(tree, qs)

    # ---- batched
    def analytic_seed():
        seed = ik.calliope_arm(targets)
        return ik.solve(tree, "GripperFrame", targets, q0={n: seed.q[n] for n in ARM}, tol=TOL)

    def row(t, q, some):  # (time per target, success rate, limits kept)
        ok, lim = check(tree, q, some)
        return t / len(some), ok.mean(), lim

    generic = "kinelib batched, generic (default start)"
    rows = {}

    t, r = best_of(args.repeat, lambda: ik.solve(tree, "GripperFrame", targets, tol=TOL))
    rows[generic] = row(t, r.q, targets)
    t, r = best_of(args.repeat, analytic_seed)
    rows["kinelib batched, analytic seed + LM"] = row(t, r.q, targets)
    if robot is not None:
        t, q = best_of(1, lambda: rtb_cpp(robot, targets))
        rows[CPP] = row(t, dict(zip(ARM, q.T)), targets)
    report(rows, generic, f"batched, {N} targets (ratio: time per target / kinelib batched generic)")
    if robot is not None:
        print(f"  generic batched solve throughput / RTB ik_LM: {rows[CPP][0] / rows[generic][0]:.1f}x (goal >= 5x)")

    # ---- one target per call
    m, few = min(args.single, N), min(args.few, args.single, N)
    some = targets[:m]
    runs = {OURS: lambda part: kinelib_single(tree, part)}
    if robot is not None:
        runs[CPP] = lambda part: dict(zip(ARM, rtb_cpp(robot, part).T))
    single = {}
    for name, (t, parts) in interleaved(args.repeat, runs, some).items():
        single[name] = row(t, {n: np.concatenate([q[n] for q in parts]) for n in ARM}, some)
    t, q = best_of(1, lambda: kinelib_analytic_single(tree, targets[:few]))
    single[f"kinelib analytic start (calliope_arm) + solve ({few} targets)"] = row(t, q, targets[:few])
    if robot is None:
        report(single, OURS, f"one target per call, {m} targets (ratio: time per target / kinelib)")
    else:
        python = f"RTB ikine_LM (Python), one call per target ({few} targets)"
        t, q = best_of(1, lambda: rtb_python(robot, targets[:few]))
        single[python] = row(t, dict(zip(ARM, q.T)), targets[:few])
        report(single, CPP, f"one target per call, {m} targets (ratio: time per target / RTB ik_LM C++)")
        ratio = single[OURS][0] / single[CPP][0]
        same = single[OURS][1] >= single[CPP][1]
        print(f"  kinelib one target / RTB ik_LM: {ratio:.2f}x the time (goal <= 4x: "
              f"{'met' if ratio <= 4 and same else 'NOT met'}), success {100 * single[OURS][1]:.2f}% "
              f"vs {100 * single[CPP][1]:.2f}%")
        print(f"  for comparison, RTB's Python ikine_LM: {1e3 * single[python][0]:.3f} ms per call "
              f"({single[python][0] / single[OURS][0]:.1f}x kinelib's time)")

    x = rng.uniform(-2, 2, 10**6)
    y = rng.uniform(-2, 2, 10**6)
    t, r = best_of(args.repeat, lambda: ik.two_link(x, y, 1.2, 0.8))
    print(f"\ntwo_link over 10^6 targets: {t:.3f} s ({np.mean(r.success) * 100:.1f}% reachable)")


if __name__ == "__main__":
    main()
