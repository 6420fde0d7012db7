"""ex06, inverse kinematics for Cozmo and Calliope.

The contract (the exercise notebook ``solutions/06_cozmo_calliope_ik.ipynb``, which states every rule):

- ``lift_angle_for_z(z)``: the shoulder angle putting Cozmo's lift_attach origin at height z
  (base frame, cozmo-tools' frames: z = 21 + 66 sin q); out of reach (asin's argument past ±1
  included), the nearest limit;
- ``head_angle_to_look_at(x, z)``: the head angle whose optical axis passes through (x, 0, z), in
  front of the camera: β + asin(7.5 / ρ) wrapped into (−π, π], then clamped to −25° .. 44.5° (a
  point behind the head gets a limit by the same rule);
- ``turn_and_drive(x, y, shoulder)``: ``(turn, distance)``: turn about cor (turn in (−π, π]), then
  drive straight (negative: backwards), so that lift_attach ends above (x, y), facing it;
- ``calliope_look_at(x, y, z)``: ``(pan, tilt)`` inside ±150° pointing CameraFrame's z axis at the
  point, in front of the camera (any such pair is right: judged by forward kinematics of kinelib's
  model); beyond the pan limit, turned round with the head tilted back over the top; when no pair
  inside the limits looks at it, the facing pair with each angle clamped to ±150° (what
  ``kinelib.ik.calliope_look_at`` returns as its closest ``q``);
- ``calliope_arm_ik(x, y, z, pitch)``: every ``(base, shoulder, elbow, wrist)``, each wrapped into
  (−π, π] *before* the limits are checked, inside the limits, putting GripperFrame at the point with
  the gripper pitched at ``pitch``, the arm facing the target, elbow down first; both entries on the
  boundary of the reach (c2 clipped into [−1, 1] when past it by round-off); ``[]`` when none.

Hidden cases cover every rule (limits on both sides, asin's domain, the wrap before the limits,
behind the head, behind Calliope, the pan axis itself, one branch or two, the boundary of the reach,
the base's limits, out of reach); every case's expected answer depends on its input.  The trusted
helpers below are cross-checked against ``kinelib.ik`` and forward kinematics in ``tests/exercises``.

Robot numbers: ``reference/robots.md`` (Cozmo: cozmo-tools' ``cozmo_kin.py``; Calliope:
Tekkotsu's ``Calliope5KP.kin``).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from .base import (Graded, Mistake, Outcome, Spec, Value, angles_close, compare_allclose, no_value_outcome, same_angles,
                   short, wrap_angle)

# Cozmo (reference/robots.md, "Cozmo"): shoulder frame d = 21, r = −39; lift arm r = 66; the
# shoulder's limits asin(−13/66) .. asin(47/66); head pivot d = 35, r = −10, limits −25° .. 44.5°;
# camera 15 mm ahead of and 7.5 mm below the pivot (camera_dummy r = 7.5, camera d = 15); cor r = −19.
SHOULDER_Z, SHOULDER_X, LIFT = 21.0, -39.0, 66.0
SHOULDER_LIMITS = (math.asin(-13 / 66), math.asin(47 / 66))
HEAD_LIMITS = (math.radians(-25.0), math.radians(44.5))
HEAD_X, HEAD_Z, CAM_BELOW = -10.0, 35.0, 7.5
COR_X = -19.0
# Calliope5KP (reference/robots.md): NECK:pan r = 32.685 at d = 618.774, NECK:tilt d = 62 (so the
# tilt axis is 680.774 mm up), the camera mount r = 52.311; both neck joints −150° .. 150°.
PAN_X, TILT_Z, CAM_UP = 32.685, 618.774 + 62.0, 52.311
NECK_LIMITS = (math.radians(-150.0), math.radians(150.0))
# ARM:base θ = −45.613°, r = 139.95, d = 134.345, qOffset 50.613° (the arm plane at 5° when
# ARM:base = 0); shoulder r = 102.327; elbow r = 146.45; wrist r = 122.19; wristrot d = 1.376
# (to the right of the arm plane), r = 22.5 (below the wrist link); GripperFrame d = 175.
ARM_LIMITS_DEG = ((-150, 75), (-57, 150), (-150, 150), (-124, 135))
ARM_JOINTS = ("ARM:base", "ARM:shoulder", "ARM:elbow", "ARM:wrist")
BASE_AXIS = (139.95 * math.cos(math.radians(-45.613)), 139.95 * math.sin(math.radians(-45.613)))
HEADING0 = math.radians(-45.613 + 50.613)

# ----------------------------------------------------------------------------- trusted helpers


def _w(a) -> float:
    """One angle wrapped into (−π, π] (the course's wrap_angle), as a float."""
    return float(wrap_angle(a))


def _clamp(q, limits):
    return min(limits[1], max(limits[0], q))


def expected_lift_angle_for_z(z):
    q = math.asin(max(-1.0, min(1.0, (z - SHOULDER_Z) / LIFT)))
    return _clamp(q, SHOULDER_LIMITS)


def expected_head_angle(x, z):
    dx, dz = x - HEAD_X, z - HEAD_Z
    q = _w(math.atan2(dz, dx) + math.asin(min(1.0, CAM_BELOW / math.hypot(dx, dz))))
    return _clamp(q, HEAD_LIMITS)


def expected_turn_and_drive(x, y, shoulder):
    cx = x - COR_X
    return (math.atan2(y, cx), math.hypot(cx, y) + COR_X - (SHOULDER_X + LIFT * math.cos(shoulder)))


def look_branches(x, y, z):
    """Calliope's two look-at pairs ``[facing, turned round]`` (wrapped) and which are inside the limits."""
    dx = x - PAN_X
    rho, v = math.hypot(dx, y), z - TILT_Z
    beta, gamma = math.atan2(v, rho), math.asin(min(1.0, CAM_UP / math.hypot(rho, v)))
    pan = math.atan2(y, dx)
    pairs = [(pan, _w(beta - gamma)), (_w(pan + math.pi), _w(math.pi - beta - gamma))]
    lo, hi = NECK_LIMITS
    inside = [all(lo - 1e-12 <= a <= hi + 1e-12 for a in p) for p in pairs]
    return pairs, inside


def expected_calliope_look_at(x, y, z):
    pairs, inside = look_branches(x, y, z)
    for p, ok in zip(pairs, inside):
        if ok:
            return p
    return tuple(_clamp(a, NECK_LIMITS) for a in pairs[0])


def _arm_plane(x, y, z, pitch):
    """``(base, hw, vw, c2)``: the base angle, the wrist in the arm plane (from the shoulder), and c2."""
    bx, by = BASE_AXIS
    lateral, L1, L2 = 1.376, 146.45, 122.19
    dx, dy = x - bx, y - by
    if dx * dx + dy * dy <= lateral ** 2:
        return None
    a = math.sqrt(dx * dx + dy * dy - lateral ** 2)
    base = math.atan2(dy, dx) + math.atan2(lateral, a) - HEADING0
    h, v = a - 102.327, z - 134.345
    hw = h - (175.0 * math.cos(pitch) + 22.5 * math.sin(pitch))
    vw = v - (175.0 * math.sin(pitch) - 22.5 * math.cos(pitch))
    return base, hw, vw, (hw * hw + vw * vw - L1 * L1 - L2 * L2) / (2 * L1 * L2)


def expected_arm(x, y, z, pitch):
    plane = _arm_plane(x, y, z, pitch)
    if plane is None:
        return []
    base, hw, vw, c2 = plane
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    L1, L2 = 146.45, 122.19
    out = []
    for sign in (1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        elbow = math.atan2(s2, c2)
        shoulder = math.atan2(vw, hw) - math.atan2(L2 * s2, L1 + L2 * c2)
        q = tuple(_w(t) for t in (base, shoulder, elbow, pitch - shoulder - elbow))
        if _in_arm_limits(q):
            out.append(q)
    return out


def _in_arm_limits(q, slack=1e-9):
    return all(math.radians(lo) - slack <= t <= math.radians(hi) + slack for t, (lo, hi) in zip(q, ARM_LIMITS_DEG))


@functools.lru_cache(maxsize=1)
def _calliope():
    import kinelib.robots
    return kinelib.robots.calliope()


def gripper_position(q):
    """GripperFrame's origin in BaseFrame for (base, shoulder, elbow, wrist), by kinelib's model."""
    return _calliope().transform("GripperFrame", "BaseFrame", dict(zip(ARM_JOINTS, q)), limits="ignore")[:3, 3]


def _arm_target(q):
    """(x, y, z, pitch) reached by the arm at q (wrapped pitch)."""
    p = gripper_position(q)
    return (float(p[0]), float(p[1]), float(p[2]), _w(q[1] + q[2] + q[3]))


def _ahead(q, p):
    """How far (mm) the target p lies ahead along the arm plane of the base angle q[0] (< 0: behind)."""
    psi = q[0] + HEADING0
    return (p[0] - BASE_AXIS[0]) * math.cos(psi) + (p[1] - BASE_AXIS[1]) * math.sin(psi)


def _faces(q, p, margin=50.0):
    """The target p lies at least ``margin`` mm ahead along the arm plane of the base angle q[0]."""
    return _ahead(q, p) >= margin

# ----------------------------------------------------------------------------- inputs


def _z_cases(rng, n=10):
    lo, hi = SHOULDER_Z - 13.0, SHOULDER_Z + 47.0          # 8 .. 68 mm: the heights the lift reaches
    return ([(float(z),) for z in rng.uniform(lo + 1, hi - 1, 4)]
            + [(float(rng.choice([lo, hi])),),               # exactly at a limit
               (float(rng.uniform(SHOULDER_Z - LIFT + 1, lo - 1)),),   # below, asin still defined
               (float(rng.uniform(-300, SHOULDER_Z - LIFT - 1)),),     # below, (z − 21)/66 < −1
               (float(rng.uniform(hi + 1, SHOULDER_Z + LIFT - 1)),),   # above, asin still defined
               (float(rng.uniform(SHOULDER_Z + LIFT + 1, 400)),)])     # above, (z − 21)/66 > 1


def _on_axis(q, t):
    """The point t mm along Cozmo's optical axis at head angle q: (x, z)."""
    c, s = math.cos(q), math.sin(q)
    cam = np.array([HEAD_X, HEAD_Z]) + np.array([[c, -s], [s, c]]) @ [15.0, -CAM_BELOW]
    p = cam + t * np.array([c, s])
    return (round(float(p[0]), 3), round(float(p[1]), 3))


def _look_cases(rng, n=10):
    out = [_on_axis(float(rng.uniform(*HEAD_LIMITS)), float(rng.uniform(40, 300))) for _ in range(5)]
    out.append(_on_axis(math.radians(float(rng.uniform(50, 80))), float(rng.uniform(40, 300))))   # above
    out.append(_on_axis(math.radians(float(rng.uniform(-80, -30))), float(rng.uniform(40, 300))))  # below
    # behind the pivot, a little above it: β + asin(7.5/ρ) passes π, so the wrap decides (−25°)
    rho = float(rng.uniform(60, 200))
    eps = float(rng.uniform(0.2, 0.8)) * math.asin(CAM_BELOW / rho)
    out.append((round(HEAD_X - rho * math.cos(eps), 3), round(HEAD_Z + rho * math.sin(eps), 3)))
    # behind and below (−25°), behind and well above (44.5°)
    for lo_deg, hi_deg in ((-170, -120), (110, 160)):
        b, r = math.radians(float(rng.uniform(lo_deg, hi_deg))), float(rng.uniform(60, 200))
        out.append((round(HEAD_X + r * math.cos(b), 3), round(HEAD_Z + r * math.sin(b), 3)))
    return out


def _turn_cases(rng, n=8):
    out = []
    for _ in range(5):
        r, a = rng.uniform(30, 300), rng.uniform(-math.pi, math.pi)
        out.append((round(float(r * math.cos(a) + COR_X), 3), round(float(r * math.sin(a)), 3),
                    float(rng.uniform(*SHOULDER_LIMITS))))
    # straight behind cor (turn π, the end of (−π, π]); close by, so the drive is backwards
    out.append((round(COR_X - float(rng.uniform(40, 200)), 3), 0.0, float(rng.uniform(*SHOULDER_LIMITS))))
    a = float(rng.uniform(-math.pi, math.pi))
    r = float(rng.uniform(30, 40))
    out.append((round(r * math.cos(a) + COR_X, 3), round(r * math.sin(a), 3), float(rng.uniform(-0.19, 0.3))))
    return out


def _calliope_look_cases(rng, n=10):
    def at(az_deg, rho, v):
        az = math.radians(az_deg)
        return (round(PAN_X + rho * math.cos(az), 3), round(rho * math.sin(az), 3), round(TILT_Z + v, 3))

    out = []
    for k in range(4):   # in front or to the side (one past 90°): the facing pair
        az = float(rng.uniform(95, 140)) * float(rng.choice([-1, 1])) if k == 0 else float(rng.uniform(-140, 140))
        r, a = float(rng.uniform(300, 2000)), float(rng.uniform(-680, 800))
        out.append(at(az, r, a))
    side = float(rng.choice([-1, 1]))
    # behind, within 30° of straight back (|pan| > 150°): turned round, tilted back over the top
    d, b = float(rng.uniform(400, 1500)), math.radians(float(rng.uniform(40, 80)))
    out.append(at(side * float(rng.uniform(155, 179)), d * math.cos(b), d * math.sin(b)))
    # ... steeply below: turned round, the tilt past −90° (wrapped from beyond +180°)
    d, b = float(rng.uniform(400, 1500)), math.radians(float(rng.uniform(-75, -55)))
    out.append(at(-side * float(rng.uniform(155, 179)), d * math.cos(b), d * math.sin(b)))
    # ... near the tilt axis's height: no pair inside the limits; the facing pair clamped
    d, b = float(rng.uniform(300, 1500)), math.radians(float(rng.uniform(-15, 12)))
    out.append(at(side * float(rng.uniform(155, 175)), d * math.cos(b), d * math.sin(b)))
    # on the pan axis itself (any pan), above or below the head
    out.append((PAN_X, 0.0, round(float(rng.choice([rng.uniform(800, 2000), rng.uniform(-300, 550)])), 3)))
    return out


def _arm_cases(rng, n=9):
    def draw(limits_deg=ARM_LIMITS_DEG):
        return [float(rng.uniform(math.radians(lo), math.radians(hi))) for lo, hi in limits_deg]

    def sample(keep, tries=4000):
        for _ in range(tries):
            q = draw()
            args = _arm_target(q)
            if _faces(q, args) and keep(q, args):
                return args
        raise RuntimeError("no such arm case found")   # not reached: each kind is common

    out = [sample(lambda q, a: len(expected_arm(*a)) == 2) for _ in range(2)]   # both elbows inside
    out.append(sample(lambda q, a: len(expected_arm(*a)) == 1))                  # one elbow inside
    # the wrap decides: the raw shoulder or wrist lies outside (−π, π] though the wrapped one is inside
    out += [sample(lambda q, a: not same_angles(expected_arm(*a), Value(array=np.array(arm_limits_before_wrap(*a)))))
            for _ in range(2)]

    def stretched(q, a):   # the boundary of the reach, c2 = 1 past by round-off, both entries inside
        plane = _arm_plane(*a)
        return plane is not None and plane[3] > 1 and len(expected_arm(*a)) == 2

    for _ in range(4000):   # elbow 0: the arm stretched straight from shoulder to wrist
        q = draw()
        q[2] = 0.0
        args = _arm_target(q)
        if _faces(q, args) and stretched(q, args):
            out.append(args)
            break
    for _ in range(4000):   # reached over the back inside the limits: those configurations are not asked for
        q = draw()
        args = _arm_target(q)
        if _ahead(q, args) < -50:
            out.append(args)
            break
    for _ in range(4000):
        # ahead of the arm plane but with ARM:base outside −150° .. 75°: no solution inside the limits
        q = [float(rng.uniform(math.radians(85), math.radians(200))), *draw()[1:]]
        args = _arm_target(q)
        if _faces(q, args) and not expected_arm(*args):
            out.append(args)
            break
    # out of reach, in a direction the base can face (the fully stretched arm is about 570 mm long)
    psi = float(rng.uniform(math.radians(-140), math.radians(75)))
    a = float(rng.uniform(650, 900))
    bx, by = BASE_AXIS
    out.append((round(bx + a * math.cos(psi), 3), round(by + a * math.sin(psi), 3),
                round(float(rng.uniform(0, 300)), 3), round(float(rng.uniform(-1.5, 1.5)), 3)))
    return out


# ----------------------------------------------------------------------------- judging

_NAN_HINT = ("an asin, acos or sqrt of a number just past its domain gives NaN: clamp its argument "
             "(into [−1, 1], or to 0) before the call, as the text says")


def _degrees_note(arr, expected) -> str:
    """A note when the received angles are the expected ones in degrees."""
    try:
        exp = np.asarray(expected, dtype=float).reshape(-1)
        got = np.asarray(arr, dtype=float).reshape(-1)
        if exp.size == got.size and exp.size and np.any(np.abs(exp) > 1e-3) and \
                np.allclose(got, np.degrees(exp), rtol=1e-6, atol=1e-6):
            return "; these are the expected angles in degrees: return radians"
    except (TypeError, ValueError):
        pass
    return ""


def _pair(got: Value, expected=None):
    if got.error or got.is_none or got.unreadable or got.array is None:
        return None, Outcome(False, f"got {got.describe()}")
    if got.array.size != 2:
        return None, Outcome(False, f"expected a pair, got shape {got.array.shape}")
    arr = got.array.reshape(-1)
    if not np.all(np.isfinite(arr)):
        return None, Outcome(False, "the answer contains NaN or infinity: " + _NAN_HINT)
    return arr, None


def judge_turn_and_drive(args, expected, got: Value) -> Outcome:
    arr, bad = _pair(got)
    if bad:
        return bad
    turn, distance = (float(v) for v in arr)
    if angles_close(turn, expected[0]) and abs(distance - expected[1]) <= 1e-6 * (1 + abs(expected[1])):
        return Outcome(True)
    if math.isclose(turn, math.degrees(expected[0]), rel_tol=1e-6, abs_tol=1e-6) and abs(expected[0]) > 1e-3:
        return Outcome(False, f"the turn {turn:.4g} is the expected turn in degrees: return radians")
    what = []
    if not angles_close(turn, expected[0]):
        what.append(f"turn {turn:.4g} rad, expected {expected[0]:.4g} rad")
    if abs(distance - expected[1]) > 1e-6 * (1 + abs(expected[1])):
        what.append(f"drive {distance:.4g} mm, expected {expected[1]:.4g} mm")
    return Outcome(False, "; ".join(what) + f": the lift point must end above ({args[0]:g}, {args[1]:g}), "
                                            f"Cozmo facing it")


def same_pair(expected, got: Value) -> bool:
    arr = got.array
    if arr is None or np.size(expected) != arr.size:
        return False
    exp = np.asarray(expected, dtype=float).reshape(-1)
    with np.errstate(invalid="ignore"):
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
    pan, tilt = (_w(a) for a in arr)
    lo, hi = NECK_LIMITS
    pairs, inside = look_branches(*args)
    if not any(inside):
        fallback = tuple(_clamp(a, NECK_LIMITS) for a in pairs[0])
        if angles_close([pan, tilt], fallback):
            return Outcome(True)
        return Outcome(False, f"no (pan, tilt) inside ±150° looks at this point (behind the robot, near the "
                              f"tilt axis's height): the task asks for the facing pair clamped into the limits, "
                              f"{short(fallback)}{_degrees_note(arr, fallback)}")
    if not (lo - 1e-9 <= pan <= hi + 1e-9 and lo - 1e-9 <= tilt <= hi + 1e-9):
        return Outcome(False, f"(pan, tilt) = {short(arr)} is outside the neck's limits ±150°"
                              f"{_degrees_note(arr, expected)}")
    T = _calliope().transform("CameraFrame", "BaseFrame", {"NECK:pan": pan, "NECK:tilt": tilt})
    R, t = T[:3, :3], T[:3, 3]
    p = R.T @ (np.asarray(args, dtype=float) - t)        # the target in the camera frame
    off = float(math.hypot(p[0], p[1]))
    if p[2] > 0 and off <= 1e-6 * (1 + float(np.linalg.norm(p))):
        return Outcome(True)
    if p[2] <= 0:
        return Outcome(False, "the target is behind the camera" + _degrees_note(arr, expected))
    return Outcome(False, f"the optical axis misses the target by {off:.3g} mm" + _degrees_note(arr, expected))


def judge_arm(args, expected, got: Value) -> Outcome:
    early = no_value_outcome(expected, got)
    if early is not None:
        return early
    arr = got.array
    rows = np.zeros((0, 4)) if arr.size == 0 else (arr.reshape(1, 4) if arr.shape == (4,) else arr)
    if rows.ndim != 2 or rows.shape[1] != 4:
        return Outcome(False, f"expected a list of (base, shoulder, elbow, wrist), got shape {arr.shape}")
    target = np.asarray(args[:3], dtype=float)
    if not expected:
        if len(rows) == 0:
            return Outcome(True)
        return Outcome(False, f"no solution inside the joint limits reaches {short(target)} with pitch "
                              f"{args[3]:.4g}; expected [], got {len(rows)}")
    if len(rows) == 0:
        return Outcome(False, f"expected {len(expected)} solution(s) inside the limits, got []")
    for k, sol in enumerate(rows):
        if not np.all(np.isfinite(sol)):
            return Outcome(False, f"solution {k} contains NaN: " + _NAN_HINT)
        sol_w = [_w(float(a)) for a in sol]
        if not _in_arm_limits(sol_w):
            return Outcome(False, f"solution {k} {short(sol)} is outside the joint limits"
                                  f"{_degrees_note(rows, expected)}")
        tip = gripper_position(sol_w)
        if np.linalg.norm(tip - target) > 1e-6 * (1 + np.linalg.norm(target)):
            return Outcome(False, f"solution {k} {short(sol)} puts the gripper at {short(tip)}, not at "
                                  f"{short(target)}{_degrees_note(rows, expected)}")
        if not angles_close(sum(sol_w[1:]), args[3]):
            return Outcome(False, f"solution {k}: shoulder + elbow + wrist = {sum(sol_w[1:]):.4g}, the "
                                  f"pitch is {args[3]:.4g}")
    if len(rows) != len(expected):
        boundary = len(expected) == 2 and angles_close(expected[0], expected[1])
        return Outcome(False, f"expected {len(expected)} solution(s) inside the limits (elbow down, elbow "
                              f"up), got {len(rows)}" + ("; on the boundary of the reach the two coincide: "
                                                         "return both entries" if boundary else ""))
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


def lift_angle_for_z_nan(z):
    import numpy as np
    q = np.arcsin((z - 21.0) / 66.0)
    return float(np.clip(q, np.arcsin(-13 / 66), np.arcsin(47 / 66)))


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
    q = math.pi - (math.pi - q) % (2 * math.pi)
    return min(math.radians(44.5), max(math.radians(-25.0), q))


def head_no_clamp(x, z):
    import math
    dx, dz = x + 10.0, z - 35.0
    q = math.atan2(dz, dx) + math.asin(min(1.0, 7.5 / math.hypot(dx, dz)))
    return math.pi - (math.pi - q) % (2 * math.pi)


def head_no_wrap(x, z):
    import math
    dx, dz = x + 10.0, z - 35.0
    q = math.atan2(dz, dx) + math.asin(min(1.0, 7.5 / math.hypot(dx, dz)))
    return min(math.radians(44.5), max(math.radians(-25.0), q))


def head_degrees(x, z):
    import math
    dx, dz = x + 10.0, z - 35.0
    q = math.atan2(dz, dx) + math.asin(min(1.0, 7.5 / math.hypot(dx, dz)))
    q = math.pi - (math.pi - q) % (2 * math.pi)
    return math.degrees(min(math.radians(44.5), max(math.radians(-25.0), q)))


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


def turn_cor_not_subtracted(x, y, shoulder):
    import math
    cx = x + 19.0
    return (math.atan2(y, cx), math.hypot(cx, y) - (-39.0 + 66.0 * math.cos(shoulder)))


def turn_shoulder_ahead(x, y, shoulder):
    import math
    cx = x + 19.0
    return (math.atan2(y, cx), math.hypot(cx, y) - 19.0 - (39.0 + 66.0 * math.cos(shoulder)))


def turn_degrees(x, y, shoulder):
    import math
    cx = x + 19.0
    return (math.degrees(math.atan2(y, cx)), math.hypot(cx, y) - 19.0 - (-39.0 + 66.0 * math.cos(shoulder)))


def _look_variant(x, y, z, offset=52.311, pan_origin=False, tilt_z=680.774, turn_round=True, limits=True,
                  back_sign=-1.0, wrap_first=True, degrees=False):
    import math

    def wrap(a):
        return math.pi - (math.pi - a) % (2 * math.pi)

    dx = x - 32.685
    rho, v = math.hypot(dx, y), z - tilt_z
    beta, gamma = math.atan2(v, rho), math.asin(max(-1.0, min(1.0, offset / math.hypot(rho, v))))
    pan = math.atan2(y, x) if pan_origin else math.atan2(y, dx)
    facing = (pan, beta - gamma)
    turned = (wrap(pan + math.pi), math.pi - beta + back_sign * gamma)
    if wrap_first:
        turned = (turned[0], wrap(turned[1]))
    lim = math.radians(150.0)
    answer = None
    for pair in ([facing, turned] if turn_round else [facing]):
        if not limits or all(-lim - 1e-12 <= a <= lim + 1e-12 for a in pair):
            answer = pair
            break
    if answer is None:
        answer = tuple(min(lim, max(-lim, a)) for a in facing)
    return tuple(math.degrees(a) for a in answer) if degrees else answer


def look_offset_ignored(x, y, z):
    return _look_variant(x, y, z, offset=0.0)


def look_pan_from_origin(x, y, z):
    return _look_variant(x, y, z, pan_origin=True)


def look_offset_wrong_side(x, y, z):
    return _look_variant(x, y, z, offset=-52.311)


def look_tilt_axis_height(x, y, z):
    return _look_variant(x, y, z, tilt_z=618.774)


def look_limits_ignored(x, y, z):
    return _look_variant(x, y, z, limits=False)


def look_never_turns_round(x, y, z):
    return _look_variant(x, y, z, turn_round=False)


def look_turned_offset_sign(x, y, z):
    return _look_variant(x, y, z, back_sign=1.0)


def look_limits_before_wrap(x, y, z):
    return _look_variant(x, y, z, wrap_first=False)


def look_degrees(x, y, z):
    return _look_variant(x, y, z, degrees=True)


def _arm_variant(x, y, z, pitch, lateral=1.376, grip=(175.0, -22.5), slides_rotation=False, heading0=5.0,
                 base_angle=-45.613, branches=(1, -1), limits=True, wrap_first=True, clip=True,
                 dedupe=False, degrees=False, over_the_back=False):
    import math

    def wrap(a):
        return math.pi - (math.pi - a) % (2 * math.pi)

    bx, by = 139.95 * math.cos(math.radians(base_angle)), 139.95 * math.sin(math.radians(base_angle))
    L1, L2 = 146.45, 122.19
    dx, dy = x - bx, y - by
    if dx * dx + dy * dy <= lateral ** 2:
        return []
    a = math.sqrt(dx * dx + dy * dy - lateral ** 2)
    # facing: the target a ahead along the arm plane; over the back: the plane turned away, target at −a
    planes = [(math.atan2(dy, dx) + math.atan2(lateral, a), a, pitch)]
    if over_the_back:
        planes.append((math.atan2(dy, dx) + math.pi - math.atan2(lateral, a), -a, pitch))
    lims = [(-150, 75), (-57, 150), (-150, 150), (-124, 135)]
    out = []
    for heading, along, tool in planes:
        base = heading - math.radians(heading0)
        h, v = along - 102.327, z - 134.345
        c, s = math.cos(tool), math.sin(tool)
        if slides_rotation:   # the slides' printed RotZ, [[c, s], [−s, c]]: a turn by −pitch
            hw, vw = h - (grip[0] * c + grip[1] * s), v - (-grip[0] * s + grip[1] * c)
        else:
            hw, vw = h - (grip[0] * c - grip[1] * s), v - (grip[0] * s + grip[1] * c)
        c2 = (hw * hw + vw * vw - L1 * L1 - L2 * L2) / (2 * L1 * L2)
        if c2 * c2 > 1 + 1e-12:
            continue
        if clip:
            c2 = max(-1.0, min(1.0, c2))
        for sign in branches:
            s2 = sign * math.sqrt(1 - c2 * c2)
            elbow = math.atan2(s2, c2)
            shoulder = math.atan2(vw, hw) - math.atan2(L2 * s2, L1 + L2 * c2)
            raw = (base, shoulder, elbow, tool - shoulder - elbow)
            q = tuple(wrap(t) for t in raw)
            checked = q if wrap_first else raw
            if not limits or all(math.radians(lo) - 1e-9 <= t <= math.radians(hi) + 1e-9
                                 for t, (lo, hi) in zip(checked, lims)):
                if not (dedupe and out and all(abs(wrap(u - w)) < 1e-9 for u, w in zip(out[-1], q))):
                    out.append(q)
    return [tuple(math.degrees(t) for t in q) for q in out] if degrees else out


def arm_one_branch(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, branches=(1,))


def arm_elbow_up_first(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, branches=(-1, 1))


def arm_lateral_ignored(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, lateral=0.0)


def arm_lateral_wrong_side(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, lateral=-1.376)


def arm_gripper_offset_ignored(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, grip=(175.0, 0.0))


def arm_gripper_offset_wrong_side(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, grip=(175.0, 22.5))


def arm_gripper_offset_slides_rotation(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, slides_rotation=True)


def arm_heading_offset_forgotten(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, heading0=0.0)


def arm_heading_offset_q_only(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, heading0=50.613)


def arm_base_axis_mirrored(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, base_angle=45.613)


def arm_no_limits(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, limits=False)


def arm_limits_before_wrap(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, wrap_first=False)


def arm_no_clip(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, clip=False)


def arm_boundary_once(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, dedupe=True)


def arm_degrees(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, degrees=True)


def arm_over_the_back_too(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch, over_the_back=True)


def arm_none_for_no_solution(x, y, z, pitch):
    return _arm_variant(x, y, z, pitch) or None


def _none_where_empty(args, expected, got: Value) -> bool:
    return bool(got.is_none) and isinstance(expected, list) and not expected


def _nan_or_raise_past_asin(args, expected, got: Value) -> bool:
    """asin of (z − 21)/66 past ±1: a ValueError (math.asin) or NaN (np.arcsin) where a limit was due."""
    if abs((args[0] - SHOULDER_Z) / LIFT) <= 1:
        return False
    if got.error:
        return "ValueError" in got.error
    return got.array is not None and bool(np.any(np.isnan(got.array)))


# ----------------------------------------------------------------------------- the spec

#: kinelib's planar solvers and its numerical IK: the notebook says "write your own"
_PLANAR = ("kinelib.ik.two_link", "kinelib.ik.two_link_closest", "kinelib.ik.three_link",
           "kinelib.ik.three_link_free", "kinelib.ik.solve")
_CLAMP = "when no angle inside the limits works, return the nearest limit (the closest possible)"
_DEGREES = "you returned degrees: angles are radians (math.degrees only for printing)"
_ASIN = ("for a height more than 66 mm from the shoulder, (z − 21)/66 is beyond ±1: math.asin raises and "
         "np.arcsin gives NaN. Clamp it into [−1, 1] before asin, then clamp the angle to the limits")

SPEC = Spec(
    exercise="ex06",
    title="Inverse kinematics for Cozmo and Calliope",
    version="3",
    n_hidden=12,
    functions=[
        Graded(
            name="lift_angle_for_z", points=2,
            expected=expected_lift_angle_for_z,
            generate=_z_cases, public=[(21.0,), (54.0,), (200.0,)], compare=compare_allclose,
            mistakes=[Mistake("asin of a number beyond ±1 (no clamp before asin)", _ASIN,
                              lift_angle_for_z_unclipped, detect=_nan_or_raise_past_asin),
                      Mistake("limits ignored", "the shoulder moves only within asin(−13/66) .. "
                              "asin(47/66); " + _CLAMP, lift_angle_for_z_no_limits),
                      Mistake("SDK pivot height (45 for 21)", "in cozmo-tools' frames the shoulder is 21 mm up "
                              "(the SDK's formula uses 45 mm, another reference point): q = asin((z − 21) / 66)",
                              lift_angle_for_z_sdk),
                      Mistake("degrees", _DEGREES, lift_angle_for_z_degrees)],
            off_limits=("kinelib.ik.cozmo_approach", "kinelib.robots.cozmo_lift_angle", "kinelib.ik.cozmo_lift_for_height"),
        ),
        Graded(
            name="head_angle_to_look_at", points=3, compare_with="kinelib.ik.cozmo_head_look_at",
            expected=expected_head_angle,
            generate=_look_cases, public=[(100.0, 27.5), (200.0, 100.0), (60.0, 200.0)],
            compare=compare_allclose,
            mistakes=[Mistake("clamped before wrapping", "wrap β + asin(7.5 / ρ) into (−π, π] before you "
                              "clamp it: for a point behind the head, a little above the pivot, it passes π "
                              "and the wrapped angle is near −π, so the answer is −25°", head_no_wrap),
                      Mistake("head limits ignored", "the head moves only within −25° .. 44.5°; " + _CLAMP,
                              head_no_clamp),
                      Mistake("offset on the wrong side", "the optical axis is *below* the pivot: "
                              "q = β + asin(7.5 / ρ), not β − asin(7.5 / ρ)", head_offset_wrong_side),
                      Mistake("aimed from the camera's rest position", "the camera moves when the head "
                              "turns: aim from the pivot, with the 7.5 mm offset: q = β + asin(7.5 / ρ)",
                              head_from_camera_rest),
                      Mistake("camera offset ignored (aimed from the pivot)",
                              "the optical axis runs 7.5 mm below the head pivot, so atan2 from the pivot "
                              "is not enough: q = β + asin(7.5 / ρ)", head_from_pivot),
                      Mistake("degrees", _DEGREES, head_degrees)],
        ),
        Graded(
            name="turn_and_drive", points=3,
            expected=expected_turn_and_drive,
            generate=_turn_cases, public=[(27.0, 0.0, 0.0), (-19.0, 100.0, 0.0), (60.0, 80.0, 0.3)],
            compare=judge_turn_and_drive, same=same_turn,
            mistakes=[Mistake("turned about the base origin", "Cozmo turns about its centre of rotation "
                              "(cor, 19 mm behind the base origin), not about the base origin",
                              turn_about_base_origin),
                      Mistake("lift offset forgotten", "it is the lift point, ℓ = −39 + 66·cos(shoulder) "
                              "ahead of the base origin, that must end above the object", turn_lift_forgotten),
                      Mistake("cor on the wrong side", "cor is 19 mm *behind* the base origin (x = −19)",
                              turn_cor_wrong_side),
                      Mistake("cor-to-base 19 mm left out of the drive", "after the turn the lift point is "
                              "19 + ℓ ahead of cor (19 mm from cor to the base origin, then ℓ): drive "
                              "|object − cor| − 19 − ℓ", turn_cor_not_subtracted),
                      Mistake("shoulder ahead of the base origin (+39)", "the shoulder is 39 mm *behind* the "
                              "base origin: ℓ = −39 + 66·cos(shoulder)", turn_shoulder_ahead),
                      Mistake("degrees", _DEGREES, turn_degrees)],
            off_limits=("kinelib.ik.cozmo_approach",),
        ),
        Graded(
            name="calliope_look_at", points=3, compare_with="kinelib.ik.calliope_look_at",
            expected=expected_calliope_look_at,
            generate=_calliope_look_cases,
            public=[(1000.0, 0.0, 733.085), (500.0, 300.0, 200.0), (-600.0, -50.0, 1400.0),
                    (-500.0, 100.0, 700.0)],
            compare=judge_calliope_look_at, same=same_pair,
            mistakes=[Mistake("limits checked before wrapping", "wrap each angle into (−π, π] before you "
                              "check the limits: turned round over a point far below, π − β − γ passes π "
                              "and its wrapped value is inside −150°", look_limits_before_wrap),
                      Mistake("turned round with the offset's sign flipped", "turned round, the camera is "
                              "still above the tilt axis: tilt = π − β − γ (the offset angle γ is subtracted "
                              "in both pairs)", look_turned_offset_sign),
                      Mistake("never turned round", "for a point behind (|pan| > 150°), pan the other way "
                              "round (pan ∓ π) and tilt back over the top, tilt = π − β − γ, when that is "
                              "inside the limits; clamp only when neither pair is", look_never_turns_round),
                      Mistake("pan/tilt limits ignored", "the neck turns only within ±150°: for a point "
                              "behind, pan the other way round (pan ∓ π) and tilt back over the top, "
                              "tilt = π − β − γ", look_limits_ignored),
                      Mistake("tilt axis at 618.774 mm (NECK:tilt's d = 62 left out)", "the tilt axis is "
                              "618.774 + 62 = 680.774 mm above BaseFrame (NECK:pan's d plus NECK:tilt's d)",
                              look_tilt_axis_height),
                      Mistake("offset on the wrong side", "the optical axis is *above* the tilt axis: "
                              "tilt = β − asin(52.311 / |D|)", look_offset_wrong_side),
                      Mistake("camera offset ignored", "the optical axis runs 52.311 mm above the tilt "
                              "axis: tilt = β − asin(52.311 / |D|), not just β", look_offset_ignored),
                      Mistake("pan from the base origin", "the pan axis is at x = 32.685 mm, not at the "
                              "BaseFrame origin", look_pan_from_origin),
                      Mistake("degrees", _DEGREES, look_degrees)],
            off_limits=("kinelib.ik.solve",),
        ),
        Graded(
            name="calliope_arm_ik", points=5, compare_with="kinelib.ik.calliope_arm",
            expected=expected_arm,
            generate=_arm_cases,
            public=[(523.685, 72.165, 50.98, -0.7), (300.0, -150.0, 60.0, -math.pi / 2), (900.0, 200.0, 100.0, 0.0)],
            compare=judge_arm, same=same_angles,
            mistakes=[Mistake("one entry on the boundary", "on the boundary of the reach (c2 = 1) the two "
                              "elbows coincide: return both entries, as in Exercise 5", arm_boundary_once),
                      Mistake("no clip of c2 at the boundary", "on the boundary of the reach round-off can "
                              "put c2 just past 1: clip it into [−1, 1] before the square root, as the text "
                              "says", arm_no_clip),
                      Mistake("None instead of []", "when there is no solution return [] (an empty list), "
                              "not None", arm_none_for_no_solution, detect=_none_where_empty),
                      Mistake("reached over the back too", "only the configurations facing the target "
                              "(the target ahead along the arm plane); leave out those reaching back over "
                              "the arm's own base", arm_over_the_back_too),
                      Mistake("limits checked before wrapping", "wrap each angle into (−π, π] before you "
                              "check the limits: pitch − shoulder − elbow (or the shoulder) can pass ±π "
                              "while its wrapped value is inside the limits", arm_limits_before_wrap),
                      Mistake("elbow up first", "elbow down (sin(elbow) ≥ 0) first, then elbow up",
                              arm_elbow_up_first),
                      Mistake("only one branch", "return both elbow branches that are inside the limits, "
                              "elbow down (sin(elbow) ≥ 0) first", arm_one_branch),
                      Mistake("joint limits ignored", "keep only the solutions inside the joint limits",
                              arm_no_limits),
                      Mistake("lateral offset on the wrong side", "the gripper is 1.376 mm to the *right* "
                              "of the arm plane: heading = atan2(D) + atan2(1.376, a), not − atan2(1.376, a)",
                              arm_lateral_wrong_side),
                      Mistake("lateral offset ignored (1.376 mm)", "the gripper is 1.376 mm to the right of "
                              "the arm plane: the base angle is atan2(D) + atan2(1.376, a), with "
                              "a = √(|D|² − 1.376²)", arm_lateral_ignored),
                      Mistake("gripper offset on the wrong side", "the gripper is 22.5 mm *below* the wrist "
                              "link: its offset is (175, −22.5) in the wrist's link frame, rotated by the pitch",
                              arm_gripper_offset_wrong_side),
                      Mistake("gripper offset ignored (22.5 mm)", "the gripper is 22.5 mm below the wrist "
                              "link as well as 175 mm along it: subtract the whole offset, rotated by the pitch",
                              arm_gripper_offset_ignored),
                      Mistake("gripper offset turned by the slides' rotation", "you turned the gripper "
                              "offset with the slides' printed rotation (kinelib.rot_z_slides, the transpose "
                              "of the active one), which turns by −pitch: use [[cos, −sin], [sin, cos]]",
                              arm_gripper_offset_slides_rotation),
                      Mistake("base heading offset forgotten", "at ARM:base = 0 the arm plane points at "
                              "5° (θ = −45.613° plus qOffset 50.613°): base = heading − 5°",
                              arm_heading_offset_forgotten),
                      Mistake("base heading offset: qOffset alone", "the arm plane's heading at ARM:base = 0 "
                              "is θ + qOffset = −45.613° + 50.613° = 5°, not 50.613°: base = heading − 5°",
                              arm_heading_offset_q_only),
                      Mistake("base axis at +45.613°", "the base axis is at 139.95 mm in direction "
                              "−45.613° (ARM:base's θ, to the right of x): B = 139.95·(cos, sin)(−45.613°)",
                              arm_base_axis_mirrored),
                      Mistake("degrees", _DEGREES, arm_degrees)],
            off_limits=_PLANAR,
        ),
    ],
)
