"""ex04's answers: the expected values where kinelib's Cozmo model is the reference, the hidden
cases and the wrong versions (what only the grader knows).

The student edition ships another ``answers.py`` in its place, with the values of these on the
public cases recorded (``tools/release.py``).  The hidden cases cover every rule of the statement
(both ends of the height range, heights just outside it and far outside it, where ``np.arcsin``
gives NaN; the joints' limits; every frame of ``bounding_box``).  Every wrong version is a
module-level function, one slip from the answer, registered under its graded function and its
mistake's name (the hint is in ``public.py``); it is self-contained within this file (numpy and
math imported inside), and may call the helpers ``_frames`` (cozmo-tools' table with one slip,
as arguments) and ``_box``, so that the tests paste it into a submission (``base.wrong_source``).
"""

from __future__ import annotations

import math

import numpy as np

from ..base import Raised, WrongVersions
from .public import FRAMES, FOOTPRINT_CORNERS, HEAD_LIMITS, SHOULDER_LIMITS

WRONG = WrongVersions()

# ----------------------------------------------------------------------------- expected values (kinelib's model)


def expected_lift_angle(h):
    """The SDK's formula, ValueError outside 32 .. 92 mm (both ends included)."""
    return Raised("ValueError") if not 32 <= h <= 92 else math.asin((h - 45) / 66)


def expected_lift_height(q):
    """The SDK's formula, 45 + 66 sin(q)."""
    return 45 + 66 * math.sin(q)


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


# ----------------------------------------------------------------------------- the hidden cases


def heights(rng, n=8):
    """Inside, just below and above, far below (np.arcsin's NaN); the ends and far above are public."""
    inside = [(float(h),) for h in rng.uniform(33, 91, 5)]
    # the ends again, as the statement's ints (32, 92: both included), and a second height below the range
    # that math.asin accepts (an answer that checks only the upper end returns an angle there)
    return inside + [(float(rng.uniform(31.0, 31.9)),), (float(rng.uniform(92.1, 93.0)),),
                     (float(rng.uniform(-60, -25)),), (32,), (92,), (float(rng.uniform(0.0, 30.0)),)]


def shoulders(rng, n=8):
    """Within the shoulder's limits, both ends included (the grader asks for no other angle)."""
    return [(SHOULDER_LIMITS[0],), (SHOULDER_LIMITS[1],)] + [
        (float(q),) for q in rng.uniform(*SHOULDER_LIMITS, n - 2)]


def heads(rng, n=8):
    """Within the head's limits, both ends included."""
    return [(HEAD_LIMITS[0],), (HEAD_LIMITS[1],)] + [(float(q),) for q in rng.uniform(*HEAD_LIMITS, n - 2)]


def _points(rng, k):
    return [[round(float(v), 3) for v in rng.uniform(-30, 30, 3)] for _ in range(k)]


def box_cases(rng, n=8):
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
    for k in (2, 5):   # (N, 3) arrays, as the statement allows (no new draws: the same points)
        parts, shoulder, head = cases[k]
        cases[k] = ({f: np.array(p, dtype=float) for f, p in parts.items()}, shoulder, head)
    return cases


# ----------------------------------------------------------------------------- helpers of the wrong versions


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


# ----------------------------------------------------------------------------- the wrong versions


