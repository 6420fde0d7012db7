"""ex07, velocity kinematics: the 2-link Jacobian (symbolic and in numbers), the geometric Jacobian of any
chain of revolute and prismatic joints, the tool-frame Jacobian, singularity, manipulability, statics.

The contract (the statement in ``solutions/07_velocity_kinematics.ipynb``; lecture 7): radians; twists are
[v; ω], linear rows first (RTB's ``jacob0``, kinelib's ``velocity.jacobian_base``); a wrench is [f; m].

- ``jacobian_2link_sym(theta0, theta1, L1, L2)``: the 2x2 sympy Matrix ∂(x, y)/∂(θ0, θ1) of the 2-link tip,
  called with sympy symbols and graded as ex02's symbolic answers (numbers at points, never ``eval``);
- ``jacobian_2link(theta0, theta1, L1, L2)``: the same 2x2 in numbers;
- ``geometric_jacobian(joint_types, axes, origins, p)``: 6xn, column i [zᵢ × (p − oᵢ); zᵢ] for 'R', [zᵢ; 0]
  for 'P' (every vector in the base frame);
- ``tool_jacobian(J, R)``: blockdiag(Rᵀ, Rᵀ)·J, the twist of the same point in the tool frame (``jacobe``);
- ``is_singular(J, tol)``: True when the smallest of J's min(m, n) singular values is at most ``tol``
  (rank below min(m, n));
- ``manipulability(J)``: Yoshikawa's μ = sqrt(det(J Jᵀ)), 0 where J has more rows than columns;
- ``joint_torques(J, F)``: τ = Jᵀ F.

The references are kinelib's (the grader trusts it): ``kinelib.velocity.manipulability`` and
``joint_torques`` themselves, and the 2-link Jacobians are the first two rows of ``velocity.jacobian_base``
of ``robots.planar_arm([L1, L2])``.  kinelib has no function of ``geometric_jacobian``'s, ``tool_jacobian``'s
or ``is_singular``'s contract (its Jacobians take a kinematic tree): those are written out in ``answers.py``
from the formulas above, and ``tests/exercises/test_ex07_spec.py`` checks them against
``velocity.jacobian_base`` and ``jacobian_tool`` on Calliope's arm and against hand-worked matrices.

Every mistake the issue names has a wrong version and a hint: the prismatic joint's column (the revolute
formula, [0; z]), (o − p) for (p − o), the base-frame vs tool-frame Jacobian (R for Rᵀ, no rotation),
degrees, the transposed Jacobian in statics (J F), det(J) or det(Jᵀ J) for a non-square J, no square root.
Each stated rule has a public case and at least two hidden ones.

The public cases, judges and hints are in ``public.py``; the hidden cases, the expected values and the wrong
versions in ``answers.py`` (see ``autograder/specs/README.md``).
"""

from __future__ import annotations

from ..base import Graded, Spec, join_mistakes
from . import answers, public

_SYMBOLIC = {"jacobian_2link_sym"}
MISTAKES = {**join_mistakes({k: v for k, v in public.HINTS.items() if k in _SYMBOLIC},
                            {k: v for k, v in answers.WRONG.items() if k[0] in _SYMBOLIC},
                            detect=public.matches_numbers),
            **join_mistakes({k: v for k, v in public.HINTS.items() if k not in _SYMBOLIC},
                            {k: v for k, v in answers.WRONG.items() if k[0] not in _SYMBOLIC})}

#: kinelib's Jacobians (lecture 7): each returns what the graded Jacobians compute.
_JACOBIANS = ("kinelib.velocity.jacobian_base", "kinelib.velocity.jacobian_tool", "kinelib.ik.jacobian")

SPEC = Spec(
    exercise="ex07",
    title="Velocity kinematics",
    version="1",
    n_hidden=10,
    functions=[
        Graded(name="jacobian_2link_sym", points=3, expected=answers.expected_jacobian_2link_sym,
               generate=answers.hidden_jacobian_2link_sym, public=public.PUBLIC["jacobian_2link_sym"],
               points_at=public.POINTS_AT["jacobian_2link_sym"], compare=public.COMPARE_SYM,
               mistakes=MISTAKES["jacobian_2link_sym"], off_limits=_JACOBIANS),
        Graded(name="jacobian_2link", points=2, expected=answers.expected_jacobian_2link,
               generate=answers.jacobian_2link_cases, public=public.PUBLIC["jacobian_2link"],
               compare=public.compare_matrix, mistakes=MISTAKES["jacobian_2link"], off_limits=_JACOBIANS),
        Graded(name="geometric_jacobian", points=4, expected=answers.expected_geometric_jacobian,
               generate=answers.geometric_jacobian_cases, public=public.PUBLIC["geometric_jacobian"],
               compare=public.compare_matrix, mistakes=MISTAKES["geometric_jacobian"], off_limits=_JACOBIANS),
        Graded(name="tool_jacobian", points=2, expected=answers.expected_tool_jacobian,
               generate=answers.tool_jacobian_cases, public=public.PUBLIC["tool_jacobian"],
               compare=public.compare_matrix, mistakes=MISTAKES["tool_jacobian"], off_limits=_JACOBIANS),
        Graded(name="is_singular", points=2, expected=answers.expected_is_singular,
               generate=answers.is_singular_cases, public=public.PUBLIC["is_singular"],
               compare=public.compare_bool, mistakes=MISTAKES["is_singular"],
               off_limits=("kinelib.velocity.manipulability",)),
        Graded(name="manipulability", points=2, compare_with="kinelib.velocity.manipulability",
               generate=answers.manipulability_cases, public=public.PUBLIC["manipulability"],
               compare=public.compare_scalar, mistakes=MISTAKES["manipulability"],
               off_limits=("kinelib.velocity.velocity_ellipsoid",)),
        Graded(name="joint_torques", points=2, compare_with="kinelib.velocity.joint_torques",
               generate=answers.joint_torques_cases, public=public.PUBLIC["joint_torques"],
               compare=public.compare_vector,
               mistakes=MISTAKES["joint_torques"]),
    ],
)
