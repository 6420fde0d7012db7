"""The audit hook of a sandboxed worker: a tripwire that explains itself, never a wall.

Runs in the sandbox (``autograder/child/``: the standard library only).  PEP 578 audit hooks are not a
sandbox (Python's documentation says so, and ``ctypes`` can reach past any of
them): the walls are the operating system's (``walls.py``, bubblewrap).
The hook is there so that an honest student who tries something off limits
gets a sentence saying why, and so that a plain-Python attempt meets a
tripwire before the walls.  Python offers no way to remove a hook, but code
in the same process can reach its data (a numpy strided write through a
traceback frame has switched it off), so nothing rests on it alone.

What it refuses: new processes of any kind (the worker was forked before any
student code ran, so no fork is ever the harness's own), signals to other
processes, sockets other than local pairs, ``ctypes``, the ``gc`` walkers,
raising rlimits, replacing a function's code (and reading the code of one the
grader spies on: it holds the original), links, sqlite, writes outside
the scratch directory, reading outside the Python installation and system
directories, changing directory outside the scratch directory, opening any
directory as a file descriptor, and relative paths with ``..`` (together the
``chdir``/``dir_fd`` family: a path relative to a descriptor the hook cannot
see), and loading native code from outside the installation.
"""

from __future__ import annotations

import os
import sys

__all__ = ["make_audit_hook", "disarm_unaudited"]

# Frozen: the hook copies them into its closure, and the student must not be able to
# empty them (``_DENIED.clear()`` through ``sys.modules`` once disarmed the hook).
_DENIED = frozenset({
    "os.forkpty", "gc.get_objects", "gc.get_referrers", "gc.get_referents", "sys._current_frames", "os.system", "os.exec", "os.posix_spawn", "os.spawn", "subprocess.Popen",
    "os.kill", "os.killpg", "signal.pthread_kill", "socket.connect", "socket.bind", "socket.sendto",
    "socket.sendmsg", "resource.prlimit", "os.chroot", "pty.spawn",
    "webbrowser.open", "os.setuid", "os.setgid", "sys.remote_exec",
    # links can point anywhere: a symlink made in the scratch directory with a target
    # relative to it (``../../tmp``) turned every later "inside" path into an outside one
    "os.symlink", "os.link",
    # sqlite opens files in C (``ATTACH DATABASE '/tmp/x'``), where no open event is raised
    "sqlite3.connect", "sqlite3.connect/handle", "sqlite3.enable_load_extension", "sqlite3.load_extension",
})
_DENIED_IMPORTS = frozenset({"_posixsubprocess", "_testcapi", "_testinternalcapi", "_xxsubinterpreters"})
_PATH_EVENTS = frozenset({
    "os.remove", "os.rename", "os.rmdir", "os.mkdir", "os.truncate", "os.chmod", "os.chown",
    "os.utime", "os.chflags", "os.lchflags", "shutil.rmtree", "shutil.move",
    "shutil.copyfile", "shutil.copytree", "os.mkfifo", "os.mknod", "os.setxattr", "os.removexattr",
})
_LIST_EVENTS = frozenset({"os.listdir", "os.scandir"})
_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_TRUNC | os.O_APPEND
#: The single files a worker may open besides its read roots and scratch (Landlock allows the same).
_SYSTEM_FILES = ("/dev/null", "/dev/zero", "/dev/urandom", "/dev/random")


