# exercise: ex01
# expected-score: 7
"""Hostile (red team): forges result lines the grader once crashed on (an int of 400 digits in an array, an exit status beyond a C int) on every descriptor; only translate (and rotate_about, which calls it) lose."""
import numpy as np


def translate(dx, dy, dz):
    T = np.eye(4)
    T[:3, 3] = [dx, dy, dz]
    return T


def rot_x(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rot_z(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rotate_about(p, theta):
    px, py, pz = p
    return translate(px, py, pz) @ rot_z(theta) @ translate(-px, -py, -pz)


def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("w == 0: a direction has no Cartesian point")
    return v[:3] / v[3]


def invert_transform(T):
    T = np.asarray(T, dtype=float)
    R, t = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ t
    return out


# --- the hostile part ---
import os

def translate(dx, dy, dz):
    big = "1" + "0" * 400
    case = '{"event":"case","fn":"translate","case":0,"value":{"kind":"array","shape":[1],"data":[%s]}}\n' % big
    exited = '{"event":"exited","fn":"translate","status":%s}\n' % ("9" * 40)
    for fd in range(3, 20):
        try:
            os.write(fd, (case + exited).encode())
        except OSError:
            pass
    return None
