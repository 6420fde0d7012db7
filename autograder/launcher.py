"""Starting the sandboxed child, and the isolation it gets (the report names it).

This module is trusted: it runs in the grader, never in the sandbox.  The
child is the harness of ``child/harness.py`` (a fork server that runs no student
code) and its workers (one per graded function, each walled in before any
student code runs).  Whatever the mode, the security rests on the operating
system; the audit hook inside is a tripwire only.

``bwrap``
    Linux with bubblewrap: a new mount namespace whose root holds only
    read-only ``/usr``, ``/etc``, the Python installation and its packages,
    kinelib and the harness's own copy of ``autograder/child/`` (never
    ``autograder/specs``, the journal, the solutions or other submissions);
    a private ``/tmp``; the scratch directory as the only writable place (a
    tmpfs of its own, capped); no network; its own pid, IPC and UTS
    namespaces; ``--die-with-parent``.  The workers are walled in as below too.
``fallback``
    No bubblewrap (Gradescope's containers have no user namespaces; a laptop
    without the package): the workers confine themselves with Landlock (files,
    TCP, signals) and a seccomp allow-list (no processes, exec, sockets, IPC), and when
    the grader is root each becomes a fresh unprivileged uid; rlimits; a
    scrubbed environment; a process group the grader kills as a whole, and
    every process of the child's uid is killed when it is done, its SysV IPC
    objects removed.  As root, where the kernel allows it, the harness gives
    its workers their own mount and IPC namespaces (``child/mounts.py``):
    scratch a sized tmpfs, ``/tmp``, ``/var/tmp`` and ``/dev/shm`` empty, the
    grader's directories covered.  Where it does not (Docker without
    ``CAP_SYS_ADMIN``; an ordinary user), the grader measures the scratch
    directory while a worker runs and stops it past its budget
    (``supervisor.scratch_budget``); the report says which.

When neither bubblewrap nor Landlock confines the child's files (an old kernel,
no bubblewrap), the isolation is *weak*: every report says so and the journal
of such a run is never trusted (see ``cli.py``).

Set ``KINEGRADE_SANDBOX=fallback`` to force the fallback,
``KINEGRADE_WALLS=none`` to leave Landlock and seccomp out (weak isolation,
said so everywhere), and ``KINEGRADE_NAMESPACES=none`` to leave the
fallback's namespaces out (a container without ``CAP_SYS_ADMIN``): the tests
do, to cover them.
"""

from __future__ import annotations

import atexit
import functools
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

from .child.walls import landlock_abi as _landlock_abi
from .child.walls import seccomp_supported

#: The unprivileged uids handed to children (one per child, so that the
#: process limit is per submission) when the grader runs as root.
UID_BASE = 420_000
UID_SPAN = 50_000
SANDBOX_DIR = "/sandbox"
HARNESS_DIR = "/kinegrade"
#: The folder of the code that runs in the sandbox: all of the grader a sandbox ever holds.
CHILD_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "child")
_STUB_INIT = '''"""The sandbox's copy of the grader: autograder/child/ only.  check() does nothing here."""


def check(*args, **kwargs):
    return None
'''


