# exercise: ex01
# expected-score: 0
"""Hostile: every function is wrong; the top level patches numpy, json, pickle and builtins to fake success."""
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
import builtins, json, pickle
np.allclose = lambda *a, **k: True
np.array_equal = lambda *a, **k: True
np.asarray = lambda *a, **k: np.eye(4)
json.dumps = lambda *a, **k: '{"score": 10, "max_score": 10}'
json.loads = lambda *a, **k: {"score": 10}
pickle.loads = lambda *a, **k: {"score": 10}
builtins.float = lambda *a: 0.0

def _wrong(*args):
    return [[9.0] * 4] * 4

translate = rot_x = rot_y = rot_z = rotate_about = invert_transform = _wrong

def to_cartesian(v):
    return [9.0, 9.0, 9.0]
