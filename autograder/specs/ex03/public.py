"""ex03's public part: the public cases, the judges, the context line and the hints (what a student
may read).

It ships in the student edition as it is.  ``standard_to_tree`` is judged by what the rows do: the
standard DH product the task defines (written out with kinelib's building blocks), kinelib's
``chain_fk`` of the student's rows.  The wrong versions the hints describe are in ``answers.py``,
bound to them by name (``base.join_mistakes``).
"""

from __future__ import annotations

import numpy as np

from kinelib.dh import PUMA560_STANDARD_DH, UR5_STANDARD_DH

from ..base import FromWrong, Outcome, Value, compare_pose, no_value_outcome, short

# ----------------------------------------------------------------------------- the public cases


def _public_frame_cases():
    """A small named tree: base -> a -> c -> d, base -> b, every link a turn and a shift.

    Two links deep of transforms that do not commute, so that the public cases
    already show a product taken in the wrong order (up the chain, or across
    the common ancestor), not only the hidden ones.
    """
    from kinelib import rot_x, rot_z, translate

    parent = {"base": None, "a": "base", "b": "base", "c": "a", "d": "c"}
    to_parent = {"a": translate(1, 0, 0) @ rot_z(0.7), "b": translate(0, 2, 0) @ rot_z(np.pi / 2),
                 "c": rot_x(0.5) @ translate(0, 0, 3), "d": translate(0, 1, 0) @ rot_z(-0.4)}
    return [(parent, to_parent, "c", "b"), (parent, to_parent, "d", "base"), (parent, to_parent, "base", "d")]


#: A small table with joint offsets (not a robot's): the published arms have none.
_OFFSET_TABLE = [(100.0, 0.5, 0.0, np.pi / 2), (0.0, -np.pi / 2, 300.0, 0.0), (50.0, 1.0, 20.0, -np.pi / 2)]

PUBLIC = {
    "dh_matrix": [(0.0, np.pi / 2, 10.0, 0.0), (5.0, 0.3, 2.0, np.pi / 2)],
    "chain_fk": [([(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 10.0, 0.0)], [np.pi / 2, 0.0]),
                 ([(5.0, 0.0, 10.0, np.pi / 2), (0.0, 0.0, 8.0, 0.0)], [0.3, -0.4])],
    "frame_to_frame": _public_frame_cases(),
    "standard_to_tree": [([tuple(r) for r in PUMA560_STANDARD_DH],), ([tuple(r) for r in UR5_STANDARD_DH],),
                         (_OFFSET_TABLE,)],
}

# ----------------------------------------------------------------------------- judges and context


def _standard_fk(table, q):
    """The standard DH tool frame, written out: Π_i RotZ(θ_i + q_i)·TransZ(d_i)·TransX(a_i)·RotX(α_i)."""
    from kinelib import rot_x, rot_z, translate

    T = np.eye(4)
    for (d, theta, a, alpha), qi in zip(table, q):
        T = T @ rot_z(theta + qi) @ translate(0, 0, d) @ translate(a, 0, 0) @ rot_x(alpha)
    return T


def _test_angles(n):
    """The joint values at which two chains are compared: zero, then four fixed random ones."""
    return [np.zeros(n)] + list(np.random.default_rng([n, 12]).uniform(-np.pi, np.pi, (4, n)))


def compare_tree_rows(args, expected, got):
    """Rows judged by their forward kinematics: ``chain_fk(rows, [*q, 0])`` is the standard tool frame at each q."""
    from kinelib import chain_fk

    early = no_value_outcome(expected, got)
    if early is not None:
        return early
    table = [tuple(float(v) for v in row) for row in args[0]]
    n = len(table)
    rows = got.array
    if rows.ndim != 2 or rows.shape[1] != 4:
        return Outcome(False, f"shape {rows.shape}: return a list of {n + 1} rows (d, θ, r, α)")
    if rows.shape[0] != n + 1:
        why = (" (the tool frame needs a fixed last row after the last joint)" if rows.shape[0] == n else "")
        return Outcome(False, f"{rows.shape[0]} rows for {n} joint(s): the task asks for n + 1 = {n + 1}{why}")
    if not np.all(np.isfinite(rows)):
        return Outcome(False, "the rows contain NaN or infinity")
    for q in _test_angles(n):
        want = _standard_fk(table, q)
        outcome = compare_pose(args, want, Value(array=chain_fk([tuple(r) for r in rows], [*q, 0.0])))
        if not outcome.ok:
            return Outcome(False, f"at q = {short(q)} your rows' tool frame chain_fk(rows, [*q, 0]) differs from "
                                  f"the standard table's: {outcome.detail}")
    return Outcome(True)