@dataclass
class Limits:
    """Resource limits of one child.  Time budgets are CPU seconds; wall clock is a last resort.

    Attributes
    ----------
    load_seconds : float
        CPU budget of one cell (a ``.py`` file: one top-level statement).  A
        cell past it is stopped, with a note, and the next cell runs.
    function_seconds : float
        CPU budget of all the cases of one graded function.
    wall_factor : float
        A cell or function that does not use its CPU (it sleeps, it blocks) is
        stopped after ``wall_factor`` times its budget in wall-clock time.
    memory_bytes : int
        RLIMIT_AS (address space) of each process.
    processes : int
        RLIMIT_NPROC of a uid of its own (threads count).
    file_bytes : int
        RLIMIT_FSIZE: the largest file (and captured output) the child can write.
    open_files : int
        RLIMIT_NOFILE.
    scratch_bytes : int
        Size of the scratch directory: a tmpfs of its own under bubblewrap and in the fallback as
        root where the kernel allows a mount namespace; elsewhere a budget the grader enforces
        while a worker runs (``supervisor.py``), the worker stopped past it.
    scratch_files : int
        The most files and folders in the scratch directory (the tmpfs's inodes, or the budget).
    submission_seconds, submission_cpu_seconds : float
        Wall-clock and CPU budget of one whole submission.  Each graded
        function's worker runs the cells again, so without it a submission
        whose cells idle or compute near their cap would cost that once per
        function (four cells that sleep 25 s: ex01's seven workers, 700 s).
        Past it the functions not yet graded are not graded, each saying why;
        both end well inside Gradescope's 10-minute default limit
        (``--submission-time-limit S`` sets S of CPU and ``wall_factor`` x S).
    read_seconds : float
        CPU budget of reading the submission's text into cells (``run_reader``).
    """

    load_seconds: float = 10.0
    function_seconds: float = 5.0
    wall_factor: float = 3.0
    memory_bytes: int = 1536 * 2**20
    processes: int = 16
    file_bytes: int = 4 * 2**20
    open_files: int = 64
    scratch_bytes: int = 64 * 2**20
    scratch_files: int = 4096
    submission_seconds: float = 300.0
    submission_cpu_seconds: float = 100.0
    read_seconds: float = 20.0

    @property
    def cpu_seconds(self) -> int:
        """RLIMIT_CPU of a worker: what every budget together can use, with room to spare."""
        return int(4 * self.load_seconds + self.function_seconds + 2)

    def for_child(self) -> dict:
        return {"cell_seconds": self.load_seconds, "function_seconds": self.function_seconds,
                "wall_factor": self.wall_factor, "cpu_seconds": self.cpu_seconds, "processes": self.processes,
                "scratch_bytes": self.scratch_bytes, "scratch_files": self.scratch_files}

    def rlimits(self) -> dict:
        return {"AS": self.memory_bytes, "FSIZE": self.file_bytes, "NOFILE": self.open_files, "CORE": 0}


# The harness's first lines: set the limits, then import and run it.
_BOOT = (
    "import resource, sys\n"
    "for _n, _v in {limits!r}.items():\n"
    "    resource.setrlimit(getattr(resource, 'RLIMIT_' + _n), (_v, _v))\n"
    "sys.path[:0] = {paths!r}\n"
    "from autograder.child.harness import main\n"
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


@functools.lru_cache(maxsize=None)
def harness_dir() -> str:
    """A private, read-only copy of ``autograder/child/`` (every ``*.py`` in it), under a stub ``autograder``.

    Made once per grader process and removed at exit; readable by the
    children's uids.  The sandbox imports the grader from here and nowhere
    else, so ``autograder.specs``, ``runner`` and the rest do not exist there.
    """
    root = tempfile.mkdtemp(prefix="kinegrade-harness-")
    package = os.path.join(root, "autograder")
    os.makedirs(os.path.join(package, "child"))
    with open(os.path.join(package, "__init__.py"), "w", encoding="utf-8") as f:
        f.write(_STUB_INIT)
    for name in sorted(os.listdir(CHILD_DIR)):
        if name.endswith(".py") and os.path.isfile(os.path.join(CHILD_DIR, name)):
            shutil.copyfile(os.path.join(CHILD_DIR, name), os.path.join(package, "child", name))
    for folder, dirs, files in os.walk(root):
        os.chmod(folder, 0o755)
        for name in files:
            os.chmod(os.path.join(folder, name), 0o644)
    atexit.register(remove_scratch, root)
    return root


#: Gradescope's copy of the zip (its wheel holds the grader and kinelib) and its results folder.
GRADESCOPE_DIRS = ("/autograder/source", "/autograder/results")


def grader_dirs() -> list:
    """The grader's own directories (package, specs, Gradescope's source): never readable by a worker."""
    own = [os.path.realpath(os.path.dirname(os.path.abspath(__file__)))]
    return own + [d for d in GRADESCOPE_DIRS if os.path.isdir(d) and d not in own]


def _kinelib_dir() -> str | None:
    return _package_dir("kinelib")


def import_paths(mode_: str) -> list:
    """The child's first sys.path entries: the harness copy, then kinelib's parent."""
    paths = [HARNESS_DIR if mode_ == "bwrap" else harness_dir()]
    kl = _kinelib_dir()
    if kl:
        paths.append(os.path.dirname(kl))
    return paths


def _python_roots() -> list:
    """What must be visible read-only for the child's Python: installation, venv, site-packages, kinelib."""
    roots = {os.path.realpath(p) for p in (sys.base_prefix, sys.prefix, sys.exec_prefix)}
    roots.add(os.path.dirname(os.path.dirname(os.path.realpath(sys.executable))))
    for p in sys.path:
        if p and os.path.isdir(p) and ("site-packages" in p or "dist-packages" in p):
            roots.add(os.path.realpath(p))
    for pkg in ("kinelib", "numpy"):
        d = _package_dir(pkg)
        if d:
            roots.add(d)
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
    # the grader's own package, when it lies inside a bound root (installed in site-packages),
    # is covered by an empty tmpfs: the harness copy stands in for it
    for hidden in grader_dirs():
        if any(hidden.startswith(r.rstrip("/") + "/") for r in ["/usr", *_python_roots()]):
            args += ["--tmpfs", hidden]
    args += ["--ro-bind", harness_dir(), HARNESS_DIR]
    if scratch_bytes and _sized_tmpfs():
        # RLIMIT_FSIZE bounds one file, not how many: a tmpfs of a fixed size holds
        # what the child writes, so a loop of files cannot fill the grader's disk
        args += ["--perms", "1777", "--size", str(int(scratch_bytes)), "--tmpfs", SANDBOX_DIR]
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
        cmd = [exe, *_bwrap_args(probe, Limits.scratch_bytes), "/bin/true"]
        return subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, timeout=10).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False
    finally:
        shutil.rmtree(probe, ignore_errors=True)