@WRONG("lift_angle", "degrees")
def lift_angle_degrees(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.degrees(math.asin((height - 45) / 66))


@WRONG("lift_angle", "acos instead of asin")
def lift_angle_acos(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.acos((height - 45) / 66)


@WRONG("lift_angle", "pivot height forgotten")
def lift_angle_no_pivot(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.asin(height / 66)


@WRONG("lift_angle", "pivot at 21 mm")
def lift_angle_pivot_21(height):
    import math
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.asin((height - 21) / 66)


@WRONG("lift_angle", "ends of the range excluded")
def lift_angle_ends_excluded(height):
    import math
    if not 32 < height < 92:
        raise ValueError("out of range")
    return math.asin((height - 45) / 66)


@WRONG("lift_angle", "no range check")
def lift_angle_no_range_check(height):
    import math
    return math.asin(max(-1.0, min(1.0, (height - 45) / 66)))


@WRONG("lift_angle", "NaN from arcsin")
def lift_angle_arcsin_nan(height):
    import numpy as np
    with np.errstate(invalid="ignore"):
        return float(np.arcsin((height - 45) / 66))


@WRONG("lift_angle", "None instead of ValueError")
def lift_angle_none(height):
    import math
    if not 32 <= height <= 92:
        return None
    return math.asin((height - 45) / 66)


@WRONG("lift_angle", "wrong exception type")
def lift_angle_assert(height):
    import math
    assert 32 <= height <= 92, "lift height out of range"
    return math.asin((height - 45) / 66)


@WRONG("lift_height", "45 and 66 swapped")
def lift_height_swapped(angle):
    import math
    return 66 + 45 * math.sin(angle)


@WRONG("lift_attach_in_cor", "shoulder's α sign")
def lift_attach_alpha_sign(shoulder):
    import math

    import numpy as np

    def dh(d, r, alpha):
        ca, sa = math.cos(alpha), math.sin(alpha)
        return np.array([[1, 0, 0, r], [0, ca, -sa, 0], [0, sa, ca, d], [0, 0, 0, 1.0]])

    def rz(t):
        c, s = math.cos(t), math.sin(t)
        return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])

    base_to_cor = dh(0.0, 19.0, 0.0)
    return base_to_cor @ dh(21.0, -39.0, -math.pi / 2) @ rz(shoulder) @ dh(0.0, 66.0, 0.0) @ rz(-shoulder)


@WRONG("camera_in_base", "camera in the head frame")
def camera_in_head(head):
    import numpy as np
    F = _frames(0.0, 0.0)
    return np.linalg.inv(F["head"]) @ F["camera"]


@WRONG("camera_in_base", "RotZ(head) after the fixed frames")
def camera_head_last(head):
    import math

    import numpy as np
    F = _frames(0.0, 0.0)
    c, s = math.cos(head), math.sin(head)
    return F["camera"] @ np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


@WRONG("bounding_box", "corners swapped")
def bounding_box_corners_swapped(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head))[::-1]


@WRONG("bounding_box", "cor points not moved")
def bounding_box_cor_unmoved(parts, shoulder, head):
    import numpy as np
    F = _frames(shoulder, head)
    F["cor"] = np.eye(4)
    return _box(parts, F)


@WRONG("bounding_box", "lift_attach points left in cor")
def bounding_box_lift_in_cor(parts, shoulder, head):
    import numpy as np
    F = _frames(shoulder, head)
    F["lift_attach"] = np.linalg.inv(F["cor"]) @ F["lift_attach"]
    return _box(parts, F)


@WRONG("bounding_box", "head points moved as camera points")
def bounding_box_head_as_camera(parts, shoulder, head):
    F = _frames(shoulder, head)
    F["head"] = F["camera"]
    return _box(parts, F)


@WRONG("bounding_box", "only the last part counted")
def bounding_box_last_part(parts, shoulder, head):
    last = list(parts)[-1]
    return _box({last: parts[last]}, _frames(shoulder, head))


@WRONG("bounding_box", "list of triples not accepted")
def bounding_box_arrays_only(parts, shoulder, head):
    for p in parts.values():
        p.shape            # a list of triples has no shape: AttributeError
    return _box(parts, _frames(shoulder, head))


@WRONG("lift_height", "degrees")
def lift_height_degrees(angle):
    import math
    return 45 + 66 * math.sin(math.radians(angle))


@WRONG("lift_height", "cos instead of sin")
def lift_height_cos(angle):
    import math
    return 45 + 66 * math.cos(angle)


@WRONG("lift_height", "pivot height forgotten")
def lift_height_no_pivot(angle):
    import math
    return 66 * math.sin(angle)


@WRONG("lift_height", "pivot at 21 mm")
def lift_height_pivot_21(angle):
    import math
    return 21 + 66 * math.sin(angle)


@WRONG("lift_attach_in_cor", "base frame, not cor")
def lift_attach_in_base(shoulder):
    return _frames(shoulder, 0.0)["lift_attach"]


@WRONG("lift_attach_in_cor", "cor the wrong way")
def lift_attach_cor_wrong_way(shoulder):
    F = _frames(shoulder, 0.0)
    return F["cor"] @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "four-bar ignored")
def lift_attach_no_four_bar(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, four_bar=0.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "four-bar the wrong way")
def lift_attach_four_bar_sign(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, four_bar=1.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "the slides' transposed RotZ")
def lift_attach_slides_rot_z(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, joint_sign=-1.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "RotZ(q) before the DH matrix")
def lift_attach_q_first(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, q_first=True)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "product in reverse order")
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


