"""ex08's public part: the public cases, the judges, the detectors and the hints (what a student may read).

It ships in the student edition as it is.  The judges take an answer by what it does: a rotation
vector or an orientation error by its exp map (``kinelib.orientation``, the grader's trusted
library) and ``|ω| <= π``, roll-pitch-yaw by the matrix it rebuilds, a slerp quaternion up to
sign.  The wrong versions the hints describe are in ``answers.py``, bound to them by name
(``base.join_mistakes``).
"""

from __future__ import annotations

import math

import numpy as np

from ..base import Outcome, Raised, Value, compare_allclose, returns_instead_of_raising

# ----------------------------------------------------------------------------- the public cases

_H = math.sqrt(0.5)
_C15, _S15 = math.cos(0.5), math.sin(0.5)
_RZ05 = np.array([[_C15, -_S15, 0], [_S15, _C15, 0], [0, 0, 1.0]])
_RY180 = np.diag([-1.0, 1.0, -1.0])
_RX03 = np.array([[1.0, 0, 0], [0, math.cos(0.3), -math.sin(0.3)], [0, math.sin(0.3), math.cos(0.3)]])
_PUBLIC_WIDE = np.array([[-7 / 9, 4 / 9, 4 / 9], [4 / 9, -1 / 9, 8 / 9], [4 / 9, 8 / 9, -1 / 9]])  # 180° about (1, 2, 2)/3
_GIMBAL = np.array([[0.0, math.sin(0.3), math.cos(0.3)], [0.0, math.cos(0.3), -math.sin(0.3)], [-1.0, 0.0, 0.0]])
_RZ3, _RZM3 = np.array([[math.cos(3.0), -math.sin(3.0), 0], [math.sin(3.0), math.cos(3.0), 0], [0, 0, 1.0]]), \
    np.array([[math.cos(3.0), math.sin(3.0), 0], [-math.sin(3.0), math.cos(3.0), 0], [0, 0, 1.0]])
_C29, _S29 = math.cos(2.9), math.sin(2.9)      # RotZ(2.9)·RotX(0.5) against RotZ(−2.9)·RotY(0.4): 49° apart, but the
_GOAL_MIX = np.array([[_C29, -_S29, 0], [_S29, _C29, 0], [0, 0, 1.0]]) @ np.array(    # error quaternion has w < 0
    [[1.0, 0, 0], [0, math.cos(0.5), -math.sin(0.5)], [0, math.sin(0.5), math.cos(0.5)]])
_FROM_MIX = np.array([[_C29, _S29, 0], [-_S29, _C29, 0], [0, 0, 1.0]]) @ np.array(
    [[math.cos(0.4), 0, math.sin(0.4)], [0, 1.0, 0], [-math.sin(0.4), 0, math.cos(0.4)]])

PUBLIC = {
    "matrix_from_axis_angle": [((0.0, 0.0, 1.0), math.pi / 2), ((1.0, 1.0, 0.0), 0.5)],
    "rotation_vector_from_matrix": [(_RZ05,), (_RY180,), (_PUBLIC_WIDE,), (np.eye(3),)],
    "matrix_from_rpy": [(0.1, 0.2, 0.3), (math.pi / 2, 0.0, math.pi / 2)],
    "rpy_from_matrix": [(_RX03 @ _RZ05,), (_GIMBAL,), (_RY180,)],
    "matrix_from_quaternion": [((_H, 0.0, 0.0, _H),), ((1.0, 1.0, 1.0, 1.0),), ((0.0, 0.0, 0.0, 0.0),)],
    "quaternion_slerp": [((1.0, 0.0, 0.0, 0.0), (_H, 0.0, 0.0, _H), 0.5),
                         ((1.0, 0.0, 0.0, 0.0), (-math.cos(1.2), 0.0, -math.sin(1.2), 0.0), 0.25),
                         ((_H, _H, 0.0, 0.0), (0.0, 0.0, _H, _H), 0.3), ((_H, 0.0, _H, 0.0), (_H, 0.0, _H, 0.0), 0.6)],
    "orientation_error": [(_RZ05 @ _RX03, _RX03), (_RZ3, _RZM3), (_GOAL_MIX, _FROM_MIX), (_RY180 @ _RX03, _RX03)],
}

# ----------------------------------------------------------------------------- judges (by what the answer does)


def _answer(got: Value, shape, what):
    """The student's array reshaped to ``shape``, or an Outcome saying why not."""
    if got.error or got.is_none or got.unreadable or got.array is None:
        return Outcome(False, f"got {got.describe()}")
    arr = got.array
    if arr.size != int(np.prod(shape)):
        return Outcome(False, f"shape {arr.shape}: {what} has shape {shape}")
    arr = arr.reshape(shape)
    if not np.all(np.isfinite(arr)):
        return Outcome(False, "the result contains NaN or infinity")
    return arr


