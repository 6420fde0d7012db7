"""The batch journal: finished reports kept for a rerun, trusted only when this grader wrote them.

Where
    ``$XDG_CACHE_HOME/kinegrade/journal`` (else ``~/.cache/kinegrade/journal``),
    never the current directory; ``--cache-dir`` overrides.  The directory is
    created 0700 and refused when it is not a directory, not owned by the
    grader's user, or writable by group or others.
Trust
    A per-user secret (32 random bytes, ``<cache home>/kinegrade/secret``,
    0600, outside any journal directory, so a journal planted in a student's
    folder cannot carry it) keys an HMAC-SHA256 of each entry's file name
    (from the key parts) and of its content.  An entry whose MAC does not
    verify is a miss.  After a run with weak isolation (a child that could
    have read the secret), the secret is replaced, so nothing written before
    is trusted again.
Failure
    Every read error is a miss.  A write error costs the journal, never the
    batch: the first one is said and the journal stops writing.

All entry operations go through a file descriptor of the directory
(``dir_fd``), without following links and without blocking on a FIFO.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import hmac
import json
import os
import secrets
import stat
import threading

from .results import Report

__all__ = ["Journal", "JournalError", "cache_home", "default_dir", "secret_path", "load_secret",
           "code_fingerprint", "limits_text", "ENTRY_LIMIT", "GRADER_VERSION"]

#: Bump when a change of the grader (not of a spec) must invalidate the journal.
GRADER_VERSION = "2"
#: The largest journal entry read (bytes).
ENTRY_LIMIT = 4 * 2**20
_SECRET_BYTES = 32
_READ = os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC
_CREATE = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC


class JournalError(Exception):
    """The journal cannot be used (the message says why)."""


# ----------------------------------------------------------------------------- places


def cache_home() -> str | None:
    """``$XDG_CACHE_HOME`` when it is an absolute path, else ``~/.cache``; None without a home."""
    xdg = os.environ.get("XDG_CACHE_HOME", "")
    if os.path.isabs(xdg):
        return xdg
    home = os.path.expanduser("~")
    return os.path.join(home, ".cache") if os.path.isabs(home) else None


def default_dir() -> str | None:
    """The default journal directory, in the grader's own cache."""
    home = cache_home()
    return os.path.join(home, "kinegrade", "journal") if home else None


def secret_path() -> str | None:
    """Where the per-user secret lives."""
    home = cache_home()
    return os.path.join(home, "kinegrade", "secret") if home else None


@functools.lru_cache(maxsize=None)
def code_fingerprint() -> str:
    """A hash of the grader's and kinelib's sources: a kept report is reused only by the same code."""
    h = hashlib.sha256(GRADER_VERSION.encode())
    here = os.path.dirname(os.path.abspath(__file__))
    for root in (here, os.path.join(os.path.dirname(here), "kinelib")):
        for folder, dirs, files in os.walk(root):
            dirs.sort()
            for name in sorted(f for f in files if f.endswith(".py")):
                path = os.path.join(folder, name)
                with open(path, "rb") as f:
                    h.update(os.path.relpath(path, root).encode() + b"\0" + f.read())
    return h.hexdigest()[:16]


def limits_text(limits) -> str:
    """The limits as one stable string (a key part)."""
    values = dataclasses.asdict(limits) if dataclasses.is_dataclass(limits) else dict(vars(limits))
    return json.dumps(values, sort_keys=True, default=str)


# ----------------------------------------------------------------------------- private files


def _private_dir(path: str) -> int:
    """A descriptor of ``path`` (made 0700 if missing), or JournalError when others could write it."""
    try:
        os.makedirs(path, mode=0o700, exist_ok=True)
        fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
    except FileExistsError:
        raise JournalError(f"{path} is not a directory") from None
    except OSError as exc:
        raise JournalError(f"{path}: {exc.strerror}") from None
    st = os.fstat(fd)
    why = None
    if st.st_uid != os.geteuid():
        why = f"{path} belongs to another user (uid {st.st_uid})"
    elif st.st_mode & 0o022:
        why = f"{path} is writable by group or others (mode {stat.S_IMODE(st.st_mode):o})"
    if why:
        os.close(fd)
        raise JournalError(why)
    return fd


