"""ex10, six-joint arms: a twist's exponential, screw axes, forward kinematics as a product of exponentials
(space and body forms, on the Puma 560 and the UR5 as lecture 10 builds them from their DH tables), the
wrist centre and the Puma's four arm solutions (Pieper's decoupling).

The contract (the statement in ``solutions/10_six_joint_arms.ipynb``; lecture 10): radians, mm; twists are
(ω, v), Lynch & Park's order (not the geometric Jacobian's [v; ω] of lecture 7).

- ``twist_exp(S, theta)``: the 4x4 e^[S]θ for a screw S = (ω, v) with |ω| = 1, or ω = 0 (a pure translation);
- ``screw_axis_revolute(omega, q)``: (ω̂, −ω̂ × q) for an axis ``omega`` of any length through ``q``;
- ``poe_fk_space(M, screws, thetas)``: e^[S1]θ1 ··· e^[Sn]θn M (screws one per row, in the base frame);
- ``poe_fk_body(M, screws, thetas)``: M e^[B1]θ1 ··· e^[Bn]θn (screws in the tool frame);
- ``wrist_centre(T, d6)``: p − d6·z of a flange pose T;
- ``puma_arm_solutions(pc)``: every (θ1, θ2, θ3) of the Puma 560 (kinelib's table) putting its wrist centre
  at ``pc``, 4 in general, in any order, ``[]`` out of reach.

The references are kinelib's (the grader trusts it): ``kinelib.screws.matrix_exp6``, ``twist_from_axis``,
``fk_space`` and ``fk_body`` themselves; the wrist centre is step 1 of ``kinelib.ik.puma560`` written out; the
arm's solutions are the distinct first three angles of ``kinelib.ik.puma560``'s eight.  The arm's answers are
judged by what they do (kinelib's DH forward kinematics of each reaches the wrist centre, none twice, all of
them), as ex05 judges IK answers.  ``tests/exercises/test_ex10_spec.py`` checks the references against
hand-worked values.

Every mistake the issue names has a wrong version and a hint: space vs body form, v = +ω × q, a missing branch
(shoulder or elbow), degrees, the wrist centre with +d6, ω not normalised, the division by θ at θ = 0.  Each
stated rule has a public case and at least two hidden ones.

The public cases, judges and hints are in ``public.py``; the hidden cases, the expected values and the wrong
versions in ``answers.py`` (see ``autograder/specs/README.md``).
"""

from __future__ import annotations

from ..base import Graded, Spec, join_mistakes
from . import answers, public

MISTAKES = join_mistakes(public.HINTS, answers.WRONG)

#: kinelib's screws and closed-form IK (lecture 10): each computes what a graded function computes.
_SCREWS = ("kinelib.screws.matrix_exp6", "kinelib.screws.twist_from_axis", "kinelib.screws.fk_space",
           "kinelib.screws.fk_body", "kinelib.screws.body_from_space", "kinelib.screws.space_from_body",
           "kinelib.screws.screws_from_dh", "kinelib.screws.screws_from_tree", "kinelib.screws.adjoint",
           "kinelib.screws.se3_hat")
_IK = ("kinelib.ik.puma560", "kinelib.ik.sixr_tree", "kinelib.ik.ur5", "kinelib.ik.two_link")

SPEC = Spec(
    exercise="ex10",
    title="Six-joint arms",
    version="1",
    n_hidden=10,
    functions=[
        Graded(name="twist_exp", points=3, compare_with="kinelib.screws.matrix_exp6",
               generate=answers.twist_exp_cases, public=public.PUBLIC["twist_exp"], compare=public.compare_exp,
               mistakes=MISTAKES["twist_exp"], off_limits=_SCREWS),
        Graded(name="screw_axis_revolute", points=2, compare_with="kinelib.screws.twist_from_axis",
               generate=answers.screw_axis_cases, public=public.PUBLIC["screw_axis_revolute"],
               compare=public.compare_twist, mistakes=MISTAKES["screw_axis_revolute"], off_limits=_SCREWS),
        Graded(name="poe_fk_space", points=3, compare_with="kinelib.screws.fk_space",
               generate=answers.poe_cases, public=public.PUBLIC["poe_fk_space"], compare=public.compare_fk,
               mistakes=MISTAKES["poe_fk_space"], off_limits=_SCREWS + _IK),
        Graded(name="poe_fk_body", points=2, compare_with="kinelib.screws.fk_body",
               generate=answers.poe_body_cases, public=public.PUBLIC["poe_fk_body"], compare=public.compare_fk,
               mistakes=MISTAKES["poe_fk_body"], off_limits=_SCREWS + _IK),
        Graded(name="wrist_centre", points=2, expected=answers.expected_wrist_centre,
               generate=answers.wrist_cases, public=public.PUBLIC["wrist_centre"], compare=public.compare_point,
               mistakes=MISTAKES["wrist_centre"], off_limits=_IK),
        Graded(name="puma_arm_solutions", points=4, expected=answers.expected_arm,
               generate=answers.arm_cases, public=public.PUBLIC["puma_arm_solutions"], compare=public.judge_arm,
               same=public.same_solution_set, expected_text=public.text_arm,
               mistakes=MISTAKES["puma_arm_solutions"], off_limits=_SCREWS + _IK),
    ],
)
