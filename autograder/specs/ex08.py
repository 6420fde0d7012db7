"""ex08, orientation: Rodrigues, the rotation vector, roll-pitch-yaw, quaternions, slerp, the orientation error.

The contract (docs/conventions.md, "Orientation"): quaternions are (w, x, y, z), as cozmo-tools'
``quat2rot``; roll-pitch-yaw means ``R = RotZ(yaw)·RotY(pitch)·RotX(roll)``; the
orientation error of R against R_goal is the rotation vector ω (axis times angle,
``|ω| <= π``) of ``R_goal·Rᵀ``, in the base frame.  Matrices are 3x3.

Answers that are right in an unusual form are accepted: a rotation vector or an
orientation error is judged by what it does (its exp map reaches the matrix, and
``|ω| <= π``), so either sign at exactly 180° passes; roll-pitch-yaw by the
matrix it rebuilds (any roll/yaw split at gimbal lock) with pitch in [−π/2, π/2];
a slerp quaternion q or −q.

Every ``wrong`` below is a self-contained wrong version (numpy and math only) so
that the tests can paste it into a submission.
"""

from __future__ import annotations

import math

import numpy as np

from .base import (Graded, Mistake, Outcome, Raised, Spec, Value, compare_allclose, random_rotation,
                   returns_instead_of_raising)

# ----------------------------------------------------------------------------- inputs (seeded)


def _unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def _half_turn(a):
    """The rotation by exactly π about the unit axis a: 2 a aᵀ − I (symmetric, so R − Rᵀ is exactly 0)."""
    a = np.asarray(a, dtype=float) / np.linalg.norm(a)
    return 2 * np.outer(a, a) - np.eye(3)


