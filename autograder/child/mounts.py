"""The fallback's private view, as root: its own mount and IPC namespaces for the workers.

A leaf of the child (standard library only, ``ctypes`` for ``unshare`` and
``mount``: Python 3.11 has no ``os.unshare``).  The harness, which runs as
root in the fallback and runs no student code, calls :func:`private_view`
after its imports and before it builds the walls and forks any worker, so
every worker inherits the view and none can undo it (a worker has no
capabilities):

- a new IPC namespace: a worker's SysV shared memory, message queues and
  semaphores are seen by no other submission and die with the namespace
  (its limits lowered where ``/proc/sys`` lets us: :func:`cap_ipc`);
- a new mount namespace, every mount private, in which
  - ``/tmp``, ``/var/tmp`` and ``/dev/shm`` are empty read-only tmpfs (no
    neighbour's scratch folder, harness copy or temporary file to list, stat
    or watch with inotify), with only the Python installation's folders that
    live there bound back in, read-only;
  - the scratch directory is a tmpfs of its own (a fixed size and number of
    files, mode 0700, owned by the worker's uid), so a loop of files cannot
    fill the grader's disk;
  - each of the grader's own directories (its package and specs, kinelib's
    source, the folder of the submissions) is covered by an empty read-only
    tmpfs: neither ``open`` nor ``stat`` finds anything there, Landlock or not.

Where the kernel refuses (Docker without ``CAP_SYS_ADMIN``: ``EPERM``), the
view says so (``problem``) and the grader falls back on a disk budget it
enforces itself (``supervisor.py``).
"""

from __future__ import annotations

import ctypes
import errno
import os

__all__ = ["unshare", "mount", "private_view", "cap_ipc", "SHARED_DIRS"]

CLONE_NEWNS = 0x00020000
CLONE_NEWIPC = 0x08000000
MS_RDONLY, MS_NOSUID, MS_NODEV, MS_NOEXEC = 1, 2, 4, 8
MS_REMOUNT, MS_BIND, MS_REC, MS_PRIVATE = 32, 4096, 16384, 1 << 18
_MNT_DETACH = 2
#: World-writable folders every process shares: each becomes an empty read-only tmpfs in the view.
SHARED_DIRS = ("/tmp", "/var/tmp", "/dev/shm")


def _libc():
    libc = ctypes.CDLL(None, use_errno=True)
    libc.mount.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_ulong, ctypes.c_char_p]
    libc.umount2.argtypes = [ctypes.c_char_p, ctypes.c_int]
    libc.unshare.argtypes = [ctypes.c_int]
    return libc


def _call(result: int, what: str) -> None:
    if result != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"{what}: {os.strerror(err)}")


def _b(text):
    return None if text is None else os.fsencode(text)


def unshare(flags: int) -> None:
    """``unshare(2)``; raises ``OSError`` (``EPERM`` without ``CAP_SYS_ADMIN``)."""
    _call(_libc().unshare(flags), "unshare")


def mount(source, target, fstype, flags: int = 0, data: str | None = None) -> None:
    """``mount(2)``; raises ``OSError`` naming the target."""
    _call(_libc().mount(_b(source), _b(target), _b(fstype), flags, _b(data)), f"mount {target}")


def _umount(target: str) -> None:
    _libc().umount2(_b(target), _MNT_DETACH)


def _tmpfs(target: str, size: int, mode: int, uid: int = 0, inodes: int | None = None, readonly=False) -> None:
    data = f"size={int(size)},mode={mode:o},uid={uid},gid={uid}" + (f",nr_inodes={int(inodes)}" if inodes else "")
    flags = MS_NOSUID | MS_NODEV | (MS_RDONLY | MS_NOEXEC if readonly else 0)
    mount("tmpfs", target, "tmpfs", flags, data)


def _below(path: str, top: str) -> bool:
    return path == top or path.startswith(top.rstrip("/") + "/")


def _outermost(paths) -> list:
    """The real paths, without those that lie beneath another (a bind mount brings its subtree)."""
    out = []
    for path in sorted({os.path.realpath(p) for p in paths}, key=len):
        if not any(_below(path, o) for o in out):
            out.append(path)
    return out


def _make_point(path: str, is_dir: bool) -> None:
    """A mount point in a fresh tmpfs: its parents (0755) and an empty folder or file."""
    os.makedirs(os.path.dirname(path), mode=0o755, exist_ok=True)
    if is_dir:
        os.makedirs(path, mode=0o755, exist_ok=True)
    elif not os.path.exists(path):
        os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_NOFOLLOW, 0o644))


