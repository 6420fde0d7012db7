"""ex04, forward kinematics for Cozmo: lift height <-> angle, the lift seen from the centre of
rotation, the camera's pose, a bounding box.

The contract (the exercise notebook ``solutions/04_cozmo_forward_kinematics.ipynb``):

- ``lift_angle(height)``: the SDK's ``asin((h − 45) / 66)``; ``ValueError`` outside 32 .. 92 mm;
- ``lift_height(angle)``: ``45 + 66 sin(angle)``;
- ``lift_attach_in_cor(shoulder)``: the 4x4 matrix taking lift_attach coordinates into the cor
  frame (lift_attach turns by −shoulder: the four-bar);
- ``camera_in_base(head)``: the 4x4 matrix taking camera coordinates into the base frame;
- ``bounding_box(parts, shoulder, head)``: ``[[xmin, ymin, zmin], [xmax, ymax, zmax]]`` in the base
  frame of points given per frame (base, cor, shoulder, lift_attach, head, camera).

References are kinelib's Cozmo model (cozmo-tools' frames) and the SDK formulas in
``kinelib.robots``; the model ``kinelib.robots.cozmo`` itself is off limits in this exercise (its
``transform`` would do the whole job), the building blocks (``dh_matrix``, ``rot_z``, ...) are not.

Every ``wrong`` below is a self-contained wrong version (numpy and math only) so that the tests
can paste it into a submission.
"""

from __future__ import annotations

import math

import numpy as np

from .base import Graded, Mistake, Raised, Spec, compare_allclose, compare_pose

SHOULDER_LIMITS = (math.asin(-13 / 66), math.asin(47 / 66))
HEAD_LIMITS = (math.radians(-25.0), math.radians(44.5))
FRAMES = ("base", "cor", "shoulder", "lift_attach", "head", "camera")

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
    out = [(float(h),) for h in rng.uniform(32, 92, n - 3)]
    # the top of the range is still inside (asin(47/66), the upper limit); then one below, one above
    return out + [(92.0,), (float(rng.uniform(10, 31)),), (float(rng.uniform(93, 120)),)]


def _lift_angles(rng, n=8):
    return [(float(q),) for q in rng.uniform(*SHOULDER_LIMITS, n)]


def _head_angles(rng, n=8):
    return [(float(q),) for q in rng.uniform(*HEAD_LIMITS, n)]


def _parts(rng):
    frames = list(rng.choice(FRAMES, size=int(rng.integers(2, 5)), replace=False))
    if "lift_attach" not in frames:
        frames[0] = "lift_attach"
    return {str(f): [[round(float(v), 3) for v in rng.uniform(-30, 30, 3)] for _ in range(int(rng.integers(1, 5)))]
            for f in frames}


def _box_cases(rng, n=8):
    return [(_parts(rng), float(rng.uniform(*SHOULDER_LIMITS)), float(rng.uniform(*HEAD_LIMITS)))
            for _ in range(n)]


# ----------------------------------------------------------------------------- known mistakes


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


def lift_angle_no_range_check(height):
    import math
    return math.asin(max(-1.0, min(1.0, (height - 45) / 66)))


def _no_error_when_out_of_range(args, expected, got):
    return isinstance(expected, Raised) and not got.error


def lift_height_degrees(angle):
    import math
    return 45 + 66 * math.sin(math.radians(angle))


def lift_height_cos(angle):
    import math
    return 45 + 66 * math.cos(angle)


def lift_height_no_pivot(angle):
    import math
    return 66 * math.sin(angle)


def _dh(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                     [0, sa, ca, d], [0, 0, 0, 1.0]])


def lift_attach_in_base(shoulder):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    return dh(21, 0, -39, np.pi / 2) @ dh(0, shoulder, 0, 0) @ dh(0, 0, 66, 0) @ dh(0, -shoulder, 0, 0)


def lift_attach_cor_wrong_way(shoulder):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    lift_to_base = dh(21, 0, -39, np.pi / 2) @ dh(0, shoulder, 0, 0) @ dh(0, 0, 66, 0) @ dh(0, -shoulder, 0, 0)
    return dh(0, 0, -19, 0) @ lift_to_base


def lift_attach_no_four_bar(shoulder):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    return dh(0, 0, 19, 0) @ dh(21, 0, -39, np.pi / 2) @ dh(0, shoulder, 0, 0) @ dh(0, 0, 66, 0)


def lift_attach_degrees(shoulder):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    q = np.radians(shoulder)
    return dh(0, 0, 19, 0) @ dh(21, 0, -39, np.pi / 2) @ dh(0, q, 0, 0) @ dh(0, 0, 66, 0) @ dh(0, -q, 0, 0)