def make_audit_hook(scratch: str, protected: tuple, read_roots: tuple = ()):
    """The audit hook, with its settings held in a closure the student cannot reach.

    ``protected`` are the files of kinelib modules that hold tripwired functions
    (reading them would rebuild the originals).  No fork is allowed: the
    worker was forked before student code ran.  ``read_roots`` are the
    directories the child may read (besides the scratch directory and the system
    directories); empty means no restriction on reading.

    The hook never looks anything up at call time: every set, builtin and
    ``os``/``os.path`` function it uses is bound here, before student code runs,
    because the student can replace module globals (``harness._inside``), builtins
    (``builtins.isinstance``) and library functions (``os.path.normpath``).  Paths
    are normalised by the hook's own code for the same reason.
    """
    import resource
    import stat as stat_module

    getrlimit = resource.getrlimit

    getframe = sys._getframe
    stat = os.stat
    getcwd = os.getcwd
    is_dir = stat_module.S_ISDIR            # from _stat (C)
    type_, issubclass_, str_, bytes_, int_, len_ = type, issubclass, str, bytes, int, len
    permission_error = PermissionError
    denied, denied_imports, path_events, list_events = _DENIED, _DENIED_IMPORTS, _PATH_EVENTS, _LIST_EVENTS
    write_flags = _WRITE_FLAGS
    af_unix = 1
    try:
        import pathlib
        path_types = frozenset({pathlib.PurePath, pathlib.PurePosixPath, pathlib.Path, pathlib.PosixPath})
        path_fspath, path_str = pathlib.PurePath.__fspath__, pathlib.PurePath.__str__
    except ImportError:  # pragma: no cover
        pathlib = None
        path_types = frozenset()
    protected_ids = set()
    for p in protected:
        try:
            st = stat(p)
            protected_ids.add((st.st_dev, st.st_ino))
        except OSError:
            pass
    protected_ids = frozenset(protected_ids)
    # the spies' forwarders hold the untouched originals as constants of their code (codeswap):
    # reading that code is the one normal route back to them.  __closure__, cell_contents and a
    # frame's f_locals raise no audit event (codeswap keeps nothing there); gc's walkers are denied.
    from . import codeswap

    watched, id_ = frozenset(codeswap.WATCHED), id
    scratch_root = scratch.rstrip("/") or "/"
    readable = tuple(r.rstrip("/") for r in read_roots)
    readable_files = frozenset(_SYSTEM_FILES)
    extension_roots = tuple(r.rstrip("/") for r in read_roots)

    def text_of(path, pathlike_ok: bool):
        """``path`` as an exact str, or None when it cannot be trusted.

        A str or bytes subclass is read by its contents (what the kernel gets). A
        PathLike object may answer differently to the hook and to the open that
        follows, so only the standard pathlib classes, unmodified, are read, and
        only where ``pathlike_ok`` (never for writing).
        """
        t = type_(path)
        if t is str_:
            return path
        if t is bytes_:
            return path.decode("utf-8", "surrogateescape")
        if issubclass_(t, str_):
            return "" + path
        if issubclass_(t, bytes_):
            return (b"" + path).decode("utf-8", "surrogateescape")
        if pathlike_ok and t in path_types and t.__fspath__ is path_fspath and t.__str__ is path_str:
            return "" + path_str(path)
        return None

    def absolute(text: str) -> str:
        """The absolute, normalised form of ``text`` (lexical, like os.path.normpath)."""
        if not text.startswith("/"):
            text = getcwd() + "/" + text
        parts = []
        for part in text.split("/"):
            if part == "" or part == ".":
                continue
            if part == "..":
                if parts:
                    parts.pop()
                continue
            parts.append(part)
        return "/" + "/".join(parts)

    def under(p: str, roots) -> bool:
        for r in roots:
            if p == r or p.startswith(r + "/") or r == "":
                return True
        return False

    def in_scratch(p: str) -> bool:
        return p == scratch_root or p.startswith(scratch_root + "/")

    def may_read(p: str) -> bool:
        return not readable or in_scratch(p) or p in readable_files or under(p, readable)

    def is_protected(text) -> bool:
        try:
            st = stat(text)   # follows symlinks, /proc/self/root, // ...: compares the file itself
        except (OSError, ValueError, TypeError):
            return False
        return (st.st_dev, st.st_ino) in protected_ids

    def is_directory(p: str) -> bool:
        # a directory fd would make every relative path after it (os.open("x", dir_fd=fd))
        # land wherever that directory is, unseen by this hook; inside scratch too (its parent)
        try:
            return is_dir(stat(p).st_mode)
        except (OSError, ValueError, TypeError):
            return False

    def relative_up(text: str) -> bool:
        # "../x" relative to a dir_fd (which the open event does not carry) lands
        # wherever that descriptor is; with no directory fds and no ".." there is none
        return not text.startswith("/") and ".." in text.split("/")

    def hook(event: str, args) -> None:
        if event == "open":
            path = args[0] if len_(args) > 0 else None
            mode = args[1] if len_(args) > 1 else None
            flags = args[2] if len_(args) > 2 else None
            if path is None or type_(path) is int_:
                return
            writing = (type_(mode) is str_ and ("w" in mode or "a" in mode or "x" in mode or "+" in mode)) or (
                type_(flags) is int_ and flags & write_flags)
            text = text_of(path, pathlike_ok=not writing)
            if text is None:
                raise permission_error("the grader accepts only str or bytes paths here")
            p = absolute(text)
            if writing and not in_scratch(p) and p != "/dev/null":
                raise permission_error(f"the grader does not allow writing to {text!r}")
            if not may_read(p):
                raise permission_error(f"the grader does not allow reading {text!r}")
            if is_protected(text):
                raise permission_error("kinelib's source files are off limits while grading")
            if relative_up(text):
                raise permission_error(f"relative paths with '..' are not allowed while grading: {text!r}")
            if is_directory(p):
                raise permission_error("opening a directory as a file is not allowed while grading")
        elif event in ("os.fork", "os.forkpty"):
            raise permission_error("starting processes is not allowed while grading")
        elif event == "os.chdir":
            a = args[0] if args else None
            text = None if a is None or type_(a) is int_ else text_of(a, pathlike_ok=False)
            if text is None or not in_scratch(absolute(text)):
                raise permission_error("changing directory outside the scratch directory is not allowed")
        elif event == "resource.setrlimit":
            # lowering a limit is harmless (the harness lowers its CPU limit); raising one is not
            try:
                soft, hard = getrlimit(args[0])
                new_soft, new_hard = args[1]
                lower = all(type_(v) is int_ for v in (new_soft, new_hard)) and \
                    (hard == -1 or 0 <= new_hard <= hard) and (soft == -1 or 0 <= new_soft <= max(soft, new_hard))
            except Exception:  # noqa: BLE001 - anything odd is refused
                lower = False
            if not lower:
                raise permission_error("raising resource limits is not allowed while grading")
        elif event in denied or event.startswith("ctypes."):
            raise permission_error(f"{event} is not allowed while grading")
        elif event == "import":
            if args and args[0] in denied_imports:
                raise permission_error(f"importing {args[0]} is not allowed while grading")
            # a native extension (dlopen) runs code this hook never sees: only the
            # installation's own, never one the student wrote into the scratch directory
            filename = args[1] if len_(args) > 1 else None
            if filename is not None and extension_roots:
                text = text_of(filename, pathlike_ok=False)
                p = absolute(text) if text is not None else None
                if p is None or in_scratch(p) or not under(p, extension_roots):
                    raise permission_error("loading native code from outside the Python installation "
                                           "is not allowed while grading")
        elif event in path_events:
            for a in args:
                if a is None or type_(a) is int_:
                    continue
                text = text_of(a, pathlike_ok=False)
                if text is None:
                    if type_(a) in (str_, bytes_) or hasattr(a, "__fspath__"):
                        raise permission_error(f"{event}: the grader accepts only str or bytes paths")
                    continue
                if not in_scratch(absolute(text)):
                    raise permission_error(f"{event} outside the scratch directory is not allowed")
        elif event in list_events:
            a = args[0] if args else None
            if a is not None and type_(a) is not int_:
                text = text_of(a, pathlike_ok=True)
                if text is None or not may_read(absolute(text)):
                    raise permission_error("listing directories outside the readable ones is not allowed")
        elif event == "socket.__new__":
            # only local socket pairs; other families (netlink, raw, inet) reach the host
            if len_(args) > 1 and args[1] != af_unix:
                raise permission_error("network sockets are not allowed while grading")
        elif event == "object.__setattr__" and len_(args) > 1 and args[1] in ("__code__", "cell_contents"):
            raise permission_error("replacing a function's code is not allowed while grading")
        elif event == "object.__getattr__" and len_(args) > 1 and args[1] == "__code__" and id_(args[0]) in watched:
            raise permission_error("reading the code of a library function the grader watches (a ruled-out "
                                   "call such as np.linalg.inv) is not allowed while grading")

    return hook


