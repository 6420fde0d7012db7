"""ex06, inverse kinematics for Cozmo and Calliope.

The contract (the exercise notebook ``solutions/06_cozmo_calliope_ik.ipynb``):

- ``lift_angle_for_z(z)``: the shoulder angle putting Cozmo's lift_attach origin at height z
  (base frame, cozmo-tools' frames: z = 21 + 66 sin q), the nearest limit when out of reach;
- ``head_angle_to_look_at(x, z)``: the head angle whose optical axis passes through (x, 0, z), in
  front of the camera, clamped to −25° .. 44.5°;
- ``turn_and_drive(x, y, shoulder)``: ``(turn, distance)``: turn about cor, then drive straight, so
  that lift_attach ends above (x, y), facing it;
- ``calliope_look_at(x, y, z)``: ``(pan, tilt)`` pointing CameraFrame's z axis at the point, inside
  the limits (any such answer is right: judged by forward kinematics);
- ``calliope_arm_ik(x, y, z, pitch)``: every ``(base, shoulder, elbow, wrist)`` inside the limits
  putting GripperFrame at the point with the gripper pitched at ``pitch``, the arm facing the target,
  elbow down first.

IK answers are judged by what they do (Calliope's look-at by forward kinematics of kinelib's model;
the others have one right answer per branch, compared modulo 2π).  The trusted helpers below are
cross-checked against ``kinelib.ik`` in ``tests/exercises``.
"""

from __future__ import annotations

import math

import numpy as np

from .base import (Graded, Mistake, Outcome, Spec, Value, angles_close, compare_allclose, same_angles, short,
                   wrap_angle)

SHOULDER_LIMITS = (math.asin(-13 / 66), math.asin(47 / 66))
HEAD_LIMITS = (math.radians(-25.0), math.radians(44.5))
NECK_LIMITS = (math.radians(-150.0), math.radians(150.0))
ARM_LIMITS_DEG = ((-150, 75), (-57, 150), (-150, 150), (-124, 135))
ARM_JOINTS = ("ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist")

# ----------------------------------------------------------------------------- trusted helpers


def _wrap(a):
    return math.pi - (math.pi - a) % (2 * math.pi)


def expected_lift_angle_for_z(z):
    q = math.asin(max(-1.0, min(1.0, (z - 21.0) / 66.0)))
    return min(SHOULDER_LIMITS[1], max(SHOULDER_LIMITS[0], q))


def expected_head_angle(x, z):
    dx, dz = x + 10.0, z - 35.0
    q = math.atan2(dz, dx) + math.asin(min(1.0, 7.5 / math.hypot(dx, dz)))
    return min(HEAD_LIMITS[1], max(HEAD_LIMITS[0], q))


def expected_turn_and_drive(x, y, shoulder):
    cx = x + 19.0
    return (math.atan2(y, cx), math.hypot(cx, y) - 19.0 - (-39.0 + 66.0 * math.cos(shoulder)))


def expected_calliope_look_at(x, y, z):
    dx = x - 32.685
    rho, v = math.hypot(dx, y), z - 680.774
    return (math.atan2(y, dx), math.atan2(v, rho) - math.asin(min(1.0, 52.311 / math.hypot(rho, v))))