def _rz(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _rx(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _gimbal_lock(roll, sign, yaw):
    """RotZ(yaw)·RotY(±90°)·RotX(roll) with RotY(±90°) exact, so the cos(pitch) entries are exactly 0."""
    ry = np.array([[0, 0, sign], [0, 1.0, 0], [-sign, 0, 0]])
    return _rz(yaw) @ ry @ _rx(roll)


def _axis_angle_cases(rng, n=8):
    out = []
    for k in range(n):
        axis = _unit(rng) * rng.uniform(0.3, 3.0)          # any length: the task says normalise
        angle = rng.uniform(-math.pi, math.pi) if k < n - 1 else rng.uniform(2 * math.pi, 3 * math.pi)
        out.append((tuple(float(x) for x in axis), float(angle)))
    return out


def _rotation_cases(rng, n=8):
    out = [(random_rotation(rng),) for _ in range(n - 3)]
    a = _unit(rng)
    c, s, t = math.cos(2.7), math.sin(2.7), 2.7                # a wide angle (155°): the symmetric part decides
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    out.append((np.eye(3) + s * K + (1 - c) * K @ K,))
    out.append((_half_turn(_unit(rng)),))                     # exactly 180°
    out.append((np.eye(3),))                                  # the identity: ω = 0
    return out


def _rpy_cases(rng, n=8):
    return [tuple(float(x) for x in rng.uniform([-math.pi, -math.pi / 2, -math.pi], [math.pi, math.pi / 2, math.pi]))
            for _ in range(n)]


def _rpy_from_matrix_cases(rng, n=8):
    out = [(random_rotation(rng),) for _ in range(n - 3)]
    r, y = rng.uniform(-math.pi, math.pi, 2)
    out.append((_gimbal_lock(float(r), 1.0, float(y)),))
    out.append((_gimbal_lock(float(y), -1.0, float(r)),))
    out.append((_rx(float(r)) @ _rz(float(y)),))
    return out


def _quaternion_cases(rng, n=8):
    out = [(tuple(float(x) for x in rng.normal(size=4) * rng.uniform(0.5, 2.0)),) for _ in range(n - 1)]
    return out + [((0.0, 0.0, 0.0, 0.0),)]


def _slerp_cases(rng, n=8):
    out = []
    for k in range(n):
        q0, q1 = rng.normal(size=(2, 4))
        q0, q1 = q0 / np.linalg.norm(q0), q1 / np.linalg.norm(q1)
        if (q0 @ q1 < 0) != (k % 2 == 1):                      # every other case needs the shortest-path flip
            q1 = -q1
        t = float(rng.uniform(0.1, 0.9))
        out.append((tuple(float(x) for x in q0), tuple(float(x) for x in q1), t))
    q = out[0][0]
    out[-1] = (q, q, 0.4)                                      # equal ends: no division by sin Ω = 0
    return out


def _error_cases(rng, n=8):
    out = [(random_rotation(rng), random_rotation(rng)) for _ in range(n - 3)]
    R = random_rotation(rng)
    out.append((_half_turn(_unit(rng)) @ R, R))                 # exactly 180° apart
    t = float(rng.uniform(2.0, 3.0))
    out.append((_rz(t), _rz(-t)))                              # goal·Rᵀ turns by 2t > π: the angle must wrap
    out.append((R, R))                                         # already there: ω = 0
    return out


# ----------------------------------------------------------------------------- public cases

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


# ----------------------------------------------------------------------------- known mistakes: Rodrigues


def axis_angle_not_normalised(axis, angle):
    import numpy as np
    a = np.asarray(axis, dtype=float)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def axis_angle_minus_sin(axis, angle):
    import numpy as np
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) - np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def axis_angle_mixed_forms(axis, angle):
    import numpy as np
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * np.outer(a, a)


def axis_angle_degrees(axis, angle):
    import numpy as np
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    t = np.radians(angle)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def axis_angle_4x4(axis, angle):
    import numpy as np
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
    return T


# ----------------------------------------------------------------------------- known mistakes: the log map


def rotvec_sign_flipped(R):
    import numpy as np
    R = np.asarray(R, dtype=float)
    v = 0.5 * np.array([R[1, 2] - R[2, 1], R[2, 0] - R[0, 2], R[0, 1] - R[1, 0]])   # ½ vee(Rᵀ − R)
    s = np.linalg.norm(v)
    theta = np.arctan2(s, (np.trace(R) - 1) / 2)
    if s < 1e-12 and theta < 1:
        return np.zeros(3)
    if theta > 2.0:
        B = 0.5 * (R + R.T) - np.cos(theta) * np.eye(3)
        k = int(np.argmax(np.diag(B)))
        a = B[:, k] / np.linalg.norm(B[:, k])
        return -theta * a if a @ v > 0 or s < 1e-12 else theta * a
    return theta * v / s


def rotvec_no_special_cases(R):
    import numpy as np
    R = np.asarray(R, dtype=float)
    theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    with np.errstate(divide="ignore", invalid="ignore"):
        return theta / (2 * np.sin(theta)) * v


def rotvec_axis_only(R):
    import numpy as np
    R = np.asarray(R, dtype=float)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    if theta > 2.0:
        B = 0.5 * (R + R.T) - np.cos(theta) * np.eye(3)
        k = int(np.argmax(np.diag(B)))
        a = B[:, k] / np.linalg.norm(B[:, k])
        return -a if a @ v < 0 else a
    n = np.linalg.norm(v)
    return v / n if n > 0 else np.zeros(3)


def rotvec_sin_times_axis(R):
    import numpy as np
    R = np.asarray(R, dtype=float)
    return 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


# ----------------------------------------------------------------------------- known mistakes: roll, pitch, yaw


def rpy_order_reversed(roll, pitch, yaw):
    import numpy as np
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rx @ Ry @ Rz


def rpy_roll_yaw_swapped(roll, pitch, yaw):
    import numpy as np
    cr, sr, cp, sp, cy, sy = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def rpy_transposed_rotations(roll, pitch, yaw):
    import numpy as np
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    Rx = np.array([[1, 0, 0], [0, cr, sr], [0, -sr, cr]])
    Ry = np.array([[cp, 0, -sp], [0, 1, 0], [sp, 0, cp]])
    Rz = np.array([[cy, sy, 0], [-sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def rpy_degrees(roll, pitch, yaw):
    import numpy as np
    roll, pitch, yaw = np.radians([roll, pitch, yaw])
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def rpy_from_matrix_no_gimbal_lock(R):
    import numpy as np
    R = np.asarray(R, dtype=float)
    return np.array([np.arctan2(R[2, 1], R[2, 2]), np.arctan2(-R[2, 0], np.hypot(R[0, 0], R[1, 0])),
                     np.arctan2(R[1, 0], R[0, 0])])


def rpy_from_matrix_xyz_order(R):
    import numpy as np
    R = np.asarray(R, dtype=float)     # the angles of R = RotX(roll)·RotY(pitch)·RotZ(yaw)
    cp = np.hypot(R[0, 0], R[0, 1])
    if cp < 1e-9:
        return np.array([np.arctan2(R[2, 1], R[1, 1]), np.arctan2(R[0, 2], cp), 0.0])
    return np.array([np.arctan2(-R[1, 2], R[2, 2]), np.arctan2(R[0, 2], cp), np.arctan2(-R[0, 1], R[0, 0])])


def rpy_from_matrix_yaw_first(R):
    import numpy as np
    R = np.asarray(R, dtype=float)
    cp = np.hypot(R[0, 0], R[1, 0])
    if cp < 1e-9:
        return np.array([0.0, np.arctan2(-R[2, 0], cp), np.arctan2(-R[1, 2], R[1, 1])])
    return np.array([np.arctan2(R[1, 0], R[0, 0]), np.arctan2(-R[2, 0], cp), np.arctan2(R[2, 1], R[2, 2])])


def rpy_from_matrix_degrees(R):
    import numpy as np
    R = np.asarray(R, dtype=float)
    cp = np.hypot(R[0, 0], R[1, 0])
    if cp < 1e-9:
        return np.degrees([np.arctan2(-R[1, 2], R[1, 1]), np.arctan2(-R[2, 0], cp), 0.0])
    return np.degrees([np.arctan2(R[2, 1], R[2, 2]), np.arctan2(-R[2, 0], cp), np.arctan2(R[1, 0], R[0, 0])])


# ----------------------------------------------------------------------------- known mistakes: quaternions


def quaternion_xyzw(q):
    import numpy as np
    if not np.any(np.asarray(q, dtype=float)):
        raise ValueError("zero quaternion")
    x, y, z, w = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]])


def quaternion_not_normalised(q):
    import numpy as np
    w, x, y, z = np.asarray(q, dtype=float)
    if not np.any(np.asarray(q, dtype=float)):
        raise ValueError("zero quaternion")
    return np.array([[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]])


def quaternion_transposed(q):
    import numpy as np
    if not np.any(np.asarray(q, dtype=float)):
        raise ValueError("zero quaternion")
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[w * w + x * x - y * y - z * z, 2 * (x * y + w * z), 2 * (x * z - w * y)],
                     [2 * (x * y - w * z), w * w - x * x + y * y - z * z, 2 * (y * z + w * x)],
                     [2 * (x * z + w * y), 2 * (y * z - w * x), w * w - x * x - y * y + z * z]])


