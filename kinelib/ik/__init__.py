"""kinelib.ik: inverse kinematics that finds every answer, is honest about the impossible, and is fast.

The lecture's hard half ("Solution space can be discontinuous; multiple
solutions; maybe no solution, so find closest approximation").

The result type
---------------
Every solver returns an :class:`IKResult`.  It *is* the list of branches
(tuples of joint values), so ``two_link(...)`` behaves like the plain list of
``(θ0, θ1)`` tuples of the ex05 contract (``len``, iteration, indexing,
``== []`` when unreachable), and it also carries ``q`` (a dict of joint
values: the first branch, or the closest approximation when none exists),
``success``, ``residual`` (mm from the tip to the target),
``orientation_residual`` (rad, for pose targets), ``iterations`` and
``reason`` (why it failed).  For arrays of targets the branches are tuples of
arrays, ``success`` etc. are arrays and ``valid[i]`` says where branch i is
exact; no solver returns NaN.

Planar arms (:mod:`kinelib.ik.planar`; lecture "Solving the 1-Link Arm",
"Solving the 2-Link Planar Arm", "Solving the 3-Link Planar Arm")
----------------------------------------------------------------------
``planar_fk(thetas, lengths)``
    tip (x, y) of a planar arm, θ cumulative, broadcasting.
``one_link(x, y, L1, limits=None)``
    θ0 = atan2(y, x), also off the circle (the closest point).
``two_link(x, y, L1, L2, limits=None)``
    every (θ0, θ1), elbow down (s2 = +√(1−c2²)) first; both (equal) entries on
    the boundary; ``[]`` when unreachable; only branches inside ``limits``.
``two_link_closest(x, y, L1, L2, limits=None)``
    the (θ0, θ1) nearest the target: exact when reachable, provably closest
    with or without limits.
``three_link(x, y, phi, L1, L2, L3, limits=None)``
    every (θ0, θ1, θ2) with θ0 + θ1 + θ2 = φ, elbow down first.
``three_link_free(x, y, L1, L2, L3, limits=None, phi0=None)``
    φ free: the lecture's search over φ from a starting value.

Robots (:mod:`kinelib.ik.robots`; lecture "Customized Kinematics Solvers",
"Calliope's 5-dof ARM", "An IK Solver for Cozmo")
------------------------------------------------------------------------
``calliope_look_at(target)``
    NECK:pan / NECK:tilt pointing CameraFrame's z axis exactly at a point
    (with the camera's offset from the tilt axis), both branches.
``calliope_arm(target, phi=None, wristrot=0.0)``
    ARM:base .. ARM:wristrot putting GripperFrame at a point with approach
    angle φ (searched when None): every branch (facing / reaching back, elbow
    down / up) inside the limits.
``cozmo_lift_for_height(height)``
    the SDK formula asin((h − 45)/66), clipped to 32 .. 92 mm and flagged.
``cozmo_head_look_at(target)``
    head angle putting a point on the camera's optical axis, exact with the
    camera's offset from the pivot, clipped to the limits and flagged.
``cozmo_approach(target, pose, offset, drive=True)``
    heading, base pose (through the centre of rotation) and lift angle putting
    the lift at an object; the closest possible when no exact solution exists.

Six-joint arms (:mod:`kinelib.ik.sixr`; closed form, every solution)
-------------------------------------------------------------------
``puma560(target, table=None, limits=None, tool=None)``
    a Puma 560's (standard DH, spherical wrist) flange at a pose (4, 4) or
    (N, 4, 4): Pieper's decoupling, up to 8 branches named
    ``left/right-up/down-noflip/flip`` (``.names``), singular cases in
    ``.singular``.
``ur5(target, table=None, limits=None, tool=None)``
    the UR family (UR3/5/10, their e-Series): Hawkins' closed form, up to 8
    branches named ``left/right-wrist_up/down-elbow_up/down``.
``sixr_tree(table, name="6R arm", limits=None)``
    a standard DH table as a tree (joints ``J1`` .. ``J6``, frame ``flange``).

Angles (:mod:`kinelib.ik._angles`, also used by the autograder's specs)
----------------------------------------------------------------------
``wrap_angle(theta)``
    angle(s) wrapped to (−π, π].

Any tree (:mod:`kinelib.ik.numerical`; lecture "For the general case, must
use gradient descent search")
---------------------------------------------------------------------
``jacobian(tree, frame, q, joints=None)``
    the geometric Jacobian (6, n) or (N, 6, n), columns :func:`chain_joints`:
    :func:`kinelib.velocity.jacobian_base` itself (the velocity-kinematics lecture).
``solve(tree, frame, target, q0=None, method="lm", ...)``
    ``target`` a position (3,), a pose (4, 4), or batches (N, 3) / (N, 4, 4)
    solved together; ``method`` "lm" (Levenberg-Marquardt, default), "dls"
    (damped least squares) or "gd" (gradient descent, for teaching); joint
    limits hold in every answer; seeded random restarts; the closest
    approximation with ``success=False`` when out of reach.

Examples
--------
>>> from kinelib import ik
>>> len(ik.two_link(1.0, 1.0, 1.0, 1.0)), ik.two_link(5.0, 0.0, 1.0, 1.0) == []
(2, True)
"""

from ._angles import wrap_angle
from .numerical import Chain, chain_joints, jacobian, rotation_error, solve
from .planar import one_link, planar_fk, three_link, three_link_free, two_link, two_link_closest
from .result import IKResult
from .sixr import PUMA560_LIMITS, UR5_LIMITS, puma560, sixr_tree, ur5
from .robots import (calliope_arm, calliope_look_at, cozmo_approach, cozmo_head_look_at,
                     cozmo_lift_for_height)

__all__ = [
    "IKResult", "planar_fk", "one_link", "two_link", "two_link_closest", "three_link", "three_link_free",
    "jacobian", "solve", "chain_joints", "Chain", "rotation_error",
    "calliope_look_at", "calliope_arm", "cozmo_lift_for_height", "cozmo_head_look_at", "cozmo_approach",
    "wrap_angle", "puma560", "ur5", "sixr_tree", "PUMA560_LIMITS", "UR5_LIMITS",
]
