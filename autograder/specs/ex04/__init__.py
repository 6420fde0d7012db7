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
...) are not.  No two cases of a function expect the same value (but lift_angle's ends, public and
hidden, since "both ends included" needs hidden cases too), so an answer that ignores its input passes
at most one case, or two at the ends, and ``scoring.ignores_input`` gives it no credit either way.

The limits, public cases, detectors and hints are in ``public.py``; the expected values, the hidden
cases and the wrong versions in ``answers.py`` (see ``autograder/specs/README.md``).
"""

from __future__ import annotations

from ..base import Graded, Spec, compare_allclose, compare_pose, join_mistakes
from . import answers, public

MISTAKES = join_mistakes(public.HINTS, answers.WRONG)

SPEC = Spec(
    exercise="ex04",
    title="Forward kinematics for Cozmo",
    version="4",
    n_hidden=11,   # lift_angle: 8 draws, the two ends as ints and a second height below the range
    functions=[
        Graded(name="lift_angle", points=1, compare_with="kinelib.robots.cozmo_lift_angle",
               expected=answers.expected_lift_angle, generate=answers.heights, public=public.PUBLIC["lift_angle"],
               compare=compare_allclose, mistakes=MISTAKES["lift_angle"],
               off_limits=("kinelib.robots.cozmo_lift_height", "kinelib.ik.cozmo_lift_for_height")),
        Graded(name="lift_height", points=1, compare_with="kinelib.robots.cozmo_lift_height",
               expected=answers.expected_lift_height, generate=answers.shoulders,
               public=public.PUBLIC["lift_height"], compare=compare_allclose, mistakes=MISTAKES["lift_height"]),
        Graded(name="lift_attach_in_cor", points=3,
               expected=answers.expected_lift_attach_in_cor, generate=answers.shoulders,
               public=public.PUBLIC["lift_attach_in_cor"], compare=compare_pose,
               mistakes=MISTAKES["lift_attach_in_cor"],
               off_limits=("kinelib.robots.cozmo", "kinelib.ik.cozmo_approach")),
        Graded(name="camera_in_base", points=3,
               expected=answers.expected_camera_in_base, generate=answers.heads,
               public=public.PUBLIC["camera_in_base"], compare=compare_pose, mistakes=MISTAKES["camera_in_base"],
               off_limits=("kinelib.robots.cozmo", "kinelib.ik.cozmo_head_look_at")),
        Graded(name="bounding_box", points=3,
               expected=answers.expected_bounding_box, generate=answers.box_cases,
               public=public.PUBLIC["bounding_box"], compare=public.compare_box, mistakes=MISTAKES["bounding_box"],
               off_limits=("kinelib.robots.cozmo",)),
    ],
)
