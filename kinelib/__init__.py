"""kinelib: a small, readable reference library for robot kinematics.

The course's library (``docs/conventions.md``): homogeneous transforms that work on
numbers, on ``(N,)`` arrays and on sympy symbols alike; Denavit-Hartenberg
matrices in the tree-friendly form of Tekkotsu and cozmo-tools; kinematic
trees with named frames; the course's robots; drawings; orientation (axis-angle,
roll-pitch-yaw, quaternions, slerp, the orientation error) in :mod:`kinelib.orientation`;
velocity kinematics (angular velocity, the geometric Jacobian in the base and tool frames,
manipulability, the velocity and force ellipsoids, statics) in :mod:`kinelib.velocity`;
twists, SE(3)'s exponential and FK by the product of exponentials in :mod:`kinelib.screws`;
URDF files read into trees by :mod:`kinelib.urdf`; and, in :mod:`kinelib.ik`, inverse kinematics.

Examples
--------
>>> import numpy as np, kinelib
>>> robot = kinelib.robots.cozmo()
>>> np.round(robot.transform("lift_attach", "base", {"shoulder": 0.0}) @ [0, 0, 0, 1], 6)
array([27.,  0., 21.,  1.])
"""

from . import orientation, robots, velocity
from .dh import chain_fk, dh_matrix, standard_to_tree
from .frames import common_ancestor, frame_to_frame
from .transforms import (direction, general_xy, invert_transform, point, rot_x, rot_y, rot_z,
                         rot_z_slides, rotate_about, scale, to_cartesian, translate)
from .tree import Joint, JointLimitWarning, KinematicTree
from .velocity import (angular_velocity, force_ellipsoid, jacobian_base, jacobian_tool, joint_torques,
                       manipulability, velocity_ellipsoid)

__all__ = [
    "translate", "rot_x", "rot_y", "rot_z", "rot_z_slides", "scale", "general_xy", "rotate_about",
    "invert_transform", "point", "direction", "to_cartesian", "dh_matrix", "chain_fk", "standard_to_tree",
    "frame_to_frame", "common_ancestor", "KinematicTree", "Joint", "JointLimitWarning", "robots",
    "orientation", "velocity", "angular_velocity", "jacobian_base", "jacobian_tool", "manipulability",
    "velocity_ellipsoid", "force_ellipsoid", "joint_torques",
]

__version__ = "0.1.0"


def __getattr__(name):
    # kinelib.ik, kinelib.display and the others load on first use: they are not needed to import kinelib
    if name in ("ik", "display", "workspace", "screws", "urdf"):
        import importlib

        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'kinelib' has no attribute {name!r}")