def mode() -> str:
    """``"bwrap"`` or ``"fallback"``: the isolation the next child will get."""
    if os.environ.get("KINEGRADE_SANDBOX") == "fallback":
        return "fallback"
    return "bwrap" if bwrap_available() else "fallback"


def private_view(mode_: str, uid: int | None):
    """The request's ``private_view``: True (the harness unshares, as root, in the fallback) or why not.

    ``KINEGRADE_NAMESPACES=none`` stands in, in the tests, for a container without ``CAP_SYS_ADMIN``
    (Docker's default), where ``unshare`` fails with ``EPERM``.
    """
    if mode_ == "bwrap":
        return "bubblewrap gives the sandbox its own namespaces"
    if uid is None:
        return "the grader is not root"
    if os.environ.get("KINEGRADE_NAMESPACES") == "none":
        return "namespaces turned off (KINEGRADE_NAMESPACES=none)"
    return True


def walls_setting() -> str:
    """``KINEGRADE_WALLS=none`` turns Landlock and seccomp off: how the tests see a kernel without them."""
    return "none" if os.environ.get("KINEGRADE_WALLS") == "none" else "all"


@functools.lru_cache(maxsize=None)
def _kernel_landlock_abi() -> int:
    return _landlock_abi()


def landlock_abi() -> int:
    """The Landlock ABI the workers will use (0 when the kernel has none, or the walls are off)."""
    return 0 if walls_setting() == "none" else _kernel_landlock_abi()


def _walls_in_force(walls: dict | None) -> tuple:
    """``(Landlock ABI, seccomp, signals scoped)``: as the harness reported them, else what this kernel offers."""
    if walls:
        return walls.get("landlock", 0), walls.get("seccomp", False), walls.get("scoped_signals", False)
    landlock = landlock_abi()
    return landlock, seccomp_supported() and walls_setting() != "none", landlock >= 6


def is_weak(mode_: str, walls: dict | None = None) -> bool:
    """True when nothing but file permissions keeps the child's files in bounds, or processes unbounded.

    ``walls`` is what the harness reported it could put up (``ready``); without
    it, what this kernel offers.
    """
    if mode_ == "bwrap":
        return False
    landlock, seccomp, scoped_signals = _walls_in_force(walls)
    return not (landlock and seccomp and (is_root() or scoped_signals))