def expected_arm(x, y, z, pitch):
    bx, by = 139.95 * math.cos(math.radians(-45.613)), 139.95 * math.sin(math.radians(-45.613))
    lateral, L1, L2 = 1.376, 146.45, 122.19
    dx, dy = x - bx, y - by
    if dx * dx + dy * dy <= lateral ** 2:
        return []
    a = math.sqrt(dx * dx + dy * dy - lateral ** 2)
    base = _wrap(math.atan2(dy, dx) + math.atan2(lateral, a) - math.radians(5.0))
    h, v = a - 102.327, z - 134.345
    hw = h - (175.0 * math.cos(pitch) + 22.5 * math.sin(pitch))
    vw = v - (175.0 * math.sin(pitch) - 22.5 * math.cos(pitch))
    c2 = (hw * hw + vw * vw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    out = []
    for sign in (1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        elbow = math.atan2(s2, c2)
        shoulder = math.atan2(vw, hw) - math.atan2(L2 * s2, L1 + L2 * c2)
        q = tuple(_wrap(t) for t in (base, shoulder, elbow, pitch - shoulder - elbow))
        if _in_arm_limits(q):
            out.append(q)
    return out


def _in_arm_limits(q, slack=1e-9):
    return all(math.radians(lo) - slack <= t <= math.radians(hi) + slack for t, (lo, hi) in zip(q, ARM_LIMITS_DEG))


def _calliope():
    import kinelib.robots
    return kinelib.robots.calliope()


def gripper_position(q):
    """GripperFrame's origin in BaseFrame for (base, shoulder, elbow, wrist), by kinelib's model."""
    return _calliope().transform("GripperFrame", "BaseFrame", dict(zip(ARM_JOINTS, q)), limits="ignore")[:3, 3]


# ----------------------------------------------------------------------------- inputs


def _z_cases(rng, n=8):
    return [(float(z),) for z in rng.uniform(8, 68, n - 3)] + [(float(rng.uniform(-20, 7)),),
                                                               (float(rng.uniform(69, 100)),), (200.0,)]


def _look_cases(rng, n=8):
    out = []
    for k in range(n):
        q = rng.uniform(*HEAD_LIMITS) if k < n - 2 else (math.radians(60) if k == n - 2 else math.radians(-50))
        t = rng.uniform(40, 300)
        # a point on the optical axis at head angle q: exact answer q (or the clamp of the limits)
        cam = np.array([-10.0, 35.0]) + np.array([[math.cos(q), -math.sin(q)], [math.sin(q), math.cos(q)]]) @ [15.0, -7.5]
        p = cam + t * np.array([math.cos(q), math.sin(q)])
        out.append((round(float(p[0]), 3), round(float(p[1]), 3)))
    return out


def _turn_cases(rng, n=8):
    out = []
    for _ in range(n):
        r, a = rng.uniform(30, 300), rng.uniform(-math.pi, math.pi)
        out.append((round(float(r * math.cos(a) - 19), 3), round(float(r * math.sin(a)), 3),
                    float(rng.uniform(*SHOULDER_LIMITS))))
    return out


def _calliope_look_cases(rng, n=8):
    out = []
    for _ in range(n):
        r, a = rng.uniform(300, 2000), rng.uniform(-2.4, 2.4)
        out.append((round(float(32.685 + r * math.cos(a)), 3), round(float(r * math.sin(a)), 3),
                    round(float(rng.uniform(0, 1500)), 3)))
    return out


def _arm_cases(rng, n=8):
    out = []
    bx, by = 139.95 * math.cos(math.radians(-45.613)), 139.95 * math.sin(math.radians(-45.613))
    while len(out) < n - 3:
        q = [float(rng.uniform(math.radians(lo), math.radians(hi))) for lo, hi in ARM_LIMITS_DEG]
        p = gripper_position(q)
        psi = q[0] + math.radians(5.0)
        if (p[0] - bx) * math.cos(psi) + (p[1] - by) * math.sin(psi) < 50:  # the arm must face the target
            continue
        pitch = _wrap(q[1] + q[2] + q[3])
        out.append((float(p[0]), float(p[1]), float(p[2]), pitch))
    while len(out) < n - 1:
        # ahead of the arm plane but with ARM:base outside −150° .. 75°: no solution inside the limits
        q = [float(rng.uniform(math.radians(85), math.radians(200))),
             *(float(rng.uniform(math.radians(lo), math.radians(hi))) for lo, hi in ARM_LIMITS_DEG[1:])]
        p = gripper_position(q)
        psi = q[0] + math.radians(5.0)
        pitch = _wrap(q[1] + q[2] + q[3])
        if (p[0] - bx) * math.cos(psi) + (p[1] - by) * math.sin(psi) >= 50 and not expected_arm(*p, pitch):
            out.append((float(p[0]), float(p[1]), float(p[2]), pitch))
    # out of reach, in a direction the base can face (the fully stretched arm is about 570 mm long)
    psi = float(rng.uniform(math.radians(-140), math.radians(75)))
    a = float(rng.uniform(650, 900))
    out.append((round(bx + a * math.cos(psi), 3), round(by + a * math.sin(psi), 3),
                round(float(rng.uniform(0, 300)), 3), round(float(rng.uniform(-1.5, 1.5)), 3)))
    return out


# ----------------------------------------------------------------------------- judging


def _pair(got: Value):
    if got.error or got.is_none or got.unreadable or got.array is None:
        return None, Outcome(False, f"got {got.describe()}")
    if got.array.size != 2:
        return None, Outcome(False, f"expected a pair, got shape {got.array.shape}")
    arr = got.array.reshape(-1)
    if not np.all(np.isfinite(arr)):
        return None, Outcome(False, "the answer contains NaN or infinity")
    return arr, None


def judge_turn_and_drive(args, expected, got: Value) -> Outcome:
    arr, bad = _pair(got)
    if bad:
        return bad
    turn, distance = arr
    if angles_close(turn, expected[0]) and abs(distance - expected[1]) <= 1e-6 * (1 + abs(expected[1])):
        return Outcome(True)
    return Outcome(False, f"turn {math.degrees(turn):.4g}°, drive {distance:.4g} mm; the lift point must "
                          f"end above ({args[0]:g}, {args[1]:g}) facing it")


def same_pair(expected, got: Value) -> bool:
    arr = got.array
    if arr is None or np.size(expected) != arr.size:
        return False
    exp = np.asarray(expected, dtype=float).reshape(-1)
    return bool(np.all(np.abs(wrap_angle(arr.reshape(-1) - exp)) < 1e-6))


def same_turn(expected, got: Value) -> bool:
    arr = got.array
    if arr is None or arr.size != 2:
        return False
    arr = arr.reshape(-1)
    return bool(angles_close(arr[0], expected[0]) and abs(arr[1] - expected[1]) < 1e-6 * (1 + abs(expected[1])))


def judge_calliope_look_at(args, expected, got: Value) -> Outcome:
    arr, bad = _pair(got)
    if bad:
        return bad
    pan, tilt = (float(_wrap(a)) for a in arr)
    lo, hi = NECK_LIMITS
    if not (lo - 1e-9 <= pan <= hi + 1e-9 and lo - 1e-9 <= tilt <= hi + 1e-9):
        return Outcome(False, f"(pan, tilt) = {short(arr)} is outside the neck's limits ±150°")
    T = _calliope().transform("CameraFrame", "BaseFrame", {"NECK:pan": pan, "NECK:tilt": tilt})
    R, t = T[:3, :3], T[:3, 3]
    p = R.T @ (np.asarray(args, dtype=float) - t)        # the target in the camera frame
    off = float(math.hypot(p[0], p[1]))
    if p[2] > 0 and off <= 1e-6 * (1 + float(np.linalg.norm(p))):
        return Outcome(True)
    if p[2] <= 0:
        return Outcome(False, "the target is behind the camera")
    return Outcome(False, f"the optical axis misses the target by {off:.3g} mm")


def judge_arm(args, expected, got: Value) -> Outcome:
    if got.error or got.is_none or got.unreadable or got.array is None:
        return Outcome(False, f"got {got.describe()}")
    arr = got.array
    rows = np.zeros((0, 4)) if arr.size == 0 else (arr.reshape(1, 4) if arr.shape == (4,) else arr)
    if rows.ndim != 2 or rows.shape[1] != 4:
        return Outcome(False, f"expected a list of (base, shoulder, elbow, wrist), got shape {arr.shape}")
    target = np.asarray(args[:3], dtype=float)
    if not expected:
        if len(rows) == 0:
            return Outcome(True)
        return Outcome(False, f"no solution inside the joint limits reaches {short(target)}; expected [], "
                              f"got {len(rows)}")
    for k, sol in enumerate(rows):
        if not np.all(np.isfinite(sol)):
            return Outcome(False, f"solution {k} contains NaN")
        sol_w = [_wrap(float(a)) for a in sol]
        if not _in_arm_limits(sol_w):
            return Outcome(False, f"solution {k} {short(sol)} is outside the joint limits")
        tip = gripper_position(sol_w)
        if np.linalg.norm(tip - target) > 1e-6 * (1 + np.linalg.norm(target)):
            return Outcome(False, f"solution {k} {short(sol)} puts the gripper at {short(tip)}, not at "
                                  f"{short(target)}")
        if not angles_close(sum(sol_w[1:]), args[3]):
            return Outcome(False, f"solution {k}: shoulder + elbow + wrist = {sum(sol_w[1:]):.4g}, the "
                                  f"pitch is {args[3]:.4g}")
    if len(rows) != len(expected):
        return Outcome(False, f"expected {len(expected)} solution(s) inside the limits (elbow down, elbow "
                              f"up), got {len(rows)}")
    for k, (sol, exp) in enumerate(zip(rows, expected)):
        if not angles_close(sol, exp):
            return Outcome(False, f"solution {k} {short(sol)} is another configuration than expected "
                                  f"{short(exp)}: face the target, elbow down (sin(elbow) ≥ 0) first")
    return Outcome(True)




# ----------------------------------------------------------------------------- known mistakes


def lift_angle_for_z_sdk(z):
    import math
    q = math.asin(max(-1.0, min(1.0, (z - 45.0) / 66.0)))
    return min(math.asin(47 / 66), max(math.asin(-13 / 66), q))


def lift_angle_for_z_unclipped(z):
    import math
    q = math.asin((z - 21.0) / 66.0)
    return min(math.asin(47 / 66), max(math.asin(-13 / 66), q))


def lift_angle_for_z_no_limits(z):
    import math
    return math.asin(max(-1.0, min(1.0, (z - 21.0) / 66.0)))


def lift_angle_for_z_degrees(z):
    import math
    q = math.asin(max(-1.0, min(1.0, (z - 21.0) / 66.0)))
    return math.degrees(min(math.asin(47 / 66), max(math.asin(-13 / 66), q)))


def head_from_pivot(x, z):
    import math
    q = math.atan2(z - 35.0, x + 10.0)
    return min(math.radians(44.5), max(math.radians(-25.0), q))


def head_from_camera_rest(x, z):
    import math
    q = math.atan2(z - 27.5, x - 5.0)
    return min(math.radians(44.5), max(math.radians(-25.0), q))


def head_offset_wrong_side(x, z):
    import math
    dx, dz = x + 10.0, z - 35.0
    q = math.atan2(dz, dx) - math.asin(min(1.0, 7.5 / math.hypot(dx, dz)))
    return min(math.radians(44.5), max(math.radians(-25.0), q))


def head_no_clamp(x, z):
    import math
    dx, dz = x + 10.0, z - 35.0
    return math.atan2(dz, dx) + math.asin(min(1.0, 7.5 / math.hypot(dx, dz)))


def turn_about_base_origin(x, y, shoulder):
    import math
    return (math.atan2(y, x), math.hypot(x, y) - (-39.0 + 66.0 * math.cos(shoulder)))


def turn_lift_forgotten(x, y, shoulder):
    import math
    return (math.atan2(y, x + 19.0), math.hypot(x + 19.0, y) - 19.0)


def turn_cor_wrong_side(x, y, shoulder):
    import math
    cx = x - 19.0
    return (math.atan2(y, cx), math.hypot(cx, y) + 19.0 - (-39.0 + 66.0 * math.cos(shoulder)))


def look_offset_ignored(x, y, z):
    import math
    dx = x - 32.685
    return (math.atan2(y, dx), math.atan2(z - 680.774, math.hypot(dx, y)))


def look_pan_from_origin(x, y, z):
    import math
    rho, v = math.hypot(x - 32.685, y), z - 680.774
    return (math.atan2(y, x), math.atan2(v, rho) - math.asin(min(1.0, 52.311 / math.hypot(rho, v))))


def look_offset_wrong_side(x, y, z):
    import math
    dx = x - 32.685
    rho, v = math.hypot(dx, y), z - 680.774
    return (math.atan2(y, dx), math.atan2(v, rho) + math.asin(min(1.0, 52.311 / math.hypot(rho, v))))


def _arm_variant(x, y, z, pitch, lateral=1.376, grip=(175.0, -22.5), heading0=5.0, branches=(1, -1),
                 limits=True):
    import math
    bx, by = 139.95 * math.cos(math.radians(-45.613)), 139.95 * math.sin(math.radians(-45.613))
    L1, L2 = 146.45, 122.19
    dx, dy = x - bx, y - by
    if dx * dx + dy * dy <= lateral ** 2:
        return []
    a = math.sqrt(dx * dx + dy * dy - lateral ** 2)
    base = math.atan2(dy, dx) + math.atan2(lateral, a) - math.radians(heading0)
    h, v = a - 102.327, z - 134.345
    hw = h - (grip[0] * math.cos(pitch) - grip[1] * math.sin(pitch))
    vw = v - (grip[0] * math.sin(pitch) + grip[1] * math.cos(pitch))
    c2 = (hw * hw + vw * vw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    lims = [(-150, 75), (-57, 150), (-150, 150), (-124, 135)]
    out = []
    for sign in branches:
        s2 = sign * math.sqrt(1 - c2 * c2)
        elbow = math.atan2(s2, c2)
        shoulder = math.atan2(vw, hw) - math.atan2(L2 * s2, L1 + L2 * c2)
        q = tuple(math.pi - (math.pi - t) % (2 * math.pi) for t in (base, shoulder, elbow, pitch - shoulder - elbow))
        if not limits or all(math.radians(lo) - 1e-9 <= t <= math.radians(hi) + 1e-9 for t, (lo, hi) in zip(q, lims)):
            out.append(q)
    return out


def arm_one_branch(x, y, z, pitch):
    import math
    bx, by = 139.95 * math.cos(math.radians(-45.613)), 139.95 * math.sin(math.radians(-45.613))
    dx, dy = x - bx, y - by
    a = math.sqrt(max(0.0, dx * dx + dy * dy - 1.376 ** 2))
    base = math.atan2(dy, dx) + math.atan2(1.376, a) - math.radians(5.0)
    h, v = a - 102.327, z - 134.345
    hw = h - (175.0 * math.cos(pitch) + 22.5 * math.sin(pitch))
    vw = v - (175.0 * math.sin(pitch) - 22.5 * math.cos(pitch))
    c2 = (hw * hw + vw * vw - 146.45 ** 2 - 122.19 ** 2) / (2 * 146.45 * 122.19)
    if c2 * c2 > 1:
        return []
    s2 = math.sqrt(1 - c2 * c2)
    elbow = math.atan2(s2, c2)
    shoulder = math.atan2(vw, hw) - math.atan2(122.19 * s2, 146.45 + 122.19 * c2)
    q = tuple(math.pi - (math.pi - t) % (2 * math.pi) for t in (base, shoulder, elbow, pitch - shoulder - elbow))
    lims = [(-150, 75), (-57, 150), (-150, 150), (-124, 135)]
    ok = all(math.radians(lo) - 1e-9 <= t <= math.radians(hi) + 1e-9 for t, (lo, hi) in zip(q, lims))
    return [q] if ok else []


def arm_lateral_ignored(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, lateral=0.0)


def arm_gripper_offset_ignored(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, grip=(175.0, 0.0))


def arm_heading_offset_forgotten(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, heading0=0.0)


def arm_no_limits(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, limits=False)


# ----------------------------------------------------------------------------- the spec

#: kinelib's planar solvers and its numerical IK: the notebook says "write your own"
_PLANAR = ("kinelib.ik.two_link", "kinelib.ik.two_link_closest", "kinelib.ik.three_link",
           "kinelib.ik.three_link_free", "kinelib.ik.solve")
_CLAMP = "when no angle inside the limits works, return the nearest limit (the closest possible)"

SPEC = Spec(
    exercise="ex06",
    title="Inverse kinematics for Cozmo and Calliope",
    version="2",
    functions=[
        Graded(
            name="lift_angle_for_z", points=2, reference="kinelib.ik.cozmo_approach",
            expected=expected_lift_angle_for_z,
            generate=_z_cases, public=[(21.0,), (54.0,), (200.0,)], compare=compare_allclose,
            mistakes=[Mistake("SDK pivot height", "in cozmo-tools' frames the shoulder is 21 mm up "
                              "(the SDK's 45 mm is another reference point): q = asin((z − 21) / 66)",
                              lift_angle_for_z_sdk),
                      Mistake("limits ignored", "the shoulder moves only within asin(−13/66) .. "
                              "asin(47/66); " + _CLAMP, lift_angle_for_z_no_limits),
                      Mistake("degrees", "you returned degrees: angles are radians", lift_angle_for_z_degrees),
                      Mistake("asin of a number beyond ±1", "for a height more than 66 mm from the shoulder "
                              "(z − 21)/66 is beyond ±1 and asin raises: clip it into [−1, 1] (or clamp z) "
                              "before asin, then clamp the angle to the limits", lift_angle_for_z_unclipped)],
            off_limits=("kinelib.robots.cozmo_lift_angle", "kinelib.ik.cozmo_lift_for_height"),
        ),
        Graded(
            name="head_angle_to_look_at", points=3, reference="kinelib.ik.cozmo_head_look_at",
            expected=expected_head_angle,
            generate=_look_cases, public=[(100.0, 27.5), (200.0, 100.0), (60.0, 200.0)],
            compare=compare_allclose,
            mistakes=[Mistake("camera offset ignored (aimed from the pivot)",
                              "the optical axis runs 7.5 mm below the head pivot, so atan2 from the pivot "
                              "is not enough: q = β + asin(7.5 / ρ)", head_from_pivot),
                      Mistake("aimed from the camera's rest position", "the camera moves when the head "
                              "turns: aim from the pivot, with the 7.5 mm offset: q = β + asin(7.5 / ρ)",
                              head_from_camera_rest),
                      Mistake("offset on the wrong side", "the optical axis is *below* the pivot: "
                              "q = β + asin(7.5 / ρ), not β − asin(7.5 / ρ)", head_offset_wrong_side),
                      Mistake("head limits ignored", "the head moves only within −25° .. 44.5°; " + _CLAMP,
                              head_no_clamp)],
        ),
        Graded(
            name="turn_and_drive", points=3, reference="kinelib.ik.cozmo_approach",
            expected=expected_turn_and_drive,
            generate=_turn_cases, public=[(27.0, 0.0, 0.0), (-19.0, 100.0, 0.0), (60.0, 80.0, 0.3)],
            compare=judge_turn_and_drive, same=same_turn,
            mistakes=[Mistake("turned about the base origin", "Cozmo turns about its centre of rotation "
                              "(cor, 19 mm behind the base origin), not about the base origin",
                              turn_about_base_origin),
                      Mistake("lift offset forgotten", "it is the lift point, ℓ = −39 + 66·cos(shoulder) "
                              "ahead of the base origin, that must end above the object", turn_lift_forgotten),
                      Mistake("cor on the wrong side", "cor is 19 mm *behind* the base origin (x = −19)",
                              turn_cor_wrong_side)],
        ),
        Graded(
            name="calliope_look_at", points=3, reference="kinelib.ik.calliope_look_at",
            expected=expected_calliope_look_at,
            generate=_calliope_look_cases,
            public=[(1000.0, 0.0, 733.085), (500.0, 300.0, 200.0), (-200.0, 400.0, 900.0)],
            compare=judge_calliope_look_at, same=same_pair,
            mistakes=[Mistake("camera offset ignored", "the optical axis runs 52.311 mm above the tilt "
                              "axis: tilt = β − asin(52.311 / |D|), not just β", look_offset_ignored),
                      Mistake("pan from the base origin", "the pan axis is at x = 32.685 mm, not at the "
                              "BaseFrame origin", look_pan_from_origin),
                      Mistake("offset on the wrong side", "the optical axis is *above* the tilt axis: "
                              "tilt = β − asin(52.311 / |D|)", look_offset_wrong_side)],
            off_limits=("kinelib.ik.solve",),
        ),
        Graded(
            name="calliope_arm_ik", points=5, reference="kinelib.ik.calliope_arm",
            expected=expected_arm,
            generate=_arm_cases,
            public=[(523.685, 72.165, 50.98, -0.7), (300.0, -150.0, 60.0, -math.pi / 2), (900.0, 200.0, 100.0, 0.0)],
            compare=judge_arm, same=same_angles,
            mistakes=[Mistake("only one branch", "return both elbow branches that are inside the limits, "
                              "elbow down (sin(elbow) ≥ 0) first", arm_one_branch),
                      Mistake("lateral offset ignored", "the gripper is 1.376 mm to the right of the arm "
                              "plane: the base angle is atan2(D) + atan2(1.376, a), with a = √(|D|² − 1.376²)",
                              arm_lateral_ignored),
                      Mistake("gripper offset ignored", "the gripper is 22.5 mm below the wrist link as "
                              "well as 175 mm along it: subtract the whole offset, rotated by the pitch",
                              arm_gripper_offset_ignored),
                      Mistake("base heading offset forgotten", "at ARM:base = 0 the arm plane points at "
                              "5° (θ = −45.613° plus qOffset 50.613°): base = heading − 5°",
                              arm_heading_offset_forgotten),
                      Mistake("joint limits ignored", "keep only the solutions inside the joint limits",
                              arm_no_limits)],
            off_limits=_PLANAR,
        ),
    ],
)
