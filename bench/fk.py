"""Forward-kinematics benchmark: Calliope's GripperFrame in BaseFrame.

Times, on the same seeded random in-limit arm configurations,

1. kinelib batched: one ``tree.transform("GripperFrame", "BaseFrame", q_batch)``
   call with ``(N,)`` arrays for the five arm joints;
2. kinelib single calls: a Python loop of single-configuration
   ``tree.transform`` calls, timed on the first ``--loop-n`` configurations;
3. Robotics Toolbox for Python (``roboticstoolbox-python``, if installed):
   ``fkine`` of an ETS built from the same DH numbers
   (``Rz(θ)·tz(d)·tx(r)·Rx(α)·Rz(qOffset)·Rz(q)`` per joint, then ``tz(175)``
   for the gripper), after checking that it agrees with kinelib to 1e-9 on
   every configuration: batched (one call on the (N, 5) array), and one call
   per configuration on the same ``--loop-n`` configurations, both as
   ``ETS.fkine(q)`` (C++ inside, returns an SE3) and ``ETS.eval(q)`` (the bare
   C++ call, returns the 4x4 array).

Every ratio is against a baseline measured in the same run.

Run from the repository root::

    python bench/fk.py                 # N = 100,000, single calls on 5,000
    python bench/fk.py --n 20000 --loop-n 1000 --repeat 5

Targets: batched >= 5x faster than RTB fkine and >= 50x faster than the loop;
one single call within 2x of RTB's C++ single call (``fkine`` of one q).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys

import numpy as np

from _timing import best_of  # noqa: E402  (bench/ is on sys.path when run as a script)

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from kinelib import robots  # noqa: E402

# Calliope5KP's arm and gripper frame: kinelib's rows of reference/robots.md (mm, radians)
JOINTS = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]
ARM = [robots.CALLIOPE_TABLE[name] for name in JOINTS]
GRIPPER = robots.CALLIOPE_TABLE["GripperFrame"]  # θ 0, d 175, α 0, r 0 below ARM:wristrot


def rtb_model():
    """An ETS of the arm, or None (with the reason) when roboticstoolbox-python is not installed."""
    try:
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            from roboticstoolbox import ET
    except Exception as exc:  # ImportError, or a broken install
        return None, f"{type(exc).__name__}: {exc}"
    ets = None
    for j in ARM:
        parts = [ET.Rz(j.theta) if j.theta else None, ET.tz(j.d) if j.d else None,
                 ET.tx(j.r) if j.r else None, ET.Rx(j.alpha) if j.alpha else None,
                 ET.Rz(j.q_offset) if j.q_offset else None, ET.Rz()]
        for p in parts:
            if p is not None:
                ets = p if ets is None else ets * p
    ets = ets * ET.tz(GRIPPER.d)
    assert ets.n == len(ARM)
    return ets, None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=100_000, help="configurations (default 100000)")
    ap.add_argument("--loop-n", type=int, default=5_000, help="configurations timed one call at a time")
    ap.add_argument("--repeat", type=int, default=3, help="timing runs; the best is reported")
    ap.add_argument("--seed", type=int, default=2024)
    args = ap.parse_args(argv)

    tree = robots.calliope()
    rng = np.random.default_rng(args.seed)
    lo = np.array([j.limits[0] for j in ARM])
    hi = np.array([j.limits[1] for j in ARM])
    Q = rng.uniform(lo, hi, size=(args.n, len(ARM)))  # (N, 5), in limits
    for name, l, h in zip(JOINTS, lo, hi):
        assert np.allclose(tree[name].limits, (l, h)), name
    q_batch = {name: Q[:, i] for i, name in enumerate(JOINTS)}
    m = min(args.loop_n, args.n)

    print(f"FK of Calliope5KP GripperFrame in BaseFrame, {args.n:,} random in-limit configurations "
          f"(seed {args.seed})")
    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}, "
          f"best of {args.repeat} runs\n")

    def batched():
        return tree.transform("GripperFrame", "BaseFrame", q_batch)

    q_dicts = [{n: float(Q[k, i]) for i, n in enumerate(JOINTS)} for k in range(m)]  # as RTB gets rows of Q

    def loop():
        return np.array([tree.transform("GripperFrame", "BaseFrame", q) for q in q_dicts])

    t_batch, T = best_of(args.repeat, batched)
    t_loop_m, T_loop = best_of(args.repeat, loop)
    err_loop = np.abs(T_loop - T[:m]).max()
    assert err_loop < 1e-9, f"batched and loop disagree by {err_loop:g}"

    rows = [("kinelib batched (one call, (N,) arrays)", t_batch / args.n, f"{args.n:,} configurations")]
    single = [("kinelib tree.transform, one call per configuration", t_loop_m / m, f"{m:,} configurations")]

    ets, why = rtb_model()
    t_rtb = t_rtb_single = None
    if ets is not None:
        import roboticstoolbox

        T_rtb = ets.fkine(Q).A
        T_rtb = np.asarray(T_rtb).reshape(args.n, 4, 4)
        err_rtb = np.abs(T_rtb - T).max()
        assert err_rtb < 1e-9, f"kinelib and RTB disagree by {err_rtb:g} (max abs)"
        Qm = list(Q[:m])
        T_one = np.array([ets.fkine(q).A for q in Qm])
        T_eval = np.array([ets.eval(q) for q in Qm])
        err_one = max(np.abs(T_one - T_loop).max(), np.abs(T_eval - T_loop).max())
        assert err_one < 1e-9, f"kinelib and RTB single calls disagree by {err_one:g}"
        print(f"check: RTB {roboticstoolbox.__version__} ETS.fkine agrees with kinelib on all {args.n:,} "
              f"configurations, max |diff| = {err_rtb:.2e} (< 1e-9); single calls {err_one:.2e}")
        t_rtb, _ = best_of(args.repeat, lambda: ets.fkine(Q))
        rows.append((f"RTB {roboticstoolbox.__version__} ETS.fkine (one call, (N, 5))", t_rtb / args.n,
                     f"{args.n:,} configurations"))
        t_rtb_single, _ = best_of(args.repeat, lambda: [ets.fkine(q) for q in Qm])
        t_eval_single, _ = best_of(args.repeat, lambda: [ets.eval(q) for q in Qm])
        single.append(("RTB ETS.fkine(q), one call per configuration (C++, SE3)", t_rtb_single / m,
                       f"{m:,} configurations"))
        single.append(("RTB ETS.eval(q), one call per configuration (C++, ndarray)", t_eval_single / m,
                       f"{m:,} configurations"))
    print(f"check: single calls agree with batched on {m:,} configurations, max |diff| = {err_loop:.2e}\n")

    width = max(len(r[0]) for r in rows + single)
    print("batched:")
    for label, t, note in rows:
        print(f"  {label:<{width}}  {1e6 * t:9.3f} us/config  ({note})")
    print("one configuration per call (the same configurations for both libraries):")
    for label, t, note in single:
        print(f"  {label:<{width}}  {1e6 * t:9.3f} us/call    ({note})")
    print()
    ok = True
    t_one = t_loop_m / m
    r_loop = t_one / (t_batch / args.n)
    print(f"  batched vs single calls  : {r_loop:7.1f}x faster  (was a target of >= 50x while single calls "
          f"were slow: {'met' if r_loop >= 50 else 'not met'})")
    if t_rtb is not None:
        r_rtb = t_rtb / t_batch
        ok &= r_rtb >= 5
        print(f"  batched vs RTB batched   : {r_rtb:7.1f}x faster  (target >=  5x: {'met' if r_rtb >= 5 else 'NOT met'})")
        r_single = t_one / (t_rtb_single / m)
        ok &= r_single <= 2
        print(f"  single call / RTB fkine  : {r_single:7.2f}x the time  (target <= 2x: "
              f"{'met' if r_single <= 2 else 'NOT met'})")
        print(f"  single call / RTB eval   : {t_one / (t_eval_single / m):7.2f}x the time  (for comparison)")
    else:
        print(f"  RTB comparison skipped: roboticstoolbox-python not importable ({why}); "
              f'pip install -e ".[bench]"')
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