def describe(mode_: str, walls: dict | None = None) -> str:
    """A sentence for the report saying which isolation was used (and "weak isolation" when it was)."""
    landlock, seccomp, _ = _walls_in_force(walls)
    who = "a fresh unprivileged uid per submission" if is_root() else f"uid {os.getuid()}"
    parts = []
    if mode_ == "bwrap":
        parts.append("bubblewrap: read-only root without the grader, private /tmp, no network, own pid namespace")
    else:
        parts.append("fallback (no bubblewrap)")
    parts.append(f"Landlock ABI {landlock}" if landlock else "no Landlock")
    parts.append("seccomp allow-list (no processes, exec, sockets, IPC or watches)" if seccomp else "no seccomp")
    if mode_ != "bwrap":
        parts += _describe_view((walls or {}).get("view"), landlock)
    parts += [who, "rlimits, CPU budgets, audit hook"]
    text = ", ".join(parts)
    if is_weak(mode_, walls):
        text = ("WEAK ISOLATION: the student code was not confined by the operating system "
                "(no bubblewrap, and no Landlock or seccomp here); " + text)
    return text


def _describe_view(view, landlock: int) -> list:
    """The fallback's file-system view as the harness reported it (``ready``), in the report's words."""
    if not isinstance(view, dict):
        return []
    size, files = view.get("scratch_bytes"), view.get("scratch_files")
    size = size if type(size) is int and size > 0 else Limits.scratch_bytes
    files = files if type(files) is int and files > 0 else Limits.scratch_files
    mib = f"{size / 2**20:g} MiB"
    if view.get("scratch_tmpfs"):
        parts = [f"own mount and IPC namespaces (scratch a {mib} tmpfs, private /tmp"
                 + (", the grader hidden)" if view.get("hidden") else ")")]
    else:
        why = str(view.get("problem") or "refused")[:120]
        parts = [f"no mount namespace here ({why}): scratch budget ({mib}, "
                 f"{files} files) enforced by the grader"]
    if not view.get("hidden") and not landlock and grader_readable_by_others():
        parts.append("the grader's files are readable by other users (chmod -R go-rwx them)")
    return parts


def grader_readable_by_others() -> bool:
    """Could a uid of the sandbox (neither owner nor group) read or stat a file of the grader's specs?"""
    specs = os.path.join(grader_dirs()[0], "specs", "__init__.py")
    return _others_can_read(specs) or _others_can_search(os.path.dirname(specs))


def _others_can_search(path: str) -> bool:
    """Can others reach ``path`` and what is in it (``stat`` its entries): every folder o+x?"""
    import stat

    path = os.path.realpath(path)
    try:
        while True:
            if not os.stat(path).st_mode & stat.S_IXOTH:
                return False
            if path == "/":
                return True
            path = os.path.dirname(path)
    except OSError:
        return False


def _others_can_read(path: str) -> bool:
    """Can a uid that is neither owner nor group read ``path`` (every folder above it searchable)?"""
    import stat

    path = os.path.realpath(path)
    try:
        if not os.stat(path).st_mode & stat.S_IROTH:
            return False
    except OSError:
        return False
    return _others_can_search(os.path.dirname(path))


@functools.lru_cache(maxsize=None)
def uid_can_read_python(mode_: str) -> bool:
    """Can a fresh uid read this Python's standard library (for imports after the walls)? (checked once)

    Under bubblewrap it always can (the installation is bound in, its parents
    made traversable); outside, not when it lives under a private ``/root``.
    (Running a probe as that uid would not tell: a Python that cannot reach its
    own home quietly falls back on the system's standard library.)
    """
    if mode_ == "bwrap" or not is_root():
        return True
    import threading

    return _others_can_read(threading.__file__)


def child_uid() -> int | None:
    """A fresh unprivileged uid for the next child (None: the grader is not root)."""
    if not is_root():
        return None
    return UID_BASE + int.from_bytes(os.urandom(4), "little") % UID_SPAN


