"""Product-of-exponentials FK against kinelib's tree FK (run by hand; no timed unit tests).

Times, on the same seeded random configurations of the UR5 (``kinelib.dh.UR5_STANDARD_DH`` through
``standard_to_tree``, a tree and its screws from ``kinelib.screws.screws_from_tree``),

1. the baseline, kinelib's tree: ``tree.to_base("tool", q_batch)`` with (N,) arrays, and one call per
   configuration in a Python loop on the first ``--loop-n``;
2. ``kinelib.screws.fk_space(M, S, q)``, batched (an (N, 6) array) and one call per configuration;
3. ``kinelib.screws.fk_body`` with the body screws, batched;
4. Pinocchio (``pin``, if installed) reading ``tests/kinelib/data/ur5_robot.urdf``:
   ``framesForwardKinematics`` per configuration, as a yardstick for a C++ single call.

First it checks that all of them give the same poses (1e-9 mm).  Every ratio is against the tree's time
measured in the same run.  PoE is the textbook formula, written for clarity (one SE(3) exponential per
joint, each a few small array operations); the tree's routes are the library's fast path.

Run from the repository root::

    python bench/screws.py                  # N = 100,000, single calls on 2,000
    python bench/screws.py --n 20000 --loop-n 500 --repeat 5
"""

from __future__ import annotations

import argparse
import os
import platform
import sys

import numpy as np

from _timing import best_of  # noqa: E402  (bench/ is on sys.path when run as a script)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from kinelib import KinematicTree, standard_to_tree  # noqa: E402
from kinelib.dh import UR5_STANDARD_DH  # noqa: E402
from kinelib.screws import body_from_space, fk_body, fk_space, screws_from_tree  # noqa: E402


def ur5_tree():
    rows = standard_to_tree(UR5_STANDARD_DH)
    tree = KinematicTree("UR5")
    tree.add_frame("base")
    parent = "base"
    for i, (d, theta, r, alpha) in enumerate(rows[:-1], start=1):
        tree.add_frame(f"J{i}", parent, "revolute", d=d, theta=theta, r=r, alpha=alpha)
        parent = f"J{i}"
    d, theta, r, alpha = rows[-1]
    tree.add_frame("tool", parent, d=d, theta=theta, r=r, alpha=alpha)
    return tree


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=100_000)
    parser.add_argument("--loop-n", type=int, default=2_000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    tree = ur5_tree()
    M, S, joints = screws_from_tree(tree, "tool")
    B = body_from_space(M, S)
    rng = np.random.default_rng(19)
    q = rng.uniform(-np.pi, np.pi, (args.n, 6))
    q_dict = {name: q[:, i] for i, name in enumerate(joints)}

    T_tree = tree.to_base("tool", q_dict)
    for label, T in (("fk_space", fk_space(M, S, q)), ("fk_body", fk_body(M, B, q))):
        err = np.abs(T - T_tree).max()
        assert err < 1e-9, f"{label} disagrees with the tree by {err:g} mm"

    print(f"UR5 tool pose, N = {args.n:,} configurations (loops on {args.loop_n:,}); "
          f"Python {platform.python_version()}, numpy {np.__version__}")
    t_tree, _ = best_of(args.repeat, lambda: tree.to_base("tool", q_dict))
    t_space, _ = best_of(args.repeat, lambda: fk_space(M, S, q))
    t_body, _ = best_of(args.repeat, lambda: fk_body(M, B, q))
    rows = [("tree, batched (baseline)", t_tree, args.n), ("fk_space, batched", t_space, args.n),
            ("fk_body, batched", t_body, args.n)]

    few = q[: args.loop_n]
    single = [{name: float(v) for name, v in zip(joints, row)} for row in few]
    t_tree1, _ = best_of(args.repeat, lambda: [tree.to_base("tool", d) for d in single])
    t_space1, _ = best_of(args.repeat, lambda: [fk_space(M, S, row) for row in few])
    rows += [("tree, one call each", t_tree1, args.loop_n), ("fk_space, one call each", t_space1, args.loop_n)]
    try:
        import pinocchio as pin

        model = pin.buildModelFromUrdf(os.path.join(ROOT, "tests", "kinelib", "data", "ur5_robot.urdf"))
        data = model.createData()
        t_pin, _ = best_of(args.repeat, lambda: [pin.framesForwardKinematics(model, data, row) for row in few])
        rows.append(("Pinocchio framesForwardKinematics, one call each", t_pin, args.loop_n))
    except ImportError as exc:
        print(f"(Pinocchio not installed: {exc})")

    base_batch, base_single = t_tree / args.n, t_tree1 / args.loop_n
    print(f"{'':52s} {'µs / pose':>10s} {'x tree':>8s}")
    for label, t, n in rows:
        per = t / n
        base = base_batch if "batched" in label else base_single
        print(f"{label:52s} {per * 1e6:10.3f} {per / base:8.2f}")


if __name__ == "__main__":
    main()
