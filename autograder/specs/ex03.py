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
"""

from __future__ import annotations

import numpy as np

from kinelib.dh import PUMA560_STANDARD_DH, UR5_STANDARD_DH

from ..drawing import as_pose, short_args, triads_figure  # no matplotlib
from .base import Graded, Mistake, Outcome, Spec, Value, compare_pose, random_pose, short

# ----------------------------------------------------------------------------- inputs


def _dh_row(rng):
    d, r = rng.uniform(-50, 50, 2)
    theta, alpha = rng.uniform(-np.pi, np.pi, 2)
    return (float(d), float(theta), float(r), float(alpha))


def _dh_cases(rng, n=8):
    return [_dh_row(rng) for _ in range(n)]


def _chain_cases(rng, n=8):
    cases = []
    for k in range(n):
        m = 1 + k % 4
        rows = [_dh_row(rng) for _ in range(m)]
        q = [float(x) for x in rng.uniform(-np.pi, np.pi, m)]
        cases.append((rows, q))
    return cases


def random_tree(rng, n_frames):
    """A random tree of frames ``f0`` (the root) .. ``f{n-1}``: (parent, to_parent)."""
    parent = {"f0": None}
    to_parent = {}
    for k in range(1, n_frames):
        name = f"f{k}"
        parent[name] = f"f{int(rng.integers(0, k))}"
        to_parent[name] = random_pose(rng)
    return parent, to_parent


def _depth(parent, f):
    k = 0
    while parent[f] is not None:
        f, k = parent[f], k + 1
    return k


def _ancestors(parent, f):
    out = [f]
    while parent[out[-1]] is not None:
        out.append(parent[out[-1]])
    return out


def _chain_tree(rng, n_frames):
    """A random tree with a deep branch: f1 .. f3 a chain under f0, the rest anywhere."""
    parent, to_parent = {"f0": None}, {}
    for k in range(1, n_frames):
        parent[f"f{k}"] = f"f{k - 1}" if k <= 3 else f"f{int(rng.integers(1, k))}"
        to_parent[f"f{k}"] = random_pose(rng)
    return parent, to_parent


def _tree_cases(rng, n=8):
    """Every relation the statement names, each once: j an ancestor of i (more than one link up), i an
    ancestor of j, i the root, j the root, cousins below a common ancestor that is not the root,
    i == j; then random pairs."""
    cases = []
    parent, to_parent = _chain_tree(rng, int(rng.integers(6, 9)))
    deep = max(parent, key=lambda f: (_depth(parent, f), f))
    cases.append((parent, to_parent, deep, _ancestors(parent, deep)[2]))        # j two links above i
    parent, to_parent = _chain_tree(rng, int(rng.integers(6, 9)))
    deep = max(parent, key=lambda f: (_depth(parent, f), f))
    cases.append((parent, to_parent, _ancestors(parent, deep)[1], deep))        # i an ancestor of j
    parent, to_parent = random_tree(rng, int(rng.integers(4, 9)))
    cases.append((parent, to_parent, "f0", str(rng.choice(sorted(parent)[1:]))))  # i the root
    parent, to_parent = _chain_tree(rng, 6)
    cases.append((parent, to_parent, max(parent, key=lambda f: (_depth(parent, f), f)), "f0"))  # j the root
    # cousins: f1 -> f2 -> f3 and f1 -> f4 -> f5, common ancestor f1 (not the root)
    parent = {"f0": None, "f1": "f0", "f2": "f1", "f3": "f2", "f4": "f1", "f5": "f4"}
    to_parent = {f: random_pose(rng) for f in parent if parent[f] is not None}
    cases.append((parent, to_parent, "f3", "f5"))
    parent, to_parent = random_tree(rng, int(rng.integers(4, 9)))
    same = str(rng.choice(sorted(parent)))
    cases.append((parent, to_parent, same, same))                               # i == j: the identity
    while len(cases) < n:
        parent, to_parent = random_tree(rng, int(rng.integers(4, 9)))
        i, j = (str(x) for x in rng.choice(sorted(parent), 2, replace=False))
        cases.append((parent, to_parent, i, j))
    return cases[:n]


def _translate(x, y, z):
    T = np.eye(4)
    T[:3, 3] = [x, y, z]
    return T


def _public_frame_cases():
    """A small named tree: base -> a -> c -> d, base -> b, every link a turn and a shift.

    Two links deep of transforms that do not commute, so that the public cases
    already show a product taken in the wrong order (up the chain, or across
    the common ancestor), not only the hidden ones.
    """
    c, s = np.cos(0.5), np.sin(0.5)
    rx = np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])
    parent = {"base": None, "a": "base", "b": "base", "c": "a", "d": "c"}
    to_parent = {"a": _translate(1, 0, 0) @ _rz(0.7), "b": _translate(0, 2, 0) @ _rz(np.pi / 2),
                 "c": rx @ _translate(0, 0, 3), "d": _translate(0, 1, 0) @ _rz(-0.4)}
    return [(parent, to_parent, "c", "b"), (parent, to_parent, "d", "base")]


def _standard_table(rng, n):
    """n random standard DH rows (d, θ, a, α): twists among 0, ±π/2 and any, offsets in about half."""
    rows = []
    for _ in range(n):
        d, a = (float(x) if rng.random() < 0.7 else 0.0 for x in rng.uniform(-500, 500, 2))
        theta = float(rng.uniform(-np.pi, np.pi)) if rng.random() < 0.5 else 0.0
        alpha = float(rng.choice([0.0, np.pi / 2, -np.pi / 2, float(rng.uniform(-np.pi, np.pi))]))
        rows.append((d, theta, a, alpha))
    return rows


def _standard_cases(rng, n=8):
    """Random tables of 1 .. 7 rows (one joint first: the degenerate chain), each with an offset."""
    cases = []
    for k in range(n):
        table = _standard_table(rng, 1 + k % 7)
        d, _, a, alpha = table[-1]
        table[-1] = (d, float(rng.uniform(0.3, 3.0)), a, alpha)     # an offset in every table (the tip's θ)
        if k % 2:
            i = int(rng.integers(0, len(table)))
            table[i] = (table[i][0], float(rng.uniform(-3.0, -0.3)), table[i][2], table[i][3])
        cases.append(([tuple(r) for r in table],))
    return cases


#: A small table with joint offsets (not a robot's): the published arms have none.
_OFFSET_TABLE = [(100.0, 0.5, 0.0, np.pi / 2), (0.0, -np.pi / 2, 300.0, 0.0), (50.0, 1.0, 20.0, -np.pi / 2)]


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

    from .base import no_value_outcome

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


# ----------------------------------------------------------------------------- known mistakes


def _rz(t):
    import numpy as np
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def dh_matrix_reversed(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    rz = np.array([[ct, -st, 0, 0], [st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    rx = np.array([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1.0]])
    tr = np.eye(4)
    tr[:3, 3] = [r, 0, d]
    return rx @ tr @ rz


def dh_matrix_swapped_d_r(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, d * ct], [st, ct * ca, -ct * sa, d * st],
                     [0, sa, ca, r], [0, 0, 0, 1.0]])


def dh_matrix_slides_rotations(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    rz = np.array([[ct, st, 0, 0], [-st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    rx = np.array([[1, 0, 0, 0], [0, ca, sa, 0], [0, -sa, ca, 0], [0, 0, 0, 1.0]])
    tr = np.eye(4)
    tr[:3, 3] = [r, 0, d]
    return rz @ tr @ rx


def dh_matrix_degrees(d, theta, r, alpha):
    import numpy as np
    theta, alpha = np.radians(theta), np.radians(alpha)
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                     [0, sa, ca, d], [0, 0, 0, 1.0]])


def _dh(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                     [0, sa, ca, d], [0, 0, 0, 1.0]])


def chain_fk_without_q(dh_rows, q):
    import numpy as np
    T = np.eye(4)
    for d, theta, r, alpha in dh_rows:
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        T = T @ np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                          [0, sa, ca, d], [0, 0, 0, 1.0]])
    return T


def chain_fk_q_first(dh_rows, q):
    import numpy as np
    T = np.eye(4)
    for (d, theta, r, alpha), qi in zip(dh_rows, q):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        cq, sq = np.cos(qi), np.sin(qi)
        rz = np.array([[cq, -sq, 0, 0], [sq, cq, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
        T = T @ rz @ np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                               [0, sa, ca, d], [0, 0, 0, 1.0]])
    return T


def chain_fk_reversed(dh_rows, q):
    import numpy as np
    T = np.eye(4)
    for (d, theta, r, alpha), qi in zip(dh_rows, q):
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        cq, sq = np.cos(qi), np.sin(qi)
        rz = np.array([[cq, -sq, 0, 0], [sq, cq, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
        dh = np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                       [0, sa, ca, d], [0, 0, 0, 1.0]])
        T = dh @ rz @ T
    return T


def frame_to_frame_inverse(parent, to_parent, i, j):
    import numpy as np

    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return np.linalg.inv(to_root(i)) @ to_root(j)


def frame_to_frame_wrong_order(parent, to_parent, i, j):
    import numpy as np

    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return to_root(i) @ np.linalg.inv(to_root(j))


def frame_to_frame_up_chain_reversed(parent, to_parent, i, j):
    import numpy as np

    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = T @ np.asarray(to_parent[f], dtype=float)
            f = parent[f]
        return T
    return np.linalg.inv(to_root(j)) @ to_root(i)


def frame_to_frame_only_up(parent, to_parent, i, j):
    import numpy as np
    T, f = np.eye(4), i
    while f != j:             # j assumed above i: past the root, to_parent[None] raises KeyError
        T = np.asarray(to_parent[f], dtype=float) @ T
        f = parent[f]
    return T


def frame_to_frame_transposed_inverse(parent, to_parent, i, j):
    import numpy as np

    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return to_root(j).T @ to_root(i)


def standard_to_tree_same_row(table):
    return [tuple(row) for row in table] + [(0.0, 0.0, 0.0, 0.0)]


def standard_to_tree_no_tip(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [tuple(row) for row in table[:-1]]


def standard_to_tree_offsets_lost(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [(d, 0.0, a, alpha) for d, theta, a, alpha in table]


def standard_to_tree_offset_left_behind(table):
    # the rows move down but each θ stays in its old row: θ_i then turns before q_i's predecessor row ends
    rows = [(0.0, 0.0, 0.0, 0.0)] + [tuple(row) for row in table]
    thetas = [row[1] for row in table] + [0.0]
    return [(d, thetas[k], a, alpha) for k, (d, _, a, alpha) in enumerate(rows)]


# ----------------------------------------------------------------------------- the picture


def _draw(name, case):
    """``--html``'s picture of a failing case (:attr:`Spec.draw`): the expected and the received frame."""
    Te, Tr = as_pose(case["expected"]), as_pose(case["received"])
    if Te is None or Tr is None:
        return None
    args = case["args"]
    if name == "frame_to_frame" and isinstance(args, list) and len(args) >= 4:
        title = f"frame_to_frame(…, {str(args[2])[:12]!s} → {str(args[3])[:12]!s})"
    elif name == "chain_fk" and isinstance(args, list) and args and isinstance(args[0], list):
        title = f"chain_fk({len(args[0])} joint(s))"
    elif name == "standard_to_tree":
        return None     # rows, not a pose: the table of the feedback says more
    else:
        title = short_args(name, args)
    return triads_figure(title, Te, Tr)


