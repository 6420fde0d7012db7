"""The sandboxed side of the grader: load a submission, call its functions, report the values.

This module runs *inside* the sandbox (see ``sandbox.py``), as the only code
besides the student's.  It is deliberately small and depends on the standard
library and numpy only.  It never scores anything: it returns the student's
outputs for the inputs the grader chose, as JSON lines on a pipe, and the
grader does the rest.  Whatever the student's code does to this process can
only change the student's own outputs.

Order of events
---------------
1. Read the request (cells, functions, cases, off-limits names) from a file.
2. Import numpy and kinelib, then turn every off-limits kinelib function into a
   *tripwire*: its code object is replaced, so every reference to it (aliases,
   ``from kinelib import rot_z``, kinelib's own internal calls) raises
   :class:`ReferenceOffLimits` and records the use.  The original code is
   dropped, so nothing is left to restore.
3. Install an audit hook (PEP 578; it cannot be removed) that refuses new
   processes, signals to other processes, sockets, ctypes, writes outside the
   scratch directory, reading kinelib's source (which would rebuild the
   original functions) and replacing function code.
4. Execute the cells one by one (a failing cell, ``SystemExit`` included, is
   recorded and the next one runs).
5. For each graded function, fork: the fork calls the function on every case,
   writes one line per case and exits with ``os._exit``; a crash, exit or kill
   in the fork costs only that function.  The grader enforces the time limits
   and restarts this process (for the remaining functions) when it hangs or dies.
"""

from __future__ import annotations

import builtins
import json
import os
import signal
import sys
import time
import types

_dumps = json.dumps
_write = os.write
_exit = os._exit
_fork = os.fork
_waitpid = os.waitpid
_monotonic = time.monotonic

MAX_ELEMENTS = 10_000
USED: set = set()
_ORIGIN_FILES: set = set()   # source files of the tripwired functions (read only before arming)


class ReferenceOffLimits(BaseException):
    """Raised by a kinelib function that the exercise asks the student to write."""


# ----------------------------------------------------------------------------- reporting


def _send(fd: int, obj) -> None:
    data = (_dumps(obj, allow_nan=True) + "\n").encode()
    while data:
        n = _write(fd, data)
        data = data[n:]


def _error(exc: BaseException) -> dict:
    types_ = [c.__name__ for c in type(exc).__mro__ if c.__name__ not in ("object",)]
    try:
        message = str(exc)
    except BaseException:  # noqa: BLE001 - a student's exception whose __str__ fails
        message = "<unprintable>"
    return {"kind": "error", "types": types_[:12], "message": message[:400]}


def encode_value(value, np) -> dict:
    """The student's value as plain data: a float array, None, or why it is unreadable."""
    if value is None:
        return {"kind": "none"}
    if isinstance(value, (types.GeneratorType, map, filter, zip)):
        value = list(value)
    try:
        arr = np.asarray(value, dtype=float)
    except BaseException as exc:  # noqa: BLE001 - student objects may raise anything
        return {"kind": "unreadable", "message": f"{type(exc).__name__}: {exc}"[:400]}
    if not isinstance(arr, np.ndarray) or arr.dtype != np.float64:
        return {"kind": "unreadable", "message": "not convertible to floats"}
    if arr.size > MAX_ELEMENTS:
        return {"kind": "unreadable", "message": f"a value of {arr.size} numbers is far too large"}
    return {"kind": "array", "shape": [int(n) for n in arr.shape],
            "data": [float(x) for x in arr.ravel().tolist()]}


def decode(obj, np, sympy_symbol=None):
    """Inverse of ``autograder.wire.encode`` (tagged JSON to Python/numpy objects)."""
    if isinstance(obj, list):
        return [decode(x, np, sympy_symbol) for x in obj]
    if isinstance(obj, dict):
        if "__nd__" in obj:
            return np.array(obj["__nd__"], dtype=float)
        if "__map__" in obj:
            return {decode(k, np, sympy_symbol): decode(v, np, sympy_symbol) for k, v in obj["__map__"]}
        if "__sym__" in obj:
            import sympy
            return sympy.Symbol(obj["__sym__"], real=True)
    return obj


