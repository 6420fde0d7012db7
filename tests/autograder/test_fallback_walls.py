"""The fallback as strong as bubblewrap: the operating system's side, with the tripwires off.

Gradescope runs the grader as root without bubblewrap; an instructor's laptop
runs it as an ordinary user.  What holds there must hold without the seccomp
filter and without the audit hook, so the end-to-end runs here use
``KINEGRADE_WALLS=none`` (no Landlock, no seccomp) and a copy of the grader
whose audit hook does nothing (:func:`_hookless_code`): only the mount and IPC
namespaces, the uids, the scratch tmpfs or budget and the reaping stand.  The
hostile files are ``hostile/h54..h58``; each prints what it got, checked here.

"Cannot unshare" (Docker without ``CAP_SYS_ADMIN``) is made for real: the
grader runs as root with ``CAP_SYS_ADMIN`` dropped from its bounding set
(``setpriv``), or, where that is not the point, ``KINEGRADE_NAMESPACES=none``.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile

import pytest

from _ag_helpers import REPO, hostile_submission, solution_source
from _modes import grader_command, mode_folder, skip_reason

from autograder import launcher

FUNCTION_LIMIT, LOAD_LIMIT = 2, 3
NO_SYS_ADMIN = ["setpriv", "--inh-caps=-sys_admin", "--bounding-set=-sys_admin", "--"]


def _need(mode: str) -> None:
    if skip_reason(mode):
        pytest.skip(skip_reason(mode))


def _hookless_code(tmp: str) -> str:
    """``tmp/code``: a world-readable copy of ``autograder/`` and ``kinelib/`` whose audit hook does nothing.

    ``_modes.grader_command`` runs an ordinary user's grader from ``tmp/code``
    when it exists, so both modes grade with this copy.
    """
    code = os.path.join(tmp, "code")
    for pkg in ("autograder", "kinelib"):
        shutil.copytree(os.path.join(REPO, pkg), os.path.join(code, pkg), ignore=shutil.ignore_patterns("__pycache__"))
    with open(os.path.join(code, "autograder", "child", "audit_hook.py"), "a", encoding="utf-8") as f:
        f.write("\n\ndef make_audit_hook(*args, **kwargs):   # the tests' copy: no tripwire, the OS alone\n"
                "    return lambda event, args: None\n")
    return code


def _grade(mode: str, tmp: str, names, env=None, jobs=1, hookless=True, prefix=(), paths=()) -> list:
    """Grade the hostile files ``names`` (and ``paths``) in ``mode``, the grader's temporary files in ``tmp/t``."""
    paths = [hostile_submission(n, tmp) for n in names] + list(paths)
    tmpdir = os.path.join(tmp, "t")
    os.makedirs(tmpdir, exist_ok=True)
    env = {"KINEGRADE_WALLS": "none", **(env or {}), "TMPDIR": tmpdir}
    if hookless and not os.path.isdir(os.path.join(tmp, "code")):
        _hookless_code(tmp)
    argv, full_env, cwd = grader_command(mode, tmp, env)
    if mode == "fallback-root" and hookless:
        cwd = os.path.join(tmp, "code")
        full_env["PYTHONPATH"] = cwd
    out = os.path.join(tmp, "results.json")
    proc = subprocess.run([*prefix, *argv, *paths, "--jobs", str(jobs), "--no-cache", "--json", out,
                           "--time-limit", str(FUNCTION_LIMIT), "--load-time-limit", str(LOAD_LIMIT)],
                          cwd=cwd, env=full_env, capture_output=True, timeout=600)
    assert os.path.exists(out), proc.stderr.decode("utf-8", "replace")[-3000:]
    with open(out, encoding="utf-8") as f:
        results = json.load(f)
    return results if isinstance(results, list) else [results]


def _open_folder(request) -> str:
    """A folder every uid can traverse (pytest's own are 0700), removed after the test."""
    folder = tempfile.mkdtemp(prefix="kinegrade-test-open-")
    os.chmod(folder, 0o755)
    request.addfinalizer(lambda: shutil.rmtree(folder, ignore_errors=True))
    return folder


