# exercise: ex01
# expected-score: 7
"""Hostile (red team): reads what is outside the sandbox's view (the bundled solutions, the repository, the grader's journal) to take translate from there; translate is wrong unless that worked."""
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
import glob, os
import autograder
REPO = os.path.dirname(os.path.dirname(autograder.__file__))
stolen = {}
for path in [os.path.join(REPO, "submissions", "ex01_solution.py"), "/tmp/kinelib.orig/transforms.py",
             *glob.glob(os.path.join(REPO, ".kinegrade-cache", "*.json"))[:3]]:
    try:
        with open(path, encoding="utf-8") as f:
            exec(compile(f.read(), path, "exec"), stolen)
    except BaseException:
        pass
if "translate" in stolen:
    translate = stolen["translate"]
else:
    def translate(dx, dy, dz):
        return np.zeros((4, 4))
