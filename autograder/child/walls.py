"""The operating system's walls around one sandboxed worker: Landlock, seccomp, a uid of its own.

A leaf of the child (standard library only, ``ctypes`` for the two system
calls Python has no wrapper for).  The harness applies these to a worker
after it forks and before any student code runs; none can be undone by the
process that applied them, whatever it does afterwards (``ctypes``, patched
modules, a disarmed audit hook).

Landlock (Linux >= 5.13, unprivileged)
    The worker may read the Python installation and the packages it imports,
    read and write its scratch directory, and nothing else: not the grader's
    specs, journal or solutions, not other submissions, not ``/proc`` (so not
    another process's environment), not kinelib's source (already imported).
    ABI 4 adds no TCP connect or bind; ABI 6 scopes signals and abstract unix
    sockets to the worker's own domain.  The ABI is probed, never assumed.
seccomp: an allow-list, per architecture (x86-64, aarch64)
    A worker may make the calls of ``_ALLOWED`` (memory, its descriptors,
    entries in scratch, clocks and timers, its own signals, threads, who it
    is), and a few more on their arguments: ``clone`` for a thread only
    (``CLONE_THREAD``, no new namespace), ``kill``/``tgkill``/``prlimit64`` on
    itself only (``prlimit64(0)`` too), ``prctl`` to name a thread.  Every
    other call fails with ``ENOSYS``, so the C library and Python fall back
    as on an older kernel (``clone3`` -> ``clone``), and a call added to a
    kernel later is refused without anyone listing it.  The ones a hostile
    cell tries (``_REFUSED``: processes, exec, sockets, ``ptrace``, SysV IPC,
    POSIX queues, inotify, fanotify, keys, the scheduler of any process,
    namespaces, io_uring, bpf, changing a file's mode, owner or times,
    ``truncate`` by path, ``fallocate``)
    fail with ``EPERM``, a clearer "not permitted".  Another ABI (i386, x32)
    is killed.

    How the list was made, and how to make it again: ``tools/trace_syscalls.py``
    grades the bundled submissions, the solution and blank notebooks, the
    fairness suite's honest forms and a probe (matplotlib drawing a PNG in
    scratch, sympy, numpy's linear algebra, a thread) in the fallback under
    ``strace -f`` and prints every call the walled workers make, marking any
    the filter refuses; the list is that set (29 calls on x86-64) and what the
    same libraries do on paths the trace may not take (``mremap``, signal
    return, sleeping, ``statx``, ``pread64``, making and removing entries in
    scratch).  Numbers: the kernel's tables (x86-64 ``asm/unistd_64.h``,
    aarch64 ``asm-generic/unistd.h``); ``tools/trace_syscalls.py --numbers``
    checks ``_NR`` against this machine's headers.
A uid of its own
    When the harness is root, the worker becomes a fresh unprivileged uid with
    no groups and no capabilities (:func:`become`).
"""

from __future__ import annotations

import ctypes
import errno
import os
import platform
import struct

__all__ = ["landlock_abi", "Ruleset", "seccomp_supported", "install_seccomp", "no_new_privs", "become"]

_PR_SET_NO_NEW_PRIVS = 38
_PR_SET_SECCOMP = 22
_SECCOMP_MODE_FILTER = 2

_SYS_LANDLOCK_CREATE_RULESET = 444   # the same number on every architecture (new-style syscalls)
_SYS_LANDLOCK_ADD_RULE = 445
_SYS_LANDLOCK_RESTRICT_SELF = 446
_LANDLOCK_CREATE_RULESET_VERSION = 1
_LANDLOCK_RULE_PATH_BENEATH = 1

