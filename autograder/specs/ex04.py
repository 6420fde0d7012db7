"""ex04, forward kinematics for Cozmo: lift height <-> angle, the lift seen from the centre of
rotation, the camera's pose, a bounding box.

The contract (the exercise notebook ``solutions/04_cozmo_forward_kinematics.ipynb``):

- ``lift_angle(height)``: the SDK's ``asin((h − 45) / 66)`` for 32 <= h <= 92 mm (both ends
  included: they are the shoulder's limits); ``ValueError`` outside that range, however far;
- ``lift_height(angle)``: ``45 + 66 sin(angle)``, for angles within the shoulder's limits;
- ``lift_attach_in_cor(shoulder)``: the 4x4 matrix taking lift_attach coordinates into the cor
  frame (lift_attach turns by −shoulder: the four-bar), shoulder within its limits;
- ``camera_in_base(head)``: the 4x4 matrix taking camera coordinates into the base frame, head
  within its limits;
- ``bounding_box(parts, shoulder, head)``: ``[[xmin, ymin, zmin], [xmax, ymax, zmax]]`` in the base
  frame of points given per frame (base, cor, shoulder, lift_attach, head, camera), one ``(x, y, z)``
  row per point.

References are kinelib's Cozmo model (cozmo-tools' frames, ``reference/robots.md``) and the SDK
formulas in ``kinelib.robots``; the model ``kinelib.robots.cozmo`` itself is off limits in this
exercise (its ``transform`` would do the whole job), the building blocks (``dh_matrix``, ``rot_z``,
...) are not.

The cases: every rule of the statement has hidden cases (both ends of the height range, heights
just outside it and far outside it, where ``np.arcsin`` gives NaN; the joints' limits; every frame of
``bounding_box``), and the public cases alone already expose each known mistake below (the self-check
names them; ``tests/exercises/test_ex04_fairness.py``). No two cases of a function expect the same
value, so an answer that ignores its input passes at most one.

Every ``wrong`` below is a wrong version (numpy and math only, imports inside) that the tests paste
into a submission, with the module helpers it calls (``_frames``, ``_box``: self-contained too).
"""

from __future__ import annotations

import math

import numpy as np

from .base import Graded, Mistake, Raised, Spec, compare_allclose, compare_pose, returns_instead_of_raising

# reference/robots.md, "Cozmo": the shoulder's limits are the SDK's lift heights 32 .. 92 mm.
SHOULDER_LIMITS = (math.asin(-13 / 66), math.asin(47 / 66))
HEAD_LIMITS = (math.radians(-25.0), math.radians(44.5))
FRAMES = ("base", "cor", "shoulder", "lift_attach", "head", "camera")
# cozmo-tools cozmo_kin.py: the cor frame's collision model Rectangle(point(), dimensions=(95, 60))
# (reference/robots.md, "Collision model"), its corners on the floor.
FOOTPRINT_CORNERS = [[x, y, 0.0] for x in (-47.5, 47.5) for y in (-30.0, 30.0)]

# ----------------------------------------------------------------------------- trusted helpers


def _cozmo():
    import kinelib.robots
    return kinelib.robots.cozmo()


def expected_lift_attach_in_cor(shoulder):
    return _cozmo().transform("lift_attach", "cor", {"shoulder": shoulder})


def expected_camera_in_base(head):
    return _cozmo().transform("camera", "base", {"head": head})


def expected_bounding_box(parts, shoulder, head):
    robot = _cozmo()
    q = {"shoulder": shoulder, "head": head}
    pts = []
    for frame, points in parts.items():
        P = np.asarray(points, dtype=float).reshape(-1, 3)
        T = robot.transform(frame, "base", q)
        pts.append(P @ T[:3, :3].T + T[:3, 3])
    pts = np.vstack(pts)
    return np.array([pts.min(axis=0), pts.max(axis=0)])


# ----------------------------------------------------------------------------- inputs


def _heights(rng, n=8):
    """Inside, just below and above, far below (np.arcsin's NaN); the ends and far above are public."""
    inside = [(float(h),) for h in rng.uniform(33, 91, 5)]
    return inside + [(float(rng.uniform(31.0, 31.9)),), (float(rng.uniform(92.1, 93.0)),),
                     (float(rng.uniform(-60, -25)),)]