def _read_small(name: str, dir_fd: int, limit: int) -> tuple:
    """``(bytes, stat)`` of the regular file ``name``; OSError/ValueError otherwise."""
    fd = os.open(name, _READ, dir_fd=dir_fd)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode) or st.st_size > limit:
            raise ValueError("not a small regular file")
        chunks, total = [], 0
        while total <= limit:
            chunk = os.read(fd, limit + 1 - total)
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
        if total > limit:
            raise ValueError("too large")
        return b"".join(chunks), st
    finally:
        os.close(fd)


def _write_new(name: str, dir_fd: int, data: bytes, replace: bool = True) -> None:
    """Write ``data`` to a new temporary file in ``dir_fd``, then put it at ``name``.

    ``replace``: ``os.replace`` (a link or a FIFO at ``name`` is replaced, its
    target untouched); otherwise ``os.link``, which fails when ``name`` exists.
    """
    tmp = f".{name}.{secrets.token_hex(8)}.tmp"
    fd = os.open(tmp, _CREATE, 0o600, dir_fd=dir_fd)
    try:
        try:
            view = memoryview(data)
            while view:
                view = view[os.write(fd, view):]
        finally:
            os.close(fd)
        if replace:
            os.replace(tmp, name, src_dir_fd=dir_fd, dst_dir_fd=dir_fd)
        else:
            os.link(tmp, name, src_dir_fd=dir_fd, dst_dir_fd=dir_fd, follow_symlinks=False)
    finally:
        try:
            os.unlink(tmp, dir_fd=dir_fd)
        except FileNotFoundError:
            pass


def _good_secret(data: bytes, st) -> bool:
    return (len(data) == _SECRET_BYTES and st.st_uid == os.geteuid() and not st.st_mode & 0o077)


def _existing_secret(name: str, dir_fd: int) -> bytes | None:
    """The sound secret at ``name`` (made now when missing), or None when it must be replaced."""
    for _attempt in range(2):
        try:
            data, st = _read_small(name, dir_fd, _SECRET_BYTES)
            return data if _good_secret(data, st) else None
        except FileNotFoundError:
            fresh = secrets.token_bytes(_SECRET_BYTES)
            try:        # os.link, not os.replace: two graders starting at once agree on one secret
                _write_new(name, dir_fd, fresh, replace=False)
                return fresh
            except FileExistsError:
                continue
        except (OSError, ValueError):
            return None
    return None


def load_secret(path: str | None = None, rotate: bool = False) -> bytes:
    """The per-user secret, made on first use; a new one when ``rotate`` or when the file is not sound.

    Raises
    ------
    JournalError
        When its directory is not private to the user or cannot be written.
    """
    path = path or secret_path()
    if not path:
        raise JournalError("no home directory for the journal's secret")
    dir_fd = _private_dir(os.path.dirname(path))
    name = os.path.basename(path)
    try:
        if not rotate:
            found = _existing_secret(name, dir_fd)
            if found:
                return found
        fresh = secrets.token_bytes(_SECRET_BYTES)
        _write_new(name, dir_fd, fresh, replace=True)
        return fresh
    except OSError as exc:
        raise JournalError(f"cannot write the journal's secret {path}: {exc.strerror}") from None
    finally:
        os.close(dir_fd)


# ----------------------------------------------------------------------------- the journal


_WEAK_MARK = ".weak-run"


def _remove(path: str) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


def _canonical(obj) -> bytes:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False).encode()