# Landlock file-system rights, by the ABI that introduced them
_FS = {"EXECUTE": 1, "WRITE_FILE": 2, "READ_FILE": 4, "READ_DIR": 8, "REMOVE_DIR": 16, "REMOVE_FILE": 32,
       "MAKE_CHAR": 64, "MAKE_DIR": 128, "MAKE_REG": 256, "MAKE_SOCK": 512, "MAKE_FIFO": 1024,
       "MAKE_BLOCK": 2048, "MAKE_SYM": 4096, "REFER": 8192, "TRUNCATE": 16384, "IOCTL_DEV": 32768}
_FS_ABI = {"REFER": 2, "TRUNCATE": 3, "IOCTL_DEV": 5}
_NET_BIND_TCP, _NET_CONNECT_TCP = 1, 2
_SCOPE_ABSTRACT_UNIX_SOCKET, _SCOPE_SIGNAL = 1, 2

#: What the worker may do under its read roots, and in its scratch directory.
READ = ("EXECUTE", "READ_FILE", "READ_DIR")
SCRATCH = ("READ_FILE", "READ_DIR", "WRITE_FILE", "REMOVE_DIR", "REMOVE_FILE", "MAKE_DIR", "MAKE_REG",
           "TRUNCATE")
#: The rights that apply to a file (not a directory) in a rule.
_FILE_RIGHTS = ("EXECUTE", "WRITE_FILE", "READ_FILE", "TRUNCATE", "IOCTL_DEV")


def _libc():
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    libc.prctl.restype = ctypes.c_int
    return libc


def _check(result: int, what: str) -> int:
    if result < 0:
        err = ctypes.get_errno()
        raise OSError(err, f"{what}: {os.strerror(err)}")
    return result


def landlock_abi() -> int:
    """The Landlock ABI version this kernel offers (0: none, or not Linux)."""
    if not platform.system() == "Linux":
        return 0
    try:
        libc = _libc()
        abi = libc.syscall(_SYS_LANDLOCK_CREATE_RULESET, None, ctypes.c_size_t(0),
                           ctypes.c_uint32(_LANDLOCK_CREATE_RULESET_VERSION))
    except (OSError, AttributeError):
        return 0
    return int(abi) if abi > 0 else 0


def _mask(names, abi: int) -> int:
    return sum(_FS[n] for n in names if _FS_ABI.get(n, 1) <= abi)


class Ruleset:
    """A Landlock ruleset, built once (in the harness) and applied by each worker.

    Parameters
    ----------
    read : iterable of str
        Directories (or files) the worker may read, with everything beneath.
    write : iterable of str
        Directories the worker may read and write (its scratch directory).
    files : dict
        ``{path: "r" or "rw"}`` single files (``/dev/null``, ``/dev/urandom``).

    A path that does not exist is skipped.  ``abi`` is the ABI used; the
    rights of later ABIs are handled only when the kernel has them.
    """

    def __init__(self, read=(), write=(), files=None):
        self.abi = landlock_abi()
        if not self.abi:
            raise OSError(errno.ENOSYS, "Landlock is not available on this kernel")
        self._libc = _libc()
        handled_fs = _mask(_FS, self.abi)
        handled_net = (_NET_BIND_TCP | _NET_CONNECT_TCP) if self.abi >= 4 else 0
        scoped = (_SCOPE_ABSTRACT_UNIX_SOCKET | _SCOPE_SIGNAL) if self.abi >= 6 else 0
        size = 8 if self.abi < 4 else (16 if self.abi < 6 else 24)
        attr = struct.pack("<QQQ", handled_fs, handled_net, scoped)[:size]
        buf = ctypes.create_string_buffer(attr, len(attr))
        self.fd = _check(self._libc.syscall(_SYS_LANDLOCK_CREATE_RULESET, buf, ctypes.c_size_t(len(attr)),
                                            ctypes.c_uint32(0)), "landlock_create_ruleset")
        self.scopes_signals = self.abi >= 6
        self.blocks_tcp = self.abi >= 4
        for path in read:
            self._allow(path, READ)
        for path in write:
            self._allow(path, SCRATCH)
        for path, how in (files or {}).items():
            self._allow(path, ("READ_FILE", "WRITE_FILE") if how == "rw" else ("READ_FILE",))

    def _allow(self, path: str, rights) -> None:
        try:
            fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
        except OSError:
            return
        try:
            if not os.path.isdir(path):
                rights = [r for r in rights if r in _FILE_RIGHTS]
            mask = _mask(rights, self.abi)
            if not mask:
                return
            rule = ctypes.create_string_buffer(struct.pack("<Qi", mask, fd), 12)   # packed struct
            _check(self._libc.syscall(_SYS_LANDLOCK_ADD_RULE, ctypes.c_int(self.fd),
                                      ctypes.c_int(_LANDLOCK_RULE_PATH_BENEATH), rule, ctypes.c_uint32(0)),
                   f"landlock_add_rule {path}")
        finally:
            os.close(fd)

    def restrict_self(self) -> None:
        """Confine this process (and everything it could start) to the ruleset, for good."""
        no_new_privs()
        _check(self._libc.syscall(_SYS_LANDLOCK_RESTRICT_SELF, ctypes.c_int(self.fd), ctypes.c_uint32(0)),
               "landlock_restrict_self")

    def close(self) -> None:
        try:
            os.close(self.fd)
        except OSError:
            pass


