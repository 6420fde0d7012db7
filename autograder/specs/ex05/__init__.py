"""ex05, inverse kinematics of planar arms.

The contract (the statement in ``solutions/05_planar_inverse_kinematics.ipynb``; the names are
fixed for the course): ``fk_2link`` gives the tip (x, y); ``ik_1link`` is atan2(y, x), also off
the circle (any angle at the base); ``ik_2link`` returns every (θ0, θ1), elbow down
(s2 = +√(1−c2²)) first, both entries on the boundary (c2 rounded past ±1 by less than about
1e-12 is clipped; the base is on the boundary when L1 = L2), ``[]`` (not None) when out of reach;
``ik_2link_closest`` returns one (θ0, θ1) putting the tip as close as possible (too far, in the
hole with L1 > L2 or L2 > L1, at the base); ``ik_3link`` returns every (θ0, θ1, θ2) with
θ0+θ1+θ2 = φ reaching (x, y), by the same rules for the wrist.

IK answers are judged by what they do: the forward kinematics of each answer must reach the
target, the set of branches must be complete and in order.  No particular angle is required
where several are right, and the feedback's "expected:" line says so (``text_branches``,
``text_closest``).  Each stated rule has a public case, at least two hidden ones and a known mistake.

The public cases, judges and hints are in ``public.py``; the expected values, the hidden cases, the
wrong versions and the pictures in ``answers.py`` (see ``autograder/specs/README.md``).
"""

from __future__ import annotations

from ..base import Graded, Spec, compare_allclose, join_mistakes, same_angles
from . import answers, public

MISTAKES = join_mistakes(public.HINTS, answers.WRONG)

SPEC = Spec(
    exercise="ex05",
    title="Inverse kinematics of planar arms",
    version="6",
    n_hidden=16,
    functions=[
        Graded(name="fk_2link", points=2, compare_with="kinelib.ik.planar_fk",
               expected=answers.expected_fk_2link, generate=answers.fk_cases, public=public.PUBLIC["fk_2link"],
               compare=compare_allclose, mistakes=MISTAKES["fk_2link"]),
        Graded(name="ik_1link", points=2, compare_with="kinelib.ik.one_link",
               expected=answers.expected_ik_1link, generate=answers.one_link_cases, public=public.PUBLIC["ik_1link"],
               compare=public.judge_one_link, same=public.same_one_link, expected_text=public.text_one_link,
               mistakes=MISTAKES["ik_1link"]),
        Graded(name="ik_2link", points=4, compare_with="kinelib.ik.two_link",
               expected=answers.expected_ik_2link, generate=answers.two_link_cases, public=public.PUBLIC["ik_2link"],
               compare=public.judge_two_link, same=same_angles, expected_text=public.text_branches,
               mistakes=MISTAKES["ik_2link"]),
        Graded(name="ik_2link_closest", points=3, compare_with="kinelib.ik.two_link_closest",
               expected=answers.expected_ik_2link_closest, generate=answers.closest_cases,
               public=public.PUBLIC["ik_2link_closest"], compare=public.judge_closest, same=same_angles,
               expected_text=public.text_closest, mistakes=MISTAKES["ik_2link_closest"]),
        Graded(name="ik_3link", points=4, compare_with="kinelib.ik.three_link",
               expected=answers.expected_ik_3link, generate=answers.three_link_cases, public=public.PUBLIC["ik_3link"],
               compare=public.judge_three_link, same=same_angles, expected_text=public.text_branches,
               mistakes=MISTAKES["ik_3link"], off_limits=("kinelib.ik.two_link",)),
    ],
    draw=answers.draw,
)