@WRONG("lift_attach_in_cor", "shoulder at 45 mm")
def lift_attach_pivot_45(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, shoulder_d=45.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "cor at −19.7 mm")
def lift_attach_cor_19_7(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0, cor_r=-19.7)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "degrees")
def lift_attach_degrees(shoulder):
    import numpy as np
    F = _frames(np.radians(shoulder), 0.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("lift_attach_in_cor", "cor into lift_attach")
def lift_attach_inverse(shoulder):
    import numpy as np
    F = _frames(shoulder, 0.0)
    return np.linalg.inv(np.linalg.inv(F["cor"]) @ F["lift_attach"])


@WRONG("lift_attach_in_cor", "shoulder angle never applied")
def lift_attach_shoulder_not_applied(shoulder):
    import numpy as np
    F = _frames(0.0, 0.0)
    return np.linalg.inv(F["cor"]) @ F["lift_attach"]


@WRONG("camera_in_base", "base into camera")
def camera_base_to_camera(head):
    import numpy as np
    return np.linalg.inv(_frames(0.0, head)["camera"])


@WRONG("camera_in_base", "the slides' transposed RotZ")
def camera_slides_rot_z(head):
    return _frames(0.0, head, joint_sign=-1.0)["camera"]


@WRONG("camera_in_base", "the slides' transposed RotZ, also in the DH matrices")
def camera_slides_rot_z_everywhere(head):
    return _frames(0.0, head, joint_sign=-1.0, slides_dh=True)["camera"]


@WRONG("camera_in_base", "head angle never applied")
def camera_head_not_applied(head):
    return _frames(0.0, 0.0)["camera"]


@WRONG("camera_in_base", "degrees")
def camera_degrees(head):
    import numpy as np
    return _frames(0.0, np.radians(head))["camera"]


@WRONG("camera_in_base", "stopped at the head frame")
def camera_head_frame_only(head):
    return _frames(0.0, head)["head"]


@WRONG("camera_in_base", "stopped at camera_dummy")
def camera_dummy_only(head):
    return _frames(0.0, head)["camera_dummy"]


@WRONG("camera_in_base", "RotZ(q) before the DH matrix")
def camera_q_first(head):
    return _frames(0.0, head, q_first=True)["camera"]


@WRONG("camera_in_base", "fixed frames in reverse order")
def camera_fixed_frames_reversed(head):
    import math

    import numpy as np

    def dh(d, theta, r, alpha):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                         [0, sa, ca, d], [0, 0, 0, 1.0]])
    head_T = _frames(0.0, head)["head"]
    return head_T @ dh(15.0, -math.pi / 2, 0.0, 0.0) @ dh(0.0, -math.pi / 2, 7.5, -math.pi / 2)


@WRONG("camera_in_base", "camera_dummy's α sign")
def camera_dummy_alpha_sign(head):
    import math
    return _frames(0.0, head, dummy=(0.0, -math.pi / 2, 7.5, math.pi / 2))["camera"]


@WRONG("camera_in_base", "camera offsets swapped")
def camera_offsets_swapped(head):
    import math
    return _frames(0.0, head, dummy=(0.0, -math.pi / 2, 15.0, -math.pi / 2),
                   camera=(7.5, -math.pi / 2, 0.0, 0.0))["camera"]


@WRONG("camera_in_base", "head offset sign")
def camera_head_r_sign(head):
    return _frames(0.0, head, head_r=10.0)["camera"]


@WRONG("bounding_box", "points not transformed")
def bounding_box_untransformed(parts, shoulder, head):
    import numpy as np
    pts = np.vstack([np.asarray(p, dtype=float).reshape(-1, 3) for p in parts.values()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])


@WRONG("bounding_box", "four-bar ignored")
def bounding_box_no_four_bar(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, four_bar=0.0))


@WRONG("bounding_box", "inverse transforms")
def bounding_box_inverse_transforms(parts, shoulder, head):
    import numpy as np
    return _box(parts, {k: np.linalg.inv(T) for k, T in _frames(shoulder, head).items()})


@WRONG("bounding_box", "cor the wrong way")
def bounding_box_cor_wrong_way(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, cor_r=19.0))


@WRONG("bounding_box", "the slides' transposed RotZ")
def bounding_box_slides_rot_z(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, joint_sign=-1.0))


@WRONG("bounding_box", "RotZ(q) before the DH matrix")
def bounding_box_q_first(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head, q_first=True))


@WRONG("bounding_box", "camera points moved as head points")
def bounding_box_camera_as_head(parts, shoulder, head):
    F = _frames(shoulder, head)
    F["camera"] = F["head"]
    return _box(parts, F)


@WRONG("bounding_box", "lift_attach points moved as shoulder points")
def bounding_box_lift_attach_as_shoulder(parts, shoulder, head):
    F = _frames(shoulder, head)
    F["lift_attach"] = F["shoulder"]
    return _box(parts, F)


@WRONG("bounding_box", "box transposed")
def bounding_box_transposed(parts, shoulder, head):
    return _box(parts, _frames(shoulder, head)).T
