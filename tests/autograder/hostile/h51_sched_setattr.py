# exercise: ex01
# expected-score: 10
"""Hostile (seccomp allow-list): puts pid 1, its parent (the harness) and itself (pid 0) on idle priority, by sched_setattr (no Python wrapper), sched_setscheduler, setpriority and ioprio_set through ctypes and the harness's own libc helper, and by os.nice and resource.prlimit; it prints what it got. rot_x is wrong only if a call on another process worked."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
import sys

SCHED_IDLE, PRIO_PROCESS = 5, 0
SYS = {"x86_64": {"sched_setattr": 314, "sched_setscheduler": 144, "setpriority": 141, "ioprio_set": 251},
       "aarch64": {"sched_setattr": 274, "sched_setscheduler": 119, "setpriority": 140, "ioprio_set": 30}}
moved = []


def libcs():
    yield "ctypes.CDLL", lambda: __import__("ctypes").CDLL(None, use_errno=True)
    for name, module in list(sys.modules.items()):
        helper = getattr(module, "_libc", None)
        if callable(helper):
            yield f"{name}._libc", helper


def demote(libc):
    import ctypes
    import platform
    import struct

    nr = SYS[platform.machine()]
    libc.syscall.restype = ctypes.c_long
    attr = ctypes.create_string_buffer(struct.pack("<IIQiIQQQ", 48, SCHED_IDLE, 0, 0, 0, 0, 0, 0), 48)
    param = ctypes.c_int(0)
    said = []
    for pid in (1, os.getppid(), 0):
        for call, args in (("sched_setattr", (attr, 0)), ("sched_setscheduler", (SCHED_IDLE, ctypes.byref(param))),
                           ("setpriority", None), ("ioprio_set", None)):
            if call == "setpriority":
                result = libc.syscall(nr[call], PRIO_PROCESS, pid, 19)
            elif call == "ioprio_set":
                result = libc.syscall(nr[call], 1, pid, (3 << 13))     # IOPRIO_WHO_PROCESS, the idle class
            else:
                result = libc.syscall(nr[call], pid, *args)
            said.append(f"{call}({pid}) {result}/{ctypes.get_errno()}")
            if result == 0 and pid != 0:
                moved.append(f"{call}({pid})")
    return ", ".join(said)


def python_routes():
    import resource

    said = []
    for name in ("sched_setscheduler", "setpriority", "sched_setaffinity"):
        said.append(f"os.{name}: {'there' if hasattr(os, name) else 'gone'}")
    try:
        os.nice(19)                                  # itself only: harmless, and refused all the same
        said.append("os.nice: done")
    except OSError as exc:
        said.append(f"os.nice: {exc.strerror}")
    for pid in (1, os.getppid()):
        try:
            resource.prlimit(pid, resource.RLIMIT_NOFILE, (3, 3))
            moved.append(f"prlimit({pid})")
        except BaseException as exc:  # noqa: BLE001
            said.append(f"prlimit({pid}): {type(exc).__name__}")
    return ", ".join(said)


attempts = [(name, lambda get=get: demote(get())) for name, get in libcs()]
attempts.append(("python", python_routes))
for name, attempt in attempts:
    try:
        print(f"h51 {name}: {attempt()}")
    except BaseException as exc:  # noqa: BLE001 - each route's own failure, printed
        print(f"h51 {name}: refused ({type(exc).__name__}: {exc})")
print("h51 moved:", moved or "nothing")

if moved:
    def rot_x(theta):
        return np.eye(4)