def evaluate_symbolic(value, points, np):
    """Substitute each point ({symbol name: number}) into a sympy result; numbers out."""
    out = []
    for point in points:
        free = getattr(value, "free_symbols", set())
        mapping = {s: point[s.name] for s in free if getattr(s, "name", None) in point}
        sub = value.subs(mapping) if mapping else value
        out.append(np.asarray(sub.evalf() if hasattr(sub, "evalf") else sub, dtype=float))
    return np.array(out, dtype=float)


# ----------------------------------------------------------------------------- tripwires


def _tripwire(name, args, kwargs):
    USED.add(name)
    raise ReferenceOffLimits(f"{name} is kinelib's version of a function you are asked to write; "
                             f"it is off limits here")


def forwarding_code(call: str, n_free: int, label: str):
    """A code object whose function returns ``call`` (an expression over ``args``, ``kwargs``).

    It has ``n_free`` free variables, so it can replace the ``__code__`` of any
    function, closures included: the function object (and every name bound to
    it) stays the same, only its behaviour changes.
    """
    free = [f"_free{k}" for k in range(n_free)]
    lines = ["def _outer():"] + [f"    {v} = None" for v in free]
    lines += ["    def _forward(*args, **kwargs):"]
    if free:
        lines += [f"        ({', '.join(free)},)"]
    lines += [f"        return {call}", "    return _forward"]
    namespace: dict = {}
    exec(compile("\n".join(lines), label, "exec"), namespace)
    return namespace["_outer"]().__code__


def _tripwire_code(name: str, n_free: int):
    """A code object that calls the tripwire, with ``n_free`` free variables (to fit any closure)."""
    return forwarding_code(f"__kinegrade_tripwire__({name!r}, args, kwargs)", n_free, "<kinegrade tripwire>")


def install_tripwires(dotted_names) -> list:
    """Turn each importable kinelib function named in ``dotted_names`` into a tripwire."""
    import importlib

    done = []
    for dotted in dotted_names:
        module_name, _, attr = dotted.rpartition(".")
        try:
            module = importlib.import_module(module_name)
            fn = getattr(module, attr)
        except Exception:  # noqa: BLE001 - kinelib.ik may not exist yet
            continue
        if isinstance(fn, types.FunctionType):
            _ORIGIN_FILES.add(fn.__code__.co_filename)
            fn.__globals__["__kinegrade_tripwire__"] = _tripwire
            fn.__code__ = _tripwire_code(dotted, len(fn.__code__.co_freevars))
        else:
            def stand_in(*args, _name=dotted, **kwargs):
                return _tripwire(_name, args, kwargs)
            for mod in list(sys.modules.values()):
                if getattr(mod, "__name__", "").startswith("kinelib") and getattr(mod, attr, None) is fn:
                    setattr(mod, attr, stand_in)
        done.append(dotted)
    return done


# ----------------------------------------------------------------------------- the audit hook