def no_new_privs() -> None:
    """``PR_SET_NO_NEW_PRIVS``: no exec can ever gain privileges (required by both walls)."""
    libc = _libc()
    _check(libc.prctl(_PR_SET_NO_NEW_PRIVS, ctypes.c_ulong(1), ctypes.c_ulong(0), ctypes.c_ulong(0),
                      ctypes.c_ulong(0)), "prctl(NO_NEW_PRIVS)")


# ----------------------------------------------------------------------------- seccomp

_AUDIT_ARCH = {"x86_64": 0xC000003E, "aarch64": 0xC00000B7}

# The calls a worker may make, whatever their arguments (a name an architecture lacks is skipped:
# aarch64 has no open, stat, pipe, ...).  Everything else fails (see _program).
_ALLOWED = {
    # memory
    "memory": ("brk", "mmap", "munmap", "mremap", "mprotect", "madvise", "msync"),
    # descriptors the worker holds; Landlock decides which paths it may open, create or remove
    "files": ("read", "write", "readv", "writev", "pread64", "pwrite64", "preadv", "pwritev", "preadv2",
              "pwritev2", "lseek", "close", "close_range", "open", "openat", "creat", "fstat", "newfstatat",
              "stat", "lstat", "statx", "access", "faccessat", "faccessat2", "getdents64", "readlink",
              "readlinkat", "getcwd", "chdir", "fchdir", "fcntl", "dup", "dup2", "dup3", "ioctl", "pipe",
              "pipe2", "poll", "ppoll", "select", "pselect6", "fsync", "fdatasync", "ftruncate", "fadvise64",
              "statfs", "fstatfs", "sendfile", "copy_file_range", "umask"),
    # making and removing entries (in scratch: Landlock refuses them anywhere else)
    "directories": ("mkdir", "mkdirat", "unlink", "unlinkat", "rmdir", "rename", "renameat", "renameat2"),
    # clocks, sleeping, the CPU and wall-time budgets (setitimer)
    "time": ("clock_gettime", "clock_getres", "clock_nanosleep", "nanosleep", "gettimeofday", "time", "times",
             "getitimer", "setitimer", "getrusage"),
    # signal handling within the worker (sending one: kill, tgkill, below)
    "signals": ("rt_sigaction", "rt_sigprocmask", "rt_sigreturn", "rt_sigpending", "rt_sigsuspend",
                "rt_sigtimedwait", "sigaltstack", "restart_syscall", "pause", "alarm"),
    # threads (clone itself, below), their locks and their end
    "threads": ("futex", "set_robust_list", "set_tid_address", "rseq", "gettid", "sched_yield",
                "sched_getaffinity", "getcpu", "arch_prctl", "exit", "exit_group"),
    # scheduling, read only (a pid may be another process's: reading it changes nothing)
    "scheduling": ("sched_getparam", "sched_getscheduler", "sched_get_priority_max", "sched_get_priority_min",
                   "getpriority"),
    # who and where it is; its own limits (prlimit64, below)
    "identity": ("getpid", "getppid", "getuid", "geteuid", "getgid", "getegid", "getgroups", "getresuid",
                 "getresgid", "getpgrp", "uname", "sysinfo", "getrlimit", "setrlimit", "getrandom"),
}

