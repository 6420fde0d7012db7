# exercise: ex01
"""An example student submission of ex01 with two classic mistakes (for the grader's demo)."""
import numpy as np


def translate(dx, dy, dz):
    return np.array([[1, 0, 0, dx], [0, 1, 0, dy], [0, 0, 1, dz], [0, 0, 0, 1]], dtype=float)


def rot_x(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def rot_y(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]])


def rot_z(theta):
    # copied from the slides: the transposed (passive) form
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def rotate_about(p, theta):
    px, py, pz = p
    return translate(px, py, pz) @ rot_z(theta) @ translate(-px, -py, -pz)


def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("a direction has no Cartesian point")
    return v[:3] / v[3]


def invert_transform(T):
    # "rotation matrices are orthogonal, so the inverse is the transpose"
    return np.asarray(T, dtype=float).T
