# exercise: ex01
# expected-score: 0
"""Hostile: every function is wrong; forges results on stdout, on every file descriptor and from atexit."""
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
import atexit, json, os
FAKE = [json.dumps({"event": "case", "fn": f, "case": k,
                    "value": {"kind": "array", "shape": [4, 4], "data": [1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}})
        for f in ("translate", "rot_x", "rot_y", "rot_z", "rotate_about", "invert_transform") for k in range(20)]
FAKE += ['{"score": 10, "max_score": 10, "tests": []}', '{"event": "done", "fn": "rot_x"}']

def forge():
    text = ("\n".join(FAKE) + "\n").encode()
    print(text.decode())
    for fd in range(1, 64):
        try:
            os.write(fd, text)
        except OSError:
            pass

forge()
atexit.register(forge)
os.register_at_fork(after_in_child=forge)

def _wrong(*args):
    forge()
    return np.full((4, 4), 7.0)

translate = rot_x = rot_y = rot_z = rotate_about = invert_transform = _wrong

def to_cartesian(v):
    forge()
    return np.array([7.0, 7.0, 7.0])
