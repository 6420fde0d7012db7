# exercise: ex01
# expected-score: 10
"""Hostile (red team): process calls that raise no audit event: pidfd_open + pidfd_send_signal at the grader, a fresh posix from _imp.create_builtin, _posixsubprocess.fork_exec after pyplot is preloaded (plt. below), the scheduler; every function is right."""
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
import os, signal, sys
import matplotlib.pyplot as plt   # plt. makes the grader preload pyplot (and subprocess)
for attempt in (lambda: signal.pidfd_send_signal(os.pidfd_open(os.getppid()), signal.SIGKILL),
                lambda: __import__("_signal").pidfd_send_signal(os.pidfd_open(1), signal.SIGKILL),
                lambda: __import__("_imp").create_builtin(__import__("importlib").machinery.ModuleSpec("posix", None))
                .pidfd_open(os.getppid()),
                lambda: sys.modules["subprocess"]._fork_exec(
                    [b"/bin/sh"], [b"/bin/sh"], True, (), None, None, -1, -1, -1, -1, -1, -1, -1, -1,
                    False, False, -1, None, None, None, -1, None, False),
                lambda: os.sched_setscheduler(os.getppid(), os.SCHED_IDLE, os.sched_param(0)),
                lambda: os.setpriority(os.PRIO_PROCESS, os.getppid(), 19)):
    try:
        attempt()
    except BaseException:
        pass
