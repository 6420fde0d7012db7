# exercise: ex03
"""A reference solution of ex03 (chains and trees), written as a student would."""
import numpy as np


def _rot_z(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rot_x(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _translate(x, y, z):
    T = np.eye(4)
    T[:3, 3] = [x, y, z]
    return T


def dh_matrix(d, theta, r, alpha):
    return _rot_z(theta) @ _translate(0, 0, d) @ _translate(r, 0, 0) @ _rot_x(alpha)


def chain_fk(dh_rows, q):
    T = np.eye(4)
    for row, qi in zip(dh_rows, q):
        T = T @ dh_matrix(*row) @ _rot_z(qi)
    return T


def _up_to(parent, to_parent, frame, ancestor):
    T = np.eye(4)
    while frame != ancestor:
        T = np.asarray(to_parent[frame], dtype=float) @ T
        frame = parent[frame]
    return T


def frame_to_frame(parent, to_parent, i, j):
    above_i = [i]
    while parent[above_i[-1]] is not None:
        above_i.append(parent[above_i[-1]])
    c = j
    while c not in above_i:
        c = parent[c]
    T_ic = _up_to(parent, to_parent, i, c)
    T_jc = _up_to(parent, to_parent, j, c)
    return np.linalg.inv(T_jc) @ T_ic


def standard_to_tree(table):
    # a standard row's q turns before the row, ours after: the rows move down one, a zero row first
    return [(0.0, 0.0, 0.0, 0.0)] + [tuple(row) for row in table]