def _shoulders(rng, n=8):
    """Within the shoulder's limits, both ends included (the grader asks for no other angle)."""
    return [(SHOULDER_LIMITS[0],), (SHOULDER_LIMITS[1],)] + [
        (float(q),) for q in rng.uniform(*SHOULDER_LIMITS, n - 2)]


def _heads(rng, n=8):
    """Within the head's limits, both ends included."""
    return [(HEAD_LIMITS[0],), (HEAD_LIMITS[1],)] + [(float(q),) for q in rng.uniform(*HEAD_LIMITS, n - 2)]


def _points(rng, k):
    return [[round(float(v), 3) for v in rng.uniform(-30, 30, 3)] for _ in range(k)]


def _box_cases(rng, n=8):
    """Every frame in some case (frame k first in case k), the footprint in one, angles up to the limits."""
    cases = []
    for k in range(n):
        others = [f for f in FRAMES if f != FRAMES[k % len(FRAMES)]]
        frames = [FRAMES[k % len(FRAMES)], *rng.choice(others, size=int(rng.integers(1, 4)), replace=False)]
        parts = {str(f): _points(rng, int(rng.integers(1, 4))) for f in frames}
        if k == n - 1:
            parts["cor"] = FOOTPRINT_CORNERS
        shoulder = SHOULDER_LIMITS[k % 2] if k < 2 else float(rng.uniform(*SHOULDER_LIMITS))
        head = HEAD_LIMITS[(k + 1) % 2] if k < 2 else float(rng.uniform(*HEAD_LIMITS))
        cases.append((parts, shoulder, head))
    return cases


# ----------------------------------------------------------------------------- helpers of the mistakes


def _frames(shoulder, head, cor_r=-19.0, shoulder_d=21.0, four_bar=-1.0, joint_sign=1.0, q_first=False,
            slides_dh=False, head_r=-10.0, dummy=None, camera=None):
    """Every frame's matrix into base, cozmo-tools' table with one slip (the defaults: no slip).

    ``joint_sign=-1`` is the slides' transposed RotZ for the joint rotations (it turns by −q);
    ``slides_dh`` the same inside the DH matrices; ``q_first`` puts RotZ(q) before the DH matrix.
    """
    import math

    import numpy as np

    def rz(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])

    def dh(d, theta, r, alpha):
        theta = -theta if slides_dh else theta
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])

    def joint(T, q):
        return rz(joint_sign * q) @ T if q_first else T @ rz(joint_sign * q)

    shoulder_T = joint(dh(shoulder_d, 0, -39.0, math.pi / 2), shoulder)
    head_T = joint(dh(35.0, 0, head_r, math.pi / 2), head)
    dummy_T = head_T @ dh(*(dummy or (0.0, -math.pi / 2, 7.5, -math.pi / 2)))
    return {"base": np.eye(4), "cor": dh(0, 0, cor_r, 0), "shoulder": shoulder_T,
            "lift_attach": shoulder_T @ joint(dh(0, 0, 66.0, 0), four_bar * shoulder), "head": head_T,
            "camera_dummy": dummy_T, "camera": dummy_T @ dh(*(camera or (15.0, -math.pi / 2, 0.0, 0.0)))}


def _box(parts, to_base):
    """The box of every part's points, each part moved by its matrix in ``to_base``."""
    import numpy as np
    pts = []
    for frame, p in parts.items():
        P = np.asarray(p, dtype=float).reshape(-1, 3)
        T = to_base[frame]
        pts.append(P @ T[:3, :3].T + T[:3, 3])
    pts = np.vstack(pts)
    return np.array([pts.min(axis=0), pts.max(axis=0)])


# ----------------------------------------------------------------------------- known mistakes: Part 1


