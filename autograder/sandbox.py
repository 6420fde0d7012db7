"""Starting the sandboxed child: bubblewrap when it works, a documented fallback otherwise.

Isolation levels (the report names the one used)
------------------------------------------------
``bwrap``
    Linux with bubblewrap: a new mount namespace whose root holds only
    read-only ``/usr``, ``/etc``, the Python installation, numpy/kinelib and the
    harness; a private ``/tmp``; the scratch directory as the only writable
    place (``/sandbox``); no network (``--unshare-net``); its own pid, IPC and
    UTS namespaces; ``--die-with-parent``; ``--new-session``.  Run as root, the
    child then drops to an unprivileged uid with no capabilities (``setpriv``),
    or, without setpriv, keeps uid 0 with ``--cap-drop ALL``.
``fallback``
    No bubblewrap (or it cannot start here): rlimits, the scratch directory
    as working directory, a new session (``setsid``) and, when the grader runs
    as root, an unprivileged uid.  The child sees the real file system
    (read-only for it only where file permissions say so).

In both, the harness (``_child.py``) sets rlimits on itself before reading
anything (CPU, address space, processes, file size, open files) and installs
an audit hook; the grader enforces the wall-clock limits and kills the child.

Set ``KINEGRADE_SANDBOX=fallback`` to force the fallback (the tests do, to
cover it).
"""

from __future__ import annotations

import functools
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass

#: The unprivileged uids handed to children (one per child, so that the
#: process limit is per submission) when the grader runs as root.
UID_BASE = 420_000
UID_SPAN = 50_000
SANDBOX_DIR = "/sandbox"


@dataclass
class Limits:
    """Resource limits of one child.

    Attributes
    ----------
    load_seconds : float
        Wall time to execute the submission's cells.
    function_seconds : float
        Wall time for all the cases of one graded function.
    cpu_seconds : int
        RLIMIT_CPU of each process.
    memory_bytes : int
        RLIMIT_AS (address space) of each process.
    processes : int
        RLIMIT_NPROC (only enforced for an unprivileged uid).
    file_bytes : int
        RLIMIT_FSIZE: the largest file (and captured output) the child can write.
    open_files : int
        RLIMIT_NOFILE.
    scratch_bytes : int
        Size of the scratch directory under bubblewrap (a tmpfs of its own).
    """

    load_seconds: float = 10.0
    function_seconds: float = 5.0
    cpu_seconds: int = 60
    memory_bytes: int = 1536 * 2**20
    processes: int = 16
    file_bytes: int = 4 * 2**20
    open_files: int = 64
    scratch_bytes: int = 64 * 2**20

    def rlimits(self) -> dict:
        return {"CPU": self.cpu_seconds, "AS": self.memory_bytes, "NPROC": self.processes,
                "FSIZE": self.file_bytes, "NOFILE": self.open_files, "CORE": 0}


# The harness's first lines: set the limits, then import and run it.
_BOOT = (
    "import resource, sys\n"
    "for _n, _v in {limits!r}.items():\n"
    "    resource.setrlimit(getattr(resource, 'RLIMIT_' + _n), (_v, _v))\n"
    "sys.path[:0] = {paths!r}\n"
    "from autograder._child import main\n"
    "main()\n"
)


def is_root() -> bool:
    return hasattr(os, "geteuid") and os.geteuid() == 0


def _package_dir(name: str) -> str | None:
    import importlib.util

    spec = importlib.util.find_spec(name)
    if spec is None or not spec.submodule_search_locations:
        return None
    return os.path.abspath(list(spec.submodule_search_locations)[0])


def import_paths() -> list:
    """The directories the child must put first on sys.path (parents of autograder and kinelib)."""
    paths = []
    for pkg in ("autograder", "kinelib"):
        d = _package_dir(pkg)
        if d and os.path.dirname(d) not in paths:
            paths.append(os.path.dirname(d))
    return paths