def quaternion_no_zero_check(q):
    import numpy as np
    with np.errstate(divide="ignore", invalid="ignore"):
        w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z]])


# ----------------------------------------------------------------------------- known mistakes: slerp


def slerp_linear(q0, q1, t):
    import numpy as np
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    if q0 @ q1 < 0:
        q1 = -q1
    q = (1 - t) * q0 + t * q1
    return q / np.linalg.norm(q)


def slerp_long_way(q0, q1, t):
    import numpy as np
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    omega = np.arccos(np.clip(q0 @ q1, -1, 1))
    if np.sin(omega) < 1e-9:
        return q0
    return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def slerp_divides_by_zero(q0, q1, t):
    import numpy as np
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    if q0 @ q1 < 0:
        q1 = -q1
    omega = np.arccos(np.clip(q0 @ q1, -1, 1))
    with np.errstate(divide="ignore", invalid="ignore"):
        return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def slerp_weights_swapped(q0, q1, t):
    import numpy as np
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    if q0 @ q1 < 0:
        q1 = -q1
    omega = np.arccos(np.clip(q0 @ q1, -1, 1))
    if np.sin(omega) < 1e-9:
        return q0
    return (np.sin(t * omega) * q0 + np.sin((1 - t) * omega) * q1) / np.sin(omega)


# ----------------------------------------------------------------------------- known mistakes: the orientation error