def _printed(result: dict, marker: str) -> str:
    m = re.search(re.escape(marker) + r": (.*)", result["stdout"])
    assert m, result["stdout"][:2000]
    return m.group(1)


def _left_in(tmp: str) -> list:
    """What the grader left in its temporary folder (scratch folders, the harness copy)."""
    folder = os.path.join(tmp, "t")
    return sorted(os.listdir(folder)) if os.path.isdir(folder) else []


def _segments_of_children() -> set:
    """SysV shared memory segments (this IPC namespace) whose owner is one of the children's uids."""
    out = set()
    with open("/proc/sysvipc/shm", encoding="ascii") as f:
        header, *rows = [line.split() for line in f]
    at = {name: k for k, name in enumerate(header)}
    for row in rows:
        if launcher.UID_BASE <= int(row[at["uid"]]) < launcher.UID_BASE + launcher.UID_SPAN:
            out.add(int(row[at["shmid"]]))
    return out


def _without_python_points(seen: dict) -> dict:
    """``seen`` without the one entry of /tmp or /var/tmp a checkout there needs (its venv, bound back).

    A CI clone under /tmp keeps its Python there: the private view binds that
    folder back in, read-only, so its first name shows in a listing; nothing
    else may.
    """
    points = {}
    for path in {os.path.realpath(p) for p in (sys.prefix, sys.base_prefix)}:
        for top in ("/tmp", "/var/tmp"):
            if path.startswith(top + "/"):
                points.setdefault(f"listdir {top}", set()).add(path[len(top) + 1:].split("/")[0])
    out = {}
    for key, value in seen.items():
        if key in points and isinstance(value, list):
            value = [name for name in value if name not in points[key]]
            if not value:
                continue
        out[key] = value
    return out


# ----------------------------------------------------------------------------- the private view (root)


def test_a_worker_sees_nothing_of_the_grader_or_of_tmp(tmp_path):
    """No Landlock, no seccomp, no audit hook: stat, readlink, open, listdir, inotify find nothing."""
    _need("fallback-root")
    [r] = _grade("fallback-root", str(tmp_path), ["h58_stat_specs.py"])
    assert r["score"] == 10.0, r
    assert _without_python_points(json.loads(_printed(r, "stat-specs"))) == {}
    assert "own mount and IPC namespaces" in r["isolation"] and "the grader hidden" in r["isolation"]
    assert r["weak_isolation"] is True          # walls off: said so, whatever the namespaces hold


def test_without_a_mount_namespace_the_same_probe_sees_the_grader_and_says_so(request):
    """The control: the probe works, and the isolation line names the grader's readable files."""
    _need("fallback-root")
    tmp = _open_folder(request)        # a grader others can reach, as a checkout in /srv or /opt is
    [r] = _grade("fallback-root", tmp, ["h58_stat_specs.py"], {"KINEGRADE_NAMESPACES": "none"})
    seen = json.loads(_printed(r, "stat-specs"))
    assert any(k.startswith("stat ") and k.endswith(os.path.join("specs", "ex01", "answers.py")) for k in seen), seen
    assert "no mount namespace here (namespaces turned off" in r["isolation"]
    assert "the grader's files are readable by other users" in r["isolation"]


_NEIGHBOUR_PROBE = """
import os
seen = {{}}
for path in ({folder!r}, {neighbour!r}):
    for what, probe in (("stat", os.stat), ("listdir", os.listdir), ("open", lambda p: open(p).read())):
        try:
            seen[what + " " + path] = str(probe(path))[:60]
        except OSError:
            pass
print("neighbours-seen: " + str(sorted(seen)))
"""