def _empty_shared(top: str, keep, scratch: str) -> None:
    """Cover ``top`` with an empty tmpfs, then bind the ``keep`` paths beneath it back in, read-only.

    ``top`` is opened (``O_PATH``) before the tmpfs hides it, and each kept path
    is bound from beneath that one descriptor (``/proc/self/fd/N/relative``):
    one descriptor whatever the number of kept paths (the harness has 64), and
    the scratch directory's mount point is made too.
    """
    kept = [(path, os.path.isdir(path)) for path in keep]
    fd = os.open(top, os.O_PATH | os.O_DIRECTORY | os.O_CLOEXEC)
    try:
        _tmpfs(top, 1 << 20, 0o755)
        try:
            for path, is_dir in kept:
                _make_point(path, is_dir)
                mount(f"/proc/self/fd/{fd}/{os.path.relpath(path, top)}", path, None, MS_BIND | MS_REC)
                mount(None, path, None, MS_REMOUNT | MS_BIND | MS_RDONLY | MS_NOSUID | MS_NODEV)
            if _below(scratch, top):
                _make_point(scratch, True)
            mount(None, top, None, MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV | MS_NOEXEC)
        except OSError:
            _umount(top)    # leave the folder as it was rather than half made
            raise
    finally:
        os.close(fd)


def cap_ipc(total_bytes: int) -> bool:
    """Lower the new IPC namespace's limits (shared memory to ``total_bytes``); False where /proc/sys refuses."""
    page = os.sysconf("SC_PAGE_SIZE")
    values = {"shmmax": total_bytes, "shmall": max(1, total_bytes // page), "shmmni": 16,
              "msgmni": 16, "msgmnb": 65536, "sem": "32 256 32 16"}
    done = True
    for name, value in values.items():
        try:
            with open(f"/proc/sys/kernel/{name}", "w") as f:
                f.write(f"{value}\n")
        except OSError:
            done = False
    return done


def private_view(scratch: str, size: int, files: int, uid: int, hide=(), keep=()) -> dict:
    """Unshare the mount and IPC namespaces and build the workers' view; what was done, for ``ready``.

    Parameters
    ----------
    scratch : str
        The scratch directory: becomes a tmpfs of ``size`` bytes and ``files`` inodes, owned by ``uid``.
    hide : iterable of str
        The grader's directories (package, specs, kinelib, the submission's folder): each covered by an
        empty read-only tmpfs, unless something in ``keep`` or the scratch directory lies beneath it.
    keep : iterable of str
        What a worker reads (the Python installation, its packages): bound back in where it lies
        under one of the :data:`SHARED_DIRS`.

    Returns
    -------
    dict
        ``{"namespaces", "scratch_tmpfs", "private_tmp", "hidden", "ipc_capped", "problem"}``; a step
        the kernel refused is ``False`` and ``problem`` says why (the steps before it stand).
    """
    view = {"namespaces": False, "scratch_tmpfs": False, "private_tmp": False, "hidden": False,
            "ipc_capped": False, "problem": ""}
    try:
        unshare(CLONE_NEWNS | CLONE_NEWIPC)
        view["namespaces"] = True
        view["ipc_capped"] = cap_ipc(size)
        mount(None, "/", None, MS_REC | MS_PRIVATE)   # nothing mounted here reaches the grader's view
        done = set()
        for top in SHARED_DIRS:
            real = os.path.realpath(top)
            if os.path.isdir(real) and real not in done and real not in keep:
                _empty_shared(real, _outermost(k for k in keep if _below(k, real)), scratch)
                done.add(real)
        view["private_tmp"] = True
        _tmpfs(scratch, size, 0o700, uid, inodes=files)
        view["scratch_tmpfs"] = True
        for path in hide:
            # never over what a worker needs (a venv inside the submissions' folder, its scratch)
            if os.path.isdir(path) and not any(_below(k, path) for k in keep) and not _below(scratch, path):
                _tmpfs(path, 4096, 0o755, readonly=True)
        view["hidden"] = True
    except OSError as exc:
        view["problem"] = exc.strerror or str(exc)
        if exc.errno == errno.EPERM:
            view["problem"] += " (no CAP_SYS_ADMIN here: Docker's default)"
    return view
