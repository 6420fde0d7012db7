"""Benchmark of kinelib.ik (run by hand: ``python bench/ik.py [--n 2000] [--seed 0]``).

Targets: random reachable Calliope GripperFrame positions, made by forward
kinematics from random joint values inside the limits.  Prints success
rates, time per target and ratios against baselines measured in the same
run:

- kinelib batched, generic (the headline): ``solve(tree, "GripperFrame",
  targets)`` with no q0 and no analytic help: the default start (the
  nearest of a table of random configurations) and restarts, as for any tree;
- kinelib batched, analytic seed: the analytic arm solver (``calliope_arm``,
  φ searched) as the initial guess, then the batched LM (``solve``);
- kinelib per-target loop: ``solve`` called once per target (default start);
- Robotics Toolbox (optional, ``pip install roboticstoolbox-python``):
  ``ik_LM`` (C++) and ``ikine_LM`` (Python) with joint limits, on an ERobot
  built from the same DH numbers (its FK is checked against kinelib's first);
- ``two_link`` over 10⁶ targets.

Timings are wall-clock best-of-``--repeat`` on this machine; ratios are what
matter.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from _timing import best_of  # noqa: E402  (bench/ is on sys.path when run as a script)

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kinelib import ik  # noqa: E402
from kinelib.robots import calliope  # noqa: E402

ARM = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]
TOL = 1e-6  # mm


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


def bench_rtb(tree, qs, targets, repeat, n_python):
    try:
        robot = rtb_model(tree)
    except Exception as exc:  # noqa: BLE001 - optional extra: report why it is skipped
        print(f"  Robotics Toolbox not available ({type(exc).__name__}: {exc}); skipped")
        return None
    qm = np.column_stack([qs[n] for n in ARM])
    T_k = tree.transform("GripperFrame", "BaseFrame", {n: qs[n] for n in ARM})
    T_r = np.array([robot.fkine(q).A for q in qm[:200]])
    fk_err = np.abs(T_r - T_k[:200]).max()
    print(f"  RTB FK vs kinelib on 200 configurations: max |ΔT| = {fk_err:.2e}")
    if fk_err > 1e-6:
        print("  RTB model disagrees with kinelib; skipped")
        return None
    mask = np.array([1, 1, 1, 0, 0, 0], dtype=float)
    poses = np.tile(np.eye(4), (len(targets), 1, 1))
    poses[:, :3, 3] = targets
    q0 = np.zeros(5)
    out = {}

    def run_cpp():
        return [robot.ik_LM(P, q0=q0, mask=mask, joint_limits=True, tol=1e-12, ilimit=30, slimit=100)
                for P in poses]

    t_cpp, sols = best_of(repeat, run_cpp)
    q_cpp = np.array([s[0] for s in sols])
    ok, lim = check(tree, {n: q_cpp[:, i] for i, n in enumerate(ARM)}, targets)
    out["ik_LM"] = (t_cpp / len(targets), ok.mean(), lim)
    m = min(n_python, len(targets))

    def run_py():
        return [robot.ikine_LM(P, q0=q0, mask=mask, joint_limits=True, tol=1e-12, seed=0) for P in poses[:m]]

    t_py, sols = best_of(1, run_py)
    q_py = np.array([s.q for s in sols])
    ok, lim = check(tree, {n: q_py[:, i] for i, n in enumerate(ARM)}, targets[:m])
    out["ikine_LM"] = (t_py / m, ok.mean(), lim)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--loop", type=int, default=200, help="targets for the per-target loop")
    ap.add_argument("--python-rtb", type=int, default=200, help="targets for RTB's Python ikine_LM")
    args = ap.parse_args(argv)

    tree = calliope()
    rng = np.random.default_rng(args.seed)
    qs = {n: rng.uniform(*tree[n].limits, args.n) for n in ARM}
    targets = tree.position("GripperFrame", qs)
    N = len(targets)
    print(f"Calliope GripperFrame position IK: {N} random reachable targets (seed {args.seed})")

    def analytic_seed():
        seed = ik.calliope_arm(targets)
        return ik.solve(tree, "GripperFrame", targets, q0={n: seed.q[n] for n in ARM}, tol=TOL)

    generic_name, analytic_name = "kinelib batched, generic (default start)", "kinelib batched, analytic seed + LM"
    rows = {}
    t, r = best_of(args.repeat, lambda: ik.solve(tree, "GripperFrame", targets, tol=TOL))
    ok, lim = check(tree, r.q, targets)
    rows[generic_name] = (t / N, ok.mean(), lim)

    t, r = best_of(args.repeat, analytic_seed)
    ok, lim = check(tree, r.q, targets)
    rows[analytic_name] = (t / N, ok.mean(), lim)

    m = min(args.loop, N)
    t, rs = best_of(1, lambda: [ik.solve(tree, "GripperFrame", p, tol=TOL) for p in targets[:m]])
    qloop = {n: np.array([x.q[n] for x in rs]) for n in ARM}
    ok, lim = check(tree, qloop, targets[:m])
    rows[f"kinelib per-target loop ({m} targets)"] = (t / m, ok.mean(), lim)

    rtb = bench_rtb(tree, qs, targets, 1, args.python_rtb)
    if rtb:
        rows["RTB ik_LM (C++), joint limits"] = rtb["ik_LM"]
        rows[f"RTB ikine_LM (Python), joint limits ({min(args.python_rtb, N)} targets)"] = rtb["ikine_LM"]

    base = rows[generic_name][0]
    print(f"\n{'solver':58s} {'success':>8s} {'limits':>7s} {'ms/target':>10s} {'x generic':>10s}")
    for name, (sec, rate, lim) in rows.items():
        print(f"{name:58s} {100 * rate:7.2f}% {'ok' if lim else 'BROKEN':>7s} {1e3 * sec:10.4f} {sec / base:10.1f}")
    if rtb:
        cpp = rtb["ik_LM"][0]
        print(f"\ngeneric batched solve throughput / RTB ik_LM: {cpp / base:.1f}x "
              f"(goal >= 5x), success {100 * rows[generic_name][1]:.2f}% within limits")
        print(f"  (with the analytic seed: {cpp / rows[analytic_name][0]:.1f}x)")

    x = rng.uniform(-2, 2, 10**6)
    y = rng.uniform(-2, 2, 10**6)
    t, r = best_of(args.repeat, lambda: ik.two_link(x, y, 1.2, 0.8))
    print(f"\ntwo_link over 10^6 targets: {t:.3f} s ({np.mean(r.success) * 100:.1f}% reachable)")


if __name__ == "__main__":
    main()
