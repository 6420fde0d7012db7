"""ex03, chains and trees: dh_matrix, chain_fk, frame_to_frame, standard_to_tree.

The contract (docs/exercises.md, docs/conventions.md): ``dh_matrix(d, θ, r, α) = RotZ(θ)·TransZ(d)·TransX(r)·RotX(α)``;
``chain_fk(dh_rows, q) = Π_i dh_matrix(*dh_rows[i])·RotZ(q[i])``;
``frame_to_frame(parent, to_parent, i, j)`` maps coordinates in frame i into
frame j through the lowest common ancestor.  The inputs of frame_to_frame are
random trees, with every relation the statement names (an ancestor either way,
the root at either end, cousins, i == j).

``standard_to_tree(table)`` (the developers' design, reference
``kinelib.standard_to_tree``) turns a standard DH table of n rows (d, θ, a, α)
(Spong, Corke: ``RotZ(θ_i + q_i)·TransZ(d_i)·TransX(a_i)·RotX(α_i)``) into n + 1
tree-friendly rows whose ``chain_fk(rows, [*q, 0])`` is the standard tool
frame.  It is judged by what the rows do: any rows with that forward
kinematics at every q (compared at several q) are right, whatever their form.
The public cases are the published Puma 560 and UR5 tables
(``kinelib.dh``, which cites them) and a small table with joint offsets.

The public cases, judges and hints are in ``public.py``; the hidden cases, the wrong versions and
the pictures in ``answers.py`` (see ``autograder/specs/README.md``).
"""

from __future__ import annotations

from ..base import Graded, Spec, compare_pose, join_mistakes
from . import answers, public

MISTAKES = join_mistakes(public.HINTS, answers.WRONG)

SPEC = Spec(
    exercise="ex03",
    title="Reference frames, chains and trees",
    version="5",
    n_hidden=12,
    functions=[
        Graded(name="dh_matrix", points=3, compare_with="kinelib.dh_matrix",
               generate=answers.dh_cases, public=public.PUBLIC["dh_matrix"], compare=compare_pose,
               mistakes=MISTAKES["dh_matrix"]),
        Graded(name="chain_fk", points=3, compare_with="kinelib.chain_fk",
               generate=answers.chain_cases, public=public.PUBLIC["chain_fk"], compare=compare_pose,
               mistakes=MISTAKES["chain_fk"]),
        Graded(name="frame_to_frame", points=4, compare_with="kinelib.frame_to_frame",
               generate=answers.tree_cases, public=public.PUBLIC["frame_to_frame"], compare=compare_pose,
               mistakes=MISTAKES["frame_to_frame"], off_limits=("kinelib.common_ancestor",),
               context=public.tree_context),
        Graded(name="standard_to_tree", points=3, compare_with="kinelib.standard_to_tree",
               generate=answers.standard_cases, public=public.PUBLIC["standard_to_tree"],
               compare=public.compare_tree_rows, same=public.same_chain,
               mistakes=MISTAKES["standard_to_tree"]),
    ],
    draw=answers.draw,
)