# ----------------------------------------------------------------------------- the spec

_ORDER = ("the multiplication order is reversed: with column vectors the transform applied first "
          "stands on the right")

def _tree_context(args) -> str:
    """The tree of a frame_to_frame input, for the feedback: ``tree (frame->parent): a->base, ...``."""
    if not isinstance(args[0], dict):
        return ""
    tree = ", ".join(f"{k}->{v}" for k, v in args[0].items() if v is not None)
    return f"tree (frame->parent): {tree[:200]}"


SPEC = Spec(
    exercise="ex03",
    title="Reference frames, chains and trees",
    version="4",
    functions=[
        Graded(
            name="dh_matrix", points=3, compare_with="kinelib.dh_matrix",
            generate=_dh_cases, public=[(0.0, np.pi / 2, 10.0, 0.0), (5.0, 0.3, 2.0, np.pi / 2)],
            compare=compare_pose,
            mistakes=[Mistake("multiplication order reversed",
                              _ORDER + ": RotZ(θ)·TransZ(d)·TransX(r)·RotX(α) (the slides' "
                              "RotX(α)·Translate(r,0,d)·RotZ(θ) is cozmo-tools' dh_matrix, which it calls with "
                              "negated parameters: the inverse, parent into joint)", dh_matrix_reversed),
                      Mistake("d and r swapped", "d and r are swapped: d moves along the previous z "
                              "axis, r along the new x axis", dh_matrix_swapped_d_r),
                      Mistake("transposed rotations (slides' form)",
                              "your rotations are the transposes of the active ones (the slides' form)",
                              dh_matrix_slides_rotations),
                      Mistake("degrees", "you used degrees: θ and α are radians", dh_matrix_degrees)],
        ),
        Graded(
            name="chain_fk", points=3, compare_with="kinelib.chain_fk",
            generate=_chain_cases,
            public=[([(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 10.0, 0.0)], [np.pi / 2, 0.0]),
                    ([(5.0, 0.0, 10.0, np.pi / 2), (0.0, 0.0, 8.0, 0.0)], [0.3, -0.4])],
            compare=compare_pose,
            mistakes=[Mistake("q never applied", "the joint variable q is never applied: each joint "
                              "turns its link frame by RotZ(q[i]) after its DH matrix",
                              chain_fk_without_q),
                      Mistake("RotZ(q) before the DH matrix",
                              _ORDER + ": each factor is dh_matrix(*row)·RotZ(q[i]), not "
                              "RotZ(q[i])·dh_matrix(*row) (which is the same as adding q to the DH θ); "
                              "the joint turns its own link frame, after RotX(α)", chain_fk_q_first),
                      Mistake("chain multiplied backwards", _ORDER + ": the base's factor comes first "
                              "(leftmost), the tip's last", chain_fk_reversed)],
        ),
        Graded(
            name="frame_to_frame", points=4, compare_with="kinelib.frame_to_frame",
            generate=_tree_cases,
            public=_public_frame_cases(),
            compare=compare_pose,
            mistakes=[Mistake("j into i", "this maps frame j into i, the inverse of what was asked: "
                              "frame_to_frame(..., i, j) takes coordinates in frame i into frame j",
                              frame_to_frame_inverse),
                      Mistake("multiplication order reversed",
                              _ORDER + ": the answer is T_cj·T_ic (the slide writes T_ic·T_cj, the "
                              "steps in the order they are taken; cozmo-tools computes base_to_joint(j)·"
                              "joint_to_base(i))", frame_to_frame_wrong_order),
                      Mistake("chain to the ancestor multiplied backwards",
                              "going up from a frame, each parent's to_parent matrix multiplies on "
                              "the left: T_ic = to_parent[p]·...·to_parent[i]",
                              frame_to_frame_up_chain_reversed),
                      Mistake("inverse by transposing", "transposing the whole matrix does not invert "
                              "the translation (T_cj = T_jc⁻¹, not T_jcᵀ)",
                              frame_to_frame_transposed_inverse),
                      Mistake("j assumed above i", "this only goes up from i until it meets j, so it works "
                              "only when j is an ancestor of i: go up from both frames to their lowest common "
                              "ancestor c and combine T_jc⁻¹·T_ic", frame_to_frame_only_up)],
            off_limits=("kinelib.common_ancestor",),
            context=_tree_context,
        ),
        Graded(
            name="standard_to_tree", points=3, compare_with="kinelib.standard_to_tree",
            generate=_standard_cases,
            public=[([tuple(r) for r in PUMA560_STANDARD_DH],), ([tuple(r) for r in UR5_STANDARD_DH],),
                    (_OFFSET_TABLE,)],
            compare=compare_tree_rows, same=same_chain,
            mistakes=[Mistake("q in the same row",
                              "you kept each q in its own row: in a standard row q_i is added to θ_i and "
                              "turns about the OLD z, before TransZ(d_i)·TransX(a_i)·RotX(α_i), while chain_fk "
                              "turns q_i after its row, about the new z; so each standard row moves down one "
                              "place, after the joint of the row above, and the first row is (0, 0, 0, 0)",
                              standard_to_tree_same_row),
                      Mistake("tip row forgotten",
                              "the last standard row is gone: after the rows move down by one it becomes a "
                              "fixed tip row, after the last joint (n + 1 rows in all)", standard_to_tree_no_tip),
                      Mistake("offsets lost",
                              "the θ of a standard row is that joint's offset (θ_i + q_i): keep it in the row, "
                              "do not set it to 0", standard_to_tree_offsets_lost),
                      Mistake("offset left in the old row",
                              "each θ moves down with its row: θ_i is added to q_i, so it must come after "
                              "RotZ(q_i), in the same row as d_i, a_i and α_i", standard_to_tree_offset_left_behind)],
        ),
    ],
    draw=_draw,
)
