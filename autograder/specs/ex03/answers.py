"""ex03's answers: the hidden cases, the wrong versions and the pictures (what only the grader knows).

The student edition ships another ``answers.py`` in its place, with the values of these on the
public cases recorded (``tools/release.py``).  The inputs of frame_to_frame are random trees, with
every relation the statement names (an ancestor either way, the root at either end, cousins,
i == j); those of standard_to_tree random tables of 1 .. 7 rows with joint offsets.  Every wrong
version is a module-level function, one slip from the answer, registered under its graded
function and its mistake's name (the hint is in ``public.py``); it is self-contained within this
file (numpy imported inside), so that the tests paste it into a submission (``base.wrong_source``).
"""

from __future__ import annotations

import numpy as np

from ...drawing import as_pose, short_args, triads_figure  # no matplotlib
from ..base import WrongVersions, random_pose

WRONG = WrongVersions()

# ----------------------------------------------------------------------------- the hidden cases


def _dh_row(rng):
    d, r = rng.uniform(-50, 50, 2)
    theta, alpha = rng.uniform(-np.pi, np.pi, 2)
    return (float(d), float(theta), float(r), float(alpha))


def dh_cases(rng, n=8):
    return [_dh_row(rng) for _ in range(n)]


def chain_cases(rng, n=8):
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


def tree_cases(rng, n=8):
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
    cases = cases[:n]
    # appended (the draws above unchanged): two more cousins below a common ancestor that is not the
    # root, and a second case with i the root
    for a, b in (("f3", "f4"), ("f5", "f2")):
        parent = {"f0": None, "f1": "f0", "f2": "f1", "f3": "f2", "f4": "f1", "f5": "f4"}
        to_parent = {f: random_pose(rng) for f in parent if parent[f] is not None}
        cases.append((parent, to_parent, a, b))
    parent, to_parent = _chain_tree(rng, 5)
    cases.append((parent, to_parent, "f0", max(parent, key=lambda f: (_depth(parent, f), f))))
    return cases


def _standard_table(rng, n):
    """n random standard DH rows (d, θ, a, α): twists among 0, ±π/2 and any, offsets in about half."""
    rows = []
    for _ in range(n):
        d, a = (float(x) if rng.random() < 0.7 else 0.0 for x in rng.uniform(-500, 500, 2))
        theta = float(rng.uniform(-np.pi, np.pi)) if rng.random() < 0.5 else 0.0
        alpha = float(rng.choice([0.0, np.pi / 2, -np.pi / 2, float(rng.uniform(-np.pi, np.pi))]))
        rows.append((d, theta, a, alpha))
    return rows


def standard_cases(rng, n=8):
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


# ----------------------------------------------------------------------------- the wrong versions


@WRONG("dh_matrix", "multiplication order reversed")
def dh_matrix_reversed(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    rz = np.array([[ct, -st, 0, 0], [st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    rx = np.array([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1.0]])
    tr = np.eye(4)
    tr[:3, 3] = [r, 0, d]
    return rx @ tr @ rz


@WRONG("dh_matrix", "d and r swapped")
def dh_matrix_swapped_d_r(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, d * ct], [st, ct * ca, -ct * sa, d * st],
                     [0, sa, ca, r], [0, 0, 0, 1.0]])


@WRONG("dh_matrix", "transposed rotations (slides' form)")
def dh_matrix_slides_rotations(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    rz = np.array([[ct, st, 0, 0], [-st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    rx = np.array([[1, 0, 0, 0], [0, ca, sa, 0], [0, -sa, ca, 0], [0, 0, 0, 1.0]])
    tr = np.eye(4)
    tr[:3, 3] = [r, 0, d]
    return rz @ tr @ rx


@WRONG("dh_matrix", "degrees")
def dh_matrix_degrees(d, theta, r, alpha):
    import numpy as np
    theta, alpha = np.radians(theta), np.radians(alpha)
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                     [0, sa, ca, d], [0, 0, 0, 1.0]])


@WRONG("dh_matrix", "the inverse (parent into joint)")
def dh_matrix_inverse(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    T = np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st], [0, sa, ca, d], [0, 0, 0, 1.0]])
    R, t = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = R.T, -R.T @ t
    return out


@WRONG("dh_matrix", "RotX(α) before the translations")
def dh_matrix_rot_x_first(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    rz = np.array([[ct, -st, 0, 0], [st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    rx = np.array([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1.0]])
    tr = np.eye(4)
    tr[:3, 3] = [r, 0, d]
    return rz @ rx @ tr


@WRONG("dh_matrix", "α turned the other way")
def dh_matrix_alpha_negated(d, theta, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(-alpha), np.sin(-alpha)
    return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st], [0, sa, ca, d], [0, 0, 0, 1.0]])


@WRONG("dh_matrix", "d and θ swapped")
def dh_matrix_d_theta_swapped(theta, d, r, alpha):
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st], [0, sa, ca, d], [0, 0, 0, 1.0]])