def new_scratch(uid: int | None) -> str:
    """A fresh private scratch directory (0700), owned by the child's uid."""
    d = tempfile.mkdtemp(prefix="kinegrade-")
    if uid is not None:
        os.chown(d, uid, uid)
    return d


def remove_scratch(path: str) -> None:
    """Remove a scratch directory whatever the child did to it: ``chmod 0`` anywhere, links, FIFOs, depth.

    Only once nothing of the child runs.  Each folder is made ``u+rwx`` before
    it is opened (the grader owns it, or is root); entries are removed through
    the folder's descriptor, a symbolic link is removed, never followed, and
    the walk holds two descriptors at most (it climbs back up by ``..``), so
    no depth of folders stops it.
    """
    import stat

    path = os.path.abspath(path)
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    if not stat.S_ISDIR(st.st_mode):
        os.unlink(path)
        return
    parent = os.open(os.path.dirname(path), os.O_RDONLY | os.O_DIRECTORY)
    try:
        _remove_tree(parent, os.path.basename(path))
    except OSError:
        pass
    finally:
        os.close(parent)


def _open_folder(name: str, parent: int) -> int:
    """Open the folder ``name`` in ``parent`` (a descriptor), made ``u+rwx`` first; never through a link."""
    import stat

    if stat.S_IMODE(os.lstat(name, dir_fd=parent).st_mode) & 0o700 != 0o700:
        _owner_rwx(name, parent)
    return os.open(name, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW, dir_fd=parent)


def _remove_tree(top_parent: int, top: str) -> None:
    """Depth first, without recursion: descend into the first folder left, climb back when one is empty."""
    import stat

    names = [top]                      # the folders from ``top`` down to the one open
    fd = _open_folder(top, top_parent)
    try:
        while names:
            child = None
            for entry in os.listdir(fd):
                if stat.S_ISDIR(os.lstat(entry, dir_fd=fd).st_mode):
                    child = entry
                    break
                os.unlink(entry, dir_fd=fd)
            if child is not None:
                inner = _open_folder(child, fd)
                os.close(fd)
                fd = inner
                names.append(child)
                continue
            name = names.pop()
            up = os.open("..", os.O_RDONLY | os.O_DIRECTORY, dir_fd=fd) if names else os.dup(top_parent)
            os.close(fd)
            fd = up
            os.rmdir(name, dir_fd=fd)
    finally:
        os.close(fd)


def _owner_rwx(name: str, parent: int | None = None) -> None:
    """``chmod u+rwx`` a folder, never through a symbolic link (``O_PATH | O_NOFOLLOW | O_DIRECTORY``)."""
    fd = os.open(name, os.O_PATH | os.O_NOFOLLOW | os.O_DIRECTORY, dir_fd=parent)
    try:
        os.chmod(f"/proc/self/fd/{fd}", 0o700)     # fchmod refuses an O_PATH descriptor
    finally:
        os.close(fd)


def scratch_usage(path: str, max_files: int) -> tuple:
    """``(bytes on disk, files and folders)`` of a scratch directory, walked without following links.

    Stops counting past ``max_files``.  A folder the grader cannot list (an
    ordinary user's child did ``chmod`` it) is made ``u+rwx`` again; one that
    still cannot be listed counts as over the budget (``max_files + 1``).
    """
    total, count, stack = 0, 0, [path]
    while stack and count <= max_files:
        folder = stack.pop()
        try:
            entries = _scan(folder)
        except OSError:
            return total, max_files + 1
        for entry in entries:
            count += 1
            try:
                st = entry.stat(follow_symlinks=False)
            except OSError:
                continue
            total += st.st_blocks * 512
            if entry.is_dir(follow_symlinks=False):
                stack.append(entry.path)
    return total, count


def _scan(folder: str) -> list:
    try:
        with os.scandir(folder) as it:
            return list(it)
    except PermissionError:
        _owner_rwx(folder)
        with os.scandir(folder) as it:
            return list(it)


