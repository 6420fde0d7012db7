"""Slips in ex03 (frames, chains and trees), written from exercises/03_frames_chains_trees.ipynb."""

from ._corpus import Slip

_TREE = '''
def frame_to_frame(parent, to_parent, i, j):
    def ancestors(f):
        chain = [f]
        while parent[chain[-1]] is not None:
            chain.append(parent[chain[-1]])
        return chain

    above_j = set(ancestors(j))
    c = next(f for f in ancestors(i) if f in above_j)

    def up_to_c(f):
        T = np.eye(4)
        while f != c:
            T = {step}
            f = parent[f]
        return T

    return {answer}
'''

SLIPS = [
    # --------------------------------------------------------------- Part 1: the DH matrix
    Slip("dh_matrix", "the slides' printed product", '''
def dh_matrix(d, theta, r, alpha):
    return rot_x(alpha) @ translate(r, 0, d) @ rot_z(theta)
''', named="multiplication order reversed"),
    Slip("dh_matrix", "RotX before the translations", '''
def dh_matrix(d, theta, r, alpha):
    return rot_z(theta) @ rot_x(alpha) @ translate(r, 0, d)
''', named='RotX(α) before the translations'),
    Slip("dh_matrix", "d and r swapped", '''
def dh_matrix(d, theta, r, alpha):
    return rot_z(theta) @ translate(0, 0, r) @ translate(d, 0, 0) @ rot_x(alpha)
''', named='d and r swapped'),
    Slip("dh_matrix", "degrees", '''
def dh_matrix(d, theta, r, alpha):
    return rot_z(math.radians(theta)) @ translate(0, 0, d) @ translate(r, 0, 0) @ rot_x(math.radians(alpha))
''', named="degrees"),
    Slip("dh_matrix", "cozmo-tools' inverse (parent into joint)", '''
def dh_matrix(d, theta, r, alpha):
    return invert_transform(rot_z(theta) @ translate(0, 0, d) @ translate(r, 0, 0) @ rot_x(alpha))
''', named='the inverse (parent into joint)'),
    Slip("dh_matrix", "alpha turned the other way", '''
def dh_matrix(d, theta, r, alpha):
    return rot_z(theta) @ translate(0, 0, d) @ translate(r, 0, 0) @ rot_x(-alpha)
''', named='α turned the other way'),
    Slip("dh_matrix", "theta and d in the other argument order", '''
def dh_matrix(theta, d, r, alpha):
    return rot_z(theta) @ translate(0, 0, d) @ translate(r, 0, 0) @ rot_x(alpha)
''', named='d and θ swapped'),
    # --------------------------------------------------------------- Part 2: chain_fk
    Slip("chain_fk", "each factor on the left", '''
def chain_fk(dh_rows, q):
    T = np.eye(4)
    for row, qi in zip(dh_rows, q):
        T = dh_matrix(*row) @ rot_z(qi) @ T
    return T
''', named='chain multiplied backwards'),
    Slip("chain_fk", "RotZ(q) before the row", '''
def chain_fk(dh_rows, q):
    T = np.eye(4)
    for row, qi in zip(dh_rows, q):
        T = T @ rot_z(qi) @ dh_matrix(*row)
    return T
''', named='RotZ(q) before the DH matrix'),
    Slip("chain_fk", "q added to theta (standard DH)", '''
def chain_fk(dh_rows, q):
    T = np.eye(4)
    for (d, theta, r, alpha), qi in zip(dh_rows, q):
        T = T @ dh_matrix(d, theta + qi, r, alpha)
    return T
''', named='RotZ(q) before the DH matrix'),
    Slip("chain_fk", "the last joint left out", '''
def chain_fk(dh_rows, q):
    T = np.eye(4)
    for k, (row, qi) in enumerate(zip(dh_rows, q)):
        T = T @ dh_matrix(*row)
        if k < len(q) - 1:
            T = T @ rot_z(qi)
    return T
''', named="last joint's q left out"),
    Slip("chain_fk", "the joint angles forgotten", '''
def chain_fk(dh_rows, q):
    T = np.eye(4)
    for row in dh_rows:
        T = T @ dh_matrix(*row)
    return T
''', named='q never applied'),
    # --------------------------------------------------------------- Part 3: frame_to_frame
    Slip("frame_to_frame", "j into i", _TREE.format(
        step="np.asarray(to_parent[f], dtype=float) @ T", answer="invert_transform(up_to_c(i)) @ up_to_c(j)"), named='j into i'),
    Slip("frame_to_frame", "parents multiplied on the right", _TREE.format(
        step="T @ np.asarray(to_parent[f], dtype=float)", answer="invert_transform(up_to_c(j)) @ up_to_c(i)"), named='chain to the ancestor multiplied backwards'),
    Slip("frame_to_frame", "the slide's T_ic T_cj as written", _TREE.format(
        step="np.asarray(to_parent[f], dtype=float) @ T", answer="up_to_c(i) @ invert_transform(up_to_c(j))"), named='multiplication order reversed'),
    Slip("frame_to_frame", "inverse by transpose", _TREE.format(
        step="np.asarray(to_parent[f], dtype=float) @ T", answer="up_to_c(j).T @ up_to_c(i)"), named='inverse by transposing'),
    Slip("frame_to_frame", "the root has no ancestors", '''
def frame_to_frame(parent, to_parent, i, j):
    def ancestors(f):
        chain = []
        while parent[f] is not None:
            f = parent[f]
            chain.append(f)
        return chain

    if i == j:
        return np.eye(4)
    above_j = set(ancestors(j)) | {j}
    c = next(f for f in [i] + ancestors(i) if f in above_j) if parent[i] is not None else None

    def up_to_c(f):
        T = np.eye(4)
        while f != c:
            T = np.asarray(to_parent[f], dtype=float) @ T
            f = parent[f]
        return T

    return invert_transform(up_to_c(j)) @ up_to_c(i)
''', named='the root as i'),
    # --------------------------------------------------------------- Part 4: standard DH to tree rows
    Slip("standard_to_tree", "the table as it is", '''
def standard_to_tree(table):
    return [tuple(row) for row in table]
''', named='the table as it is'),
    Slip("standard_to_tree", "the zero row at the end", '''
def standard_to_tree(table):
    return [tuple(row) for row in table] + [(0.0, 0.0, 0.0, 0.0)]
''', named='q in the same row'),
    Slip("standard_to_tree", "offsets dropped", '''
def standard_to_tree(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [(d, 0.0, a, alpha) for d, theta, a, alpha in table]
''', named='offsets lost'),
    Slip("standard_to_tree", "theta negated", '''
def standard_to_tree(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [(d, -theta, a, alpha) for d, theta, a, alpha in table]
''', named='offset negated'),
    Slip("standard_to_tree", "d and theta swapped", '''
def standard_to_tree(table):
    return [(0.0, 0.0, 0.0, 0.0)] + [(theta, d, a, alpha) for d, theta, a, alpha in table]
'''),
]