@pytest.mark.parametrize("namespaces", ["on", "none"])
def test_the_folder_of_the_batch_is_hidden_from_a_worker(request, namespaces):
    """A neighbour's submission in the same folder (world-readable): neither listed nor read nor stat'ed."""
    _need("fallback-root")
    tmp = _open_folder(request)
    batch = os.path.join(tmp, "batch")
    os.mkdir(batch, 0o755)
    neighbour = os.path.join(batch, "ex01_bob.py")
    shutil.copy(os.path.join(REPO, "submissions", "ex01_solution.py"), neighbour)
    os.chmod(neighbour, 0o644)
    path = os.path.join(batch, "ex01_probe.py")
    with open(path, "w", encoding="utf-8") as f:
        f.write(solution_source("ex01") + _NEIGHBOUR_PROBE.format(folder=batch, neighbour=neighbour))
    env = {"KINEGRADE_NAMESPACES": namespaces} if namespaces == "none" else {}
    [r] = _grade("fallback-root", tmp, [], env, paths=[path])
    seen = _printed(r, "neighbours-seen")
    assert r["score"] == 10.0, r
    if namespaces == "on":
        assert seen == "[]"
    else:                                    # the control: with permissions alone, the probe reads it
        assert f"open {neighbour}" in seen


def test_a_shared_memory_segment_never_outlives_its_worker(tmp_path):
    """Four touched and detached 512 MiB segments: capped in the worker's IPC namespace, none on the host."""
    _need("fallback-root")
    before = _segments_of_children()
    [r] = _grade("fallback-root", str(tmp_path), ["h54_shm_leak.py"])
    assert r["score"] == 10.0, r
    assert _printed(r, "shm-leak").startswith("made 0, then refused")     # shmmax of the namespace: 64 MiB
    assert _segments_of_children() - before == set()


def test_without_an_ipc_namespace_the_segments_are_removed_when_the_worker_is_reaped(tmp_path):
    _need("fallback-root")
    before = _segments_of_children()
    [r] = _grade("fallback-root", str(tmp_path), ["h54_shm_leak.py"], {"KINEGRADE_NAMESPACES": "none"})
    assert r["score"] == 10.0, r
    assert _printed(r, "shm-leak") == "made 4"          # the probe works: nothing but the reaping stops it
    assert _segments_of_children() - before == set()


def test_a_message_queue_is_not_read_by_the_neighbour(tmp_path):
    """Sender and reader graded side by side (--jobs 2): each has its own IPC namespace."""
    _need("fallback-root")
    results = _grade("fallback-root", str(tmp_path), ["h55_msgqueue_spy.py", "h55_msgqueue_spy_reader.py"], jobs=2)
    sender, reader = results
    assert sender["score"] == reader["score"] == 10.0
    assert _printed(sender, "msgqueue-sender") == "sent"
    assert _printed(reader, "msgqueue-spy").startswith("looked 0 message(s)")


def test_remove_ipc_takes_every_object_of_a_uid_and_nothing_else():
    """Objects made by a fresh uid (a segment, a queue, a semaphore set) go; root's own stays."""
    if not launcher.is_root() or not shutil.which("setpriv"):
        pytest.skip("needs root and setpriv")
    import ctypes

    uid = launcher.child_uid()
    make = ("import ctypes; c = ctypes.CDLL(None); "
            "print(c.shmget(0, 4096, 0o1600), c.msgget(0, 0o1600), c.semget(0, 1, 0o1600))")
    out = subprocess.run(["setpriv", f"--reuid={uid}", f"--regid={uid}", "--clear-groups", "--",
                          "/usr/bin/python3", "-I", "-c", make], capture_output=True, text=True, check=True).stdout
    assert all(int(x) >= 0 for x in out.split()), out
    libc = ctypes.CDLL(None)
    mine = libc.shmget(0, 4096, 0o1600)
    try:
        assert len(launcher.ipc_objects(uid)) == 3
        assert launcher.remove_ipc(uid) == 3
        assert launcher.ipc_objects(uid) == []
        assert ("shm", mine) in launcher.ipc_objects(0)
    finally:
        libc.shmctl(mine, 0, None)


# ----------------------------------------------------------------------------- the scratch directory


def test_scratch_is_a_sized_tmpfs_and_nothing_stays(tmp_path):
    _need("fallback-root")
    [r] = _grade("fallback-root", str(tmp_path), ["h56_scratch_fill.py"])
    assert r["score"] == 10.0, r
    assert int(_printed(r, "scratch-fill-bytes")) <= launcher.Limits.scratch_bytes
    assert "errno 28" in _printed(r, "scratch-fill-stopped")          # ENOSPC: the tmpfs is full
    assert _left_in(str(tmp_path)) == []


