"""Jacobian benchmark: Calliope's GripperFrame, one configuration per call (run by hand).

Times, on the same seeded random in-limit arm configurations,

1. kinelib: ``ik.jacobian(tree, "GripperFrame", q)`` with ``q`` a dict of
   numbers (the one-configuration path, :meth:`kinelib.ik.Chain.at`, the one
   the solver uses);
2. kinelib batched, for scale: one ``ik.jacobian`` call with (N,) arrays;
3. Pinocchio (optional, ``pip install pin``, the ``bench`` extra):
   ``computeFrameJacobian(model, data, q, frame, LOCAL_WORLD_ALIGNED)`` (C++)
   on a model built from the same rows of ``kinelib.robots.CALLIOPE_TABLE``
   (each joint placed at ``RotZ(θ)·TransZ(d)·TransX(r)·RotX(α)·RotZ(qOffset)``,
   then turning about its z), after checking that its Jacobian agrees with
   kinelib's on every configuration.  Skipped, saying why, when ``import
   pinocchio`` fails.

Timings are wall-clock on this machine; ratios are what matter.  Run from
the repository root::

    python bench/jacobian.py                 # 5,000 configurations
    python bench/jacobian.py --n 1000 --repeat 5
"""

from __future__ import annotations

import argparse
import os
import platform
import sys

import numpy as np

from _timing import best_of  # noqa: E402  (bench/ is on sys.path when run as a script)

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from kinelib import dh_matrix, ik, robots, rot_z  # noqa: E402

JOINTS = ["ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist", "ARM:wristrot"]
FRAME = "GripperFrame"


def pinocchio_model():
    """``(pinocchio, model, data, frame id)`` of Calliope's arm, or ``(None, reason)`` without Pinocchio."""
    try:
        import pinocchio as pin
    except Exception as exc:  # ImportError, or a broken install
        return None, f"{type(exc).__name__}: {exc}"
    model, parent = pin.Model(), 0
    for name in JOINTS:
        j = robots.CALLIOPE_TABLE[name]
        placement = dh_matrix(j.d, j.theta, j.r, j.alpha) @ rot_z(j.q_offset)
        parent = model.addJoint(parent, pin.JointModelRZ(), pin.SE3(placement), name)
        model.lowerPositionLimit[parent - 1], model.upperPositionLimit[parent - 1] = j.limits
    g = robots.CALLIOPE_TABLE[FRAME]
    frame = model.addFrame(pin.Frame(FRAME, parent, pin.SE3(dh_matrix(g.d, g.theta, g.r, g.alpha)),
                                     pin.FrameType.OP_FRAME))
    return (pin, model, model.createData(), frame), None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=5_000, help="configurations (default 5000)")
    ap.add_argument("--repeat", type=int, default=3, help="timing runs; the best is reported")
    ap.add_argument("--seed", type=int, default=2024)
    args = ap.parse_args(argv)

    tree = robots.calliope()
    rng = np.random.default_rng(args.seed)
    Q = np.column_stack([rng.uniform(*tree[name].limits, args.n) for name in JOINTS])  # (N, 5), in limits
    q_dicts = [dict(zip(JOINTS, map(float, row))) for row in Q]
    print(f"Geometric Jacobian of Calliope5KP {FRAME} in BaseFrame, {args.n:,} random in-limit configurations "
          f"(seed {args.seed})")
    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}, "
          f"best of {args.repeat} runs\n")

    assert ik.chain_joints(tree, FRAME) == JOINTS
    t_one, J_one = best_of(args.repeat, lambda: np.array([ik.jacobian(tree, FRAME, q) for q in q_dicts]))
    t_batch, J_batch = best_of(args.repeat, lambda: ik.jacobian(tree, FRAME, dict(zip(JOINTS, Q.T))))
    err = np.abs(J_one - J_batch).max()
    assert err < 1e-9, f"one-configuration and batched Jacobians disagree by {err:g}"
    rows = [("kinelib ik.jacobian(tree, frame, q), one call per configuration", t_one / args.n),
            ("kinelib ik.jacobian, one batched call ((N,) arrays), per configuration", t_batch / args.n)]

    found, why = pinocchio_model()
    if found is not None:
        pin, model, data, frame = found
        world = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED  # [origin velocity; angular velocity] in the base axes
        Q_pin = [np.ascontiguousarray(q) for q in Q]
        J_pin = np.array([pin.computeFrameJacobian(model, data, q, frame, world) for q in Q_pin])
        err_pin = np.abs(J_pin - J_one).max()
        assert err_pin < 1e-9, f"Pinocchio and kinelib Jacobians disagree by {err_pin:g}"
        print(f"check: Pinocchio {pin.__version__} computeFrameJacobian agrees with kinelib on all "
              f"{args.n:,} configurations, max |diff| = {err_pin:.2e} (< 1e-9)")
        t_pin, _ = best_of(args.repeat, lambda: [pin.computeFrameJacobian(model, data, q, frame, world)
                                                 for q in Q_pin])
        rows.append((f"Pinocchio {pin.__version__} computeFrameJacobian(model, data, q, frame), one call (C++)",
                     t_pin / args.n))
    print(f"check: one-configuration calls agree with the batched call, max |diff| = {err:.2e}\n")

    width = max(len(label) for label, _ in rows)
    for label, t in rows:
        print(f"  {label:<{width}}  {1e6 * t:9.3f} us/config")
    print()
    if found is not None:
        print(f"  kinelib one call / Pinocchio one call: {t_one / t_pin:7.1f}x the time")
    else:
        print(f'  Pinocchio comparison skipped: pinocchio not importable ({why}); pip install -e ".[bench]"')
    return 0


if __name__ == "__main__":
    sys.exit(main())