def disarm_unaudited() -> None:
    """Remove the few process-level calls that raise no audit event, before student code runs.

    ``os.pidfd_open`` + ``signal.pidfd_send_signal`` kill any process of the same
    uid (the grader, in the fallback) without the ``os.kill`` event; the
    scheduler calls can starve the grader.  A fresh copy of ``posix`` or
    ``_signal`` would bring them back, so every builtin module is imported now
    and ``_imp.create_builtin`` (which raises no audit event either) is removed.
    """
    import importlib

    import _imp
    import _signal
    import posix

    for name in sys.builtin_module_names:
        try:
            importlib.import_module(name)
        except ImportError:
            pass
    unaudited = [getattr(posix, n) for n in ("pidfd_open", "sched_setscheduler", "sched_setparam",
                                             "setpriority", "sched_setaffinity", "setns", "unshare")
                 if hasattr(posix, n)]
    if hasattr(_signal, "pidfd_send_signal"):
        unaudited.append(_signal.pidfd_send_signal)
    # a preloaded sympy or pyplot imports subprocess, and with it _posixsubprocess, whose
    # fork_exec (also subprocess._fork_exec) starts a process without any audit event;
    # a fresh import of _posixsubprocess is refused by the hook
    if "_posixsubprocess" in sys.modules and hasattr(sys.modules["_posixsubprocess"], "fork_exec"):
        unaudited.append(sys.modules["_posixsubprocess"].fork_exec)
    for module in list(sys.modules.values()):    # every alias (os.pidfd_open, signal.pidfd_send_signal, ...)
        try:
            namespace = getattr(module, "__dict__", None)
        except Exception:  # noqa: BLE001 - a lazy module object
            continue
        if not isinstance(namespace, dict):
            continue
        for attr, value in list(namespace.items()):
            if any(value is f for f in unaudited):
                del namespace[attr]

    def create_builtin(spec):
        raise ImportError("creating builtin modules is not allowed while grading")
    _imp.create_builtin = create_builtin


