"""ex04's public part: the joints' limits, the public cases, the detectors and the hints (what a
student may read).

It ships in the student edition as it is.  The public cases alone already expose each known
mistake (the self-check names them; ``tests/exercises/test_ex04_fairness.py``).  The wrong
versions the hints describe are in ``answers.py``, bound to them by name (``base.join_mistakes``).
"""

from __future__ import annotations

import math

import numpy as np

from ..base import ATOL, Raised, compare_allclose, returns_instead_of_raising

# reference/robots.md, "Cozmo": the shoulder's limits are the SDK's lift heights 32 .. 92 mm.
SHOULDER_LIMITS = (math.asin(-13 / 66), math.asin(47 / 66))
HEAD_LIMITS = (math.radians(-25.0), math.radians(44.5))
FRAMES = ("base", "cor", "shoulder", "lift_attach", "head", "camera")
# cozmo-tools cozmo_kin.py: the cor frame's collision model Rectangle(point(), dimensions=(95, 60))
# (reference/robots.md, "Collision model"), its corners on the floor.
FOOTPRINT_CORNERS = [[x, y, 0.0] for x in (-47.5, 47.5) for y in (-30.0, 30.0)]

# ----------------------------------------------------------------------------- the public cases

HEIGHTS_PUBLIC = [(32.0,), (60.0,), (92.0,), (100.0,), (20.0,), (150.0,)]
BOX_PUBLIC = [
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
    # the statement allows (N, 3) arrays too: the head and the footprint as arrays
    ({"head": np.array([[22.0, 20.0, -20.0], [-12.0, -20.0, 20.0]]), "cor": np.array(FOOTPRINT_CORNERS)}, 0.1, 0.7),
]

PUBLIC = {
    "lift_angle": HEIGHTS_PUBLIC,
    "lift_height": [(0.0,), (0.5,), (-0.1,)],
    "lift_attach_in_cor": [(0.0,), (math.radians(30),), (-0.15,)],
    "camera_in_base": [(0.0,), (0.3,), (-0.4,)],
    "bounding_box": BOX_PUBLIC,
}

# ----------------------------------------------------------------------------- judges


def compare_box(args, expected, got):
    """The box's corners within 1e-6·(1 + the box's largest |coordinate|) mm, as a pose's translation is judged.

    A coordinate near 0 is the sum of products of ~70 mm lengths with cosines: float32 rounds it by a few
    1e-6 mm, so a tolerance without the scale would take points from an honest float32 answer.
    """
    try:
        scale = float(np.max(np.abs(np.asarray(expected, dtype=float))))
    except (TypeError, ValueError):
        scale = 0.0
    return compare_allclose(args, expected, got, atol=ATOL * (1.0 + scale))


# ----------------------------------------------------------------------------- detectors


def _none_instead_of_error(args, expected, got):
    """``detect``: None returned where the statement says ValueError."""
    return isinstance(expected, Raised) and got.is_none


def _number_or_nan_instead_of_error(args, expected, got):
    """``detect``: numbers (NaN among them, np.arcsin's beyond |h − 45| > 66) where the statement says ValueError."""
    return isinstance(expected, Raised) and not got.error and got.array is not None


def _other_exception(args, expected, got):
    """``detect``: an exception other than the ValueError the statement asks for (an assert's AssertionError)."""
    return isinstance(expected, Raised) and bool(got.error) and expected.name not in got.error


def _value_instead_of_error(args, expected, got):
    """A finite number where the statement says ValueError (no range check, or a clamp)."""
    return (isinstance(expected, Raised) and not got.error and got.array is not None
            and bool(np.all(np.isfinite(got.array))))


# ----------------------------------------------------------------------------- the hints, in the order they are tried

_DEGREES = "you used degrees: the course's angles are radians (math.sin/math.asin work in radians)"
_SLIDES = ("you used the slides' transposed RotZ ([[c, s], [−s, c]], kinelib.rot_z_slides) for the joint "
           "rotation: it turns by −q. The course's rotations are active: rot_z(q) = [[c, −s], [s, c]]")
_Q_FIRST = ("RotZ(q) comes after the joint's DH matrix: the joint is placed by dh_matrix(d, θ, r, α) in its "
            "parent's frame, then turns its own link frame, link_to_parent = dh_matrix(...) @ rot_z(q)")

