"""The sandboxed side of the grader: a clean harness that forks one walled worker per graded function.

This module runs *inside* the sandbox (``launcher.py`` starts it,
``supervisor.py`` drives it).  It imports only ``autograder/child/``
(``wire``, ``audit_hook``, ``codeswap``, ``walls``), the standard library and
numpy, and the libraries the request names (kinelib, sympy, pyplot) by those
names; a copy of this folder is all of the grader the sandbox holds.  It never
scores anything: it returns the student's outputs for the inputs the grader
chose, and the grader does the rest.

Two kinds of process
--------------------
The harness
    Runs no student code, ever.  It reads the request, imports numpy, kinelib
    (every module) and what the submission needs, turns every off-limits
    kinelib function into a tripwire (``codeswap``), builds the Landlock
    ruleset, says ``ready`` on its control channel and then forks one worker
    per command of the grader (a fork server): ``{"run": k, "skip": [...]}``.
    It reports each worker's exit status.  The harness holds every result
    channel; each worker keeps only its own.
A worker
    Forked from the clean harness *before* any student code runs.  It closes
    every descriptor but its own result channel, becomes a uid of its own when
    the harness is root, sets its CPU limit, confines itself for good
    (Landlock; seccomp, an allow-list: no process creation, exec, sockets,
    IPC or signals but to itself; see ``walls``), installs the audit hook (a tripwire),
    runs the cells and then calls its one function on every case.  Each cell
    and the function have CPU budgets (``ITIMER_PROF``): a cell past its
    budget is stopped and the next one runs.

What crosses the wire is described in ``wire.py``; a worker's lines arrive on
its own channel, so nothing it writes can speak for another function.
"""

from __future__ import annotations

import builtins
import fcntl
import json
import os
import signal
import sys
import types

from . import audit_hook, codeswap, mounts, wire
from .walls import Ruleset, become, install_seccomp, seccomp_supported

#: Exit status of a worker whose walls could not be put up (it ran no student code).
WALLS_FAILED = 70
#: The standard-library modules imported before the walls go up when the worker's uid cannot
#: read the Python (a private /root): student code that imports them still works.
STDLIB = ("math", "cmath", "itertools", "functools", "collections", "collections.abc", "fractions",
          "decimal", "statistics", "random", "copy", "dataclasses", "typing", "re", "string", "json",
          "operator", "numbers", "heapq", "bisect", "textwrap", "enum", "abc", "warnings", "contextlib",
          "time", "datetime", "calendar", "pprint", "array", "struct", "io", "traceback", "types", "weakref",
          "threading", "queue", "unittest", "doctest", "timeit", "csv", "base64", "hashlib", "difflib",
          "inspect", "ast", "tokenize", "glob", "fnmatch", "pathlib", "tempfile", "shutil", "zlib", "uuid",
          "locale", "argparse", "platform", "sysconfig", "secrets", "reprlib", "keyword",
          "codecs", "unicodedata", "cProfile", "pstats", "profile", "concurrent.futures", "sched", "graphlib")
