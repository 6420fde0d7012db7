"""ex02, symbolic transforms with sympy: RotateAbout, the DH matrix and its inverse, the 2-link
FK, the centre of a planar rigid motion.

The contract (the exercise notebook ``solutions/02_symbolic_transforms.ipynb``): each function is
called with sympy symbols (``Symbol`` placeholders, created ``real=True`` in the sandbox) and returns
a sympy Matrix in those symbols:

- ``rotate_about_sym(px, py, theta)``: Translate(p)·RotZ(θ)·Translate(−p), 4x4;
- ``dh_sym(d, theta, r, alpha)``: RotZ(θ)·TransZ(d)·TransX(r)·RotX(α), 4x4;
- ``dh_inverse_sym(d, theta, r, alpha)``: its inverse, 4x4;
- ``fk_2link_sym(theta0, theta1, L1, L2)``: the tip [x, y], 2x1;
- ``rotation_center_sym(dx, dy, theta)``: the fixed point [cx, cy] of Translate(dx, dy, 0)·RotZ(θ), 2x1.

Graded by numeric equivalence: the sandbox substitutes random points (``points_at``) into the
returned expression (``subs``, never ``eval``/``sympify`` of a string) and returns the numbers; the
grader compares them with kinelib's numeric reference at the same points (seeded by the symbols'
names).  Each function has two public cases, the notebook's own symbols and symbols of other names, and
three hidden ones in names drawn from the seed, so an answer built from the notebook's own global symbols
instead of the arguments fails the second public case and every hidden one, and the points change with
the seed.  The shape is judged at every point (a 1x2 row is not the 2x1 column asked for).  Known mistakes are genuine sympy functions (the tests paste
them into a submission); the grader recognises them by evaluating them at the same points
(``detect``), or by what they raise: ``math.cos`` / ``np.cos`` on a symbol (the hint: use
``sympy.cos``), and symbols left over once the arguments' are substituted (an answer in the
notebook's own symbols).  A wrong answer's feedback shows the values substituted where it differs,
its value there and the reference's (``base.compare_symbolic``).

The points, cases, judges and hints are in ``public.py``; the hidden cases, the references at the
points and the wrong versions in ``answers.py`` (see ``autograder/specs/README.md``).
"""

from __future__ import annotations

from ..base import Graded, Spec, join_mistakes
from . import answers, public

MISTAKES = join_mistakes(public.HINTS, answers.WRONG, detect=public.matches_numbers)

SPEC = Spec(
    exercise="ex02",
    title="Symbolic transforms with sympy",
    version="7",
    functions=[
        Graded(name="rotate_about_sym", points=2, compare_with="kinelib.rotate_about",
               expected=answers.expected_rotate_about_sym, generate=answers.hidden_rotate_about_sym,
               public=public.PUBLIC["rotate_about_sym"], points_at=public.POINTS_AT["rotate_about_sym"],
               compare=public.COMPARE["rotate_about_sym"], expected_text=public.EXPECTED_TEXT["rotate_about_sym"],
               mistakes=MISTAKES["rotate_about_sym"]),
        Graded(name="dh_sym", points=2, compare_with="kinelib.dh_matrix",
               expected=answers.expected_dh_sym, generate=answers.hidden_dh_sym,
               public=public.PUBLIC["dh_sym"], points_at=public.POINTS_AT["dh_sym"],
               compare=public.COMPARE["dh_sym"], expected_text=public.EXPECTED_TEXT["dh_sym"],
               mistakes=MISTAKES["dh_sym"]),
        Graded(name="dh_inverse_sym", points=3,
               expected=answers.expected_dh_inverse_sym, generate=answers.hidden_dh_inverse_sym,
               public=public.PUBLIC["dh_inverse_sym"], points_at=public.POINTS_AT["dh_inverse_sym"],
               compare=public.COMPARE["dh_inverse_sym"], expected_text=public.EXPECTED_TEXT["dh_inverse_sym"],
               mistakes=MISTAKES["dh_inverse_sym"],
               off_limits=("kinelib.invert_transform", "kinelib.dh_matrix"),
               forbidden_calls=public.GENERAL_INVERSES),
        Graded(name="fk_2link_sym", points=2,
               expected=answers.expected_fk_2link_sym, generate=answers.hidden_fk_2link_sym,
               public=public.PUBLIC["fk_2link_sym"], points_at=public.POINTS_AT["fk_2link_sym"],
               compare=public.COMPARE["fk_2link_sym"], expected_text=public.EXPECTED_TEXT["fk_2link_sym"],
               mistakes=MISTAKES["fk_2link_sym"],
               off_limits=("kinelib.robots.planar_arm",)),
        Graded(name="rotation_center_sym", points=3,
               expected=answers.expected_rotation_center_sym, generate=answers.hidden_rotation_center_sym,
               public=public.PUBLIC["rotation_center_sym"], points_at=public.POINTS_AT["rotation_center_sym"],
               compare=public.COMPARE["rotation_center_sym"],
               expected_text=public.EXPECTED_TEXT["rotation_center_sym"],
               mistakes=MISTAKES["rotation_center_sym"],
               off_limits=("kinelib.rotate_about",)),
    ],
)