def lift_attach_inverse(shoulder):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    T = dh(0, 0, 19, 0) @ dh(21, 0, -39, np.pi / 2) @ dh(0, shoulder, 0, 0) @ dh(0, 0, 66, 0) @ dh(0, -shoulder, 0, 0)
    return np.linalg.inv(T)


def camera_base_to_camera(head):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    T = dh(35, 0, -10, np.pi / 2) @ dh(0, head, 0, 0) @ dh(0, -np.pi / 2, 7.5, -np.pi / 2) @ dh(15, -np.pi / 2, 0, 0)
    return np.linalg.inv(T)


def camera_head_reversed(head):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    return dh(35, 0, -10, np.pi / 2) @ dh(0, -head, 0, 0) @ dh(0, -np.pi / 2, 7.5, -np.pi / 2) @ dh(15, -np.pi / 2, 0, 0)


def camera_head_not_applied(head):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    return dh(35, 0, -10, np.pi / 2) @ dh(0, -np.pi / 2, 7.5, -np.pi / 2) @ dh(15, -np.pi / 2, 0, 0)


def lift_attach_shoulder_not_applied(shoulder):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    return dh(0, 0, 19, 0) @ dh(21, 0, -39, np.pi / 2) @ dh(0, 0, 66, 0)


def camera_degrees(head):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    q = np.radians(head)
    return dh(35, 0, -10, np.pi / 2) @ dh(0, q, 0, 0) @ dh(0, -np.pi / 2, 7.5, -np.pi / 2) @ dh(15, -np.pi / 2, 0, 0)


def camera_head_frame_only(head):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    return dh(35, 0, -10, np.pi / 2) @ dh(0, head, 0, 0)


def bounding_box_untransformed(parts, shoulder, head):
    import numpy as np
    pts = np.vstack([np.asarray(p, dtype=float).reshape(-1, 3) for p in parts.values()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])


def bounding_box_no_four_bar(parts, shoulder, head):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    shoulder_T = dh(21, 0, -39, np.pi / 2) @ dh(0, shoulder, 0, 0)
    head_T = dh(35, 0, -10, np.pi / 2) @ dh(0, head, 0, 0)
    to_base = {"base": np.eye(4), "cor": dh(0, 0, -19, 0), "shoulder": shoulder_T,
               "lift_attach": shoulder_T @ dh(0, 0, 66, 0), "head": head_T,
               "camera": head_T @ dh(0, -np.pi / 2, 7.5, -np.pi / 2) @ dh(15, -np.pi / 2, 0, 0)}
    pts = []
    for frame, p in parts.items():
        P = np.asarray(p, dtype=float).reshape(-1, 3)
        T = to_base[frame]
        pts.append(P @ T[:3, :3].T + T[:3, 3])
    pts = np.vstack(pts)
    return np.array([pts.min(axis=0), pts.max(axis=0)])


def bounding_box_inverse_transforms(parts, shoulder, head):
    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    shoulder_T = dh(21, 0, -39, np.pi / 2) @ dh(0, shoulder, 0, 0)
    head_T = dh(35, 0, -10, np.pi / 2) @ dh(0, head, 0, 0)
    to_base = {"base": np.eye(4), "cor": dh(0, 0, -19, 0), "shoulder": shoulder_T,
               "lift_attach": shoulder_T @ dh(0, 0, 66, 0) @ dh(0, -shoulder, 0, 0), "head": head_T,
               "camera": head_T @ dh(0, -np.pi / 2, 7.5, -np.pi / 2) @ dh(15, -np.pi / 2, 0, 0)}
    pts = []
    for frame, p in parts.items():
        P = np.asarray(p, dtype=float).reshape(-1, 3)
        T = np.linalg.inv(to_base[frame])
        pts.append(P @ T[:3, :3].T + T[:3, 3])
    pts = np.vstack(pts)
    return np.array([pts.min(axis=0), pts.max(axis=0)])


# ----------------------------------------------------------------------------- the spec

_DEGREES = "you used degrees: the course's angles are radians (math.sin/math.asin work in radians)"
_COZMO = "kinelib.robots.cozmo"
_BOX_PUBLIC = [
    ({"base": [[0.0, 0.0, 0.0], [10.0, -5.0, 2.0]]}, 0.0, 0.0),
    ({"lift_attach": [[0.0, 0.0, 0.0], [5.0, 10.0, -20.0]], "camera": [[0.0, 0.0, 10.0]]}, 0.5, 0.3),
]