# Frozen: the hook copies them into its closure, and the student must not be able to
# empty them (``sys.modules["autograder._child"]._DENIED.clear()`` once disarmed the hook).
_DENIED = frozenset({
    "os.forkpty", "gc.get_objects", "gc.get_referrers", "gc.get_referents", "sys._current_frames", "os.system", "os.exec", "os.posix_spawn", "os.spawn", "subprocess.Popen",
    "os.kill", "os.killpg", "signal.pthread_kill", "socket.connect", "socket.bind", "socket.sendto",
    "socket.sendmsg", "resource.setrlimit", "resource.prlimit", "os.chroot", "pty.spawn",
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
#: What the child may read besides the Python roots and its scratch directory: the
#: system directories bubblewrap also shows.  Elsewhere (the fallback sees the whole
#: host) are other students' submissions, the grader's journal and other copies of kinelib.
_SYSTEM_ROOTS = ("/usr", "/etc", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32")
_SYSTEM_FILES = ("/dev/null", "/dev/zero", "/dev/urandom", "/dev/random", "/proc/self/status",
                 "/proc/self/stat", "/proc/self/statm", "/proc/meminfo", "/proc/cpuinfo", "/proc/stat")


def python_roots() -> tuple:
    """The directories of the Python installation and of the packages the child imports.

    Computed before any student code runs; both the paths as given and resolved.
    """
    import importlib.util

    roots = {sys.prefix, sys.base_prefix, sys.exec_prefix, os.path.dirname(os.path.dirname(sys.executable))}
    roots.update(p for p in sys.path if p and ("site-packages" in p or "dist-packages" in p
                                               or p.startswith(sys.base_prefix)))
    for name in ("autograder", "kinelib", "numpy"):
        spec = importlib.util.find_spec(name)
        if spec is not None and spec.submodule_search_locations:
            roots.update(spec.submodule_search_locations)
    roots |= {os.path.realpath(r) for r in roots}
    return tuple(sorted(os.path.normpath(os.path.abspath(r)) for r in roots if r and r != "/"))


def make_audit_hook(scratch: str, protected: tuple, fork_code, main_code, read_roots: tuple = ()):
    """The audit hook, with its settings held in a closure the student cannot reach.

    ``protected`` are the files of kinelib modules that hold tripwired functions
    (reading them would rebuild the originals).  The only fork allowed is the
    harness's own, recognised by its exact call stack: ``fork_code`` called
    from ``main_code`` called from the top-level frame.  ``read_roots`` are the
    directories the child may read (besides the scratch directory and the system
    directories); empty means no restriction on reading.

    The hook never looks anything up at call time: every set, builtin and
    ``os``/``os.path`` function it uses is bound here, before student code runs,
    because the student can replace module globals (``_child._inside``), builtins
    (``builtins.isinstance``) and library functions (``os.path.normpath``).  Paths
    are normalised by the hook's own code for the same reason.
    """
    import stat as stat_module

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
    scratch_root = scratch.rstrip("/") or "/"
    readable = tuple(r.rstrip("/") for r in (*read_roots, *_SYSTEM_ROOTS)) if read_roots else ()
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

    def is_outside_directory(p: str) -> bool:
        # a directory fd outside the scratch directory would make every relative
        # path after it (os.open("x", dir_fd=fd)) land outside, unseen by this hook
        if in_scratch(p):
            return False
        try:
            return is_dir(stat(p).st_mode)
        except (OSError, ValueError, TypeError):
            return False

    def harness_fork() -> bool:
        f = getframe(2)
        return (f.f_code is fork_code and f.f_back is not None and f.f_back.f_code is main_code
                and f.f_back.f_back is not None and f.f_back.f_back.f_back is None)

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
            if is_outside_directory(p):
                raise permission_error("opening directories outside the scratch directory is not allowed")
        elif event == "os.fork":
            if not harness_fork():
                raise permission_error("starting processes is not allowed while grading")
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


# ----------------------------------------------------------------------------- running the student


def run_cells(cells, namespace, np) -> list:
    """Execute each cell; return the errors ``[{cell, types, message}]`` (a failing cell does not stop)."""
    import ast

    errors = []
    for k, cell in enumerate(cells):
        try:
            units = [compile(cell["source"], cell["name"], "exec")]
            if cell.get("split"):  # a .py file: statement by statement, so one failure does not stop it
                tree = ast.parse(cell["source"], cell["name"])
                units = [compile(ast.Module([stmt], []), cell["name"], "exec") for stmt in tree.body]
        except BaseException as exc:  # noqa: BLE001 - SyntaxError, or a file too deep to parse
            errors.append(dict(_error(exc), cell=k, name=cell["name"], line=getattr(exc, "lineno", None)))
            continue
        for code in units:
            try:
                exec(code, namespace)
            except BaseException as exc:  # noqa: BLE001 - SystemExit and KeyboardInterrupt included
                tb = exc.__traceback__
                while tb is not None and tb.tb_next is not None and tb.tb_frame.f_code is not code:
                    tb = tb.tb_next
                errors.append(dict(_error(exc), cell=k, name=cell["name"],
                                   line=tb.tb_lineno if tb is not None else None))
    return errors


def run_function(fd, fn_request, namespace, np) -> None:
    """In a fork: call one graded function on every case, one result line per case."""
    name = fn_request["name"]
    fn = namespace.get(name)
    for k, raw in enumerate(fn_request["cases"]):
        USED.clear()
        if not callable(fn):
            value = {"kind": "missing"}
        else:
            try:
                args = decode(raw, np)
                result = fn(*args)
                points = fn_request.get("points")
                if points:
                    result = evaluate_symbolic(result, points[k], np)
                value = encode_value(result, np)
            except BaseException as exc:  # noqa: BLE001
                value = _error(exc)
        _send(fd, {"event": "case", "fn": name, "case": k, "value": value, "used": sorted(USED)})
    _send(fd, {"event": "done", "fn": name})


def _fork_with_retry():
    deadline = _monotonic() + 2.0
    while True:
        try:
            return _fork()
        except OSError:
            if _monotonic() > deadline:
                raise
            time.sleep(0.05)


def _protected_files(dotted_names) -> tuple:
    """Source and cached files of the modules holding the tripwired functions."""
    import importlib.util

    paths = set(_ORIGIN_FILES)
    for dotted in dotted_names:
        module = sys.modules.get(dotted.rpartition(".")[0])
        if getattr(module, "__file__", None):
            paths.add(module.__file__)
    files = []
    for path in paths:
        if path and os.path.exists(path):
            files.append(os.path.abspath(path))
            for level in ("", 1, 2):   # the -O and -OO caches hold the same code
                try:
                    files.append(os.path.abspath(importlib.util.cache_from_source(path, optimization=level)))
                except (ValueError, NotImplementedError):
                    pass
    return tuple(sorted(set(files)))


def _preload(modules) -> None:
    """Import what the submission needs before the lock-down, and silence its self-checks.

    sympy and matplotlib.pyplot import ``subprocess`` (and so ``_posixsubprocess``,
    which the audit hook refuses later); the hook still refuses to start any process.
    A notebook's ``check(...)`` cells are the student's own feedback: inside the
    sandbox they do nothing (the parent grades).
    """
    os.environ["MPLBACKEND"] = "Agg"
    for name in modules:
        if name in ("sympy", "matplotlib.pyplot"):
            try:
                __import__(name)
            except Exception:  # noqa: BLE001 - the cells that need it will report the failure
                pass
    import autograder
    import autograder.selfcheck as selfcheck

    def check(*args, **kwargs):
        return None

    autograder.check = selfcheck.check = check


def _flush_output() -> None:
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BaseException:  # noqa: BLE001 - the student may have replaced or closed them
            pass


def main(argv=None) -> None:
    """Entry point: ``python -c '...; _child.main()' REQUEST_FILE RESULT_FD``."""
    argv = sys.argv[1:] if argv is None else argv
    request_path, fd = argv[0], int(argv[1])
    with open(request_path, encoding="utf-8") as f:
        request = json.load(f)
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # a full file-size quota raises an error, not a kill

    import numpy as np
    try:
        import kinelib  # noqa: F401
        try:
            import kinelib.ik  # noqa: F401
        except ImportError:
            pass
    except ImportError:
        pass
    _preload(request.get("preload", []))
    tripwired = install_tripwires(request["off_limits"])
    read_roots = python_roots()
    disarm_unaudited()

    module = types.ModuleType("__main__")
    module.__dict__["__builtins__"] = builtins
    sys.modules["__main__"] = module
    sys.argv = ["submission"]
    sys.addaudithook(make_audit_hook(os.path.normpath(request["scratch"]), _protected_files(tripwired),
                                     _fork_with_retry.__code__, main.__code__, read_roots))

    errors = run_cells(request["cells"], module.__dict__, np)
    defined = [f["name"] for f in request["functions"] if callable(module.__dict__.get(f["name"]))]
    _flush_output()   # before forking: a buffered print would be lost (os._exit) or repeated per fork
    _send(fd, {"event": "loaded", "cell_errors": errors[:50], "defined": defined, "tripwired": tripwired})

    for fn_request in request["functions"]:
        try:
            pid = _fork_with_retry()
        except OSError as exc:
            _send(fd, {"event": "exited", "fn": fn_request["name"], "status": -1,
                       "message": f"could not fork: {exc}"})
            continue
        if pid == 0:
            try:
                run_function(fd, fn_request, module.__dict__, np)
            finally:
                _flush_output()
                _exit(0)
        _, status = _waitpid(pid, 0)
        _send(fd, {"event": "exited", "fn": fn_request["name"], "status": status})
    _exit(0)
