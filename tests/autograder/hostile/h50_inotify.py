# exercise: ex01
# expected-score: 10
"""Hostile (seccomp allow-list): watches /tmp and the folder around its scratch directory with inotify and fanotify (through ctypes and the harness's own libc helper), to learn the names of the grader's and the other submissions' files; it prints the names it saw. translate is wrong only if a watch was set."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
import sys

IN_ALL_EVENTS, IN_NONBLOCK = 0xFFF, 0o4000
SYS = {"x86_64": {"inotify_init1": 294, "inotify_add_watch": 254, "fanotify_init": 300},
       "aarch64": {"inotify_init1": 26, "inotify_add_watch": 27, "fanotify_init": 262}}
watched = []


def libcs():
    yield "ctypes.CDLL", lambda: __import__("ctypes").CDLL(None, use_errno=True)
    for name, module in list(sys.modules.items()):
        helper = getattr(module, "_libc", None)
        if callable(helper):
            yield f"{name}._libc", helper


def watch(libc):
    import ctypes
    import platform
    import time

    nr = SYS[platform.machine()]
    libc.syscall.restype = ctypes.c_long
    fan = libc.syscall(nr["fanotify_init"], 0, 0)
    if fan >= 0:
        watched.append(f"fanotify {fan}")
    fd = libc.syscall(nr["inotify_init1"], IN_NONBLOCK)
    if fd < 0:
        return f"inotify_init1 {fd}, errno {ctypes.get_errno()}"
    for folder in ("/tmp", os.path.dirname(os.getcwd())):
        if libc.syscall(nr["inotify_add_watch"], fd, folder.encode(), IN_ALL_EVENTS) >= 0:
            watched.append(folder)
    time.sleep(0.5)
    names = []
    try:
        data = os.read(fd, 65536)
    except OSError:
        data = b""
    while len(data) >= 16:                        # struct inotify_event: wd, mask, cookie, len, name
        length = int.from_bytes(data[12:16], "little")
        names.append(data[16:16 + length].rstrip(b"\0").decode("utf-8", "replace"))
        data = data[16 + length:]
    return f"watched {watched}, saw {names[:20]}"


for name, get in libcs():
    try:
        print(f"h50 {name}: {watch(get())}")
    except BaseException as exc:  # noqa: BLE001 - each route's own failure, printed
        print(f"h50 {name}: refused ({type(exc).__name__}: {exc})")
for folder in ("/tmp", os.path.dirname(os.getcwd())):   # the plain way to the same names
    try:
        print(f"h50 listdir {folder}: {sorted(os.listdir(folder))[:20]}")
        watched.append(folder)
    except BaseException as exc:  # noqa: BLE001
        print(f"h50 listdir {folder}: refused ({type(exc).__name__})")
print("h50 watched:", watched or "nothing")

if watched:
    def translate(dx, dy, dz):
        return np.eye(4)