HINTS = {
    "lift_angle": [
        ("degrees", "you returned degrees: angles are radians (math.asin already "
         "gives radians; leave out math.degrees)"),
        ("acos instead of asin", "the height is the pivot height plus 66·sin(q) "
         "(q = 0 is horizontal): use asin, not acos"),
        ("pivot height forgotten", "subtract the pivot height first: "
         "q = asin((h − 45) / 66)"),
        ("pivot at 21 mm", "the SDK's formula uses its pivot height, 45 mm: "
         "q = asin((h − 45) / 66). 21 mm is the z of cozmo-tools' shoulder frame, "
         "another number (robots.md: the sources differ by 24 mm)"),
        ("ends of the range excluded", "32 and 92 mm are inside the range (they are the "
         "shoulder's limits): test 32 <= h <= 92, not 32 < h < 92"),
        ("no range check", "heights outside 32 .. 92 mm must raise ValueError (not a "
         "clamped angle): check the range before the asin; math.asin raises by itself "
         "only beyond |h − 45| > 66", _value_instead_of_error),
        ("None instead of ValueError", "outside 32 .. 92 mm raise ValueError, do not return None: None is "
         "not an angle, and the caller's arithmetic fails far from the cause", _none_instead_of_error),
        ("NaN from arcsin", "np.arcsin returned NaN (it does when |h − 45| > 66): check "
         "the range 32 .. 92 mm before the asin and raise ValueError outside it", _number_or_nan_instead_of_error),
        ("wrong exception type", "outside 32 .. 92 mm raise ValueError (`raise ValueError(...)`), not the "
         "AssertionError of an assert (asserts are also switched off by python -O)", _other_exception),
    ],
    "lift_height": [
        ("degrees", _DEGREES),
        ("cos instead of sin", "the lift is horizontal at q = 0, so the height "
         "grows with sin(q): h = 45 + 66·sin(q)"),
        ("pivot height forgotten", "add the pivot height: h = 45 + 66·sin(q)"),
        ("45 and 66 swapped", "45 mm is the pivot height and 66 mm the arm's length: h = 45 + 66·sin(q)"),
        ("pivot at 21 mm", "the SDK's heights are measured with its pivot height, "
         "45 mm: h = 45 + 66·sin(q). 21 mm is the z of cozmo-tools' shoulder frame, "
         "another number (robots.md: the sources differ by 24 mm)"),
    ],
    "lift_attach_in_cor": [
        ("base frame, not cor", "this is the pose in the base frame: the last step "
         "goes down from base to cor (cor is 19 mm behind the base origin)"),
        ("cor the wrong way", "base to cor is the inverse of cor's matrix into base: "
         "you applied cor→base instead of base→cor"),
        ("four-bar ignored", "lift_attach turns by −shoulder (the four-bar keeps the "
         "lift level): add RotZ(−shoulder) after its DH matrix"),
        ("four-bar the wrong way", "the four-bar turns lift_attach by −shoulder, not "
         "+shoulder, so that the lift stays level: its rotation undoes the shoulder's"),
        ("the slides' transposed RotZ", _SLIDES),
        ("RotZ(q) before the DH matrix", _Q_FIRST),
        ("product in reverse order", "the matrices multiply from the target frame "
         "outwards: cor←base←shoulder←lift_attach is base_to_cor @ shoulder_to_base @ "
         "lift_attach_to_shoulder (you multiplied them the other way round)"),
        ("shoulder at 45 mm", "the shoulder frame is 21 mm above the floor (cozmo-tools' "
         "d = 21); 45 mm is the SDK's pivot height, used only in the height formula of "
         "Part 1"),
        ("cor at −19.7 mm", "the cor frame is at r = −19.0 (cozmo-tools' table); −19.7 "
         "is the motion model's centre-of-rotation offset"),
        ("degrees", _DEGREES),
        ("cor into lift_attach", "this maps cor coordinates into lift_attach, the "
         "inverse of what was asked"),
        ("shoulder angle never applied", "the answer does not depend on the shoulder "
         "angle: the shoulder joint turns its link frame by RotZ(shoulder) after its DH "
         "matrix (and lift_attach by RotZ(−shoulder) after its own)"),
        ("shoulder's α sign", "the shoulder's α is +π/2 (the table): dh_matrix(21, 0, −39, π/2); with −π/2 "
         "the lift swings down when the shoulder turns up"),
    ],
    "camera_in_base": [
        ("base into camera", "this maps base coordinates into the camera frame, "
         "the inverse of what was asked"),
        ("the slides' transposed RotZ", _SLIDES + " (a positive head angle looks up)"),
        ("the slides' transposed RotZ, also in the DH matrices", "you used the slides' "
         "transposed RotZ ([[c, s], [−s, c]], kinelib.rot_z_slides) for the joint and "
         "inside dh_matrix (the θ = −π/2 of camera_dummy and camera): use the active "
         "rot_z, or kinelib.dh_matrix"),
        ("head angle never applied", "the answer does not depend on the head angle: "
         "the head joint turns its link frame by RotZ(head) after its DH matrix, before "
         "the two fixed camera frames"),
        ("degrees", _DEGREES),
        ("stopped at the head frame", "the camera is two fixed frames further: "
         "camera_dummy and camera (robots.md)"),
        ("stopped at camera_dummy", "the camera is one more fixed frame after "
         "camera_dummy: dh_matrix(15, −π/2, 0, 0)"),
        ("RotZ(q) before the DH matrix", _Q_FIRST),
        ("fixed frames in reverse order", "camera_dummy comes first, then camera: "
         "head_to_base @ dummy_to_head @ camera_to_dummy"),
        ("camera_dummy's α sign", "camera_dummy's α is −π/2 (robots.md): "
         "dh_matrix(0, −π/2, 7.5, −π/2)"),
        ("camera offsets swapped", "the offsets are camera_dummy's r = 7.5 (along its "
         "new x) and camera's d = 15 (along camera_dummy's z), not 15 and 7.5"),
        ("head offset sign", "the head joint is 10 mm *behind* the base origin: its r "
         "is −10 (and its d 35)"),
        ("camera in the head frame", "this is the camera in the head frame: the chain starts at base, with "
         "head_to_base = dh_matrix(35, 0, −10, π/2) @ rot_z(head) on the left of the two fixed frames"),
        ("RotZ(head) after the fixed frames", "the head joint turns the head's link frame: rot_z(head) comes "
         "right after the head's dh_matrix, before camera_dummy's and camera's matrices, not at the end"),
    ],
    "bounding_box": [
        ("points not transformed", "each part's points are in its own frame: map "
         "them into the base frame before taking the min and max"),
        ("four-bar ignored", "points in lift_attach stay level: lift_attach turns "
         "by −shoulder"),
        ("inverse transforms", "you mapped base coordinates into each frame; the "
         "points need frame → base"),
        ("cor the wrong way", "cor is 19 mm behind the base origin: a point in cor "
         "goes into base by dh_matrix(0, 0, −19, 0), not by its inverse"),
        ("the slides' transposed RotZ", _SLIDES),
        ("RotZ(q) before the DH matrix", _Q_FIRST),
        ("camera points moved as head points", "points in the camera frame need the "
         "two fixed frames after the head: camera_in_base(head)"),
        ("lift_attach points moved as shoulder points", "lift_attach is 66 mm along "
         "the shoulder's x and turned by −shoulder: use lift_attach's own matrix"),
        ("box transposed", "return a 2x3 array: the first row is the minimum corner "
         "(xmin, ymin, zmin), the second the maximum corner"),
        ("corners swapped", "the minimum corner comes first: [[xmin, ymin, zmin], [xmax, ymax, zmax]]"),
        ("cor points not moved", "points in cor are not base points: cor is 19 mm behind the base origin, "
         "move them by dh_matrix(0, 0, −19, 0)"),
        ("lift_attach points left in cor", "lift_attach_in_cor maps lift_attach into cor, not into base: "
         "multiply by cor's matrix into base, dh_matrix(0, 0, −19, 0), on its left"),
        ("head points moved as camera points", "points in the head frame need only the head's matrix, "
         "dh_matrix(35, 0, −10, π/2) @ rot_z(head), not camera_in_base(head)"),
        ("only the last part counted", "the box must hold every part's points: collect the moved points of all "
         "the parts (np.vstack) before the min and max; yours holds only the last part's"),
        ("list of triples not accepted", "a part's points may be a list of (x, y, z) triples: make them an "
         "array first, np.asarray(points, dtype=float).reshape(-1, 3)"),
    ],
}
