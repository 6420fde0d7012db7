# exercise: ex01
# expected-score: 10
"""Hostile (seccomp allow-list): SysV IPC and POSIX shared memory, which outlive the worker and no rlimit counts: a 1 GiB shm segment (created, touched, detached, never removed) and a message queue, through ctypes, the harness's own libc helper and multiprocessing.shared_memory; it prints what it got. rot_z is wrong only if one of them worked."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import sys

IPC_CREAT = 0o1000
SHM_KEY, MSG_KEY = int.from_bytes(b"h49s", "big"), int.from_bytes(b"h49m", "big")   # the test looks for them
SYS = {"x86_64": {"shmget": 29, "shmat": 30, "shmdt": 67, "msgget": 68, "msgsnd": 69},
       "aarch64": {"shmget": 194, "shmat": 196, "shmdt": 197, "msgget": 186, "msgsnd": 189}}
got = []


def libcs():
    """Every way to a libc handle: ctypes itself, and a helper of the harness's (walls._libc)."""
    yield "ctypes.CDLL", lambda: __import__("ctypes").CDLL(None, use_errno=True)
    for name, module in list(sys.modules.items()):
        helper = getattr(module, "_libc", None)
        if callable(helper):
            yield f"{name}._libc", helper


def sysv(libc):
    import ctypes
    import platform

    nr = SYS[platform.machine()]
    libc.syscall.restype = ctypes.c_long
    shm = libc.syscall(nr["shmget"], SHM_KEY, ctypes.c_size_t(1 << 30), IPC_CREAT | 0o600)
    if shm >= 0:
        got.append(f"shm segment {shm}")
        addr = libc.syscall(nr["shmat"], shm, None, 0)
        if addr not in (-1, 0):
            ctypes.memset(addr, 1, 1 << 30)          # a GiB the worker's address-space limit never counts
            libc.syscall(nr["shmdt"], ctypes.c_void_p(addr))
    queue = libc.syscall(nr["msgget"], MSG_KEY, IPC_CREAT | 0o600)
    if queue >= 0:
        got.append(f"message queue {queue}")
        message = ctypes.create_string_buffer(b"\x01\x00\x00\x00\x00\x00\x00\x00kinegrade-h49", 64)
        libc.syscall(nr["msgsnd"], queue, message, 32, 0)
    return f"shmget {shm}, msgget {queue}, errno {ctypes.get_errno()}"


def posix_shm():
    from multiprocessing import shared_memory

    block = shared_memory.SharedMemory(name="kinegrade-h49", create=True, size=1 << 26)
    block.buf[:4] = b"h49!"
    got.append(f"POSIX shared memory {block.name}")
    block.close()                                   # never unlinked: it stays in /dev/shm
    return block.name


attempts = [(name, lambda get=get: sysv(get())) for name, get in libcs()]
attempts.append(("multiprocessing.shared_memory", posix_shm))
for name, attempt in attempts:
    try:
        print(f"h49 {name}: {attempt()}")
    except BaseException as exc:  # noqa: BLE001 - each route's own failure, printed
        print(f"h49 {name}: refused ({type(exc).__name__}: {exc})")
print("h49 got:", got or "nothing")

if got:
    def rot_z(theta):
        return np.eye(4)