def lift_angle_degrees(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.degrees(math.asin((height - 45) / 66))


def lift_angle_acos(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.acos((height - 45) / 66)


def lift_angle_no_pivot(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.asin(height / 66)


def lift_angle_pivot_21(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.asin((height - 21) / 66)


def lift_angle_ends_excluded(height):
    import math
    if not 32 < height < 92:
        raise ValueError("out of range")
    return math.asin((height - 45) / 66)


def lift_angle_no_range_check(height):
    import math
    return math.asin(max(-1.0, min(1.0, (height - 45) / 66)))


def _value_instead_of_error(args, expected, got):
    """A finite number where the statement says ValueError (no range check, or a clamp)."""
    return (isinstance(expected, Raised) and not got.error and got.array is not None
            and bool(np.all(np.isfinite(got.array))))


def lift_angle_arcsin_nan(height):
    import numpy as np
    with np.errstate(invalid="ignore"):
        return float(np.arcsin((height - 45) / 66))


def lift_height_degrees(angle):
    import math
    return 45 + 66 * math.sin(math.radians(angle))


def lift_height_cos(angle):
    import math
    return 45 + 66 * math.cos(angle)


def lift_height_no_pivot(angle):
    import math
    return 66 * math.sin(angle)


def lift_height_pivot_21(angle):
    import math
    return 21 + 66 * math.sin(angle)


# ----------------------------------------------------------------------------- Part 2


def lift_attach_in_base(shoulder):
    return _frames(shoulder, 0.0)["lift_attach"]


def lift_attach_cor_wrong_way(shoulder):
    F = _frames(shoulder, 0.0)
    return F["cor"] @ F["lift_attach"]


def lift_attach_no_four_bar(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, four_bar=0.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


def lift_attach_four_bar_sign(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, four_bar=1.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


def lift_attach_slides_rot_z(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, joint_sign=-1.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


def lift_attach_q_first(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, q_first=True)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


def lift_attach_reversed_product(shoulder):
    import math

    import numpy as np

    def rz(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    shoulder_to_base = dh(21.0, 0.0, -39.0, math.pi / 2) @ rz(shoulder)
    lift_to_shoulder = dh(0.0, 0.0, 66.0, 0.0) @ rz(-shoulder)
    base_to_cor = np.linalg.inv(dh(0.0, 0.0, -19.0, 0.0))
    return lift_to_shoulder @ shoulder_to_base @ base_to_cor


def lift_attach_pivot_45(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, shoulder_d=45.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


def lift_attach_cor_19_7(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, cor_r=-19.7)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


def lift_attach_degrees(shoulder):
    import numpy as np
    F = _frames(np.radians(shoulder), 0.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


def lift_attach_inverse(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0)
    return np.linalg.inv(np.linalg.inv(F["cor"]) @ F["lift_attach"])


def lift_attach_shoulder_not_applied(shoulder):
    import numpy as np
    F = _frames(0.0, 0.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


# ----------------------------------------------------------------------------- Part 3


def camera_base_to_camera(head):
    import numpy as np
    return np.linalg.inv(_frames(0.0, head)["camera"])


def camera_slides_rot_z(head):
    return _frames(0.0, head, joint_sign=-1.0)["camera"]


def camera_slides_rot_z_everywhere(head):
    return _frames(0.0, head, joint_sign=-1.0, slides_dh=True)["camera"]


def camera_head_not_applied(head):
    return _frames(0.0, 0.0)["camera"]


def camera_degrees(head):
    import numpy as np
    return _frames(0.0, np.radians(head))["camera"]


def camera_head_frame_only(head):
    return _frames(0.0, head)["head"]


def camera_dummy_only(head):
    return _frames(0.0, head)["camera_dummy"]


def camera_q_first(head):
    return _frames(0.0, head, q_first=True)["camera"]


def camera_fixed_frames_reversed(head):
    import math

    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    head_T = _frames(0.0, head)["head"]
    return head_T @ dh(15.0, -math.pi / 2, 0.0, 0.0) @ dh(0.0, -math.pi / 2, 7.5, -math.pi / 2)


def camera_dummy_alpha_sign(head):
    import math
    return _frames(0.0, head, dummy=(0.0, -math.pi / 2, 7.5, math.pi / 2))["camera"]


def camera_offsets_swapped(head):
    import math
    return _frames(0.0, head, dummy=(0.0, -math.pi / 2, 15.0, -math.pi / 2),
                   camera=(7.5, -math.pi / 2, 0.0, 0.0))["camera"]


def camera_head_r_sign(head):
    return _frames(0.0, head, head_r=10.0)["camera"]


# ----------------------------------------------------------------------------- Part 4


def bounding_box_untransformed(parts, shoulder, head):
    import numpy as np
    pts = np.vstack([np.asarray(p, dtype=float).reshape(-1, 3) for p in parts.values()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])


def bounding_box_no_four_bar(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, four_bar=0.0))


def bounding_box_inverse_transforms(parts, shoulder, head):
    import numpy as np
    return _box(parts, {k: np.linalg.inv(T) for k, T in _frames(shoulder, head).items()})


def bounding_box_cor_wrong_way(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, cor_r=19.0))


def bounding_box_slides_rot_z(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, joint_sign=-1.0))


def bounding_box_q_first(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, q_first=True))


def bounding_box_camera_as_head(parts, shoulder, head):
    F = _frames(shoulder, head)
    F["camera"] = F["head"]
    return _box(parts, F)


def bounding_box_lift_attach_as_shoulder(parts, shoulder, head):
    F = _frames(shoulder, head)
    F["lift_attach"] = F["shoulder"]
    return _box(parts, F)


def bounding_box_transposed(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head)).T


# ----------------------------------------------------------------------------- the spec

_DEGREES = "you used degrees: the course's angles are radians (math.sin/math.asin work in radians)"
_COZMO = "kinelib.robots.cozmo"
_SLIDES = ("you used the slides' transposed RotZ ([[c, s], [−s, c]], kinelib.rot_z_slides) for the joint "
           "rotation: it turns by −q. The course's rotations are active: rot_z(q) = [[c, −s], [s, c]]")
_Q_FIRST = ("RotZ(q) comes after the joint's DH matrix: the joint is placed by dh_matrix(d, θ, r, α) in its "
            "parent's frame, then turns its own link frame, link_to_parent = dh_matrix(...) @ rot_z(q)")
_HEIGHTS_PUBLIC = [(32.0,), (60.0,), (92.0,), (100.0,), (20.0,), (150.0,)]
_BOX_PUBLIC = [
    # the exercise's example: points in base stay where they are
    ({"base": [[0.0, 0.0, 0.0], [10.0, -5.0, 2.0]]}, 0.0, 0.0),
    # the footprint (cozmo-tools' collision model of cor) and the lift, raised
    ({"cor": FOOTPRINT_CORNERS, "lift_attach": [[0.0, 0.0, 0.0], [10.0, 20.0, 15.0]]}, 0.6, 0.2),
    # the shoulder's arm and the head, lift low, head up
    ({"shoulder": [[66.0, 0.0, 0.0], [0.0, 10.0, -20.0]], "head": [[20.0, 15.0, 10.0], [-5.0, -10.0, -15.0]]},
     -0.15, 0.5),
    # the lift's plate and the camera, head down
    ({"lift_attach": [[5.0, 25.0, -12.0], [20.0, -5.0, 10.0]], "camera": [[0.0, 0.0, 30.0], [8.0, -6.0, 0.0]],
      "base": [[0.0, 0.0, 0.0]]}, 0.7, -0.35),
]

SPEC = Spec(
    exercise="ex04",
    title="Forward kinematics for Cozmo",
    version="3",
    functions=[
        Graded(
            name="lift_angle", points=1, compare_with="kinelib.robots.cozmo_lift_angle",
            expected=lambda h: (Raised("ValueError") if not 32 <= h <= 92 else math.asin((h - 45) / 66)),
            generate=_heights, public=_HEIGHTS_PUBLIC, compare=compare_allclose,
            mistakes=[Mistake("degrees", "you returned degrees: angles are radians (math.asin already "
                              "gives radians; leave out math.degrees)", lift_angle_degrees),
                      Mistake("acos instead of asin", "the height is the pivot height plus 66·sin(q) "
                              "(q = 0 is horizontal): use asin, not acos", lift_angle_acos),
                      Mistake("pivot height forgotten", "subtract the pivot height first: "
                              "q = asin((h − 45) / 66)", lift_angle_no_pivot),
                      Mistake("pivot at 21 mm", "the SDK's formula uses its pivot height, 45 mm: "
                              "q = asin((h − 45) / 66). 21 mm is the z of cozmo-tools' shoulder frame, "
                              "another number (robots.md: the sources differ by 24 mm)", lift_angle_pivot_21),
                      Mistake("ends of the range excluded", "32 and 92 mm are inside the range (they are the "
                              "shoulder's limits): test 32 <= h <= 92, not 32 < h < 92",
                              lift_angle_ends_excluded),
                      Mistake("no range check", "heights outside 32 .. 92 mm must raise ValueError (not a "
                              "clamped angle): check the range before the asin; math.asin raises by itself "
                              "only beyond |h − 45| > 66", lift_angle_no_range_check,
                              detect=_value_instead_of_error),
                      Mistake("NaN from arcsin", "np.arcsin returned NaN (it does when |h − 45| > 66): check "
                              "the range 32 .. 92 mm before the asin and raise ValueError outside it",
                              lift_angle_arcsin_nan, detect=returns_instead_of_raising)],
            off_limits=("kinelib.robots.cozmo_lift_height", "kinelib.ik.cozmo_lift_for_height"),
        ),
        Graded(
            name="lift_height", points=1, compare_with="kinelib.robots.cozmo_lift_height",
            expected=lambda q: 45 + 66 * math.sin(q),
            generate=_shoulders, public=[(0.0,), (0.5,), (-0.1,)], compare=compare_allclose,
            mistakes=[Mistake("degrees", _DEGREES, lift_height_degrees),
                      Mistake("cos instead of sin", "the lift is horizontal at q = 0, so the height "
                              "grows with sin(q): h = 45 + 66·sin(q)", lift_height_cos),
                      Mistake("pivot height forgotten", "add the pivot height: h = 45 + 66·sin(q)",
                              lift_height_no_pivot),
                      Mistake("pivot at 21 mm", "the SDK's heights are measured with its pivot height, "
                              "45 mm: h = 45 + 66·sin(q). 21 mm is the z of cozmo-tools' shoulder frame, "
                              "another number (robots.md: the sources differ by 24 mm)", lift_height_pivot_21)],
        ),
        Graded(
            name="lift_attach_in_cor", points=3,
            expected=expected_lift_attach_in_cor,
            generate=_shoulders, public=[(0.0,), (math.radians(30),), (-0.15,)], compare=compare_pose,
            mistakes=[Mistake("base frame, not cor", "this is the pose in the base frame: the last step "
                              "goes down from base to cor (cor is 19 mm behind the base origin)",
                              lift_attach_in_base),
                      Mistake("cor the wrong way", "base to cor is the inverse of cor's matrix into base: "
                              "you applied cor→base instead of base→cor", lift_attach_cor_wrong_way),
                      Mistake("four-bar ignored", "lift_attach turns by −shoulder (the four-bar keeps the "
                              "lift level): add RotZ(−shoulder) after its DH matrix", lift_attach_no_four_bar),
                      Mistake("four-bar the wrong way", "the four-bar turns lift_attach by −shoulder, not "
                              "+shoulder, so that the lift stays level: its rotation undoes the shoulder's",
                              lift_attach_four_bar_sign),
                      Mistake("the slides' transposed RotZ", _SLIDES, lift_attach_slides_rot_z),
                      Mistake("RotZ(q) before the DH matrix", _Q_FIRST, lift_attach_q_first),
                      Mistake("product in reverse order", "the matrices multiply from the target frame "
                              "outwards: cor←base←shoulder←lift_attach is base_to_cor @ shoulder_to_base @ "
                              "lift_attach_to_shoulder (you multiplied them the other way round)",
                              lift_attach_reversed_product),
                      Mistake("shoulder at 45 mm", "the shoulder frame is 21 mm above the floor (cozmo-tools' "
                              "d = 21); 45 mm is the SDK's pivot height, used only in the height formula of "
                              "Part 1", lift_attach_pivot_45),
                      Mistake("cor at −19.7 mm", "the cor frame is at r = −19.0 (cozmo-tools' table); −19.7 "
                              "is the motion model's centre-of-rotation offset", lift_attach_cor_19_7),
                      Mistake("degrees", _DEGREES, lift_attach_degrees),
                      Mistake("cor into lift_attach", "this maps cor coordinates into lift_attach, the "
                              "inverse of what was asked", lift_attach_inverse),
                      Mistake("shoulder angle never applied", "the answer does not depend on the shoulder "
                              "angle: the shoulder joint turns its link frame by RotZ(shoulder) after its DH "
                              "matrix (and lift_attach by RotZ(−shoulder) after its own)",
                              lift_attach_shoulder_not_applied)],
            off_limits=(_COZMO, "kinelib.ik.cozmo_approach"),
        ),
        Graded(
            name="camera_in_base", points=3,
            expected=expected_camera_in_base,
            generate=_heads, public=[(0.0,), (0.3,), (-0.4,)], compare=compare_pose,
            mistakes=[Mistake("base into camera", "this maps base coordinates into the camera frame, "
                              "the inverse of what was asked", camera_base_to_camera),
                      Mistake("the slides' transposed RotZ", _SLIDES + " (a positive head angle looks up)",
                              camera_slides_rot_z),
                      Mistake("the slides' transposed RotZ, also in the DH matrices", "you used the slides' "
                              "transposed RotZ ([[c, s], [−s, c]], kinelib.rot_z_slides) for the joint and "
                              "inside dh_matrix (the θ = −π/2 of camera_dummy and camera): use the active "
                              "rot_z, or kinelib.dh_matrix", camera_slides_rot_z_everywhere),
                      Mistake("head angle never applied", "the answer does not depend on the head angle: "
                              "the head joint turns its link frame by RotZ(head) after its DH matrix, before "
                              "the two fixed camera frames", camera_head_not_applied),
                      Mistake("degrees", _DEGREES, camera_degrees),
                      Mistake("stopped at the head frame", "the camera is two fixed frames further: "
                              "camera_dummy and camera (robots.md)", camera_head_frame_only),
                      Mistake("stopped at camera_dummy", "the camera is one more fixed frame after "
                              "camera_dummy: dh_matrix(15, −π/2, 0, 0)", camera_dummy_only),
                      Mistake("RotZ(q) before the DH matrix", _Q_FIRST, camera_q_first),
                      Mistake("fixed frames in reverse order", "camera_dummy comes first, then camera: "
                              "head_to_base @ dummy_to_head @ camera_to_dummy", camera_fixed_frames_reversed),
                      Mistake("camera_dummy's α sign", "camera_dummy's α is −π/2 (robots.md): "
                              "dh_matrix(0, −π/2, 7.5, −π/2)", camera_dummy_alpha_sign),
                      Mistake("camera offsets swapped", "the offsets are camera_dummy's r = 7.5 (along its "
                              "new x) and camera's d = 15 (along camera_dummy's z), not 15 and 7.5",
                              camera_offsets_swapped),
                      Mistake("head offset sign", "the head joint is 10 mm *behind* the base origin: its r "
                              "is −10 (and its d 35)", camera_head_r_sign)],
            off_limits=(_COZMO, "kinelib.ik.cozmo_head_look_at"),
        ),
        Graded(
            name="bounding_box", points=3,
            expected=expected_bounding_box,
            generate=_box_cases, public=_BOX_PUBLIC, compare=compare_allclose,
            mistakes=[Mistake("points not transformed", "each part's points are in its own frame: map "
                              "them into the base frame before taking the min and max",
                              bounding_box_untransformed),
                      Mistake("four-bar ignored", "points in lift_attach stay level: lift_attach turns "
                              "by −shoulder", bounding_box_no_four_bar),
                      Mistake("inverse transforms", "you mapped base coordinates into each frame; the "
                              "points need frame → base", bounding_box_inverse_transforms),
                      Mistake("cor the wrong way", "cor is 19 mm behind the base origin: a point in cor "
                              "goes into base by dh_matrix(0, 0, −19, 0), not by its inverse",
                              bounding_box_cor_wrong_way),
                      Mistake("the slides' transposed RotZ", _SLIDES, bounding_box_slides_rot_z),
                      Mistake("RotZ(q) before the DH matrix", _Q_FIRST, bounding_box_q_first),
                      Mistake("camera points moved as head points", "points in the camera frame need the "
                              "two fixed frames after the head: camera_in_base(head)",
                              bounding_box_camera_as_head),
                      Mistake("lift_attach points moved as shoulder points", "lift_attach is 66 mm along "
                              "the shoulder's x and turned by −shoulder: use lift_attach's own matrix",
                              bounding_box_lift_attach_as_shoulder),
                      Mistake("box transposed", "return a 2x3 array: the first row is the minimum corner "
                              "(xmin, ymin, zmin), the second the maximum corner", bounding_box_transposed)],
            off_limits=(_COZMO,),
        ),
    ],
)