class Journal:
    """Finished reports of one journal directory, authenticated with the per-user secret.

    Use :meth:`open`; :meth:`name` gives an entry's file name from the key
    parts, :meth:`read` and :meth:`write` use it.  ``problem`` is the first
    reason the journal failed (said once by the caller through ``on_problem``).
    """

    def __init__(self, directory: str, dir_fd: int, secret: bytes, secret_file: str | None = None,
                 on_problem=None):
        self.directory, self._fd, self._secret, self._secret_file = directory, dir_fd, secret, secret_file
        self.on_problem = on_problem
        self.problem: str | None = None
        self.reading = self.writing = True
        self.weak_seen = False
        self._lock = threading.Lock()

    @classmethod
    def open(cls, directory: str | None = None, secret_file: str | None = None, on_problem=None) -> "Journal":
        """The journal at ``directory`` (default :func:`default_dir`); JournalError when unusable."""
        directory = directory or default_dir()
        if not directory:
            raise JournalError("no home directory for the journal (pass --cache-dir)")
        secret_file = secret_file or secret_path()
        # a weak run that never finished (the grader was killed) left its mark: its children could
        # have read the secret and planted entries, so nothing signed with that secret is trusted
        secret = load_secret(secret_file, rotate=os.path.lexists(secret_file + _WEAK_MARK))
        _remove(secret_file + _WEAK_MARK)
        return cls(directory, _private_dir(directory), secret, secret_file, on_problem)

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def _say(self, why: str) -> None:
        with self._lock:
            if self.problem is not None:
                return
            self.problem = why
        if self.on_problem:
            self.on_problem(why)

    # -- names and MACs

    def name(self, parts) -> str:
        """The entry's file name: an HMAC of the key parts (sha256, exercise, seed, ...)."""
        text = "\x1f".join(str(p) for p in parts).encode("utf-8", "surrogatepass")
        return hmac.new(self._secret, b"kinegrade-name\0" + text, hashlib.sha256).hexdigest()[:40] + ".json"

    def _mac(self, name: str, body: bytes) -> str:
        return hmac.new(self._secret, b"kinegrade-entry\0" + name.encode() + b"\0" + body,
                        hashlib.sha256).hexdigest()

    # -- entries

    def read(self, name: str) -> Report | None:
        """The report kept under ``name``, or None (missing, not ours, malformed, not a file...)."""
        if not self.reading or self._fd is None:
            return None
        try:
            data, _ = _read_small(name, self._fd, ENTRY_LIMIT)
            entry = json.loads(data.decode("utf-8"))
            body = _canonical(entry["report"])
            if not hmac.compare_digest(self._mac(name, body), str(entry["mac"])):
                return None
            return _report_of(entry["report"])
        except Exception:  # noqa: BLE001 - any trouble with an entry is a miss, never a crash
            return None

    def write(self, name: str, report: Report) -> None:
        """Keep ``report`` under ``name``; never a report of the grader's trouble or of weak isolation."""
        if report.weak_isolation:
            self.distrust()
        if not self.writing or self._fd is None or report.grader_trouble or report.weak_isolation:
            return
        try:
            obj = _plain_report(report)
            body = _canonical(obj)
        except (TypeError, ValueError):     # a NaN somewhere: not worth keeping
            return
        try:
            _write_new(name, self._fd, _canonical({"mac": self._mac(name, body), "report": obj}))
        except OSError as exc:
            self.writing = False
            self._say(f"cannot write to the journal {self.directory} ({exc.strerror}); "
                      "the rest of the batch is graded without keeping results")

    # -- weak isolation

    def distrust(self) -> None:
        """A child ran with weak isolation: stop reading and writing, and replace the secret (now and at
        :meth:`finish`, which makes whatever this run wrote untrusted too)."""
        with self._lock:
            first = not self.weak_seen
            self.weak_seen, self.reading, self.writing = True, False, False
        if first:
            try:     # marks the run until finish(): a grader killed before then leaves it for the next
                fd = os.open(self._secret_file + _WEAK_MARK, os.O_WRONLY | os.O_CREAT | os.O_NOFOLLOW, 0o600)
                os.close(fd)
            except (OSError, TypeError):
                pass
            self.rotate_secret()

    def rotate_secret(self) -> None:
        """Replace the per-user secret: every entry written so far stops being trusted."""
        try:
            self._secret = load_secret(self._secret_file, rotate=True)
        except JournalError as exc:
            self.reading = self.writing = False
            self._say(f"{exc}; the journal is not used")

    def finish(self) -> None:
        """End of a run: after weak isolation, the secret is replaced once more."""
        if self.weak_seen:
            self.rotate_secret()
            if self.reading is False and self.problem is None and self._secret_file:
                _remove(self._secret_file + _WEAK_MARK)
        self.close()


def _plain_report(report: Report) -> dict:
    return report.to_dict(failing=True)   # the failing cases too (plain numbers), for --html's pictures


def _report_of(obj) -> Report:
    return Report.from_dict(obj)