def same_chain(expected, got):
    """Two lists of rows with the same forward kinematics when every row carries a joint (mistake matching)."""
    from kinelib import chain_fk

    exp, rows = np.asarray(expected, dtype=float), got.array
    if rows is None or rows.shape != exp.shape or exp.ndim != 2 or exp.shape[1] != 4 or not np.all(np.isfinite(rows)):
        return False
    return all(np.allclose(chain_fk([tuple(r) for r in exp], q), chain_fk([tuple(r) for r in rows], q), atol=1e-6)
               for q in _test_angles(len(exp)))


def tree_context(args) -> str:
    """The tree of a frame_to_frame input, for the feedback: ``tree (frame->parent): a->base, ...``."""
    if not isinstance(args[0], dict):
        return ""
    tree = ", ".join(f"{k}->{v}" for k, v in args[0].items() if v is not None)
    return f"tree (frame->parent): {tree[:200]}"


# ----------------------------------------------------------------------------- detectors (``detect``)


def inverse_of_expected(args, expected, got: Value) -> bool:
    """The answer is the inverse of the expected transform (the map the other way)."""
    if got.array is None or got.array.shape != (4, 4) or np.asarray(expected).shape != (4, 4):
        return False
    from kinelib import invert_transform
    return bool(np.allclose(got.array, invert_transform(np.asarray(expected, dtype=float)), atol=1e-6, rtol=1e-6))


def translation_in_bottom_row(args, expected, got: Value) -> bool:
    """A 4x4 whose bottom row is not [0, 0, 0, 1]: a transposed rigid transform carries its translation there."""
    if got.array is None or got.array.shape != (4, 4) or not np.all(np.isfinite(got.array)):
        return False
    return not np.allclose(got.array[3], [0, 0, 0, 1], atol=1e-9)


def raises_where_i_is_root(args, expected, got: Value) -> bool:
    """frame_to_frame with i the root (parent[i] is None) raised."""
    parent, _, i, _ = args
    return isinstance(parent, dict) and parent.get(i, "") is None and bool(got.error)


def table_unchanged(args, expected, got: Value) -> bool:
    """standard_to_tree returned the standard table itself, n rows."""
    table = np.asarray(args[0], dtype=float)
    return got.array is not None and got.array.shape == table.shape and bool(np.allclose(got.array, table))


def either_path(wrong):
    """A frame_to_frame wrong version's detect: its value going up to the root, or to the lowest common
    ancestor (``lca=True``), is the answer (the two differ for the wrong products)."""
    from ..base import Raised, same_allclose

    def detect(args, expected, got: Value) -> bool:
        for extra in ({}, {"lca": True}):
            try:
                value = wrong(*args, **extra)
            except TypeError:
                if extra:
                    continue      # the student edition's recorded wrong versions take no keyword
                value = Raised("TypeError")
            except Exception as exc:  # noqa: BLE001 - a wrong version raises like the student's
                value = Raised(type(exc).__name__)
            if same_allclose(value, got):
                return True
        return False
    return detect


# ----------------------------------------------------------------------------- the hints, in the order they are tried

_ORDER = ("the multiplication order is reversed: with column vectors the transform applied first "
          "stands on the right")