def _judge_rotation_vector(omega_or_outcome, R_target, R_from=None) -> Outcome:
    """ω passes when ``|ω| <= π`` and ``exp(ω)·R_from == R_target`` (R_from the identity by default)."""
    from kinelib.orientation import matrix_from_rotation_vector

    if isinstance(omega_or_outcome, Outcome):
        return omega_or_outcome
    w = omega_or_outcome
    angle = float(np.linalg.norm(w))
    if angle > math.pi + 1e-9:
        return Outcome(False, f"|ω| = {angle:.6g} > π: wrap the angle, the same turn the other way is "
                              f"{2 * math.pi - angle:.6g} rad")
    R_from = np.eye(3) if R_from is None else np.asarray(R_from, dtype=float)
    reached = matrix_from_rotation_vector(w) @ R_from
    err = float(np.max(np.abs(reached - np.asarray(R_target, dtype=float))))
    if err <= 1e-6:
        return Outcome(True)
    return Outcome(False, f"exp(ω) does not give the rotation asked for (largest entry off by {err:.3g})")


def judge_rotation_vector(args, expected, got: Value) -> Outcome:
    """rotation_vector_from_matrix(R): ``exp(ω) == R`` and ``|ω| <= π`` (either sign at exactly 180°)."""
    return _judge_rotation_vector(_answer(got, (3,), "ω"), args[0])


def judge_orientation_error(args, expected, got: Value) -> Outcome:
    """orientation_error(R_goal, R): ``exp(ω)·R == R_goal`` and ``|ω| <= π``."""
    return _judge_rotation_vector(_answer(got, (3,), "ω"), args[0], args[1])


def judge_rpy(args, expected, got: Value) -> Outcome:
    """rpy_from_matrix(R): the angles rebuild R, and pitch is in [−π/2, π/2] (any split at gimbal lock)."""
    from kinelib.orientation import matrix_from_rpy

    rpy = _answer(got, (3,), "(roll, pitch, yaw)")
    if isinstance(rpy, Outcome):
        return rpy
    if abs(rpy[1]) > math.pi / 2 + 1e-9:
        return Outcome(False, f"pitch = {rpy[1]:.6g} is outside [−π/2, π/2]")
    err = float(np.max(np.abs(matrix_from_rpy(*rpy) - np.asarray(args[0], dtype=float))))
    if err <= 1e-6:
        return Outcome(True)
    return Outcome(False, f"RotZ(yaw)·RotY(pitch)·RotX(roll) of your angles is not R (largest entry off by {err:.3g})")


def judge_quaternion(args, expected, got: Value) -> Outcome:
    """A unit quaternion equal to the expected one up to sign (q and −q are the same rotation)."""
    if isinstance(expected, Raised):
        return compare_allclose(args, expected, got)
    q = _answer(got, (4,), "a quaternion (w, x, y, z)")
    if isinstance(q, Outcome):
        return q
    e = np.asarray(expected, dtype=float)
    if np.allclose(q, e, atol=1e-6) or np.allclose(q, -e, atol=1e-6):
        return Outcome(True)
    return Outcome(False, f"largest difference {float(min(np.abs(q - e).max(), np.abs(q + e).max())):.3g} "
                          f"(q and −q both accepted)")


def same_up_to_sign(expected, got: Value) -> bool:
    """Mistake matching for quaternions: equal up to sign."""
    if isinstance(expected, Raised):
        return bool(got.error) and expected.name in got.error
    if got.array is None or got.array.size != np.size(expected):
        return False
    q, e = got.array.reshape(-1), np.asarray(expected, dtype=float).reshape(-1)
    return bool(np.allclose(q, e, atol=1e-6, equal_nan=True) or np.allclose(q, -e, atol=1e-6, equal_nan=True))


def compare_matrix(args, expected, got: Value) -> Outcome:
    """A 3x3 matrix, entry by entry (``allclose``), the shape the task states."""
    if not isinstance(expected, Raised) and got.array is not None and got.array.shape != (3, 3):
        return Outcome(False, f"shape {got.array.shape}: the task asks for a 3x3 matrix")
    return compare_allclose(args, expected, got)


def _four_by_four(args, expected, got):
    """A 4x4 whose rotation block is right."""
    if isinstance(expected, Raised) or got.array is None or got.array.shape != (4, 4):
        return False
    return bool(np.allclose(got.array[:3, :3], expected, atol=1e-6))


# ----------------------------------------------------------------------------- the hints, in the order they are tried

_DEGREES = "you used degrees: the course's angles are radians (np.sin/np.cos take radians)"
_SPECIAL = ("θ/(2 sin θ)·vee(R − Rᵀ) breaks where sin θ = 0: at θ = 0 return ω = 0, and near θ = π take the "
            "axis from the symmetric part R + Rᵀ = 2cos θ·I + 2(1 − cos θ)·a aᵀ")