@WRONG("chain_fk", "last joint's q left out")
def chain_fk_last_q_left_out(dh_rows, q):
    import numpy as np
    T = np.eye(4)
    for k, (row, qi) in enumerate(zip(dh_rows, q)):
        T = T @ _dh_then_q(*row, qi if k < len(q) - 1 else 0.0)
    return T


def _dh_then_q(d, theta, r, alpha, q):
    """dh_matrix(d, θ, r, α)·RotZ(q), written out (the wrong versions' building block)."""
    import numpy as np
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    dh = np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st], [0, sa, ca, d], [0, 0, 0, 1.0]])
    cq, sq = np.cos(q), np.sin(q)
    return dh @ np.array([[cq, -sq, 0, 0], [sq, cq, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


@WRONG("chain_fk", "q never applied")
def chain_fk_without_q(dh_rows, q):
    import numpy as np
    T = np.eye(4)
    for d, theta, r, alpha in dh_rows:
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
        T = T @ np.array([[ct, -st * ca, st * sa, r * ct], [st, ct * ca, -ct * sa, r * st],
                          [0, sa, ca, d], [0, 0, 0, 1.0]])
    return T


@WRONG("chain_fk", "RotZ(q) before the DH matrix")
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


@WRONG("chain_fk", "chain multiplied backwards")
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


@WRONG("frame_to_frame", "j into i")
def frame_to_frame_inverse(parent, to_parent, i, j):
    import numpy as np

    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return np.linalg.inv(to_root(i)) @ to_root(j)


def _top(parent, i, j, lca):
    """Where a wrong version's walk up from i and from j ends: the root, or (``lca``) their lowest common ancestor."""
    up, f = [], i
    while f is not None:
        up.append(f)
        f = parent[f]
    if not lca:
        return up[-1]
    f = j
    while f not in up:
        f = parent[f]
    return f


@WRONG("frame_to_frame", "multiplication order reversed")
def frame_to_frame_wrong_order(parent, to_parent, i, j, lca=False):
    import numpy as np
    c = _top(parent, i, j, lca)

    def to_root(f):
        T = np.eye(4)
        while f != c:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return to_root(i) @ np.linalg.inv(to_root(j))


@WRONG("frame_to_frame", "chain to the ancestor multiplied backwards")
def frame_to_frame_up_chain_reversed(parent, to_parent, i, j, lca=False):
    import numpy as np
    c = _top(parent, i, j, lca)

    def to_root(f):
        T = np.eye(4)
        while f != c:
            T = T @ np.asarray(to_parent[f], dtype=float)
            f = parent[f]
        return T
    return np.linalg.inv(to_root(j)) @ to_root(i)


@WRONG("frame_to_frame", "j assumed above i")
def frame_to_frame_only_up(parent, to_parent, i, j):
    import numpy as np
    T, f = np.eye(4), i
    while f != j:             # j assumed above i: past the root, to_parent[None] raises KeyError
        T = np.asarray(to_parent[f], dtype=float) @ T
        f = parent[f]
    return T


@WRONG("frame_to_frame", "the root as i")
def frame_to_frame_root_as_i(parent, to_parent, i, j):
    import numpy as np
    if parent[i] is None:
        raise KeyError(i)           # the walk up from i starts at its parent: none for the root

    def up(f):
        chain = [f]
        while parent[chain[-1]] is not None:
            chain.append(parent[chain[-1]])
        return chain

    c = next(f for f in up(i) if f in set(up(j)))

    def to_c(f):
        T = np.eye(4)
        while f != c:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return np.linalg.inv(to_c(j)) @ to_c(i)


@WRONG("frame_to_frame", "inverse by transposing")
def frame_to_frame_transposed_inverse(parent, to_parent, i, j):
    import numpy as np

    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T
    return to_root(j).T @ to_root(i)


@WRONG("standard_to_tree", "the table as it is")
def standard_to_tree_unchanged(table):
    return [tuple(row) for row in table]


@WRONG("standard_to_tree", "offset negated")
def standard_to_tree_offset_negated(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [(d, -theta, a, alpha) for d, theta, a, alpha in table]


@WRONG("standard_to_tree", "q in the same row")
def standard_to_tree_same_row(table):
    return [tuple(row) for row in table] + [(0.0, 0.0, 0.0, 0.0)]


@WRONG("standard_to_tree", "tip row forgotten")
def standard_to_tree_no_tip(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [tuple(row) for row in table[:-1]]


@WRONG("standard_to_tree", "offsets lost")
def standard_to_tree_offsets_lost(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [(d, 0.0, a, alpha) for d, theta, a, alpha in table]


@WRONG("standard_to_tree", "offset left in the old row")
def standard_to_tree_offset_left_behind(table):
    # the rows move down but each θ stays in its old row: θ_i then turns before q_i's predecessor row ends
    rows = [(0.0, 0.0, 0.0, 0.0)] + [tuple(row) for row in table]
    thetas = [row[1] for row in table] + [0.0]
    return [(d, thetas[k], a, alpha) for k, (d, _, a, alpha) in enumerate(rows)]


# ----------------------------------------------------------------------------- the picture


def draw(name, case):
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