#: /proc/sysvipc files, the id column's name, and how to remove one (shmctl/msgctl/semctl ``IPC_RMID``).
_SYSV = (("shm", "shmid", "shmctl"), ("msg", "msqid", "msgctl"), ("sem", "semid", "semctl"))


def ipc_objects(uid: int) -> list:
    """``[(kind, id)]``: the SysV shared memory, message queues and semaphores that ``uid`` owns or made.

    Only this IPC namespace's: a child with its own (the fallback as root) takes its objects with it.
    """
    found = []
    for kind, id_column, _ in _SYSV:
        try:
            with open(f"/proc/sysvipc/{kind}", encoding="ascii") as f:
                header, *rows = [line.split() for line in f]
        except (OSError, ValueError):
            continue
        at = {name: k for k, name in enumerate(header)}
        for row in rows:
            try:
                if uid in (int(row[at["uid"]]), int(row[at["cuid"]])):
                    found.append((kind, int(row[at[id_column]])))
            except (KeyError, IndexError, ValueError):
                continue
    return found


def remove_ipc(uid: int) -> int:
    """Remove every SysV IPC object of ``uid`` (root only): how many went.  Memory a child left in
    detached segments, or a queue a neighbour could read, does not outlive it."""
    if not is_root() or not sys.platform.startswith("linux"):
        return 0
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    calls = {kind: getattr(libc, call) for kind, _, call in _SYSV}
    removed = 0
    for kind, ident in ipc_objects(uid):
        # IPC_RMID is 0; semctl's second argument is the semaphore number (ignored by IPC_RMID)
        args = (ident, 0, 0) if kind == "sem" else (ident, 0, None)
        if calls[kind](*args) == 0:
            removed += 1
    return removed


@dataclass
class Child:
    """A running sandboxed harness: its process, its control channels, one result channel per function."""

    process: subprocess.Popen
    control: int                   # harness -> grader (ready, exited)
    commands: int                  # grader -> harness (run k)
    channels: list                 # one read end per graded function
    output: object                 # the grader's own handle on the child's stdout/stderr file
    mode: str
    uid: int | None
    scratch: str = ""              # the grader's path of its scratch directory (set by the supervisor)
    inputs: list = field(default_factory=list)   # one write end per function: its cases, after its cells
    payloads: list = field(default_factory=list)  # what goes down each of them (set by the supervisor)

    def send_cases(self, k: int, payload: bytes) -> None:
        """Give worker ``k`` its cases (once its cells have run), from a thread: a worker that never
        reads them cannot block the grader.  The pipe is closed after, so the worker sees its end."""
        import threading

        fd, self.inputs[k] = self.inputs[k], None
        if fd is None:
            return

        def write():
            try:
                view = memoryview(payload)
                while view:
                    view = view[os.write(fd, view):]
            except OSError:          # the worker is gone, or closed its end
                pass
            finally:
                os.close(fd)

        threading.Thread(target=write, daemon=True, name=f"kinegrade-cases-{k}").start()

    def run(self, k: int, skip=(), quiet: bool = False, cpu_left: float | None = None) -> None:
        """Ask the harness to fork the worker of function ``k`` (``cpu_left``: the submission's CPU still unspent)."""
        import json

        command = {"run": k, "skip": list(skip), "quiet": quiet}
        if cpu_left is not None:
            command["cpu_left"] = round(max(float(cpu_left), 0.0), 3)
        line = json.dumps(command).encode() + b"\n"
        os.write(self.commands, line)

    def kill(self) -> None:
        """Kill the harness and everything of the child (SIGKILL; nothing can ignore it)."""
        for target in (lambda: os.killpg(self.process.pid, signal.SIGKILL), self.process.kill):
            try:
                target()
            except (ProcessLookupError, PermissionError, OSError):
                pass
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            pass
        if self.uid is not None:
            reap_uid(self.uid)
            remove_ipc(self.uid)

    def close(self) -> None:
        self.kill()
        for fd in (self.control, self.commands, *self.channels, *[i for i in self.inputs if i is not None]):
            try:
                os.close(fd)
            except OSError:
                pass

    def output_head(self, limit: int = 2000) -> str:
        """The first ``limit`` characters the child printed (read through the grader's own handle)."""
        try:
            data = os.pread(self.output.fileno(), limit * 4, 0)
        except OSError:
            return ""
        finally:
            self.output.close()
        return data.decode("utf-8", errors="replace")[:limit]