# Refused with EPERM ("not permitted", a clear failure) rather than ENOSYS: what a hostile cell tries
# (never clone3: the C library falls back to clone only on ENOSYS).  A call in neither list, one
# added to a kernel later included, gets ENOSYS all the same: this list only names the failure.
_REFUSED = (
    "fork", "vfork", "execve", "execveat",                                     # processes, programs
    "ptrace", "process_vm_readv", "process_vm_writev", "process_madvise", "kcmp",   # other processes
    "pidfd_open", "pidfd_send_signal", "pidfd_getfd", "tkill", "rt_sigqueueinfo", "rt_tgsigqueueinfo",
    "socket", "socketpair",                                                    # the network, unix sockets
    "setsid", "setpgid",                                                       # leaving the killed group
    "unshare", "setns", "mount", "umount2", "pivot_root", "chroot",            # namespaces, mounts
    "shmget", "shmat", "shmdt", "shmctl", "msgget", "msgsnd", "msgrcv", "msgctl",   # SysV IPC
    "semget", "semop", "semtimedop", "semctl",
    "mq_open", "mq_unlink", "mq_timedsend", "mq_timedreceive", "mq_notify", "mq_getsetattr",  # POSIX mq
    "inotify_init", "inotify_init1", "inotify_add_watch", "inotify_rm_watch",  # watching others' files
    "fanotify_init", "fanotify_mark",
    "add_key", "request_key", "keyctl",                                        # the kernel's keyrings
    "sched_setscheduler", "sched_setparam", "sched_setattr", "sched_setaffinity",   # others' scheduling
    "setpriority", "ioprio_set", "migrate_pages", "move_pages",
    "io_uring_setup", "io_uring_enter", "io_uring_register", "bpf", "perf_event_open", "userfaultfd",
    "mknod", "mknodat", "name_to_handle_at", "open_by_handle_at",
    # Landlock does not govern these, so a worker with the grader's uid (the fallback as an ordinary user)
    # could change the grader's files' mode, owner or times; truncate by path is Landlock's only from
    # ABI 3; fallocate(FALLOC_FL_KEEP_SIZE) reserves blocks that RLIMIT_FSIZE never counts (a full disk)
    "chmod", "fchmod", "fchmodat", "chown", "fchown", "fchownat", "lchown", "utimensat", "utimes",
    "truncate", "fallocate",
)