def _log_map(E):
    """A right rotation vector of E (|ω| <= π), used by the wrong versions below."""
    import numpy as np
    E = np.asarray(E, dtype=float)
    v = 0.5 * np.array([E[2, 1] - E[1, 2], E[0, 2] - E[2, 0], E[1, 0] - E[0, 1]])
    s = np.linalg.norm(v)
    c = np.clip((np.trace(E) - 1) / 2, -1, 1)
    theta = np.arctan2(s, c)
    if c < -0.5:
        B = 0.5 * (E + E.T) - c * np.eye(3)
        k = int(np.argmax(np.diag(B)))
        a = B[:, k] / np.linalg.norm(B[:, k])
        return -theta * a if a @ v < 0 else theta * a
    return v * (theta / s if s > 0 else 1.0)


def error_R_times_goal_T(R_goal, R):
    import numpy as np
    return _log_map(np.asarray(R, dtype=float) @ np.asarray(R_goal, dtype=float).T)


def error_body_frame(R_goal, R):
    import numpy as np
    return _log_map(np.asarray(R, dtype=float).T @ np.asarray(R_goal, dtype=float))


def error_rpy_difference(R_goal, R):
    import numpy as np

    def rpy(M):
        M = np.asarray(M, dtype=float)
        return np.array([np.arctan2(M[2, 1], M[2, 2]), np.arctan2(-M[2, 0], np.hypot(M[0, 0], M[1, 0])),
                         np.arctan2(M[1, 0], M[0, 0])])
    return rpy(R_goal) - rpy(R)


def error_angle_not_wrapped(R_goal, R):
    import numpy as np

    def quaternion(M):                      # Shepperd's method, w >= 0
        M = np.asarray(M, dtype=float)
        tr = np.trace(M)
        sq = [1 + tr, 1 + M[0, 0] - M[1, 1] - M[2, 2], 1 - M[0, 0] + M[1, 1] - M[2, 2],
              1 - M[0, 0] - M[1, 1] + M[2, 2]]
        k = int(np.argmax(sq))
        r = np.sqrt(sq[k])
        d21, d02, d10 = M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]
        s01, s02, s12 = M[0, 1] + M[1, 0], M[0, 2] + M[2, 0], M[1, 2] + M[2, 1]
        q = [[r, d21 / r, d02 / r, d10 / r], [d21 / r, r, s01 / r, s02 / r],
             [d02 / r, s01 / r, r, s12 / r], [d10 / r, s02 / r, s12 / r, r]][k]
        q = 0.5 * np.array(q)
        return q if q[0] >= 0 else -q
    g, c = quaternion(R_goal), quaternion(R)
    w1, x1, y1, z1 = g
    w2, x2, y2, z2 = c * [1, -1, -1, -1]                  # the conjugate: the inverse of R
    e = np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                  w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])
    n = np.linalg.norm(e[1:])
    if n < 1e-12:
        return np.zeros(3)
    return 2 * np.arccos(np.clip(e[0], -1, 1)) * e[1:] / n     # 2·acos(w) is in [0, 2π]: never wrapped


def error_no_half_turn(R_goal, R):
    import numpy as np
    E = np.asarray(R_goal, dtype=float) @ np.asarray(R, dtype=float).T
    theta = np.arccos(np.clip((np.trace(E) - 1) / 2, -1, 1))
    v = np.array([E[2, 1] - E[1, 2], E[0, 2] - E[2, 0], E[1, 0] - E[0, 1]])
    if theta < 1e-9:
        return np.zeros(3)
    with np.errstate(divide="ignore", invalid="ignore"):
        return theta / (2 * np.sin(theta)) * v


# ----------------------------------------------------------------------------- the spec

_DEGREES = "you used degrees: the course's angles are radians (np.sin/np.cos take radians)"
_SPECIAL = ("θ/(2 sin θ)·vee(R − Rᵀ) breaks where sin θ = 0: at θ = 0 return ω = 0, and near θ = π take the "
            "axis from the symmetric part R + Rᵀ = 2cos θ·I + 2(1 − cos θ)·a aᵀ")