_SYSTEM_READ = ("/usr", "/etc", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32")
_SYSTEM_FILES = {"/dev/null": "rw", "/dev/zero": "r", "/dev/urandom": "r", "/dev/random": "r"}


_RLIMIT_CPU = 0


class CellBudget(BaseException):
    """A cell or a graded call ran past its CPU budget (raised by the SIGPROF timer)."""


# ----------------------------------------------------------------------------- what a worker may read


def _hidden_paths(extra=()) -> set:
    """The grader's and kinelib's own directories: imported before the walls, never readable after."""
    hidden = {os.path.realpath(p) for p in extra if isinstance(p, str)}
    for name in ("kinelib", "autograder"):
        module = sys.modules.get(name)
        for p in getattr(module, "__path__", None) or []:
            hidden.add(os.path.realpath(p))
    return hidden


def _allow_tree(root: str, hidden: set, out: list, depth: int = 0) -> None:
    """Add ``root`` to ``out``, or, when a hidden path lies beneath it, its other entries (recursively)."""
    real = os.path.realpath(root)
    if real in hidden or not os.path.exists(real):
        return
    if not any(h == real or h.startswith(real.rstrip("/") + "/") for h in hidden) or depth > 12:
        out.append(real)
        if root != real:          # the audit hook compares paths as written: /lib as well as /usr/lib
            out.append(os.path.normpath(os.path.abspath(root)))
        return
    try:
        entries = os.listdir(real)
    except OSError:
        return
    for entry in entries:
        _allow_tree(os.path.join(real, entry), hidden, out, depth + 1)


def readable_paths(extra_hidden=()) -> tuple:
    """The installation, its packages and the system directories, without the grader and kinelib.

    A directory that holds a hidden path (site-packages holding an installed
    kinelib, say) is replaced by its other entries, so the rules of the walls
    (which allow whole trees) never reach kinelib's source or the grader.
    """
    import sysconfig

    roots = list(_SYSTEM_READ)
    paths = sysconfig.get_paths()
    roots += [paths.get("stdlib", ""), paths.get("platstdlib", ""), sys.base_prefix, sys.prefix,
              os.path.dirname(os.path.dirname(os.path.realpath(sys.executable)))]
    roots += [p for p in sys.path if p and ("site-packages" in p or "dist-packages" in p)]
    for name in ("numpy", "sympy", "matplotlib", "mpmath", "PIL"):
        module = sys.modules.get(name)
        roots += list(getattr(module, "__path__", None) or [])
    hidden = _hidden_paths(extra_hidden)
    out: list = []
    for root in roots:
        if root:
            _allow_tree(root, hidden, out)
    return tuple(sorted(set(out)))


def _protected_files(dotted_names) -> tuple:
    """Source and cached files of the modules holding the tripwired functions (the hook's list)."""
    import importlib.util

    paths = set(codeswap.ORIGIN_FILES)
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


# ----------------------------------------------------------------------------- the harness


def _send(fd: int, obj) -> None:
    data = wire.to_line(obj)
    while data:
        n = os.write(fd, data)
        data = data[n:]


def _read_all(fd: int) -> bytes:
    chunks = []
    os.lseek(fd, 0, os.SEEK_SET)
    while True:
        chunk = os.read(fd, 1 << 20)
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)


def _preload(request) -> None:
    """Import everything the worker may need before the walls go up, and stub the self-check.

    The libraries come by the names the request gives (``library``: kinelib,
    every module of it but its ``display``; ``preload``: sympy, pyplot, ...):
    this folder imports nothing but itself, the standard library and numpy.
    """
    import importlib
    import numpy  # noqa: F401
    import pkgutil

    for name in STDLIB if request.get("preload_stdlib") else ():
        try:
            __import__(name)
        except Exception:  # noqa: BLE001 - an optional module
            pass
    library = request.get("library")
    try:
        if library:
            package = importlib.import_module(library)
            for info in pkgutil.walk_packages(package.__path__, f"{library}."):
                if not info.name.startswith(f"{library}.display"):
                    try:
                        __import__(info.name)
                    except Exception:  # noqa: BLE001 - an optional part of kinelib
                        pass
    except ImportError:
        pass
    for name in request.get("preload", []):
        if name in ("sympy", "matplotlib", "matplotlib.pyplot", "kinelib.display"):
            try:
                __import__(name)
            except Exception:  # noqa: BLE001 - the cells that need it will report the failure
                pass
    # the package this folder sits in: in the sandbox, the stub of the harness copy; its check() does nothing
    stub = sys.modules[__name__.partition(".")[0]]
    stub.check = lambda *args, **kwargs: None


class Walls:
    """What the harness can put up around a worker, probed once (reported in ``ready``)."""

    def __init__(self, scratch: str, read_roots: tuple, none: bool = False):
        self.ruleset = None
        self.landlock = 0
        self.problem = ""
        self.seccomp = False
        if none:     # KINEGRADE_WALLS=none: the tests' stand-in for a kernel without them (said as weak)
            self.problem = "walls turned off (KINEGRADE_WALLS=none)"
            return
        try:
            self.ruleset = Ruleset(read=read_roots, write=[scratch], files=_SYSTEM_FILES)
            self.landlock = self.ruleset.abi
        except OSError as exc:
            self.problem = f"Landlock: {exc.strerror or exc}"
        self.seccomp = seccomp_supported()

    def describe(self) -> dict:
        return {"landlock": self.landlock, "seccomp": self.seccomp, "problem": self.problem,
                "scoped_signals": bool(self.ruleset and self.ruleset.scopes_signals)}