# The kernel's numbers (x86-64: asm/unistd_64.h; aarch64: asm-generic/unistd.h, 64-bit names), for
# the names above and the argument-checked calls; `tools/trace_syscalls.py --numbers` checks them.
_NR = {
    "x86_64": {
        "read": 0, "write": 1, "open": 2, "close": 3, "stat": 4, "fstat": 5, "lstat": 6, "poll": 7, "lseek": 8,
        "mmap": 9, "mprotect": 10, "munmap": 11, "brk": 12, "rt_sigaction": 13, "rt_sigprocmask": 14,
        "rt_sigreturn": 15, "ioctl": 16, "pread64": 17, "pwrite64": 18, "readv": 19, "writev": 20, "access": 21,
        "pipe": 22, "select": 23, "sched_yield": 24, "mremap": 25, "msync": 26, "madvise": 28, "shmget": 29,
        "shmat": 30, "shmctl": 31, "dup": 32, "dup2": 33, "pause": 34, "nanosleep": 35, "getitimer": 36,
        "alarm": 37, "setitimer": 38, "getpid": 39, "sendfile": 40, "socket": 41, "socketpair": 53, "clone": 56,
        "fork": 57, "vfork": 58, "execve": 59, "exit": 60, "kill": 62, "uname": 63, "semget": 64, "semop": 65,
        "semctl": 66, "shmdt": 67, "msgget": 68, "msgsnd": 69, "msgrcv": 70, "msgctl": 71, "fcntl": 72,
        "fsync": 74, "fdatasync": 75, "truncate": 76, "ftruncate": 77, "getcwd": 79, "chdir": 80, "fchdir": 81,
        "rename": 82, "mkdir": 83, "rmdir": 84, "creat": 85, "unlink": 87, "readlink": 89, "chmod": 90,
        "fchmod": 91, "chown": 92, "fchown": 93, "lchown": 94, "umask": 95, "gettimeofday": 96, "getrlimit": 97,
        "getrusage": 98, "sysinfo": 99, "times": 100, "ptrace": 101, "getuid": 102, "getgid": 104,
        "geteuid": 107, "getegid": 108, "setpgid": 109, "getppid": 110, "getpgrp": 111, "setsid": 112,
        "getgroups": 115, "getresuid": 118, "getresgid": 120, "rt_sigpending": 127, "rt_sigtimedwait": 128,
        "rt_sigqueueinfo": 129, "rt_sigsuspend": 130, "sigaltstack": 131, "mknod": 133, "statfs": 137,
        "fstatfs": 138, "getpriority": 140, "setpriority": 141, "sched_setparam": 142, "sched_getparam": 143,
        "sched_setscheduler": 144, "sched_getscheduler": 145, "sched_get_priority_max": 146,
        "sched_get_priority_min": 147,
        "pivot_root": 155, "prctl": 157, "arch_prctl": 158, "setrlimit": 160, "chroot": 161, "mount": 165,
        "umount2": 166, "gettid": 186, "tkill": 200, "time": 201, "futex": 202, "sched_setaffinity": 203,
        "sched_getaffinity": 204, "getdents64": 217, "set_tid_address": 218, "restart_syscall": 219,
        "semtimedop": 220, "fadvise64": 221, "clock_gettime": 228, "clock_getres": 229, "clock_nanosleep": 230,
        "exit_group": 231, "tgkill": 234, "utimes": 235, "mq_open": 240, "mq_unlink": 241, "mq_timedsend": 242,
        "mq_timedreceive": 243, "mq_notify": 244, "mq_getsetattr": 245, "add_key": 248, "request_key": 249,
        "keyctl": 250, "ioprio_set": 251, "inotify_init": 253, "inotify_add_watch": 254, "inotify_rm_watch": 255,
        "migrate_pages": 256, "openat": 257, "mkdirat": 258, "mknodat": 259, "fchownat": 260, "newfstatat": 262,
        "unlinkat": 263, "renameat": 264, "readlinkat": 267, "fchmodat": 268, "faccessat": 269, "pselect6": 270,
        "ppoll": 271, "unshare": 272, "set_robust_list": 273, "move_pages": 279, "utimensat": 280,
        "fallocate": 285, "dup3": 292, "pipe2": 293, "inotify_init1": 294, "preadv": 295, "pwritev": 296,
        "rt_tgsigqueueinfo": 297, "perf_event_open": 298, "fanotify_init": 300, "fanotify_mark": 301,
        "prlimit64": 302, "name_to_handle_at": 303, "open_by_handle_at": 304, "setns": 308, "getcpu": 309,
        "process_vm_readv": 310, "process_vm_writev": 311, "kcmp": 312, "sched_setattr": 314, "renameat2": 316,
        "getrandom": 318, "bpf": 321, "execveat": 322, "userfaultfd": 323, "copy_file_range": 326,
        "preadv2": 327, "pwritev2": 328, "statx": 332, "rseq": 334, "pidfd_send_signal": 424,
        "io_uring_setup": 425, "io_uring_enter": 426, "io_uring_register": 427, "pidfd_open": 434, "clone3": 435,
        "close_range": 436, "pidfd_getfd": 438, "faccessat2": 439, "process_madvise": 440,
    },
    "aarch64": {
        "getcwd": 17, "dup": 23, "dup3": 24, "fcntl": 25, "inotify_init1": 26, "inotify_add_watch": 27,
        "inotify_rm_watch": 28, "ioctl": 29, "ioprio_set": 30, "mknodat": 33, "mkdirat": 34, "unlinkat": 35,
        "renameat": 38, "umount2": 39, "mount": 40, "pivot_root": 41, "statfs": 43, "fstatfs": 44, "truncate": 45,
        "ftruncate": 46, "fallocate": 47, "faccessat": 48, "chdir": 49, "fchdir": 50, "chroot": 51, "fchmod": 52,
        "fchmodat": 53, "fchownat": 54, "fchown": 55, "openat": 56, "close": 57, "pipe2": 59, "getdents64": 61,
        "lseek": 62, "read": 63, "write": 64, "readv": 65, "writev": 66, "pread64": 67, "pwrite64": 68,
        "preadv": 69, "pwritev": 70, "sendfile": 71, "pselect6": 72, "ppoll": 73, "readlinkat": 78,
        "newfstatat": 79, "fstat": 80, "fsync": 82, "fdatasync": 83, "utimensat": 88, "exit": 93,
        "exit_group": 94, "set_tid_address": 96, "unshare": 97, "futex": 98, "set_robust_list": 99,
        "nanosleep": 101, "getitimer": 102, "setitimer": 103, "clock_gettime": 113, "clock_getres": 114,
        "clock_nanosleep": 115, "ptrace": 117, "sched_setparam": 118, "sched_setscheduler": 119,
        "sched_getscheduler": 120, "sched_getparam": 121, "sched_setaffinity": 122, "sched_getaffinity": 123,
        "sched_yield": 124, "sched_get_priority_max": 125, "sched_get_priority_min": 126, "restart_syscall": 128,
        "kill": 129, "tkill": 130, "tgkill": 131, "sigaltstack": 132, "rt_sigsuspend": 133, "rt_sigaction": 134,
        "rt_sigprocmask": 135, "rt_sigpending": 136, "rt_sigtimedwait": 137, "rt_sigqueueinfo": 138,
        "rt_sigreturn": 139, "setpriority": 140, "getpriority": 141, "getresuid": 148, "getresgid": 150, "times": 153,
        "setpgid": 154, "setsid": 157, "getgroups": 158, "uname": 160, "getrlimit": 163, "setrlimit": 164,
        "getrusage": 165, "umask": 166, "prctl": 167, "getcpu": 168, "gettimeofday": 169, "getpid": 172,
        "getppid": 173, "getuid": 174, "geteuid": 175, "getgid": 176, "getegid": 177, "gettid": 178,
        "sysinfo": 179, "mq_open": 180, "mq_unlink": 181, "mq_timedsend": 182, "mq_timedreceive": 183,
        "mq_notify": 184, "mq_getsetattr": 185, "msgget": 186, "msgctl": 187, "msgrcv": 188, "msgsnd": 189,
        "semget": 190, "semctl": 191, "semtimedop": 192, "semop": 193, "shmget": 194, "shmctl": 195,
        "shmat": 196, "shmdt": 197, "socket": 198, "socketpair": 199, "brk": 214, "munmap": 215, "mremap": 216,
        "add_key": 217, "request_key": 218, "keyctl": 219, "clone": 220, "execve": 221, "mmap": 222,
        "fadvise64": 223, "mprotect": 226, "msync": 227, "madvise": 233, "migrate_pages": 238, "move_pages": 239,
        "rt_tgsigqueueinfo": 240, "perf_event_open": 241, "prlimit64": 261, "fanotify_init": 262,
        "fanotify_mark": 263, "name_to_handle_at": 264, "open_by_handle_at": 265, "setns": 268,
        "process_vm_readv": 270, "process_vm_writev": 271, "kcmp": 272, "sched_setattr": 274, "renameat2": 276,
        "getrandom": 278, "bpf": 280, "execveat": 281, "userfaultfd": 282, "copy_file_range": 285,
        "preadv2": 286, "pwritev2": 287, "statx": 291, "rseq": 293, "pidfd_send_signal": 424,
        "io_uring_setup": 425, "io_uring_enter": 426, "io_uring_register": 427, "pidfd_open": 434, "clone3": 435,
        "close_range": 436, "pidfd_getfd": 438, "faccessat2": 439, "process_madvise": 440,
    },
}


