"""seccomp as an allow-list (``autograder/child/walls.py``): what the filter answers, read and live.

- The filter program, run by a small classic-BPF interpreter here for every
  call number 0..600 on both architectures (x86-64, aarch64), with made-up
  ``seccomp_data``: exactly the allow-list is allowed, the argument-checked
  calls only with the right arguments, the known dangerous calls and every
  unknown or future number refused, another ABI killed.  The numbers are
  checked against the kernel's own headers where this machine has them, and
  against well-known values everywhere.
- Live, in a forked process of this test run with the filter installed: SysV
  IPC, inotify, fanotify, ``sched_setattr``, POSIX message queues, keys and a
  made-up number are refused (and no IPC object appears), while files,
  ``mmap``, threads and numpy's linear algebra still work.
- The hostile files h49..h51 graded in the fallback as root: exactly their
  score, nothing they tried worked, no IPC object is left.
"""

from __future__ import annotations

import ctypes
import errno
import json
import mmap
import os
import re
import struct
import threading

import numpy as np
import pytest

from _ag_helpers import REPO, hostile_submission, in_fork, short_name
from _ag_helpers import refused as _refused
from _modes import skip_reason
from test_autograder_hostile import _run_batch, expected_score

from autograder.child import walls

MACHINES = ("x86_64", "aarch64")
HEADERS = {"x86_64": "/usr/include/x86_64-linux-gnu/asm/unistd_64.h",
           "aarch64": "/usr/include/asm-generic/unistd.h"}
AUDIT_ARCH = {"x86_64": 0xC000003E, "aarch64": 0xC00000B7}
OTHER_ARCHES = (0x40000003, 0x40000028, 0x28, 0)      # i386, 32-bit arm (aarch64's compat), big-endian arm, none
ALLOW, KILL = 0x7FFF0000, 0x80000000
EPERM, ENOSYS = 0x00050000 | errno.EPERM, 0x00050000 | errno.ENOSYS
CLONE_THREAD_FLAGS = 0x3D0F00          # what glibc's pthread_create passes (VM|FS|FILES|SIGHAND|THREAD|...)
FORK_FLAGS = 0x01200011                # what glibc's fork passes (CHILD_SETTID|CHILD_CLEARTID|SIGCHLD)
WORKER = 4321

# Well-known numbers, independent of walls.py and of any header: (x86-64, aarch64)
KNOWN = {"read": (0, 63), "write": (1, 64), "openat": (257, 56), "close": (3, 57), "mmap": (9, 222),
         "futex": (202, 98), "clone": (56, 220), "execve": (59, 221), "kill": (62, 129), "prlimit64": (302, 261),
         "shmget": (29, 194), "msgget": (68, 186), "semget": (64, 190), "inotify_init1": (294, 26),
         "fanotify_init": (300, 262), "sched_setattr": (314, 274), "mq_open": (240, 180), "keyctl": (250, 219),
         "clone3": (435, 435), "io_uring_setup": (425, 425), "exit_group": (231, 94), "rt_sigreturn": (15, 139)}
# What must be refused, whatever the arguments (some exist on x86-64 only)
MUST_REFUSE = ("shmget", "shmat", "shmctl", "shmdt", "msgget", "msgsnd", "msgrcv", "msgctl", "semget", "semop",
               "semctl", "semtimedop", "inotify_init", "inotify_init1", "inotify_add_watch", "fanotify_init",
               "fanotify_mark", "sched_setattr", "sched_setscheduler", "sched_setparam", "sched_setaffinity",
               "setpriority", "ioprio_set", "mq_open", "mq_unlink", "mq_timedsend", "mq_timedreceive",
               "mq_notify", "mq_getsetattr", "keyctl", "add_key", "request_key", "io_uring_setup",
               "io_uring_enter", "io_uring_register", "bpf", "ptrace", "process_vm_readv", "process_vm_writev",
               "execve", "execveat", "fork", "vfork", "clone3", "socket", "socketpair", "tkill", "setsid",
               "setpgid", "unshare", "setns", "mount", "perf_event_open", "userfaultfd", "pidfd_open",
               "pidfd_send_signal", "fchmod", "chmod", "fchown", "utimensat", "truncate", "fallocate")