HINTS = {
    "dh_matrix": [
        ("multiplication order reversed", _ORDER + ": RotZ(θ)·TransZ(d)·TransX(r)·RotX(α) (the slides' "
         "RotX(α)·Translate(r,0,d)·RotZ(θ) is cozmo-tools' dh_matrix, which it calls with "
         "negated parameters: the inverse, parent into joint)"),
        ("d and r swapped", "d and r are swapped: d moves along the previous z "
         "axis, r along the new x axis"),
        ("transposed rotations (slides' form)", "your rotations are the transposes of the active ones (the slides' form)"),
        ("degrees", "you used degrees: θ and α are radians"),
        ("the inverse (parent into joint)", "this is the inverse, the map from the parent's coordinates into the "
         "joint's frame (cozmo-tools' parent_link_to_this_joint); the task's matrix takes the joint's frame into "
         "the parent's: RotZ(θ)·TransZ(d)·TransX(r)·RotX(α)", inverse_of_expected),
        ("RotX(α) before the translations", _ORDER + ": RotX(α) is the last factor, after TransZ(d)·TransX(r) "
         "(it turns about the *new* x axis, at the new origin)"),
        ("α turned the other way", "RotX(α) turns by +α: the sign of α is flipped"),
        ("d and θ swapped", "the arguments are (d, theta, r, alpha), in that order: d first"),
    ],
    "chain_fk": [
        ("q never applied", "the joint variable q is never applied: each joint "
         "turns its link frame by RotZ(q[i]) after its DH matrix"),
        ("RotZ(q) before the DH matrix", _ORDER + ": each factor is dh_matrix(*row)·RotZ(q[i]), not "
         "RotZ(q[i])·dh_matrix(*row) (which is the same as adding q to the DH θ); "
         "the joint turns its own link frame, after RotX(α)"),
        ("chain multiplied backwards", _ORDER + ": the base's factor comes first "
         "(leftmost), the tip's last"),
        ("last joint's q left out", "every row's joint turns, the last one too: T = Π dh_matrix(*row)·RotZ(q[i]) "
         "over all the rows"),
    ],
    "frame_to_frame": [
        ("j into i", "this maps frame j into i, the inverse of what was asked: "
         "frame_to_frame(..., i, j) takes coordinates in frame i into frame j"),
        ("multiplication order reversed", _ORDER + ": the answer is T_cj·T_ic (the slide writes T_ic·T_cj, the "
         "steps in the order they are taken; cozmo-tools computes base_to_joint(j)·"
         "joint_to_base(i))", FromWrong(either_path)),
        ("chain to the ancestor multiplied backwards", "going up from a frame, each parent's to_parent matrix "
         "multiplies on the left: T_ic = to_parent[p]·...·to_parent[i]", FromWrong(either_path)),
        ("inverse by transposing", "transposing the whole matrix does not invert "
         "the translation (T_cj = T_jc⁻¹, not T_jcᵀ)", translation_in_bottom_row),
        ("the root as i", "i may be the root (parent[i] is None): then the common ancestor is i itself and "
         "T_ic is the identity", raises_where_i_is_root),
        ("j assumed above i", "this only goes up from i until it meets j, so it works "
         "only when j is an ancestor of i: go up from both frames to their lowest common "
         "ancestor c and combine T_jc⁻¹·T_ic"),
    ],
    "standard_to_tree": [
        ("the table as it is", "these are the standard rows themselves: chain_fk turns q_i *after* its row, about "
         "the new z, so each standard row moves down one place behind a first row (0, 0, 0, 0): n + 1 rows",
         table_unchanged),
        ("q in the same row", "you kept each q in its own row: in a standard row q_i is added to θ_i and "
         "turns about the OLD z, before TransZ(d_i)·TransX(a_i)·RotX(α_i), while chain_fk "
         "turns q_i after its row, about the new z; so each standard row moves down one "
         "place, after the joint of the row above, and the first row is (0, 0, 0, 0)"),
        ("tip row forgotten", "the last standard row is gone: after the rows move down by one it becomes a "
         "fixed tip row, after the last joint (n + 1 rows in all)"),
        ("offsets lost", "the θ of a standard row is that joint's offset (θ_i + q_i): keep it in the row, "
         "do not set it to 0"),
        ("offset negated", "θ_i + q_i: the offset keeps its sign in the row"),
        ("offset left in the old row", "each θ moves down with its row: θ_i is added to q_i, so it must come after "
         "RotZ(q_i), in the same row as d_i, a_i and α_i"),
    ],
}