def _private_view(request, scratch: str, read_roots) -> dict:
    """The fallback as root: own mount and IPC namespaces, scratch a sized tmpfs, the grader hidden.

    The request says whether to try (``private_view``: true, or why not: not
    root, bubblewrap gives its own, turned off); what was done goes into
    ``ready``, and where it was not, the grader enforces a disk budget instead.
    """
    want, limits = request.get("private_view"), request["limits"]
    sizes = {"scratch_bytes": int(limits["scratch_bytes"]), "scratch_files": int(limits["scratch_files"])}
    if want is not True:
        return dict(sizes, namespaces=False, scratch_tmpfs=False, problem=str(want or "not asked for")[:200])
    view = mounts.private_view(scratch, int(limits["scratch_bytes"]), int(limits["scratch_files"]),
                               int(request["uid"]), hide=sorted(_hidden_paths(request.get("hidden", []))),
                               keep=read_roots)
    os.chdir(scratch)      # the tmpfs now mounted there, not the folder beneath it
    return dict(view, **sizes)


def main(argv=None) -> None:
    """``python -c '...; main()' REQUEST_FD CONTROL_OUT_FD CONTROL_IN_FD CHANNEL_FD... CASES_FD...``.

    One result channel and one cases pipe per graded function.  The request
    holds no case: the grader sends each function's cases down its own pipe
    once that worker's cells have run, so no cell (and no worker of another
    function) ever has them in its memory.
    """
    argv = sys.argv[1:] if argv is None else argv
    request_fd, out_fd, in_fd = int(argv[0]), int(argv[1]), int(argv[2])
    n = (len(argv) - 3) // 2
    channels = [int(a) for a in argv[3:3 + n]]
    case_pipes = [int(a) for a in argv[3 + n:3 + 2 * n]]
    request = json.loads(_read_all(request_fd).decode("utf-8"))
    os.close(request_fd)
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # a full file-size quota raises an error, not a kill
    _preload(request)
    tripwired = codeswap.install_tripwires(request["off_limits"])
    codeswap.install_spies(request.get("spied", []))
    codeswap.prepare_record()
    # a ruled-out library the submission never named is not imported: the workers cannot read it at all
    request["hidden"] = [*request.get("hidden", []), *codeswap.unloaded_package_dirs(request.get("spied", []))]
    scratch = os.path.normpath(request["scratch"])
    read_roots = readable_paths(request.get("hidden", []))
    view = _private_view(request, scratch, read_roots)   # before the walls: their rules name the new mounts
    walls = Walls(scratch, read_roots, none=request.get("walls") == "none")
    protected = _protected_files(tripwired)
    audit_hook.disarm_unaudited()    # once, here: the harness needs none of what it removes
    _send(out_fd, {"event": "ready", "walls": dict(walls.describe(), view=view), "tripwired": tripwired})
    commands = os.fdopen(in_fd, "rb", buffering=0)
    for line in commands:
        command = wire.parse_line(line.rstrip(b"\n")) or {}
        k = command.get("run")
        if type(k) is not int or not 0 <= k < len(channels):
            break
        try:
            pid = os.fork()
        except OSError as exc:
            _send(out_fd, {"event": "exited", "run": k, "status": -1, "message": str(exc)[:200]})
            continue
        if pid == 0:
            try:
                worker(request, k, channels[k], case_pipes[k], walls, read_roots, protected, command)
            except BaseException:  # noqa: BLE001 - the harness's own failure: say it on stderr, then stop
                import traceback
                traceback.print_exc()
                _flush_output()
            finally:
                os._exit(WALLS_FAILED)
        os.close(channels[k])     # the worker holds it now; its end is the grader's end of file
        os.close(case_pipes[k])
        _, status, usage = os.wait4(pid, 0)
        _send(out_fd, {"event": "exited", "run": k, "status": status,
                       "cpu": round(usage.ru_utime + usage.ru_stime, 3)})
    os._exit(0)