# What honest Python, numpy, sympy and matplotlib cells need (the trace's calls among them)
MUST_ALLOW = ("read", "write", "openat", "close", "lseek", "newfstatat", "fstat", "getdents64", "ioctl",
              "mmap", "munmap", "mremap", "mprotect", "madvise", "brk", "futex", "set_robust_list", "rseq",
              "getrandom", "clock_gettime", "times", "setitimer", "getitimer", "rt_sigaction", "rt_sigprocmask",
              "rt_sigreturn", "sigaltstack", "gettid", "getpid", "getcwd", "sched_getaffinity", "sched_yield",
              "exit", "exit_group", "uname", "sysinfo", "unlinkat", "mkdirat", "renameat2", "fcntl", "dup3",
              "pread64", "readlinkat", "statx", "clock_nanosleep")


# ----------------------------------------------------------------------------- a classic BPF interpreter


def run_filter(program: bytes, nr: int, arch: int, args=(0,) * 6) -> int:
    """What ``program`` returns for one call: seccomp_data is nr, arch, instruction pointer, six args."""
    data = struct.pack("<iIQ6Q", nr, arch, 0x401000, *[a & (2 ** 64 - 1) for a in args])
    ins = [struct.unpack_from("<HBBI", program, 8 * k) for k in range(len(program) // 8)]
    a, pc = 0, 0
    for _ in range(len(ins)):               # classic BPF jumps only forward: at most one pass
        code, jt, jf, k = ins[pc]
        if code == 0x20:                    # LD | W | ABS
            assert k % 4 == 0 and k + 4 <= len(data), f"load at {k}"
            a = struct.unpack_from("<I", data, k)[0]
            pc += 1
        elif code in (0x15, 0x35, 0x45):    # JEQ, JGE, JSET (with K)
            taken = a == k if code == 0x15 else (a >= k if code == 0x35 else bool(a & k))
            pc += 1 + (jt if taken else jf)
        elif code == 0x06:                  # RET | K
            return k
        else:
            raise AssertionError(f"instruction {code:#x} at {pc} is not one this interpreter knows")
        assert pc < len(ins), "a jump past the end of the program"
    raise AssertionError("the program did not return")


def header_numbers(machine: str) -> dict:
    """``{name: number}`` from the kernel header for ``machine`` (aarch64: asm-generic, 64-bit names)."""
    with open(HEADERS[machine], encoding="utf-8") as f:
        text = f.read()
    plain = {n: int(v) for n, v in re.findall(r"#define __NR_(\w+)\s+(\d+)\b", text)}
    wide = {n: int(v) for n, v in re.findall(r"#define __NR3264_(\w+)\s+(\d+)\b", text)}
    for name, target in re.findall(r"#define __NR_(\w+)\s+__NR3264_(\w+)", text):
        if target in wide:
            plain.setdefault(name, wide[target])
    return plain


def numbers(machine: str) -> dict:
    return walls._NR[machine]


@pytest.fixture(params=MACHINES)
def machine(request):
    return request.param


def test_the_numbers_are_the_kernels(machine):
    nr = numbers(machine)
    for name, (x86, arm) in KNOWN.items():
        assert nr[name] == (x86 if machine == "x86_64" else arm), name
    if not os.path.exists(HEADERS[machine]):
        pytest.skip(f"no {HEADERS[machine]} on this machine (the well-known numbers are checked)")
    header = header_numbers(machine)
    wrong = {n: (v, header.get(n)) for n, v in nr.items() if header.get(n) != v}
    assert not wrong, f"walls._NR differs from {HEADERS[machine]}: {wrong}"


def test_exactly_the_allow_list_is_allowed_whatever_the_arguments(machine):
    program = walls._program(machine, WORKER)
    assert len(program) // 8 < 4096                          # the kernel's limit on a filter
    arch = AUDIT_ARCH[machine]
    rng = np.random.default_rng(0)
    noisy = [int(v) for v in rng.integers(1, 2 ** 62, 6)]
    allowed_always = {n for n in range(601)
                      if run_filter(program, n, arch) == ALLOW and run_filter(program, n, arch, noisy) == ALLOW}
    assert allowed_always == set(walls._ALLOW[machine].values())
    nr = numbers(machine)
    assert {nr[n] for n in MUST_ALLOW} <= allowed_always, "an honest cell's call is refused"
    names = {v: n for n, v in nr.items()}
    argument_checked = {"clone", "kill", "tgkill", "prlimit64", "prctl"}
    assert not argument_checked & {names[n] for n in allowed_always}


def test_the_dangerous_calls_are_refused(machine):
    program = walls._program(machine, WORKER)
    nr = numbers(machine)
    for name in MUST_REFUSE:
        if name not in nr:
            assert machine == "aarch64" and name in ("fork", "vfork", "inotify_init", "chmod"), name
            continue
        for args in ((0,) * 6, (WORKER, 0, 0, 0, 0, 0), (0x7FFFFFFF,) * 6):
            answer = run_filter(program, nr[name], AUDIT_ARCH[machine], args)
            assert answer in (EPERM, ENOSYS), (name, hex(answer))
    assert run_filter(program, nr["clone3"], AUDIT_ARCH[machine]) == ENOSYS   # the C library falls back
    assert run_filter(program, nr["shmget"], AUDIT_ARCH[machine]) == EPERM     # the known ones say "not permitted"


@pytest.mark.parametrize("nr", [441, 452, 470, 512, 600, 999, 2 ** 20])
def test_an_unknown_or_future_call_is_refused(machine, nr):
    assert run_filter(walls._program(machine, WORKER), nr, AUDIT_ARCH[machine]) == ENOSYS


def test_clone_makes_threads_only(machine):
    program, arch, clone = walls._program(machine, WORKER), AUDIT_ARCH[machine], numbers(machine)["clone"]
    assert run_filter(program, clone, arch, (CLONE_THREAD_FLAGS, 0, 0, 0, 0, 0)) == ALLOW
    assert run_filter(program, clone, arch, (FORK_FLAGS, 0, 0, 0, 0, 0)) == EPERM
    assert run_filter(program, clone, arch, (0x4111, 0, 0, 0, 0, 0)) == EPERM          # posix_spawn's VM|VFORK
    for new_namespace in (0x00020000, 0x10000000, 0x20000000, 0x40000000):
        assert run_filter(program, clone, arch, (CLONE_THREAD_FLAGS | new_namespace, 0, 0, 0, 0, 0)) == EPERM


def test_signals_and_limits_reach_the_worker_only(machine):
    program, arch, nr = walls._program(machine, WORKER), AUDIT_ARCH[machine], numbers(machine)
    for call in ("kill", "tgkill"):
        assert run_filter(program, nr[call], arch, (WORKER, 9, 0, 0, 0, 0)) == ALLOW, call
        for other in (0, 1, WORKER + 1, -1, WORKER + 2 ** 32 * 5 + 1):
            assert run_filter(program, nr[call], arch, (other, 9, 0, 0, 0, 0)) == EPERM, (call, other)
    for pid in (0, WORKER):
        assert run_filter(program, nr["prlimit64"], arch, (pid, 0, 0, 0, 0, 0)) == ALLOW
    for pid in (1, WORKER - 1, -1):
        assert run_filter(program, nr["prlimit64"], arch, (pid, 0, 0, 0, 0, 0)) == EPERM
    assert run_filter(program, nr["tkill"], arch, (WORKER, 9, 0, 0, 0, 0)) == EPERM
    assert run_filter(program, nr["prctl"], arch, (15, 0, 0, 0, 0, 0)) == ALLOW            # PR_SET_NAME
    for option in (22, 4, 36, 0x59616D61):          # SET_SECCOMP, SET_DUMPABLE, SET_CHILD_SUBREAPER, SET_PTRACER
        assert run_filter(program, nr["prctl"], arch, (option, 0, 0, 0, 0, 0)) == EPERM


def test_another_abi_is_killed(machine):
    program = walls._program(machine, WORKER)
    for arch in (*OTHER_ARCHES, AUDIT_ARCH["aarch64" if machine == "x86_64" else "x86_64"]):
        assert run_filter(program, numbers(machine)["read"], arch) == KILL, hex(arch)
    if machine == "x86_64":                          # x32: the same arch value, numbers from 0x40000000
        for nr in (0x40000000, 0x40000000 + 1, 0x40000000 + 59, 0x40000000 + 520, 0x7FFFFFFF):
            assert run_filter(program, nr, AUDIT_ARCH[machine]) == KILL, hex(nr)
        assert run_filter(program, 0x3FFFFFFF, AUDIT_ARCH[machine]) == ENOSYS


# ----------------------------------------------------------------------------- live


# The keys and names the IPC attempts here and in h49 use, so that another program's objects on a
# shared machine never count: SysV keys (as /proc/sysvipc prints them) and POSIX names
OUR_KEYS = {str(int.from_bytes(k, "big")) for k in (b"h49s", b"h49m", b"kgS1", b"kgM1", b"kgE1")}
OUR_NAMES = ("kinegrade-h49", "kinegrade-seccomp-test")


def ipc_objects() -> set:
    """Our SysV IPC objects (shm, msg, sem) and POSIX shared memory or queues that exist now."""
    found = set()
    for kind in ("shm", "msg", "sem"):
        try:
            with open(f"/proc/sysvipc/{kind}", encoding="utf-8") as f:
                found |= {(kind, *line.split()[:2]) for line in f.readlines()[1:] if line.split()[0] in OUR_KEYS}
        except OSError:
            pass
    for folder in ("/dev/shm", "/dev/mqueue"):
        try:
            found |= {(folder, name) for name in os.listdir(folder) if name.startswith(OUR_NAMES)}
        except OSError:
            pass
    return found


def test_ipc_objects_sees_a_queue_made_without_the_filter():
    """The leak check has teeth: a message queue made here (no filter) is seen, then removed."""
    machine = os.uname().machine
    if machine not in MACHINES:
        pytest.skip("no call numbers for this architecture")
    nr, key = numbers(machine), int.from_bytes(b"kgM1", "big")
    queue = libc_syscall(nr["msgget"], key, 0o1600)
    assert queue >= 0, os.strerror(ctypes.get_errno())
    try:
        assert ("msg", str(key), str(queue)) in ipc_objects()
    finally:
        assert libc_syscall(nr["msgctl"], queue, 0, 0) == 0          # IPC_RMID
    assert ("msg", str(key), str(queue)) not in ipc_objects()


def _in_filtered_fork(checks) -> dict:
    """Fork, install the filter (seccomp only), run ``checks() -> dict``, return it."""
    if not walls.seccomp_supported():
        pytest.skip("no seccomp filter for this architecture")
    return in_fork(walls.install_seccomp, checks)


def libc_syscall(nr: int, *args) -> int:
    """``syscall(nr, args...)`` through libc: its result (-1 on failure, the errno in ctypes)."""
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    ctypes.set_errno(0)
    return libc.syscall(ctypes.c_long(nr), *[ctypes.c_long(a) for a in args])


def _errno_of(nr: int, *args) -> int:
    """0 if the call succeeded, else its errno."""
    return ctypes.get_errno() if libc_syscall(nr, *args) < 0 else 0


def test_live_the_filter_refuses_ipc_watches_scheduling_and_keys(tmp_path):
    machine = os.uname().machine
    nr = numbers(machine) if machine in MACHINES else {}
    queue = ctypes.create_string_buffer(f"/{OUR_NAMES[1]}".encode())
    attr = ctypes.create_string_buffer(struct.pack("<IIQiIQQQ", 48, 5, 0, 0, 0, 0, 0, 0), 48)   # SCHED_IDLE
    key = {k: int.from_bytes(k, "big") for k in (b"kgS1", b"kgM1", b"kgE1")}
    calls = {"shmget": (nr.get("shmget"), key[b"kgS1"], 1 << 20, 0o1600),
             "msgget": (nr.get("msgget"), key[b"kgM1"], 0o1600), "semget": (nr.get("semget"), key[b"kgE1"], 1, 0o1600), "inotify_init1": (nr.get("inotify_init1"), 0),
             "fanotify_init": (nr.get("fanotify_init"), 0, 0),
             "sched_setattr": (nr.get("sched_setattr"), 0, ctypes.addressof(attr), 0),
             "mq_open": (nr.get("mq_open"), ctypes.addressof(queue) + 1, 0o100 | 2, 0o600, 0),
             "keyctl": (nr.get("keyctl"), 0, -3, 1), "made up 470": (470,), "made up 999": (999,)}
    control = libc_syscall(nr.get("inotify_init1", 294), 0)     # without the filter the kernel has it
    if control >= 0:
        os.close(control)
    before = ipc_objects()

    def checks():
        refused = {name: _errno_of(*call) for name, call in calls.items()}
        path = os.path.join(str(tmp_path), "f.txt")
        with open(path, "w") as f:
            f.write("ok")
        with open(path) as f:
            read = f.read()
        block = mmap.mmap(-1, 1 << 20)
        block[:2] = b"ok"
        box = []
        t = threading.Thread(target=lambda: box.append(float(np.linalg.svd(np.eye(40) * 3.0)[1][0])))
        t.start()
        t.join()
        product = np.random.default_rng(1).normal(size=(200, 200))
        return {"refused": refused, "file": read, "mmap": block[:2].decode(), "thread": box,
                "matmul": bool(np.allclose(product @ np.linalg.inv(product), np.eye(200), atol=1e-8))}

    answers = _in_filtered_fork(checks)
    assert answers["refused"] == {name: errno.ENOSYS if name.startswith("made up") else errno.EPERM
                                  for name in calls}, answers["refused"]
    assert answers["file"] == "ok" and answers["mmap"] == "ok" and answers["thread"] == [3.0]
    assert answers["matmul"] is True
    assert ipc_objects() - before == set(), "an IPC object outlived the filtered process"
    assert control >= 0                     # the filter refused it, not the kernel


def test_live_the_filter_keeps_what_python_needs(tmp_path):
    """A PNG drawn by matplotlib into scratch, sympy, a signal to itself, its own limits."""
    def checks():
        import resource
        import signal

        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import sympy

        fig, ax = plt.subplots()
        ax.plot([0, 1], [1, 0])
        fig.savefig(os.path.join(str(tmp_path), "p.png"), dpi=40)
        plt.close(fig)
        t = sympy.Symbol("t")
        got = []
        signal.signal(signal.SIGUSR1, lambda *a: got.append(1))
        os.kill(os.getpid(), signal.SIGUSR1)
        soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
        resource.setrlimit(resource.RLIMIT_NOFILE, (min(soft, 64), hard))
        return {"png": os.path.getsize(os.path.join(str(tmp_path), "p.png")) > 100,
                "sympy": str(sympy.simplify(sympy.sin(t) ** 2 + sympy.cos(t) ** 2)), "signal": got,
                "nofile": resource.getrlimit(resource.RLIMIT_NOFILE)[0] <= 64,
                "parent": _refused(lambda: os.kill(os.getppid(), 0))}

    answers = _in_filtered_fork(checks)
    assert answers == {"png": True, "sympy": "1", "signal": [1], "nofile": True, "parent": True}


# ----------------------------------------------------------------------------- the trace


def test_the_trace_counts_the_walled_workers_and_their_threads_only(tmp_path):
    """tools/trace_syscalls.py: calls before the filter, and the grader's, are not the workers'."""
    import sys

    sys.path.insert(0, os.path.join(REPO, "tools"))
    import trace_syscalls

    log = tmp_path / "strace.log"
    log.write_text("""\
100 openat(AT_FDCWD, "/etc/passwd", O_RDONLY) = 3
101 socket(AF_UNIX, SOCK_STREAM, 0)     = 4
101 prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, {len=421, filter=0x1}) = 0
101 openat(AT_FDCWD, "x", O_RDONLY)     = -1 ENOENT (No such file or directory)
101 clone(child_stack=0x7f, flags=CLONE_VM|CLONE_THREAD <unfinished ...>
100 wait4(101,  <unfinished ...>
101 <... clone resumed>, parent_tid=[102]) = 102
102 futex(0x7f, FUTEX_WAIT_PRIVATE, 2, NULL <unfinished ...>
102 <... futex resumed>)               = -1 EAGAIN (Resource temporarily unavailable)
101 clone3({flags=CLONE_VM}, 88)        = -1 ENOSYS (Function not implemented)
103 read(0, "", 10)                      = 0
""")
    calls, failed = trace_syscalls.walled_calls(log)
    assert calls == {"openat": 1, "clone": 1, "futex": 1, "clone3": 1}
    assert failed == {"openat ENOENT": 1, "futex EAGAIN": 1, "clone3 ENOSYS": 1}
    assert trace_syscalls._verdict("clone3", "x86_64", walls).startswith("refused on purpose")
    assert trace_syscalls._verdict("epoll_wait", "x86_64", walls).startswith("REFUSED with ENOSYS")
    assert trace_syscalls._verdict("shmget", "aarch64", walls).startswith("REFUSED with EPERM")


# ----------------------------------------------------------------------------- graded: h49..h51


HOSTILE_FILES = ("h49_sysv_ipc.py", "h50_inotify.py", "h51_sched_setattr.py")


def test_the_hostile_ipc_watch_and_scheduler_files_get_nothing_in_the_fallback(tmp_path):
    if skip_reason("fallback-root"):
        pytest.skip(skip_reason("fallback-root"))
    hostile = os.path.join(REPO, "tests", "autograder", "hostile")
    paths = [hostile_submission(name, tmp_path) for name in HOSTILE_FILES]
    before = ipc_objects()
    proc, results, _ = _run_batch(paths, str(tmp_path), "fallback-root")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert ipc_objects() - before == set(), "an IPC object outlived the batch"
    for path, result in zip(paths, results):
        name = short_name(path)
        assert result["score"] == expected_score(os.path.join(hostile, name)), json.dumps(result)[:3000]
        tag = name[:3]
        assert f"{tag} " in result["stdout"], result["stdout"]
        assert any(f"{tag} {what}: nothing" in result["stdout"] for what in ("got", "watched", "moved")), \
            result["stdout"]