SPEC = Spec(
    exercise="ex04",
    title="Forward kinematics for Cozmo",
    version="2",
    functions=[
        Graded(
            name="lift_angle", points=1, reference="kinelib.robots.cozmo_lift_angle",
            expected=lambda h: (Raised("ValueError") if not 32 <= h <= 92 else math.asin((h - 45) / 66)),
            generate=_heights, public=[(32.0,), (60.0,), (100.0,)], compare=compare_allclose,
            mistakes=[Mistake("degrees", "you returned degrees: angles are radians", lift_angle_degrees),
                      Mistake("acos instead of asin", "the height is the pivot height plus 66·sin(q) "
                              "(q = 0 is horizontal): use asin, not acos", lift_angle_acos),
                      Mistake("pivot height forgotten", "subtract the pivot height first: "
                              "q = asin((h − 45) / 66)", lift_angle_no_pivot),
                      Mistake("no range check", "heights outside the lift's 32 .. 92 mm must raise "
                              "ValueError", lift_angle_no_range_check, detect=_no_error_when_out_of_range)],
            off_limits=("kinelib.robots.cozmo_lift_height", "kinelib.ik.cozmo_lift_for_height"),
        ),
        Graded(
            name="lift_height", points=1, reference="kinelib.robots.cozmo_lift_height",
            expected=lambda q: 45 + 66 * math.sin(q),
            generate=_lift_angles, public=[(0.0,), (0.5,)], compare=compare_allclose,
            mistakes=[Mistake("degrees", _DEGREES, lift_height_degrees),
                      Mistake("cos instead of sin", "the lift is horizontal at q = 0, so the height "
                              "grows with sin(q): h = 45 + 66·sin(q)", lift_height_cos),
                      Mistake("pivot height forgotten", "add the pivot height: h = 45 + 66·sin(q)",
                              lift_height_no_pivot)],
        ),
        Graded(
            name="lift_attach_in_cor", points=3, reference=_COZMO,
            expected=expected_lift_attach_in_cor,
            generate=_lift_angles, public=[(0.0,), (math.radians(30),)], compare=compare_pose,
            mistakes=[Mistake("base frame, not cor", "this is the pose in the base frame: the last step "
                              "goes down from base to cor (cor is 19 mm behind the base origin)",
                              lift_attach_in_base),
                      Mistake("cor the wrong way", "base to cor is the inverse of cor's matrix into base: "
                              "you applied cor→base instead of base→cor", lift_attach_cor_wrong_way),
                      Mistake("four-bar ignored", "lift_attach turns by −shoulder (the four-bar keeps the "
                              "lift level): add RotZ(−shoulder) after its DH matrix", lift_attach_no_four_bar),
                      Mistake("degrees", _DEGREES, lift_attach_degrees),
                      Mistake("cor into lift_attach", "this maps cor coordinates into lift_attach, the "
                              "inverse of what was asked", lift_attach_inverse),
                      Mistake("shoulder angle never applied", "the answer does not depend on the shoulder "
                              "angle: the shoulder joint turns its link frame by RotZ(shoulder) after its DH "
                              "matrix (and lift_attach by RotZ(−shoulder) after its own)",
                              lift_attach_shoulder_not_applied)],
            off_limits=("kinelib.ik.cozmo_approach",),
        ),
        Graded(
            name="camera_in_base", points=3, reference=_COZMO,
            expected=expected_camera_in_base,
            generate=_head_angles, public=[(0.0,), (0.3,)], compare=compare_pose,
            mistakes=[Mistake("base into camera", "this maps base coordinates into the camera frame, "
                              "the inverse of what was asked", camera_base_to_camera),
                      Mistake("head turns the wrong way", "the head joint turns its link frame by "
                              "RotZ(+head) after its DH matrix (a positive head angle looks up)",
                              camera_head_reversed),
                      Mistake("head angle never applied", "the answer does not depend on the head angle: "
                              "the head joint turns its link frame by RotZ(head) after its DH matrix, before "
                              "the two fixed camera frames", camera_head_not_applied),
                      Mistake("degrees", _DEGREES, camera_degrees),
                      Mistake("stopped at the head frame", "the camera is two fixed frames further: "
                              "camera_dummy and camera (robots.md)", camera_head_frame_only)],
            off_limits=("kinelib.ik.cozmo_head_look_at",),
        ),
        Graded(
            name="bounding_box", points=3, reference=_COZMO,
            expected=expected_bounding_box,
            generate=_box_cases, public=_BOX_PUBLIC, compare=compare_allclose,
            mistakes=[Mistake("points not transformed", "each part's points are in its own frame: map "
                              "them into the base frame before taking the min and max",
                              bounding_box_untransformed),
                      Mistake("four-bar ignored", "points in lift_attach stay level: lift_attach turns "
                              "by −shoulder", bounding_box_no_four_bar),
                      Mistake("inverse transforms", "you mapped base coordinates into each frame; the "
                              "points need frame → base", bounding_box_inverse_transforms)],
        ),
    ],
)