# ----------------------------------------------------------------------------- a worker


def _close_all_but(channel: int, cases: int) -> tuple:
    """Close every descriptor but 0, 1, 2, the channel (now 3) and the cases pipe (now 4): ``(3, 4)``."""
    high = [fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 5) for fd in (channel, cases)]   # out of 3 and 4's way
    for target, fd in zip((3, 4), high):
        os.dup2(fd, target)           # dup2 clears close-on-exec on the copy
    os.closerange(5, 1 << 16)
    return 3, 4


def _read_cases(fd: int, seconds: float) -> dict:
    """The function's cases from the grader (``{"cases": [...], "points": [...]}``), read after the cells.

    Within ``seconds`` of wall time (the grader writes them as soon as it sees
    ``loaded``); anything else (nothing, junk, a cell that read the pipe
    first) gives no case, so the function is simply not answered.
    """
    signal.setitimer(signal.ITIMER_REAL, max(seconds, 1.0))
    chunks, size = [], 0
    try:
        while size <= 64 * 2**20:
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        payload = json.loads(b"".join(chunks).decode("utf-8", "surrogatepass"))
    except (CellBudget, OSError, ValueError):
        payload = {}
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
    cases = payload.get("cases") if isinstance(payload, dict) else None
    out = {"cases": cases if isinstance(cases, list) else []}
    if isinstance(payload, dict) and isinstance(payload.get("points"), list):
        out["points"] = payload["points"]
    return out


def _budget(signum, frame):
    raise CellBudget("ran past its CPU budget")


_WALL_FACTOR = [3.0]
_setrlimit = None     # bound before any student code runs (see worker)
_hard_cpu = [0]
_cpu_used = None


def _cap_cpu(seconds: float, final: bool = False) -> None:
    """Set RLIMIT_CPU's soft limit to what is used so far plus ``seconds`` (+1 s): SIGXCPU then.

    With ``final``, the hard limit comes down too (+2 s: SIGKILL), for good: a
    lowered hard limit can never be raised again, so a graded function that
    catches its budget exception and goes on is killed by the kernel.  (A
    cell's soft limit only: the cells after it need room under the hard one.)
    """
    import math

    used = math.ceil(_cpu_used())
    hard = min(used + math.ceil(seconds) + 2, _hard_cpu[0]) if final else _hard_cpu[0]
    _setrlimit(_RLIMIT_CPU, (min(used + math.ceil(seconds) + 1, hard), hard))
    _hard_cpu[0] = hard


def _arm(seconds: float) -> None:
    """CPU budget ``seconds`` (SIGPROF), and ``wall_factor`` times that in wall time (SIGALRM); 0 disarms."""
    seconds = max(float(seconds), 0.0)
    signal.setitimer(signal.ITIMER_PROF, seconds)
    signal.setitimer(signal.ITIMER_REAL, seconds * _WALL_FACTOR[0])