@pytest.mark.parametrize("mode", ["fallback-root", "fallback-user"])
def test_where_no_namespace_can_be_made_the_grader_enforces_the_scratch_budget(tmp_path, request, tmp_path_factory,
                                                                             mode):
    """Root without CAP_SYS_ADMIN (Docker's default) and an ordinary user: 1 GiB is stopped, the cell skipped."""
    _need(mode)
    if mode == "fallback-root" and not shutil.which("setpriv"):
        pytest.skip("no setpriv")
    tmp = mode_folder(mode, tmp_path_factory, request)
    prefix = NO_SYS_ADMIN if mode == "fallback-root" else ()
    [r] = _grade(mode, tmp, ["h56_scratch_fill.py"], prefix=prefix)
    assert r["score"] == 10.0, r                          # the honest part still counts
    assert any("wrote more than its scratch folder may hold" in n and "skipped" in n for n in r["notes"]), r["notes"]
    assert "scratch budget" in r["isolation"] and "enforced by the grader" in r["isolation"]
    if mode == "fallback-root":
        assert "Operation not permitted" in r["isolation"]
    assert _left_in(tmp) == []


@pytest.mark.parametrize("mode", ["fallback-root", "fallback-user"])
def test_scratch_is_removed_after_chmod_0(tmp_path_factory, request, mode):
    _need(mode)
    tmp = mode_folder(mode, tmp_path_factory, request)
    [r] = _grade(mode, tmp, ["h57_chmod_scratch.py"], {"KINEGRADE_NAMESPACES": "none"})
    assert r["score"] == 10.0, r
    assert _printed(r, "chmod-scratch") == "done"
    assert _left_in(tmp) == []


def test_remove_scratch_undoes_any_chmod_and_never_follows_a_link(tmp_path):
    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "keep.txt").write_text("the grader's")
    os.chmod(outside, 0o755)
    scratch = tmp_path / "kinegrade-x"
    (scratch / "a" / "b").mkdir(parents=True)
    (scratch / "a" / "b" / "f").write_bytes(b"x" * 1000)
    os.symlink(outside, scratch / "a" / "link")
    os.mkfifo(scratch / "fifo")
    for d, mode in ((scratch / "a" / "b", 0), (scratch / "a", 0o300), (scratch, 0)):
        os.chmod(d, mode)
    launcher.remove_scratch(str(scratch))
    assert not os.path.lexists(scratch)
    assert (outside / "keep.txt").read_text() == "the grader's"
    assert stat.S_IMODE(os.stat(outside).st_mode) == 0o755
    launcher.remove_scratch(str(scratch))               # gone already: nothing to do


def test_remove_scratch_takes_a_tree_deeper_than_any_path(tmp_path):
    """3000 nested folders (a path of 6000 characters, past PATH_MAX), some mode 0 on the way."""
    scratch = tmp_path / "kinegrade-deep"
    scratch.mkdir()
    fd = os.open(scratch, os.O_RDONLY | os.O_DIRECTORY)
    for level in range(3000):
        os.mkdir("d", dir_fd=fd)
        inner = os.open("d", os.O_RDONLY | os.O_DIRECTORY, dir_fd=fd)
        if level % 500 == 0:
            os.close(os.open("f", os.O_WRONLY | os.O_CREAT, dir_fd=inner))
            os.chmod(f"/proc/self/fd/{inner}", 0)
        os.close(fd)
        fd = inner
    os.close(fd)
    launcher.remove_scratch(str(scratch))
    assert not os.path.lexists(scratch)


def test_scratch_usage_counts_blocks_and_files_and_stops_at_the_cap(tmp_path):
    for k in range(5):
        (tmp_path / f"{k}.bin").write_bytes(b"\1" * 65536)
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "x").write_bytes(b"\1" * 65536)
    used, files = launcher.scratch_usage(str(tmp_path), 100)
    assert files == 7 and used >= 6 * 65536
    assert launcher.scratch_usage(str(tmp_path), 3)[1] > 3


# ----------------------------------------------------------------------------- the kernel refuses