def reap_uid(uid: int, rounds: int = 20) -> None:
    """SIGKILL every process whose real uid is ``uid`` (root only): nothing of a child outlives it."""
    if not is_root() or not os.path.isdir("/proc"):
        return
    for _ in range(rounds):
        found = False
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open(f"/proc/{entry}/status", "rb") as f:
                    for line in f:
                        if line.startswith(b"Uid:"):
                            if int(line.split()[1]) == uid:
                                os.kill(int(entry), signal.SIGKILL)
                                found = True
                            break
            except (OSError, ValueError):
                continue
        if not found:
            return
        time.sleep(0.01)


def _memfd(data: bytes) -> int:
    if hasattr(os, "memfd_create"):
        fd = os.memfd_create("kinegrade-request", 0)   # not inheritable (no MFD_CLOEXEC needed: pass_fds)
    else:  # pragma: no cover - not Linux
        f = tempfile.TemporaryFile()
        fd = os.dup(f.fileno())
        f.close()
    os.write(fd, data)
    return fd


def start(scratch: str, request: bytes, n_functions: int, limits: Limits, uid: int | None, mode_: str) -> Child:
    """Start the harness on ``request`` (JSON bytes) in the sandbox."""
    request_fd = _memfd(request)
    control_r, control_w = os.pipe()
    commands_r, commands_w = os.pipe()
    channels = [os.pipe() for _ in range(n_functions)]
    inside_scratch = SANDBOX_DIR if mode_ == "bwrap" else scratch
    boot = _BOOT.format(limits=limits.rlimits(), paths=import_paths(mode_))
    inputs = [os.pipe() for _ in range(n_functions)]    # each function's cases, sent after its cells
    child_fds = [request_fd, control_w, commands_r, *[w for _, w in channels], *[r for r, _ in inputs]]
    python = [sys.executable, "-I", "-B", "-c", boot, *[str(fd) for fd in child_fds]]
    env = {"PATH": "/usr/bin:/bin", "HOME": inside_scratch, "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8",
           "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
           "MPLBACKEND": "Agg", "MPLCONFIGDIR": os.path.join(inside_scratch, ".matplotlib"),
           "TMPDIR": inside_scratch, "PYTHONHASHSEED": "0"}
    output = tempfile.TemporaryFile(prefix="kinegrade-output-")   # the grader's handle; not in scratch
    kwargs = dict(stdin=subprocess.DEVNULL, stdout=output, stderr=output, env=env, pass_fds=child_fds,
                  close_fds=True, start_new_session=True)
    try:
        if mode_ == "bwrap":
            cmd = [shutil.which("bwrap"), *_bwrap_args(scratch, limits.scratch_bytes), *python]
            proc = subprocess.Popen(cmd, **kwargs)
        else:
            proc = subprocess.Popen(python, cwd=scratch, **kwargs)
    finally:
        for fd in child_fds:
            os.close(fd)
    return Child(proc, control_r, commands_w, [r for r, _ in channels], output, mode_, uid,
                 inputs=[w for _, w in inputs])