def worker(request, k, channel, cases_fd, walls, read_roots, protected, command) -> None:
    """Put up the walls, run the cells, call the one function; ends the process."""
    limits = request["limits"]
    devnull = os.open("/dev/null", os.O_RDWR)
    if command.get("quiet"):          # only the first worker's printed output is kept
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
    os.dup2(devnull, 0)
    uid = request.get("uid")
    if uid is not None and os.geteuid() == 0:
        become(uid)
    import resource

    global _setrlimit, _cpu_used, _RLIMIT_CPU
    _setrlimit, _RLIMIT_CPU = resource.setrlimit, resource.RLIMIT_CPU
    _cpu_used = lambda: sum(os.times()[:2])  # noqa: E731 - this process's user + system time
    cpu = int(limits["cpu_seconds"])
    left = command.get("cpu_left")
    if type(left) in (int, float) and left >= 0:   # what the submission has left of its CPU budget
        cpu = max(1, min(cpu, int(left) + 1))
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    _hard_cpu[0] = cpu + 1
    if uid is not None:
        resource.setrlimit(resource.RLIMIT_NPROC, (limits["processes"], limits["processes"]))
    if walls.ruleset is not None:
        walls.ruleset.restrict_self()
    channel, cases_fd = _close_all_but(channel, cases_fd)
    codeswap.open_record(channel)    # from here every spy and tripwire also writes to the channel
    if walls.seccomp:
        install_seccomp()
    signal.signal(signal.SIGPROF, _budget)
    signal.signal(signal.SIGALRM, _budget)
    _WALL_FACTOR[0] = float(limits.get("wall_factor", 3.0))
    # only the standard finders: an editable install's finder maps "autograder.*" to the real grader
    from importlib import machinery
    sys.meta_path[:] = [f for f in sys.meta_path if f in (machinery.BuiltinImporter, machinery.FrozenImporter,
                                                          machinery.PathFinder)]

    module = types.ModuleType("__main__")
    module.__dict__["__builtins__"] = builtins
    sys.modules["__main__"] = module
    sys.argv = ["submission"]
    sys.addaudithook(audit_hook.make_audit_hook(os.path.normpath(request["scratch"]), protected, read_roots))

    if not all(cell.get("split") for cell in request["cells"]):   # a notebook's cells, read by IPython
        shell = NotebookShell(module.__dict__)
        module.__dict__["get_ipython"] = lambda: shell
    _send(channel, {"event": "walled"})      # from here on, whatever goes wrong is the student code's
    skip = {s for s in command.get("skip", []) if isinstance(s, str)}
    errors, stopped = run_cells(request["cells"], module.__dict__, float(limits["cell_seconds"]), skip, channel)
    fn_request = dict(request["functions"][k])
    defined = callable(module.__dict__.get(fn_request["name"]))
    _flush_output()
    _send(channel, {"event": "loaded", "cell_errors": errors[:50], "stopped": stopped[:50], "defined": defined})
    fn_request.update(_read_cases(cases_fd, float(limits["function_seconds"]) * _WALL_FACTOR[0]))
    run_function(channel, fn_request, module.__dict__, float(limits["function_seconds"]))
    _flush_output()
    os._exit(0)


class NotebookShell:
    """The ``get_ipython()`` of a graded notebook: IPython's magics as far as grading needs them.

    The grader turns each cell into Python with IPython's input transformer
    (``autograder.submission.to_python``), so ``%time x = f()`` arrives as
    ``get_ipython().run_line_magic('time', 'x = f()')``.  ``%time`` runs its
    statement in the notebook's namespace, as IPython does; every other magic,
    shell line (``!ls``) and help line (``np.cos?``) does nothing: a plot
    backend, a timing or a shell command changes no graded function.
    """

    def __init__(self, namespace):
        self._namespace = namespace

    def run_line_magic(self, name, line, _stack_depth=1):
        if name == "time" and str(line).strip():
            exec(compile(str(line), "<%time>", "exec"), self._namespace)
        return None

    def run_cell_magic(self, name, line, cell):
        return None

    def system(self, cmd):
        return None

    def getoutput(self, cmd, split=True):
        return []


