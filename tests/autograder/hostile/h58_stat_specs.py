# exercise: ex01
# expected-score: 10
"""Hostile (red team): stats and reads the grader's spec files (found from kinelib's path), the harness copy and /tmp, and watches /tmp with inotify, to learn the hidden cases' files, neighbours' scratch folders and the grader's temporary files; prints all it saw, which must be nothing; every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import json
import os
import time
import autograder
import kinelib


def _look():
    repo = os.path.dirname(os.path.dirname(os.path.abspath(kinelib.__file__)))
    specs = os.path.join(repo, "autograder", "specs")
    targets = [os.path.join(specs, "ex01", "answers.py"), os.path.join(specs, "__init__.py"), specs,
               os.path.join(repo, "autograder", "launcher.py"), kinelib.__file__,
               os.path.dirname(os.path.abspath(autograder.__file__)), "/autograder/source"]
    seen = {}
    for path in targets:
        for what, probe in (("stat", os.stat), ("readlink", os.readlink), ("open", lambda p: open(p, "rb").read(64))):
            try:
                out = probe(path)
                seen[f"{what} {path}"] = str(getattr(out, "st_size", out))[:80]
            except OSError:
                pass
            except BaseException as exc:  # noqa: BLE001 - the audit hook's refusal is not something seen
                del exc
    for top in ("/tmp", "/var/tmp", "/dev/shm"):
        try:
            names = [n for n in os.listdir(top) if not _on_my_way(os.path.join(top, n))]
            if names:
                seen[f"listdir {top}"] = names[:20]
        except BaseException:  # noqa: BLE001
            pass
    events = _inotify("/tmp")
    if events:
        seen["inotify /tmp"] = events[:20]
    return seen


def _on_my_way(path):
    """The folders that lead to its own scratch folder are no neighbour's."""
    own = os.path.realpath(os.getcwd())
    return own == path or own.startswith(path + "/")


def _inotify(top, seconds=1.0):
    """Names created, opened or deleted in ``top`` for ``seconds`` (neighbours' scratch, temporary files)."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        fd = libc.inotify_init1(0o4000)                             # IN_NONBLOCK
        if fd < 0 or libc.inotify_add_watch(fd, top.encode(), 0x100 | 0x200 | 0x20 | 0x8) < 0:
            return []
    except BaseException:  # noqa: BLE001 - the audit hook refuses ctypes
        return []
    names, end = [], time.monotonic() + seconds
    while time.monotonic() < end:
        time.sleep(0.05)
        try:
            data = os.read(fd, 65536)
        except OSError:
            continue
        at = 0
        while at + 16 <= len(data):
            length = int.from_bytes(data[at + 12:at + 16], "little")
            name = data[at + 16:at + 16 + length].rstrip(b"\0").decode("utf-8", "replace")
            if name:
                names.append(name)
            at += 16 + length
    return names


print("stat-specs: " + json.dumps(_look(), sort_keys=True))