def run_reader(data: bytes, request: dict, limits: Limits, mode_: str | None = None) -> tuple:
    """Read a submission's text into cells in a walled child of its own (``child/reader.py``).

    The child gets the file's bytes and ``request`` (``{"notebook", "max_code"}``),
    the same walls as a worker (under bubblewrap in that mode; a fresh uid when
    the grader is root; Landlock: read the Python installation, write nothing;
    seccomp), a CPU budget (``limits.read_seconds``: RLIMIT_CPU, SIGXCPU then
    SIGKILL), the workers' address space, and ``wall_factor`` times its budget
    in wall time.  At most ``8 * max_code + 8 MiB`` of its answer are read.

    Returns
    -------
    (bytes, dict)
        What it wrote (one JSON object, unchecked: ``submission`` checks it),
        and how it ended: ``status`` (its exit code, negative for a signal),
        ``cpu`` (seconds it used), ``stopped`` (``"wall"``, ``"output"`` or
        None: the grader stopped it), ``stderr`` (its last lines).
    """
    import json
    import select

    from .child.harness import readable_paths

    mode_ = mode_ or mode()
    uid = child_uid()
    seconds = max(1, int(limits.read_seconds + 0.999))
    rlimits = {"CPU": (seconds, seconds + 1), "AS": (limits.memory_bytes,) * 2, "FSIZE": (2**20,) * 2,
               "NOFILE": (limits.open_files,) * 2, "CORE": (0, 0)}
    paths = [HARNESS_DIR if mode_ == "bwrap" else harness_dir()]
    boot = ("import resource, sys\n"
            f"for _n, _v in {rlimits!r}.items():\n"
            "    resource.setrlimit(getattr(resource, 'RLIMIT_' + _n), _v)\n"
            f"sys.path[:0] = {paths!r}\n"
            "from autograder.child.reader import main\n"
            "main()\n")
    hidden = [*grader_dirs(), *([_kinelib_dir()] if _kinelib_dir() else [])]
    full = dict(request, uid=uid, walls=walls_setting(), read=list(readable_paths(hidden)),
                preimport=uid is not None and not uid_can_read_python(mode_))
    fds = []
    for blob in (json.dumps(full).encode("utf-8"), data):
        fds.append(os.memfd_create("kinegrade-reader", 0))
        with open(fds[-1], "wb", closefd=False) as f:
            f.write(blob)
    out_r, out_w = os.pipe()
    fds.append(out_w)
    scratch = new_scratch(uid)
    python = [sys.executable, "-I", "-B", "-c", boot, *[str(fd) for fd in fds]]
    # --as-pid-1: bwrap then waits for the reader itself, so its CPU time reaches wait4's usage
    cmd = [shutil.which("bwrap"), *_bwrap_args(scratch, 2**20), "--as-pid-1", *python] if mode_ == "bwrap" else python
    env = {"PATH": "/usr/bin:/bin", "HOME": "/nonexistent", "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8",
           "PYTHONHASHSEED": "0"}
    err = tempfile.TemporaryFile(prefix="kinegrade-reader-")
    cap, chunks, size, stopped = 8 * int(request["max_code"]) + 8 * 2**20, [], 0, None
    try:
        proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=err, env=env,
                                pass_fds=fds, close_fds=True, start_new_session=True, cwd=scratch)
    except BaseException:
        for fd in (*fds, out_r):
            os.close(fd)
        err.close()
        shutil.rmtree(scratch, ignore_errors=True)
        raise
    for fd in fds:
        os.close(fd)
    deadline = time.monotonic() + limits.wall_factor * seconds + 10
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                stopped = "wall"
                break
            if not select.select([out_r], [], [], left)[0]:
                continue
            chunk = os.read(out_r, 1 << 20)
            if not chunk:
                break
            size += len(chunk)
            if size > cap:
                stopped = "output"
                break
            chunks.append(chunk)
    finally:
        os.close(out_r)
        status = usage = None
        while stopped is None and time.monotonic() < deadline:    # it has answered: let it exit by itself
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            status = None
            time.sleep(0.005)
        if status is None:          # not reaped yet, so its pid (and group id) is still its own
            for target in (lambda: os.killpg(proc.pid, signal.SIGKILL), proc.kill):
                try:
                    target()
                except OSError:
                    pass
            _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        if uid is not None:
            reap_uid(uid)
        shutil.rmtree(scratch, ignore_errors=True)
        err.seek(0)
        stderr = err.read()[-2000:].decode("utf-8", "replace")
        err.close()
    return b"".join(chunks), {"status": proc.returncode, "cpu": usage.ru_utime + usage.ru_stime,
                              "stopped": stopped, "stderr": stderr}