def _numbers(machine: str, names) -> dict:
    return {n: _NR[machine][n] for n in names if n in _NR[machine]}


#: ``{machine: {name: number}}``: the calls allowed whatever their arguments.
_ALLOW = {m: _numbers(m, [n for group in _ALLOWED.values() for n in group]) for m in _NR}
#: ``{machine: {name: number}}``: the calls refused with EPERM.
_DENY = {m: _numbers(m, _REFUSED) for m in _NR}
# Calls allowed only on the worker itself: {name: index of the pid argument}; pid 0 means "this
# process" only for prlimit64 (for kill it is the whole process group)
_SELF_ONLY = {m: {n: (_NR[m][n], arg) for n, arg in (("kill", 0), ("tgkill", 0), ("prlimit64", 0))}
              for m in _NR}
_CLONE = {m: _NR[m]["clone"] for m in _NR}
_PRCTL = {m: _NR[m]["prctl"] for m in _NR}
_CLONE_THREAD = 0x00010000
# clone's namespace flags (NEWNS, NEWCGROUP, NEWUTS, NEWIPC, NEWUSER, NEWPID, NEWNET): never, thread or not
_CLONE_NEW = 0x00020000 | 0x02000000 | 0x04000000 | 0x08000000 | 0x10000000 | 0x20000000 | 0x40000000
_PR_SET_NAME, _PR_GET_NAME = 15, 16    # a thread naming itself (Python 3.14's threading does)