def _python_roots() -> list:
    """What must be visible read-only for the child's Python: installation, venv, site-packages."""
    roots = {os.path.realpath(p) for p in (sys.base_prefix, sys.prefix, sys.exec_prefix)}
    roots.add(os.path.dirname(os.path.dirname(os.path.realpath(sys.executable))))
    for p in sys.path:
        if p and os.path.isdir(p) and "site-packages" in p:
            roots.add(os.path.realpath(p))
    for pkg in ("autograder", "kinelib", "numpy"):
        d = _package_dir(pkg)
        if d:
            roots.add(d)
    # drop roots inside other roots; /usr is bound anyway
    out = []
    for r in sorted(roots, key=len):
        if r.startswith("/usr/") or r == "/usr" or any(r == o or r.startswith(o + os.sep) for o in out):
            continue
        out.append(r)
    return out


def _bwrap_args(scratch: str, scratch_bytes: int | None = None) -> list:
    args = ["--die-with-parent", "--new-session", "--unshare-ipc", "--unshare-pid", "--unshare-net",
            "--unshare-uts", "--unshare-cgroup-try", "--ro-bind", "/usr", "/usr"]
    for top in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
        if os.path.islink(top):
            args += ["--symlink", os.readlink(top), top]
        elif os.path.isdir(top):
            args += ["--ro-bind", top, top]
    args += ["--ro-bind", "/etc", "/etc"]
    # /tmp first: the Python roots bound below may live under /tmp (a CI clone, say)
    args += ["--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp"]
    made = {"/", "/usr", "/etc", "/tmp", "/dev", "/proc"}
    for root in _python_roots():
        parts = root.strip("/").split("/")
        for k in range(1, len(parts)):
            d = "/" + "/".join(parts[:k])
            if d not in made:
                args += ["--perms", "0755", "--dir", d]
                made.add(d)
        args += ["--ro-bind", root, root]
        made.add(root)
    if scratch_bytes and _sized_tmpfs():
        # RLIMIT_FSIZE bounds one file, not how many: on a bind of the host's scratch
        # directory, a loop of 4 MiB files filled the grader's disk.  A tmpfs of a fixed
        # size holds what the child writes; the request is bound into it read-only.
        args += ["--perms", "1777", "--size", str(int(scratch_bytes)), "--tmpfs", SANDBOX_DIR,
                 "--ro-bind", os.path.join(scratch, "request.json"), SANDBOX_DIR + "/request.json"]
    else:
        args += ["--bind", scratch, SANDBOX_DIR]
    args += ["--chdir", SANDBOX_DIR]
    return args


@functools.lru_cache(maxsize=None)
def _sized_tmpfs() -> bool:
    """Does this bwrap take ``--size`` for a tmpfs (0.9 and some 0.8 builds)? (probed once)"""
    exe = shutil.which("bwrap")
    if not exe:
        return False
    try:
        return subprocess.run([exe, "--ro-bind", "/", "/", "--perms", "1777", "--size", str(2**20),
                               "--tmpfs", "/tmp", "/bin/true"], stdin=subprocess.DEVNULL,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=10).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


@functools.lru_cache(maxsize=None)
def bwrap_available() -> bool:
    """True when ``bwrap`` exists and can start a sandbox here (probed once)."""
    exe = shutil.which("bwrap")
    if not exe or not sys.platform.startswith("linux"):
        return False
    probe = tempfile.mkdtemp(prefix="kinegrade-probe-")
    try:
        open(os.path.join(probe, "request.json"), "w").close()
        cmd = [exe, *_bwrap_args(probe, Limits.scratch_bytes), *_drop_privileges(os.getuid()), "/bin/true"]
        return subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, timeout=10).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False
    finally:
        shutil.rmtree(probe, ignore_errors=True)


def _drop_privileges(uid: int) -> list:
    """The command prefix that, inside bwrap, becomes ``uid`` with no capabilities (when root)."""
    if not is_root():
        return []
    setpriv = shutil.which("setpriv")
    if setpriv:
        return [setpriv, f"--reuid={uid}", f"--regid={uid}", "--clear-groups", "--inh-caps=-all",
                "--bounding-set=-all", "--no-new-privs", "--"]
    return []


def mode() -> str:
    """``"bwrap"`` or ``"fallback"``: the isolation the next child will get."""
    if os.environ.get("KINEGRADE_SANDBOX") == "fallback":
        return "fallback"
    return "bwrap" if bwrap_available() else "fallback"