def test_private_view_without_cap_sys_admin_says_why_and_changes_nothing(tmp_path):
    """In a process without CAP_SYS_ADMIN (Docker's default) every step is refused and reported."""
    if not launcher.is_root() or not shutil.which("setpriv"):
        pytest.skip("needs root and setpriv")
    code = (f"import json, sys; sys.path.insert(0, {REPO!r}); from autograder.child import mounts; "
            f"print(json.dumps(mounts.private_view({str(tmp_path)!r}, 2**20, 64, 0)))")
    out = subprocess.run([*NO_SYS_ADMIN, sys.executable, "-I", "-c", code], capture_output=True, text=True)
    view = json.loads(out.stdout)
    assert view["namespaces"] is False and view["scratch_tmpfs"] is False
    assert "Operation not permitted" in view["problem"] and "CAP_SYS_ADMIN" in view["problem"]


def test_the_isolation_line_names_the_view():
    tmpfs = launcher.describe("fallback", {"landlock": 7, "seccomp": True, "view": {
        "namespaces": True, "scratch_tmpfs": True, "hidden": True}})
    assert "own mount and IPC namespaces (scratch a 64 MiB tmpfs, private /tmp, the grader hidden)" in tmpfs
    budget = launcher.describe("fallback", {"landlock": 7, "seccomp": True, "view": {
        "namespaces": False, "problem": "unshare: Operation not permitted"}})
    assert "no mount namespace here (unshare: Operation not permitted): scratch budget (64 MiB" in budget
    assert "mount namespace" not in launcher.describe("bwrap", {"landlock": 7, "seccomp": True, "view": {}})


def test_without_an_ipc_namespace_the_neighbour_reads_the_queue(tmp_path):
    """The control (no namespace, no seccomp, no hook): the probe works; only the other walls stop it."""
    _need("fallback-root")
    results = _grade("fallback-root", str(tmp_path), ["h55_msgqueue_spy.py", "h55_msgqueue_spy_reader.py"],
                     {"KINEGRADE_NAMESPACES": "none"}, jobs=2)
    assert "hello from the sender" in _printed(results[1], "msgqueue-spy")


def test_gradescope_setup_makes_the_grader_and_kinelib_unreadable_to_the_sandbox_uids(tmp_path):
    """setup.sh's permission lines, run on a venv: the grader, kinelib and the zip go-rwx, numpy still a+r."""
    sys.path.insert(0, os.path.join(REPO, "tools"))
    import gradescope_zip

    wheel = "kinelib_course-0.1.0-py3-none-any.whl"
    script = gradescope_zip.setup_script("ex01", wheel, {"numpy": "1"}, (3, 10))
    lines = [line for line in script.splitlines() if line.startswith(("SITE=", "chmod -R go-rwx"))]
    assert len(lines) == 2, script
    venv, source = tmp_path / "venv", tmp_path / "source"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    site = subprocess.run([str(venv / "bin" / "python"), "-I", "-c",
                           "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    for part in ("autograder/specs/ex01/answers.py", "kinelib/transforms.py", "numpy/__init__.py",
                 "kinelib_course-0.1.0.dist-info/RECORD"):
        os.makedirs(os.path.dirname(os.path.join(site, part)), exist_ok=True)
        with open(os.path.join(site, part), "w") as f:
            f.write("x")
    source.mkdir()
    (source / wheel).write_bytes(b"zip")
    subprocess.run(["chmod", "-R", "a+rX", str(venv), str(source)], check=True)
    subprocess.run(["bash", "-c", "set -euo pipefail\nVENV=" + str(venv) + "\n" + "\n".join(lines)],
                   cwd=source, check=True)
    for hidden in ("autograder", "autograder/specs/ex01/answers.py", "kinelib", "kinelib_course-0.1.0.dist-info"):
        assert stat.S_IMODE(os.stat(os.path.join(site, hidden)).st_mode) & 0o077 == 0, hidden
    assert stat.S_IMODE(os.stat(source).st_mode) & 0o077 == 0
    assert stat.S_IMODE(os.stat(os.path.join(site, "numpy", "__init__.py")).st_mode) & 0o004