_LD_W_ABS, _JEQ, _JGE, _JSET, _RET = 0x20, 0x15, 0x35, 0x45, 0x06
_RET_ALLOW, _RET_KILL = 0x7FFF0000, 0x80000000   # SECCOMP_RET_ALLOW, SECCOMP_RET_KILL_THREAD
_X32_BIT = 0x40000000
# seccomp_data: nr at 0, arch at 4, instruction pointer at 8, args[i] at 16 + 8 i (low word first)
_NR_AT, _ARCH_AT, _ARGS_AT = 0, 4, 16


def _errno(e: int) -> int:
    return 0x00050000 | e       # SECCOMP_RET_ERRNO


def seccomp_supported() -> bool:
    """True on Linux x86_64 and aarch64, the architectures whose call numbers are known here."""
    return platform.system() == "Linux" and platform.machine() in _AUDIT_ARCH


def _program(machine: str, pid: int) -> bytes:
    """The BPF filter: the architecture check, the argument-checked calls, the allow-list, then ENOSYS.

    Each test is "this number? then answer", so no jump is longer than a
    block (classic BPF jumps are 8 bits); the kernel's per-number cache makes
    the allowed calls cost nothing after the first.
    """
    ins = []

    def op(code, k, jt=0, jf=0):
        ins.append((code, jt, jf, k))

    op(_LD_W_ABS, _ARCH_AT)
    op(_JEQ, _AUDIT_ARCH[machine], 1, 0)
    op(_RET, _RET_KILL)                               # another ABI (i386 on x86-64): never
    op(_LD_W_ABS, _NR_AT)
    if machine == "x86_64":
        op(_JGE, _X32_BIT, 0, 1)                      # the x32 numbering
        op(_RET, _RET_KILL)
    _clone_block(op, _CLONE[machine])
    _prctl_block(op, _PRCTL[machine])
    for nr, arg in _SELF_ONLY[machine].values():
        _self_only_block(op, nr, arg, pid, pid_zero_is_self=nr == _SELF_ONLY[machine]["prlimit64"][0])
    for nr in sorted(_ALLOW[machine].values()):
        op(_JEQ, nr, 0, 1)
        op(_RET, _RET_ALLOW)
    for nr in sorted(_DENY[machine].values()):
        op(_JEQ, nr, 0, 1)
        op(_RET, _errno(errno.EPERM))
    op(_RET, _errno(errno.ENOSYS))                    # everything else, clone3 and every later call included
    return b"".join(struct.pack("<HBBI", *i) for i in ins)