HINTS = {
    "matrix_from_axis_angle": [
        ("axis not normalised", "normalise the axis first: Rodrigues' formula needs a unit axis (the task allows "
         "any length)"),
        ("rotation by −θ", "the sin θ term has the wrong sign: R = I + sin θ·K + (1 − cos θ)·K², with K·v = a × v, "
         "turns by +θ (counter-clockwise looking down the axis)"),
        ("two forms mixed", "you mixed the two forms of Rodrigues' formula: it is I + sin θ·K + (1 − cos θ)·K², or "
         "cos θ·I + sin θ·K + (1 − cos θ)·a aᵀ"),
        ("degrees", _DEGREES),
        ("4x4 instead of 3x3", "return the 3x3 rotation matrix, not a 4x4 transform", _four_by_four),
    ],
    "rotation_vector_from_matrix": [
        ("sign flipped", "your ω turns the other way: sin θ·a = ½·vee(R − Rᵀ) = ½·(R₂₁ − R₁₂, R₀₂ − R₂₀, R₁₀ − R₀₁), "
         "not of Rᵀ − R"),
        ("no special cases at 0° and 180°", _SPECIAL),
        ("axis without the angle", "ω is angle times axis, not the unit axis alone"),
        ("sin θ instead of θ", "½·vee(R − Rᵀ) is sin θ·a: divide by sin θ and multiply by θ (θ from cos θ = "
         "(trace R − 1)/2)"),
    ],
    "matrix_from_rpy": [
        ("RPY order reversed", "the order is reversed: roll-pitch-yaw is RotZ(yaw)·RotY(pitch)·RotX(roll) (roll is "
         "applied first, so it stands on the right)"),
        ("roll and yaw swapped", "roll turns about x and yaw about z: you swapped them"),
        ("transposed rotations (slides' form)", "your RotX, RotY, RotZ are the transposes of the active rotations "
         "(the slides' form)"),
        ("degrees", _DEGREES),
    ],
    "rpy_from_matrix": [
        ("no gimbal-lock case", "at pitch = ±90° the entries R₀₀, R₁₀, R₂₁, R₂₂ are all 0 and atan2(0, 0) tells "
         "nothing: there only roll ∓ yaw is defined; set yaw = 0 and read roll from R₀₁ and R₁₁"),
        ("RPY order reversed", "these are the angles of RotX(roll)·RotY(pitch)·RotZ(yaw); the task's order is "
         "RotZ(yaw)·RotY(pitch)·RotX(roll), so pitch = atan2(−R₂₀, ...)"),
        ("returned (yaw, pitch, roll)", "return the angles in the order (roll, pitch, yaw)"),
        ("degrees", "you returned degrees: return radians"),
    ],
    "matrix_from_quaternion": [
        ("(x, y, z, w) order", "the course's quaternions are (w, x, y, z), w the scalar part first (cozmo-tools' "
         "quat2rot(q0, q1, q2, q3)); you read w from the last entry"),
        ("not normalised", "normalise q first (or divide by |q|²): only a unit quaternion's formula is a rotation"),
        ("transposed (the conjugate)", "the signs of the w·x, w·y, w·z terms are flipped: that is the rotation of "
         "the conjugate, the inverse"),
        ("no ValueError for the zero quaternion", "the zero quaternion is no rotation: raise ValueError instead of "
         "dividing by |q| = 0", returns_instead_of_raising),
    ],
    "quaternion_slerp": [
        ("linear interpolation", "this is linear interpolation (normalised): it has the right ends but does not "
         "turn at constant speed; use sin((1 − t)Ω)·q0 + sin(tΩ)·q1 over sin Ω"),
        ("not the shortest path", "when q0·q1 < 0, interpolate to −q1 (the same rotation): otherwise the path "
         "turns the long way round"),
        ("division by sin Ω = 0", "when q0 and q1 are (almost) equal sin Ω = 0: return q0 (or interpolate linearly) "
         "instead of dividing by zero"),
        ("weights swapped", "t = 0 must give q0 and t = 1 give q1: the weight of q0 is sin((1 − t)Ω)"),
    ],
    "orientation_error": [
        ("R·R_goalᵀ", "the error is the rotation taking R onto R_goal, R_goal·Rᵀ; R·R_goalᵀ is its inverse (ω with "
         "the wrong sign)"),
        ("body frame", "Rᵀ·R_goal is the error in the current frame; the task asks for it in the base frame, "
         "R_goal·Rᵀ (they differ by the rotation R)"),
        ("roll-pitch-yaw difference", "the difference of roll-pitch-yaw angles is not a rotation vector: take the "
         "axis-angle of R_goal·Rᵀ"),
        ("angle not wrapped", "2·acos(w) lies in [0, 2π]: when it is above π take the turn the other way (use −q "
         "when w < 0), so that |ω| <= π"),
        ("no 180° case", _SPECIAL),
    ],
}
