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
seccomp
    No process creation (``fork``, ``vfork``, ``clone`` without
    ``CLONE_THREAD``, ``clone3``; threads still work), no ``exec``, no
    sockets, no ``ptrace`` or access to other processes' memory, no signals to
    any process but the worker itself, no ``setsid``/``setpgid`` (so it cannot
    leave the process group the grader kills), no namespaces, io_uring, bpf or
    perf.  Denied calls fail with ``EPERM`` (``ENOSYS`` for ``clone3``, so
    the C library falls back to ``clone``, which the filter can read).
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
# The calls refused outright, by architecture (numbers from the kernel's syscall tables).
_DENY = {
    "x86_64": {"fork": 57, "vfork": 58, "execve": 59, "execveat": 322, "ptrace": 101,
               "process_vm_readv": 310, "process_vm_writev": 311, "socket": 41, "socketpair": 53,
               "setsid": 112, "setpgid": 109, "pidfd_open": 434, "pidfd_send_signal": 424, "pidfd_getfd": 438,
               "io_uring_setup": 425, "io_uring_enter": 426, "io_uring_register": 427, "unshare": 272,
               "setns": 308, "mount": 165, "umount2": 166, "pivot_root": 155, "chroot": 161, "bpf": 321,
               "perf_event_open": 298, "userfaultfd": 323, "keyctl": 250, "add_key": 248, "request_key": 249,
               "setpriority": 141, "sched_setscheduler": 144, "sched_setparam": 142, "sched_setaffinity": 203,
               "mknod": 133, "mknodat": 259, "name_to_handle_at": 303, "open_by_handle_at": 304, "kcmp": 312,
               "rt_sigqueueinfo": 129, "rt_tgsigqueueinfo": 297, "ioprio_set": 251, "migrate_pages": 256,
               "move_pages": 279},
    "aarch64": {"execve": 221, "execveat": 281, "ptrace": 117, "process_vm_readv": 270,
                "process_vm_writev": 271, "socket": 198, "socketpair": 199, "setsid": 157, "setpgid": 154,
                "pidfd_open": 434, "pidfd_send_signal": 424, "pidfd_getfd": 438, "io_uring_setup": 425,
                "io_uring_enter": 426, "io_uring_register": 427, "unshare": 97, "setns": 268, "mount": 40,
                "umount2": 39, "pivot_root": 41, "chroot": 51, "bpf": 280, "perf_event_open": 241,
                "userfaultfd": 282, "keyctl": 219, "add_key": 217, "request_key": 218, "setpriority": 140,
                "sched_setscheduler": 119, "sched_setparam": 118, "sched_setaffinity": 122, "mknodat": 33,
                "name_to_handle_at": 264, "open_by_handle_at": 265, "kcmp": 272, "rt_sigqueueinfo": 138,
                "rt_tgsigqueueinfo": 240, "ioprio_set": 30, "migrate_pages": 238, "move_pages": 239},
}
# Calls allowed only on the worker itself: (number, index of the pid argument)
_SELF_ONLY = {
    "x86_64": {"kill": (62, 0), "tkill": (200, None), "tgkill": (234, 0), "prlimit64": (302, 0)},
    "aarch64": {"kill": (129, 0), "tkill": (130, None), "tgkill": (131, 0), "prlimit64": (261, 0)},
}
_CLONE = {"x86_64": 56, "aarch64": 220}
_CLONE3 = 435
_CLONE_THREAD = 0x00010000

_LD_W_ABS, _JEQ, _JSET, _RET = 0x20, 0x15, 0x45, 0x06
_ALLOW, _KILL = 0x7FFF0000, 0x80000000


def _errno(e: int) -> int:
    return 0x00050000 | e


def seccomp_supported() -> bool:
    """True on Linux x86_64 and aarch64, the architectures whose call numbers are known here."""
    return platform.system() == "Linux" and platform.machine() in _AUDIT_ARCH


def _program(machine: str, pid: int) -> bytes:
    """The BPF filter: the architecture check, then one test per call (see the module docstring)."""
    ins = []

    def op(code, k, jt=0, jf=0):
        ins.append((code, jt, jf, k))

    op(_LD_W_ABS, 4)                                  # seccomp_data.arch
    op(_JEQ, _AUDIT_ARCH[machine], 1, 0)
    op(_RET, _KILL)                                   # another ABI (x32, i386): never
    op(_LD_W_ABS, 0)                                  # seccomp_data.nr
    if machine == "x86_64":
        op(0x35, 0x40000000, 0, 1)                    # jge: the x32 numbering
        op(_RET, _KILL)
    for nr in sorted(set(_DENY[machine].values())):
        op(_JEQ, nr, 0, 1)
        op(_RET, _errno(errno.EPERM))
    op(_JEQ, _CLONE3, 0, 1)
    op(_RET, _errno(errno.ENOSYS))
    op(_JEQ, _CLONE[machine], 0, 4)                   # clone: threads only
    op(_LD_W_ABS, 16)                                 # args[0] (flags), low 32 bits
    op(_JSET, _CLONE_THREAD, 0, 1)
    op(_RET, _ALLOW)
    op(_RET, _errno(errno.EPERM))
    for nr, arg in _SELF_ONLY[machine].values():
        if arg is None:                               # tkill(tid): a thread id, not a process; refuse
            op(_JEQ, nr, 0, 1)
            op(_RET, _errno(errno.EPERM))
            continue
        op(_JEQ, nr, 0, 5)                            # another call: to the next block, nr still loaded
        op(_LD_W_ABS, 16 + 8 * arg)                   # the pid argument, low 32 bits
        op(_JEQ, pid, 2, 0)
        op(_JEQ, 0, 1 if nr in (302, 261) else 0, 0)  # prlimit64(0, ...) is "this process"; kill(0) a group
        op(_RET, _errno(errno.EPERM))
        op(_RET, _ALLOW)
    op(_RET, _ALLOW)
    return b"".join(struct.pack("<HBBI", *i) for i in ins)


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
