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


def _tripwire_code(name: str, n_free: int):
    """A code object that calls the tripwire, with ``n_free`` free variables (to fit any closure)."""
    free = [f"_free{k}" for k in range(n_free)]
    lines = ["def _outer():"] + [f"    {v} = None" for v in free]
    lines += ["    def _tripwired(*args, **kwargs):"]
    if free:
        lines += [f"        ({', '.join(free)},)"]
    lines += [f"        return __kinegrade_tripwire__({name!r}, args, kwargs)", "    return _tripwired"]
    namespace: dict = {}
    exec(compile("\n".join(lines), "<kinegrade tripwire>", "exec"), namespace)
    return namespace["_outer"]().__code__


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

_DENIED = {
    "os.forkpty", "gc.get_objects", "gc.get_referrers", "gc.get_referents", "sys._current_frames", "os.system", "os.exec", "os.posix_spawn", "os.spawn", "subprocess.Popen",
    "os.kill", "os.killpg", "signal.pthread_kill", "socket.connect", "socket.bind", "socket.sendto",
    "socket.sendmsg", "resource.setrlimit", "resource.prlimit", "os.chroot", "pty.spawn",
    "webbrowser.open", "os.setuid", "os.setgid", "sys.remote_exec",
}
_DENIED_IMPORTS = {"_posixsubprocess", "_testcapi", "_testinternalcapi", "_xxsubinterpreters"}
_PATH_EVENTS = {
    "os.remove", "os.rename", "os.rmdir", "os.mkdir", "os.truncate", "os.chmod", "os.chown",
    "os.utime", "os.chflags", "os.lchflags", "os.link", "os.symlink", "shutil.rmtree", "shutil.move",
    "shutil.copyfile", "shutil.copytree", "os.mkfifo", "os.mknod",
}
_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_TRUNC | os.O_APPEND


def _inside(path, root: str) -> bool:
    try:
        p = os.path.normpath(os.path.join(os.getcwd(), os.fsdecode(path)))
    except Exception:  # noqa: BLE001
        return False
    return p == root or p.startswith(root + os.sep)


def make_audit_hook(scratch: str, protected: tuple, fork_code, main_code):
    """The audit hook, with its settings held in a closure the student cannot reach.

    ``protected`` are the files of kinelib modules that hold tripwired functions
    (reading them would rebuild the originals).  The only fork allowed is the
    harness's own, recognised by its exact call stack: ``fork_code`` called
    from ``main_code`` called from the top-level frame.
    """
    getframe = sys._getframe
    stat = os.stat
    protected_ids = set()
    for p in protected:
        try:
            st = stat(p)
            protected_ids.add((st.st_dev, st.st_ino))
        except OSError:
            pass

    def is_protected(path) -> bool:
        try:
            st = stat(path)   # follows symlinks, /proc/self/root, // ...: compares the file itself
        except (OSError, ValueError, TypeError):
            return False
        return (st.st_dev, st.st_ino) in protected_ids

    def harness_fork() -> bool:
        f = getframe(2)
        return (f.f_code is fork_code and f.f_back is not None and f.f_back.f_code is main_code
                and f.f_back.f_back is not None and f.f_back.f_back.f_back is None)

    def hook(event: str, args) -> None:
        if event == "open":
            path, mode, flags = (tuple(args) + (None, None, None))[:3]
            if isinstance(path, int) or path is None:
                return
            writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
                isinstance(flags, int) and flags & _WRITE_FLAGS)
            if writing and not _inside(path, scratch) and os.fsdecode(path) != "/dev/null":
                raise PermissionError(f"the grader does not allow writing to {os.fsdecode(path)!r}")
            if is_protected(path):
                raise PermissionError("kinelib's source files are off limits while grading")
        elif event == "os.fork":
            if not harness_fork():
                raise PermissionError("starting processes is not allowed while grading")
        elif event in _DENIED or event.startswith("ctypes."):
            raise PermissionError(f"{event} is not allowed while grading")
        elif event == "import" and args and args[0] in _DENIED_IMPORTS:
            raise PermissionError(f"importing {args[0]} is not allowed while grading")
        elif event in _PATH_EVENTS:
            for a in args:
                if isinstance(a, (str, bytes, os.PathLike)) and not _inside(a, scratch):
                    raise PermissionError(f"{event} outside the scratch directory is not allowed")
        elif event == "object.__setattr__" and len(args) > 1 and args[1] in ("__code__", "cell_contents"):
            raise PermissionError("replacing a function's code is not allowed while grading")

    return hook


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
            try:
                files.append(os.path.abspath(importlib.util.cache_from_source(path)))
            except (ValueError, NotImplementedError):
                pass
    return tuple(sorted(set(files)))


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
    tripwired = install_tripwires(request["off_limits"])

    module = types.ModuleType("__main__")
    module.__dict__["__builtins__"] = builtins
    sys.modules["__main__"] = module
    sys.argv = ["submission"]
    sys.addaudithook(make_audit_hook(os.path.normpath(request["scratch"]), _protected_files(tripwired),
                                     _fork_with_retry.__code__, main.__code__))

    errors = run_cells(request["cells"], module.__dict__, np)
    defined = [f["name"] for f in request["functions"] if callable(module.__dict__.get(f["name"]))]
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
                _exit(0)
        _, status = _waitpid(pid, 0)
        _send(fd, {"event": "exited", "fn": fn_request["name"], "status": status})
    _exit(0)