SPEC = Spec(
    exercise="ex08",
    title="Orientation",
    version="1",
    functions=[
        Graded(
            name="matrix_from_axis_angle", points=3, compare_with="kinelib.orientation.matrix_from_axis_angle",
            generate=_axis_angle_cases, public=[((0.0, 0.0, 1.0), math.pi / 2), ((1.0, 1.0, 0.0), 0.5)],
            compare=compare_matrix, off_limits=("kinelib.orientation.matrix_from_rotation_vector",),
            mistakes=[Mistake("axis not normalised", "normalise the axis first: Rodrigues' formula needs a unit "
                              "axis (the task allows any length)", axis_angle_not_normalised),
                      Mistake("rotation by −θ", "the sin θ term has the wrong sign: R = I + sin θ·K + (1 − cos θ)·K², "
                              "with K·v = a × v, turns by +θ (counter-clockwise looking down the axis)",
                              axis_angle_minus_sin),
                      Mistake("two forms mixed", "you mixed the two forms of Rodrigues' formula: it is "
                              "I + sin θ·K + (1 − cos θ)·K², or cos θ·I + sin θ·K + (1 − cos θ)·a aᵀ",
                              axis_angle_mixed_forms),
                      Mistake("degrees", _DEGREES, axis_angle_degrees),
                      Mistake("4x4 instead of 3x3", "return the 3x3 rotation matrix, not a 4x4 transform",
                              axis_angle_4x4, detect=_four_by_four)],
        ),
        Graded(
            name="rotation_vector_from_matrix", points=3, compare_with="kinelib.orientation.rotation_vector_from_matrix",
            generate=_rotation_cases, public=[(_RZ05,), (_RY180,), (_PUBLIC_WIDE,), (np.eye(3),)],
            compare=judge_rotation_vector, off_limits=("kinelib.orientation.axis_angle_from_matrix",),
            mistakes=[Mistake("sign flipped", "your ω turns the other way: sin θ·a = ½·vee(R − Rᵀ) = "
                              "½·(R₂₁ − R₁₂, R₀₂ − R₂₀, R₁₀ − R₀₁), not of Rᵀ − R", rotvec_sign_flipped),
                      Mistake("no special cases at 0° and 180°", _SPECIAL, rotvec_no_special_cases),
                      Mistake("axis without the angle", "ω is angle times axis, not the unit axis alone",
                              rotvec_axis_only),
                      Mistake("sin θ instead of θ", "½·vee(R − Rᵀ) is sin θ·a: divide by sin θ and multiply by θ "
                              "(θ from cos θ = (trace R − 1)/2)", rotvec_sin_times_axis)],
        ),
        Graded(
            name="matrix_from_rpy", points=2, compare_with="kinelib.orientation.matrix_from_rpy",
            generate=_rpy_cases, public=[(0.1, 0.2, 0.3), (math.pi / 2, 0.0, math.pi / 2)],
            compare=compare_matrix,
            mistakes=[Mistake("RPY order reversed", "the order is reversed: roll-pitch-yaw is "
                              "RotZ(yaw)·RotY(pitch)·RotX(roll) (roll is applied first, so it stands on the right)",
                              rpy_order_reversed),
                      Mistake("roll and yaw swapped", "roll turns about x and yaw about z: you swapped them",
                              rpy_roll_yaw_swapped),
                      Mistake("transposed rotations (slides' form)", "your RotX, RotY, RotZ are the transposes of "
                              "the active rotations (the slides' form)", rpy_transposed_rotations),
                      Mistake("degrees", _DEGREES, rpy_degrees)],
        ),
        Graded(
            name="rpy_from_matrix", points=3, compare_with="kinelib.orientation.rpy_from_matrix",
            generate=_rpy_from_matrix_cases, public=[(_RX03 @ _RZ05,), (_GIMBAL,), (_RY180,)],
            compare=judge_rpy,
            mistakes=[Mistake("no gimbal-lock case", "at pitch = ±90° the entries R₀₀, R₁₀, R₂₁, R₂₂ are all 0 and "
                              "atan2(0, 0) tells nothing: there only roll ∓ yaw is defined; set yaw = 0 and read "
                              "roll from R₀₁ and R₁₁", rpy_from_matrix_no_gimbal_lock),
                      Mistake("RPY order reversed", "these are the angles of RotX(roll)·RotY(pitch)·RotZ(yaw); the "
                              "task's order is RotZ(yaw)·RotY(pitch)·RotX(roll), so pitch = atan2(−R₂₀, ...)",
                              rpy_from_matrix_xyz_order),
                      Mistake("returned (yaw, pitch, roll)", "return the angles in the order (roll, pitch, yaw)",
                              rpy_from_matrix_yaw_first),
                      Mistake("degrees", "you returned degrees: return radians", rpy_from_matrix_degrees)],
        ),
        Graded(
            name="matrix_from_quaternion", points=2, compare_with="kinelib.orientation.matrix_from_quaternion",
            generate=_quaternion_cases,
            public=[((_H, 0.0, 0.0, _H),), ((1.0, 1.0, 1.0, 1.0),), ((0.0, 0.0, 0.0, 0.0),)],
            compare=compare_matrix,
            mistakes=[Mistake("(x, y, z, w) order", "the course's quaternions are (w, x, y, z), w the scalar part "
                              "first (cozmo-tools' quat2rot(q0, q1, q2, q3)); you read w from the last entry",
                              quaternion_xyzw),
                      Mistake("not normalised", "normalise q first (or divide by |q|²): only a unit quaternion's "
                              "formula is a rotation", quaternion_not_normalised),
                      Mistake("transposed (the conjugate)", "the signs of the w·x, w·y, w·z terms are flipped: "
                              "that is the rotation of the conjugate, the inverse", quaternion_transposed),
                      Mistake("no ValueError for the zero quaternion", "the zero quaternion is no rotation: raise "
                              "ValueError instead of dividing by |q| = 0", quaternion_no_zero_check,
                              detect=returns_instead_of_raising)],
        ),
        Graded(
            name="quaternion_slerp", points=3, compare_with="kinelib.orientation.quaternion_slerp",
            generate=_slerp_cases,
            public=[((1.0, 0.0, 0.0, 0.0), (_H, 0.0, 0.0, _H), 0.5),
                    ((1.0, 0.0, 0.0, 0.0), (-math.cos(1.2), 0.0, -math.sin(1.2), 0.0), 0.25),
                    ((_H, _H, 0.0, 0.0), (0.0, 0.0, _H, _H), 0.3), ((_H, 0.0, _H, 0.0), (_H, 0.0, _H, 0.0), 0.6)],
            compare=judge_quaternion, same=same_up_to_sign,
            mistakes=[Mistake("linear interpolation", "this is linear interpolation (normalised): it has the right "
                              "ends but does not turn at constant speed; use sin((1 − t)Ω)·q0 + sin(tΩ)·q1 over sin Ω",
                              slerp_linear),
                      Mistake("not the shortest path", "when q0·q1 < 0, interpolate to −q1 (the same rotation): "
                              "otherwise the path turns the long way round", slerp_long_way),
                      Mistake("division by sin Ω = 0", "when q0 and q1 are (almost) equal sin Ω = 0: return q0 "
                              "(or interpolate linearly) instead of dividing by zero", slerp_divides_by_zero),
                      Mistake("weights swapped", "t = 0 must give q0 and t = 1 give q1: the weight of q0 is "
                              "sin((1 − t)Ω)", slerp_weights_swapped)],
        ),
        Graded(
            name="orientation_error", points=4, compare_with="kinelib.orientation.orientation_error",
            generate=_error_cases,
            public=[(_RZ05 @ _RX03, _RX03), (_RZ3, _RZM3), (_GOAL_MIX, _FROM_MIX), (_RY180 @ _RX03, _RX03)],
            compare=judge_orientation_error, off_limits=("kinelib.ik.rotation_error",),
            mistakes=[Mistake("R·R_goalᵀ", "the error is the rotation taking R onto R_goal, R_goal·Rᵀ; R·R_goalᵀ "
                              "is its inverse (ω with the wrong sign)", error_R_times_goal_T),
                      Mistake("body frame", "Rᵀ·R_goal is the error in the current frame; the task asks for it in "
                              "the base frame, R_goal·Rᵀ (they differ by the rotation R)", error_body_frame),
                      Mistake("roll-pitch-yaw difference", "the difference of roll-pitch-yaw angles is not a "
                              "rotation vector: take the axis-angle of R_goal·Rᵀ", error_rpy_difference),
                      Mistake("angle not wrapped", "2·acos(w) lies in [0, 2π]: when it is above π take the turn "
                              "the other way (use −q when w < 0), so that |ω| <= π", error_angle_not_wrapped),
                      Mistake("no 180° case", _SPECIAL, error_no_half_turn)],
        ),
    ],
)