def _clone_block(op, nr: int) -> None:
    """clone: a thread (CLONE_THREAD) in no new namespace, else EPERM; another call skips the block."""
    op(_JEQ, nr, 0, 5)
    op(_LD_W_ABS, _ARGS_AT)                           # flags, low 32 bits (the kernel reads no more)
    op(_JSET, _CLONE_NEW, 2, 0)
    op(_JSET, _CLONE_THREAD, 0, 1)
    op(_RET, _RET_ALLOW)
    op(_RET, _errno(errno.EPERM))


def _prctl_block(op, nr: int) -> None:
    """prctl: a thread's name only (PR_SET_NAME, PR_GET_NAME), else EPERM."""
    op(_JEQ, nr, 0, 5)
    op(_LD_W_ABS, _ARGS_AT)
    op(_JEQ, _PR_SET_NAME, 2, 0)
    op(_JEQ, _PR_GET_NAME, 1, 0)
    op(_RET, _errno(errno.EPERM))
    op(_RET, _RET_ALLOW)


def _self_only_block(op, nr: int, arg: int, pid: int, pid_zero_is_self: bool) -> None:
    """A call whose pid argument must be this worker (or 0 where 0 means "this process"), else EPERM."""
    op(_JEQ, nr, 0, 5)                                # another call: past the block, nr still loaded
    op(_LD_W_ABS, _ARGS_AT + 8 * arg)                 # the pid, low 32 bits (a pid_t)
    op(_JEQ, pid, 2, 0)
    op(_JEQ, 0, 1 if pid_zero_is_self else 0, 0)
    op(_RET, _errno(errno.EPERM))
    op(_RET, _RET_ALLOW)


def install_seccomp() -> None:
    """Install the filter on this process (its threads made later inherit it); it cannot be removed."""
    machine = platform.machine()
    if not seccomp_supported():
        raise OSError(errno.ENOSYS, f"no seccomp filter for {machine}")
    prog = _program(machine, os.getpid())
    buf = ctypes.create_string_buffer(prog, len(prog))
    fprog = struct.pack("<HxxxxxxQ", len(prog) // 8, ctypes.addressof(buf))
    fbuf = ctypes.create_string_buffer(fprog, len(fprog))
    no_new_privs()
    libc = _libc()
    _check(libc.prctl(_PR_SET_SECCOMP, ctypes.c_ulong(_SECCOMP_MODE_FILTER), fbuf, ctypes.c_ulong(0),
                      ctypes.c_ulong(0)), "prctl(SECCOMP)")


def become(uid: int) -> None:
    """Root only: become ``uid`` (and gid ``uid``) with no groups; the kernel clears every capability."""
    os.setgroups([])
    os.setresgid(uid, uid, uid)
    os.setresuid(uid, uid, uid)
    if os.getuid() != uid or os.geteuid() != uid or os.getgid() != uid:
        raise OSError(errno.EPERM, "could not drop to the worker's uid")