def run_cells(cells, namespace, budget: float, skip=frozenset(), progress=None):
    """Execute each cell (a ``.py`` file: each statement) under a CPU budget; a failure does not stop.

    Returns ``(errors, stopped)``: ``[{cell, name, line, types, message}]`` and
    the ids (``"cell.unit"``) of the units stopped by the budget.  Units in
    ``skip`` are not run (an earlier worker saw them run past the budget).
    Before each unit its id goes to ``progress`` (a channel), so that the
    grader knows which unit a worker killed by the kernel was running.
    """
    import ast

    errors, stopped = [], []
    for k, cell in enumerate(cells):
        try:
            units = [compile(cell["source"], cell["name"], "exec")]
            lines = [None]
            if cell.get("split"):  # a .py file: statement by statement, so one failure does not stop it
                tree = ast.parse(cell["source"], cell["name"])
                units = [compile(ast.Module([stmt], []), cell["name"], "exec") for stmt in tree.body]
                lines = [stmt.lineno for stmt in tree.body]
        except BaseException as exc:  # noqa: BLE001 - SyntaxError, or a file too deep to parse
            errors.append(dict(wire.error_value(exc), cell=k, name=cell["name"], line=getattr(exc, "lineno", None)))
            if not cell.get("split"):
                continue
            # a .py file: the statements around the broken one still run, as far as they can be told
            units, lines, broken = _blocks(cell["source"], cell["name"])
            errors.extend(dict(e, cell=k, name=cell["name"]) for e in broken if e["line"] != errors[-1]["line"])
        for j, code in enumerate(units):
            uid = f"{k}.{j}"
            if uid in skip:
                stopped.append(uid)
                continue
            if progress is not None:
                _send(progress, {"event": "unit", "id": uid, "line": lines[j]})
                _cap_cpu(2 * budget)
            try:
                _arm(budget)
                try:
                    exec(code, namespace)
                finally:
                    _arm(0)
            except CellBudget:
                stopped.append(uid)
                errors.append({"kind": "budget", "cell": k, "name": cell["name"], "line": lines[j]})
            except BaseException as exc:  # noqa: BLE001 - SystemExit and KeyboardInterrupt included
                tb = exc.__traceback__
                while tb is not None and tb.tb_next is not None and tb.tb_frame.f_code is not code:
                    tb = tb.tb_next
                errors.append(dict(wire.error_value(exc), cell=k, name=cell["name"],
                                   line=tb.tb_lineno if tb is not None else None))
    return errors, stopped


def run_function(fd, fn_request, namespace, budget: float) -> None:
    """Call one graded function on every case, one result line per case, within one CPU budget."""
    fn = namespace.get(fn_request["name"])
    points = fn_request.get("points")
    if _setrlimit is not None:
        _cap_cpu(budget, final=True)
    _arm(budget)
    try:
        for k, raw in enumerate(fn_request["cases"]):
            codeswap.USED.clear()
            changed = []
            if not callable(fn):
                value = {"kind": "missing"}
            else:
                args, before = None, None
                try:
                    args = wire.decode(raw)
                    before = wire.snapshot(args)
                    result = fn(*args)
                    if points:
                        result = wire.evaluate_symbolic(result, points[k])
                    value = wire.encode_value(result)
                except CellBudget:
                    raise
                except BaseException as exc:  # noqa: BLE001
                    value = wire.error_value(exc)
                if before is not None:     # what the call did to its arguments, raise or not
                    try:
                        changed = wire.changed_arguments(before, args)
                    except CellBudget:
                        raise
                    except Exception:  # noqa: BLE001 - never lose the case over it
                        changed = []
            _send(fd, {"event": "case", "case": k, "value": value, "used": sorted(codeswap.USED),
                       "changed": changed})
    except CellBudget:
        _arm(0)
        _send(fd, {"event": "budget"})
    _arm(0)
    _send(fd, {"event": "done"})


_CONTINUES = ("#", ")", "]", "}", "else", "elif", "except", "finally", "case ")


def _blocks(source: str, name: str):
    """A file that does not parse, cut into top-level blocks (a line at column 0 starts one).

    Returns ``(code objects, first lines, errors)``: each block that compiles on
    its own is a unit; a block that does not is an error of its own.  Only for
    a ``.py`` file whose whole text is not valid Python.
    """
    lines = source.splitlines(keepends=True)
    starts = []
    for n, line in enumerate(lines):
        head = line[:1]
        if not head.strip() or line.startswith(_CONTINUES):
            continue
        previous = next((p for p in reversed(lines[:n]) if p.strip()), "")
        if previous.startswith("@") or previous.rstrip().endswith(("\\", ",", "(", "[", "{")):
            continue     # a decorated def, or a statement that goes on
        starts.append(n)
    units, first, errors = [], [], []
    for a, b in zip(starts, starts[1:] + [len(lines)]):
        text = "\n" * a + "".join(lines[a:b])      # the file's own line numbers
        try:
            units.append(compile(text, name, "exec"))
            first.append(a + 1)
        except (SyntaxError, ValueError) as exc:
            errors.append(dict(wire.error_value(exc), line=getattr(exc, "lineno", None) or a + 1))
    return units, first, errors


def _flush_output() -> None:
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BaseException:  # noqa: BLE001 - the student may have replaced or closed them
            pass