def describe(mode_: str) -> str:
    """A sentence for the report saying which isolation was used."""
    who = "an unprivileged uid" if is_root() else f"uid {os.getuid()}"
    if mode_ == "bwrap":
        caps = "no capabilities" if is_root() and shutil.which("setpriv") else "--cap-drop ALL"
        if is_root() and not shutil.which("setpriv"):
            who = "uid 0"
        return (f"bubblewrap: read-only root, private /tmp, no network, own pid namespace, "
                f"{who}, {caps}, rlimits, audit hook")
    if is_root() and not fallback_can_drop():
        who = "uid 0 (an unprivileged uid cannot run this Python here)"
    return f"fallback (no bubblewrap): rlimits, scratch directory, new session, {who}, audit hook"


@dataclass
class Child:
    """A running sandboxed child and where to find its scratch directory."""

    process: subprocess.Popen
    result_fd: int
    scratch: str
    mode: str

    def kill(self) -> None:
        """Kill the child and everything it started (SIGKILL; nothing can ignore it)."""
        try:
            if self.mode == "fallback":
                os.killpg(self.process.pid, 9)
            else:
                self.process.kill()
        except (ProcessLookupError, PermissionError, OSError):
            pass
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            pass

    def close(self) -> None:
        self.kill()
        try:
            os.close(self.result_fd)
        except OSError:
            pass


def new_scratch(uid: int | None) -> str:
    """A fresh private scratch directory, owned by the child's uid."""
    d = tempfile.mkdtemp(prefix="kinegrade-")
    if uid is not None:
        os.chown(d, uid, uid)
    return d


def child_uid(mode_: str = "bwrap") -> int | None:
    """A fresh unprivileged uid for the next child (None: keep the grader's uid).

    None when the grader is not root, or, in the fallback, when an
    unprivileged uid cannot even start this Python (e.g. it lives under a
    private ``/root``); the report then says the child kept uid 0.
    """
    if not is_root():
        return None
    if mode_ == "fallback" and not fallback_can_drop():
        return None
    return UID_BASE + int.from_bytes(os.urandom(4), "little") % UID_SPAN


@functools.lru_cache(maxsize=None)
def fallback_can_drop() -> bool:
    """Can an unprivileged uid run this Python outside bubblewrap? (probed once)"""
    try:
        return subprocess.run([sys.executable, "-I", "-S", "-c", "pass"], user=UID_BASE, group=UID_BASE,
                              extra_groups=[], cwd="/", stdin=subprocess.DEVNULL,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              timeout=10).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def start(scratch: str, request_file: str, limits: Limits, uid: int | None, mode_: str) -> Child:
    """Start the harness on ``request_file`` in the sandbox; results arrive on ``Child.result_fd``."""
    read_fd, write_fd = os.pipe()
    inside_scratch = SANDBOX_DIR if mode_ == "bwrap" else scratch
    rl = limits.rlimits()
    if uid is None:  # NPROC counts every process of the uid: only meaningful for a uid of its own
        rl.pop("NPROC")
    boot = _BOOT.format(limits=rl, paths=import_paths())
    python = [sys.executable, "-I", "-B", "-c", boot,
              os.path.join(inside_scratch, os.path.basename(request_file)), str(write_fd)]
    env = {"PATH": "/usr/bin:/bin", "HOME": inside_scratch, "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8",
           "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
           "MPLBACKEND": "Agg", "MPLCONFIGDIR": os.path.join(inside_scratch, ".matplotlib"),
           "TMPDIR": inside_scratch}
    output = open(os.path.join(scratch, "output.txt"), "wb")
    kwargs = dict(stdin=subprocess.DEVNULL, stdout=output, stderr=output, env=env,
                  pass_fds=(write_fd,), close_fds=True)
    if mode_ == "bwrap":
        cmd = [shutil.which("bwrap"), *_bwrap_args(scratch, limits.scratch_bytes), *_drop_privileges(uid or 0),
               *python]
        if uid is not None and not _drop_privileges(uid):
            cmd[1:1] = ["--cap-drop", "ALL"]
        proc = subprocess.Popen(cmd, start_new_session=True, **kwargs)
    else:
        extra = dict(user=uid, group=uid, extra_groups=[]) if uid is not None else {}
        proc = subprocess.Popen(python, cwd=scratch, start_new_session=True, **extra, **kwargs)
    output.close()
    os.close(write_fd)
    return Child(proc, read_fd, scratch, mode_)
