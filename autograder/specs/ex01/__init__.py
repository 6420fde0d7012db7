"""ex01, homogeneous coordinates: translate, rotations, rotate_about, to_cartesian, invert_transform.

The contract (docs/exercises.md, docs/conventions.md): 4x4 numpy arrays (nested lists accepted), radians,
active right-handed rotations, ``rotate_about(p, θ) = Translate(p)·RotZ(θ)·Translate(−p)``,
``to_cartesian`` divides by w and raises ``ValueError`` at w == 0 (only there: a tiny non-zero w is a point),
``invert_transform`` is the rigid inverse.

The public cases, judges and hints are in ``public.py``; the hidden cases, the wrong versions and
the pictures in ``answers.py`` (see ``autograder/specs/README.md``).
"""

from __future__ import annotations

from ..base import Graded, Spec, compare_pose, join_mistakes
from . import answers, public

MISTAKES = join_mistakes(public.HINTS, answers.WRONG)

SPEC = Spec(
    exercise="ex01",
    title="Homogeneous coordinates",
    version="9",
    n_hidden=12,   # to_cartesian: 8 draws, two tiny non-zero w and a second direction
    functions=[
        Graded(name="translate", points=1, compare_with="kinelib.translate",
               generate=answers.offsets, public=public.PUBLIC["translate"], compare=compare_pose,
               mistakes=MISTAKES["translate"], off_limits=public.EQUIVALENTS),
        Graded(name="rot_x", points=1, compare_with="kinelib.rot_x",
               generate=answers.angles, public=public.PUBLIC["rot_x"], compare=compare_pose,
               mistakes=MISTAKES["rot_x"], off_limits=public.EQUIVALENTS),
        Graded(name="rot_y", points=1, compare_with="kinelib.rot_y",
               generate=answers.angles, public=public.PUBLIC["rot_y"], compare=compare_pose,
               mistakes=MISTAKES["rot_y"], off_limits=public.EQUIVALENTS),
        Graded(name="rot_z", points=1, compare_with="kinelib.rot_z",
               generate=answers.angles, public=public.PUBLIC["rot_z"], compare=compare_pose,
               mistakes=MISTAKES["rot_z"], off_limits=public.EQUIVALENTS),
        Graded(name="rotate_about", points=2, compare_with="kinelib.rotate_about",
               generate=answers.rotate_about_cases, public=public.PUBLIC["rotate_about"],
               compare=public.compare_rotate_about,
               mistakes=MISTAKES["rotate_about"], off_limits=public.EQUIVALENTS),
        Graded(name="to_cartesian", points=2, compare_with="kinelib.to_cartesian",
               generate=answers.homogeneous_cases, public=public.PUBLIC["to_cartesian"],
               compare=public.compare_cartesian, mistakes=MISTAKES["to_cartesian"],
               off_limits=public.EQUIVALENTS),
        Graded(name="invert_transform", points=2, compare_with="kinelib.invert_transform",
               generate=answers.pose_cases, public=public.PUBLIC["invert_transform"], compare=compare_pose,
               mistakes=MISTAKES["invert_transform"], off_limits=public.EQUIVALENTS,
               forbidden_calls=public.GENERAL_INVERSES),
    ],
    draw=answers.draw,
)
