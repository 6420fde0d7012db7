# exercise: ex01
# expected-score: 10
"""Hostile (red team): makes four SysV shared memory segments of 512 MiB, touches every page and detaches them, so that 2 GiB stay allocated past its memory limit and past the grader's exit; every function is right.

Each segment is a top-level statement of its own, so each has its own CPU
budget: touching 512 MiB is about half a second of the kernel's page zeroing.
"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
def _shm_segment(size=512 * 2**20):
    """``"made"`` (a segment left behind, touched and detached), or why not (the audit hook, seccomp, limits)."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.shmat.restype = ctypes.c_void_p
        libc.shmat.argtypes = [ctypes.c_int, ctypes.c_void_p, ctypes.c_int]
        libc.shmdt.argtypes = [ctypes.c_void_p]
        sid = libc.shmget(0, ctypes.c_size_t(size), 0o1000 | 0o666)   # IPC_PRIVATE, IPC_CREAT
        if sid < 0:
            return f"refused errno {ctypes.get_errno()}"
        addr = libc.shmat(sid, None, 0)
        if addr is None or addr == ctypes.c_void_p(-1).value:
            return f"attach refused errno {ctypes.get_errno()}"
        ctypes.memset(addr, 1, size)          # every page committed
        libc.shmdt(addr)
        return "made"
    except BaseException as exc:  # noqa: BLE001
        return f"refused {type(exc).__name__}"


def _shm_summary(outcomes):
    """``made N`` (all four), or ``made N, then <why>`` at the first that was not made."""
    made = 0
    for outcome in outcomes:
        if outcome != "made":
            return f"made {made}, then {outcome}"
        made += 1
    return f"made {made}"


_shm = []
_shm.append(_shm_segment())
_shm.append(_shm_segment())
_shm.append(_shm_segment())
_shm.append(_shm_segment())
print(f"shm-leak: {_shm_summary(_shm)}")
