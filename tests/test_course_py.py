"""``course.py``: which Python it runs the course with, ``lab``'s ending, ``grade``'s default, the hub files.

- lab's environment detection (``tools/courselab.py``): ``KINELIB_COURSE_ENV``, an existing
  ``.venv``, a Python that already has the course (modules looked up from a neutral folder);
- signals: ``run_foreground`` passes SIGTERM, SIGINT and SIGHUP on to the child's whole process
  group and waits (a fake child and its own child); ``course.py lab`` ended by a SIGTERM to its
  pid alone ends JupyterLab and its kernel (a real server, a real kernel), and that server hides
  build leftovers and the news prompt;
- ``course.py grade`` keeps no list of kinegrade's options: kinegrade's own parser decides
  whether a submission was named (``--bundled``);
- the repo2docker files (``binder/``) install the course's dependencies (everything the notebooks
  import) and not the course, whose checkout the kernels import (``tests/delivery/test_hub.py``
  runs that recipe);
- on a JupyterHub, ``course.py lab`` (the instructor's and the edition's) says where the hub shows the
  course and starts no server;
- a shared machine: the ordinary user's venv is per checkout and never another's to delete;
  ``KINEGRADE_UNPRIVILEGED_PYTHON`` names one outright; apt-get waits for the dpkg lock.

No test waits on a clock to decide anything: waits are bounded polls for a state.
"""

from __future__ import annotations

import ast
import hashlib
import importlib.util
import json
import os
import re
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "binder"))

import courselab  # noqa: E402
import jupyter_config  # noqa: E402


def load_course():
    spec = importlib.util.spec_from_file_location("course_under_test", ROOT / "course.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def poll(predicate, what: str, bound: float = 60.0, step: float = 0.1):
    """Wait until ``predicate()`` is true (at most ``bound`` seconds, then fail saying ``what``)."""
    deadline = time.monotonic() + bound
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(step)
    pytest.fail(f"{what}: not within {bound} s")


# ----------------------------------------------------------------------------- which Python


def never_called(python, env=None):
    raise AssertionError("the modules were looked up although the setting decides")


@pytest.mark.parametrize("setting, venv_exists, missing, kind", [
    (None, True, [], "venv"),                  # an existing .venv wins
    (None, False, [], "system"),               # a hub or Binder image: nothing to build
    (None, False, ["jupyterlab"], "venv"),     # a fresh machine: build .venv
    ("system", True, [], "system"),            # forced, even beside a .venv
    ("venv", False, [], "venv"),               # forced, even with everything installed
    ("VENV ", False, [], "venv"),
])
def test_choose_environment(tmp_path, setting, venv_exists, missing, kind):
    venv_python = tmp_path / ".venv" / "bin" / "python"
    if venv_exists:
        venv_python.parent.mkdir(parents=True)
        venv_python.write_text("")
    env = {} if setting is None else {courselab.ENV_VAR: setting}
    look = never_called if (setting or "").strip().lower() == "venv" or (setting is None and venv_exists) \
        else (lambda python, env=None: list(missing))
    choice = courselab.choose_environment(venv_python, env=env, python="/hub/python", missing=look)
    assert choice.kind == kind
    assert choice.python == (Path("/hub/python") if kind == "system" else venv_python)
    if missing and kind == "venv":
        assert "jupyterlab" in choice.why


def test_system_without_the_course_and_an_unknown_setting_are_errors(tmp_path):
    with pytest.raises(SystemExit, match="cannot import ipywidgets, nbval"):
        courselab.choose_environment(tmp_path / "py", env={courselab.ENV_VAR: "system"},
                                     missing=lambda python, env=None: ["ipywidgets", "nbval"])
    with pytest.raises(SystemExit, match="neither 'system'"):
        courselab.choose_environment(tmp_path / "py", env={courselab.ENV_VAR: "conda"}, missing=never_called)


def test_modules_are_looked_up_from_a_neutral_folder():
    assert courselab.missing_modules(sys.executable) == []       # this venv has the course
    # course.py is importable from the checkout, not from anywhere else: it does not count
    no_path = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}   # (a worktree's PYTHONPATH has it)
    assert courselab.missing_modules(sys.executable, modules=("numpy", "course", "no_such_module_xyz"),
                                     env=no_path) == ["course", "no_such_module_xyz"]
    assert courselab.missing_modules("/no/such/python", modules=("numpy",)) == ["numpy"]


def test_course_py_uses_the_running_python_without_building_a_venv(monkeypatch):
    course = load_course()
    monkeypatch.setattr(course.courselab, "choose_environment",
                        lambda venv_python: courselab.Choice("system", Path(sys.executable), "a test"))
    monkeypatch.setattr(course, "ensure_bwrap", lambda: None)
    monkeypatch.setattr(course, "ensure_unprivileged_python", lambda: None)
    monkeypatch.setattr(course.venv, "EnvBuilder", never_called)
    monkeypatch.setattr(course, "run", never_called)             # no pip install either
    course.setup()
    assert course.PY == Path(sys.executable)
    assert course.grade_command(["--seed", "3"])[0] == Path(sys.executable)


def run_test_command(monkeypatch, environ):
    """``course.py test`` with ``environ``, recording each run's pytest arguments and kernel instead of running."""
    course = load_course()
    for name in ("setup", "ensure_chromium", "ensure_browser_driver"):
        monkeypatch.setattr(course, name, lambda: None)
    monkeypatch.setattr(course.os, "environ", dict(environ))
    runs = []
    monkeypatch.setattr(course, "run", lambda cmd, env, **kw: runs.append(
        ([str(c) for c in cmd[1:]], env.get("OPENBLAS_CORETYPE"))) or 0)
    assert course.main(["test"]) == 0
    return runs


def test_the_test_command_runs_the_library_and_strict_notebooks_again_on_another_blas_kernel(monkeypatch):
    """Issue: another CPU's OpenBLAS kernel changed last bits, and a test and a committed output with them."""
    runs = run_test_command(monkeypatch, {"PATH": os.environ["PATH"]})
    first = [args for args, kernel in runs if kernel is None]
    again = [args for args, kernel in runs if kernel == "Prescott"]
    assert len(first) + len(again) == len(runs)
    assert any("tests" in args for args in first) and any("exercises" in args for args in first)
    assert any("tests/kinelib" in args for args in again)
    strict = [args for args in again if "--nbval" in args]
    assert strict and {"lectures", "solutions"} <= set(strict[0])


def test_a_machine_that_pins_the_plain_kernel_gets_no_second_pass(monkeypatch, capsys):
    runs = run_test_command(monkeypatch, {"PATH": os.environ["PATH"], "OPENBLAS_CORETYPE": "PRESCOTT"})
    assert {kernel for _, kernel in runs} == {"PRESCOTT"}      # its own setting, never changed
    assert "no second kernel" in capsys.readouterr().out


def _patched_test_command(monkeypatch, cpus, run):
    course = load_course()
    for name in ("setup", "ensure_chromium", "ensure_browser_driver"):
        monkeypatch.setattr(course, name, lambda: None)
    monkeypatch.setattr(course, "cores", lambda: cpus)
    monkeypatch.setattr(course, "run", run)
    return course


def test_with_two_cores_the_other_runs_go_beside_pytest_and_their_output_follows_it(monkeypatch, capsys):
    order = []

    def run(cmd, env, out=None, **kw):
        args = " ".join(str(c) for c in cmd[1:])
        if out is None:
            order.append("first")
            print("pytest output")
        else:
            print(f"[log of {args}]", file=out, flush=True)
        return 1 if "exercises" in args else 0  # the blank exercises' lax run fails

    course = _patched_test_command(monkeypatch, 2, run)
    assert course.main(["test"]) == 1
    out = capsys.readouterr().out
    assert order == ["first"]  # only pytest over tests/ writes to the terminal directly
    logs = [line for line in out.splitlines() if line.startswith("[log of")]
    assert len(logs) == len(course.TEST_RUNS) - 1 + len(course.other_kernel_runs(os.environ))
    assert out.index("pytest output") < out.index("[log of")  # each log printed after pytest ends
    failed = [line for line in out.splitlines() if "FAILED (exit 1):" in line]
    assert len(failed) == 1 and "exercises" in failed[0] and "tests FAILED (exit 1)" in out


def test_with_one_core_the_runs_go_one_after_another_on_the_terminal(monkeypatch):
    outs = []
    course = _patched_test_command(monkeypatch, 1, lambda cmd, env, out=None, **kw: outs.append(out) or 0)
    assert course.main(["test"]) == 0
    assert len(outs) >= len(course.TEST_RUNS) and outs == [None] * len(outs)


def test_a_run_that_cannot_start_beside_pytest_is_a_failure(monkeypatch, capsys):
    def run(cmd, env, out=None, **kw):
        if out is not None and "--nbval-lax" in cmd:
            raise OSError("no such interpreter")
        return 0

    course = _patched_test_command(monkeypatch, 2, run)
    assert course.main(["test"]) == 1
    out = capsys.readouterr().out
    assert "could not run" in out and "no such interpreter" in out and "tests FAILED" in out


def test_lab_command_and_environment():
    cmd = courselab.lab_command("/py", ROOT, "lectures/01_x.ipynb", ["--no-browser"])
    assert cmd[:4] == ["/py", "-m", "jupyter", "lab"] and cmd[-1] == "--no-browser"
    assert f"--ServerApp.root_dir={ROOT}" in cmd and "--LabApp.default_url=/lab/tree/lectures/01_x.ipynb" in cmd
    env = courselab.lab_environment(ROOT, env={"JUPYTER_CONFIG_PATH": "/theirs", "PYTHONPATH": "/p"})
    assert env["JUPYTER_CONFIG_PATH"] == os.pathsep.join([str(ROOT / "binder" / "jupyter"), "/theirs"])
    assert env["PYTHONPATH"] == "/p"
    assert courselab.lab_environment(ROOT, env={}, pythonpath=True)["PYTHONPATH"] == str(ROOT)


# ----------------------------------------------------------------------------- signals

GRANDCHILD = r"""
import os, signal, sys
out = sys.argv[1]
def stop(signum, frame):
    open(os.path.join(out, "grandchild"), "w").write(signal.Signals(signum).name)
    sys.exit(0)
signal.signal(signal.SIGTERM, stop)
signal.signal(signal.SIGINT, stop)
open(os.path.join(out, "grandchild-ready"), "w").write(str(os.getpid()))
while True:
    signal.pause()
"""

CHILD = r"""
import os, signal, subprocess, sys, time
out = sys.argv[1]
grandchild = subprocess.Popen([sys.executable, "-c", sys.argv[2], out])   # same process group
def stop(signum, frame):
    open(os.path.join(out, "child"), "w").write(signal.Signals(signum).name)
    grandchild.wait()
    sys.exit(3)
signal.signal(signal.SIGTERM, stop)
signal.signal(signal.SIGINT, stop)
while not os.path.exists(os.path.join(out, "grandchild-ready")):
    time.sleep(0.01)
open(os.path.join(out, "ready"), "w").write(f"{os.getpid()} {grandchild.pid}")
while True:
    signal.pause()
"""

DRIVER = r"""
import sys
sys.path.insert(0, sys.argv[1])
import courselab
sys.exit(courselab.run_foreground([sys.executable, "-c", sys.argv[2], sys.argv[3], sys.argv[4]]))
"""


def running(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat", encoding="utf-8") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@pytest.mark.skipif(not Path("/proc").is_dir() or os.name != "posix", reason="POSIX process groups and /proc")
@pytest.mark.parametrize("sent, forwarded", [(signal.SIGTERM, "SIGTERM"), (signal.SIGINT, "SIGINT"),
                                             (signal.SIGHUP, "SIGTERM")])
def test_a_signal_to_the_parent_goes_to_the_child_s_whole_group_and_the_parent_waits(tmp_path, sent, forwarded):
    driver = subprocess.Popen([sys.executable, "-c", DRIVER, str(ROOT / "tools"), CHILD, str(tmp_path), GRANDCHILD])
    try:
        ready = poll(lambda: (tmp_path / "ready").exists() and (tmp_path / "ready").read_text(), "the fake child")
        child, grandchild = (int(x) for x in ready.split())
        assert os.getpgid(child) == os.getpgid(grandchild) != os.getpgid(driver.pid)   # a group of its own
        os.kill(driver.pid, sent)                                   # the parent alone
        assert driver.wait(timeout=60) == 3                         # the child's own exit status
        assert (tmp_path / "child").read_text() == forwarded
        assert (tmp_path / "grandchild").read_text() == forwarded    # the whole group got it
        assert not running(child) and not running(grandchild)
    finally:  # whatever failed: end every process this test started, by its id
        started = (tmp_path / "ready").read_text().split() if (tmp_path / "ready").exists() else []
        for pid in [driver.pid, *map(int, started)]:
            if running(pid):
                os.kill(pid, signal.SIGKILL)
        driver.wait()


def test_the_status_of_a_child_ended_by_a_signal_is_128_plus_n(tmp_path):
    code = courselab.run_foreground([sys.executable, "-c", "import os, signal; os.kill(os.getpid(), signal.SIGTERM)"])
    assert code == 128 + signal.SIGTERM


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    """``course.py lab`` on a free port with a token of the test's own; its processes found by a marker."""

    def __init__(self, tmp_path: Path):
        self.token, self.marker = secrets.token_hex(16), secrets.token_hex(8)
        self.port = free_port()
        home = tmp_path / "jupyter"
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MPLBACKEND", *courselab.HUB_VARS)}
        env.update({"JUPYTER_CONFIG_DIR": str(home / "config"), "JUPYTER_RUNTIME_DIR": str(home / "runtime"),
                    "JUPYTERLAB_SETTINGS_DIR": str(home / "settings"),
                    "JUPYTERLAB_WORKSPACES_DIR": str(home / "workspaces"), "IPYTHONDIR": str(home / "ipython"),
                    courselab.ENV_VAR: "system", "KINELIB_COURSE_TEST": self.marker})
        self.log = open(tmp_path / "lab.log", "w+b")
        self.proc = subprocess.Popen(
            [sys.executable, str(ROOT / "course.py"), "lab", "--no-browser", "--ServerApp.ip=127.0.0.1",
             f"--ServerApp.port={self.port}", "--ServerApp.port_retries=0", f"--IdentityProvider.token={self.token}"],
            cwd=ROOT, env=env, stdin=subprocess.DEVNULL, stdout=self.log, stderr=subprocess.STDOUT,
            start_new_session=True)

    def request(self, path: str, data: bytes | None = None, raw: bool = False):
        req = urllib.request.Request(f"http://127.0.0.1:{self.port}{path}", data=data,
                                     headers={"Authorization": f"token {self.token}"})
        with urllib.request.urlopen(req, timeout=10) as response:
            body = response.read().decode("utf-8")
        return body if raw else json.loads(body)

    def up(self) -> bool:
        if self.proc.poll() is not None:
            self.log.seek(0)
            pytest.fail(f"course.py lab exited with {self.proc.returncode}:\n{self.log.read().decode()[-3000:]}")
        try:
            return bool(self.request("/api/status"))
        except OSError:
            return False

    def ours(self) -> list:
        """Running processes that carry this run's marker (course.py's environment, inherited)."""
        import psutil

        found = []
        for p in psutil.process_iter():
            try:
                if p.environ().get("KINELIB_COURSE_TEST") == self.marker and p.status() != psutil.STATUS_ZOMBIE:
                    found.append(p)
            except (psutil.Error, OSError):
                continue
        return found

    def kill_all(self):
        for p in self.ours():
            try:
                p.kill()
            except Exception:  # noqa: BLE001 - gone already
                pass
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.log.close()


@pytest.mark.skipif(os.name != "posix", reason="POSIX signals")
def test_sigterm_to_course_py_lab_ends_jupyterlab_and_its_kernel(tmp_path):
    pytest.importorskip("psutil")
    pytest.importorskip("jupyterlab")
    server = Server(tmp_path)
    try:
        poll(server.up, "JupyterLab answering")
        # the course's settings: build leftovers hidden, no news
        root = {item["name"] for item in server.request("/api/contents/")["content"]}
        assert "lectures" in root and "exercises" in root
        assert not any(name.endswith(".egg-info") or name == "__pycache__" for name in root), sorted(root)
        kinelib = {item["name"] for item in server.request("/api/contents/kinelib")["content"]}
        assert "tree.py" in kinelib and "__pycache__" not in kinelib
        page = server.request("/lab", raw=True)
        config = json.loads(page.split('id="jupyter-config-data" type="application/json">', 1)[1].split("</script>")[0])
        assert "@jupyterlab/apputils-extension:announcements" in config["disabledExtensions"]
        assert server.request("/lab/api/news") == {"news": []}
        # a kernel, then SIGTERM to course.py's pid alone
        kernel = server.request("/api/kernels", data=json.dumps({"name": "python3"}).encode())
        poll(lambda: [p for p in server.ours() if kernel["id"] in " ".join(p.cmdline())], "the kernel's process")
        assert len(server.ours()) >= 3                              # course.py, jupyter, the kernel
        os.kill(server.proc.pid, signal.SIGTERM)
        assert server.proc.wait(timeout=60) == 0                    # JupyterLab stopped cleanly
        left = [f"{p.pid}: {' '.join(p.cmdline())[:120]}" for p in server.ours()]
        assert not left, f"left running after course.py lab ended: {left}"
    finally:
        server.kill_all()


# ----------------------------------------------------------------------------- grade


def test_course_py_keeps_no_copy_of_kinegrade_s_options():
    course = load_course()
    assert not hasattr(course, "_VALUED") and not hasattr(course, "_has_path")
    assert course.grade_command(["--csv", "g.csv", "--", "-odd.py"])[2:] == \
        ["autograder", "--bundled", ROOT / "submissions", "--csv", "g.csv", "--", "-odd.py"]


EX01_ROT_Z = "def rot_z(theta):\n    import numpy as np\n    return np.eye(4)\n"


def kinegrade(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "autograder", *args], cwd=cwd or ROOT, capture_output=True,
                          text=True, timeout=120)


def test_kinegrade_decides_whether_a_submission_was_named(tmp_path):
    bundled = tmp_path / "bundled"
    bundled.mkdir()
    (bundled / "ex01_a.py").write_text(EX01_ROT_Z)
    (bundled / "notes.txt").write_text("not a submission")
    mine = tmp_path / "ex01_mine.py"
    mine.write_text(EX01_ROT_Z)
    common = ["--quiet", "--no-cache", "--json"]
    # only options, among them valued ones course.py never knew (their values look like paths)
    proc = kinegrade("--bundled", str(bundled), "--time-limit", "5", "--seed", "3", *common, str(tmp_path / "a.json"))
    assert proc.returncode == 0, proc.stderr
    report = json.loads((tmp_path / "a.json").read_text())
    assert Path(report["submission"]).name == "ex01_a.py" and report["seed"] == 3
    # a submission named: the bundled ones are not graded
    proc = kinegrade("--bundled", str(bundled), *common, str(tmp_path / "b.json"), "--", str(mine))
    assert proc.returncode == 0, proc.stderr
    assert Path(json.loads((tmp_path / "b.json").read_text())["submission"]).name == "ex01_mine.py"


@pytest.mark.parametrize("args, says", [
    ([], "required: SUBMISSION"),                                  # kinegrade alone: a usage error
    (["--bundled", "/no/such/folder"], "no such directory"),
    (["--bundled", "EMPTY"], "no .py or .ipynb file"),
])
def test_kinegrade_without_a_submission_is_a_usage_error(tmp_path, args, says):
    (tmp_path / "EMPTY").mkdir()
    proc = kinegrade(*[str(tmp_path / a) if a == "EMPTY" else a for a in args])
    assert proc.returncode == 2 and says in proc.stderr


# ----------------------------------------------------------------------------- hub and Binder


def third_party_imports(folders) -> set[str]:
    names = set()
    for folder in folders:
        for path in sorted((ROOT / folder).glob("*.ipynb")):
            for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
                if cell["cell_type"] != "code":
                    continue
                source = "\n".join(line for line in "".join(cell["source"]).splitlines()
                                   if not line.lstrip().startswith(("%", "!")))
                for node in ast.walk(ast.parse(source)):
                    if isinstance(node, ast.Import):
                        names |= {a.name.split(".")[0] for a in node.names}
                    elif isinstance(node, ast.ImportFrom) and node.level == 0:
                        names.add(node.module.split(".")[0])
    return {n for n in names if n not in sys.stdlib_module_names}


def _requirement_names(lines) -> set:
    return {re.split(r"[<>=!~\[; ]", line, maxsplit=1)[0].strip().lower() for line in lines}


def test_binder_installs_the_dependencies_not_the_course_and_so_everything_the_notebooks_import():
    import tomllib

    lines = [line.strip() for line in (ROOT / "binder" / "requirements.txt").read_text().splitlines()
             if line.strip() and not line.startswith("#")]
    assert not [line for line in lines if line.startswith((".", "-e", "file:", "/"))], lines   # not the course
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    wanted = project["dependencies"] + project["optional-dependencies"]["course"]
    assert sorted(lines) == sorted(wanted + ["nbgitpuller"])          # pyproject's, to the letter
    installed = _requirement_names(wanted)
    provided_by = {"ipython": "ipykernel", "mpl_toolkits": "matplotlib"}   # import name -> requirement
    for name in third_party_imports(["lectures", "exercises"]) - {"kinelib", "autograder"}:
        assert provided_by.get(name.lower(), name.lower()) in installed, name
    assert "ipywidgets" in installed
    post_build = (ROOT / "binder" / "postBuild").read_text()
    assert os.access(ROOT / "binder" / "postBuild", os.X_OK)
    assert "binder/jupyter_config.py" in post_build and "binder/course_path.py" in post_build


def test_the_hub_image_gets_the_course_s_jupyter_settings_merged(tmp_path):
    labconfig = tmp_path / "etc" / "jupyter" / "labconfig"
    labconfig.mkdir(parents=True)
    (labconfig / "page_config.json").write_text(json.dumps({"disabledExtensions": {"theirs": True}, "x": 1}))
    written = jupyter_config.install(tmp_path)
    assert {p.name for p in written} == {"jupyter_server_config.json", "page_config.json"}
    page = json.loads((labconfig / "page_config.json").read_text())
    assert page == {"disabledExtensions": {"theirs": True, "@jupyterlab/apputils-extension:announcements": True},
                    "x": 1}
    server = json.loads((tmp_path / "etc" / "jupyter" / "jupyter_server_config.json").read_text())
    assert {"*.egg-info", "__pycache__"} <= set(server["ContentsManager"]["hide_globs"])
    before = {p: p.read_text() for p in written}
    jupyter_config.install(tmp_path)
    assert {p: p.read_text() for p in written} == before     # twice is once


# ----------------------------------------------------------------------------- on a hub


@pytest.mark.parametrize("edition", [False, True])
def test_course_py_lab_on_a_hub_says_where_the_course_is_and_starts_no_server(tmp_path, edition):
    """The instructor's and the edition's: the hub's URL path of lecture 1, exit 0, no JupyterLab started."""
    course_py, home = ROOT / "course.py", ROOT.parent
    if edition:  # the edition's course.py and courselab.py, where release puts them
        home = tmp_path / "home"
        (home / ROOT.name / "tools").mkdir(parents=True)
        course_py = home / ROOT.name / "course.py"
        course_py.write_bytes((ROOT / "tools" / "edition" / "course.py").read_bytes())
        (home / ROOT.name / "tools" / "courselab.py").write_bytes((ROOT / "tools" / "courselab.py").read_bytes())
    env = {k: v for k, v in os.environ.items() if k not in courselab.HUB_VARS}
    env.update({"JUPYTERHUB_SERVICE_PREFIX": "/user/alice/", "HOME": str(home),
                courselab.ENV_VAR: "no-such-setting"})     # would stop set-up, which must not run at all
    proc = subprocess.run([sys.executable, str(course_py), "lab"], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    first = "lectures/01_homogeneous_coordinates.ipynb"
    assert f"/user/alice/lab/tree/{ROOT.name}/{first}" in proc.stdout
    assert "no second" in proc.stdout and "jupyter" not in proc.stdout.replace("JupyterHub", "").replace(
        "JupyterLab", "").lower()


def test_the_hub_is_told_by_either_variable_and_a_course_outside_home_is_named_by_its_path(tmp_path):
    assert courselab.hub_prefix({}) is None
    assert courselab.hub_prefix({"JUPYTERHUB_API_URL": "http://hub:8081/hub/api"}) == "/"
    assert courselab.hub_prefix({"JUPYTERHUB_SERVICE_PREFIX": "/user/bob"}) == "/user/bob/"
    env = {"JUPYTERHUB_SERVICE_PREFIX": "/user/bob/"}
    home = tmp_path / "home"
    (home / "course").mkdir(parents=True)
    assert "/user/bob/lab/tree/course/lectures/x.ipynb" in courselab.hub_message(home / "course", "lectures/x.ipynb",
                                                                                 env, home=home)
    assert "/user/bob/lab/tree/lectures/x.ipynb" in courselab.hub_message(home, "lectures/x.ipynb", env, home=home)
    elsewhere = courselab.hub_message(tmp_path / "srv", "lectures/x.ipynb", env, home=home)
    assert str(tmp_path / "srv") in elsewhere and "lab/tree" not in elsewhere


# ----------------------------------------------------------------------------- a shared machine


def test_the_ordinary_user_s_venv_is_per_checkout(tmp_path):
    course = load_course()
    a, b = tmp_path / "a" / "course", tmp_path / "b" / "course"
    va, vb = course.unprivileged_venv(a, tmp_path), course.unprivileged_venv(b, tmp_path)
    assert va != vb and va.parent == vb.parent == tmp_path
    assert va.name == "kinegrade-unprivileged-" + hashlib.sha256(str(a.resolve()).encode()).hexdigest()[:12]
    assert course.unprivileged_venv(a, tmp_path) == va                       # the same checkout, the same path
    assert course.unprivileged_venv() == course.unprivileged_venv(ROOT)      # this checkout's by default


def test_a_rebuild_never_deletes_another_checkout_s_venv(tmp_path, monkeypatch):
    course = load_course()
    theirs = tmp_path / "theirs"
    (theirs / "bin").mkdir(parents=True)
    (theirs / "bin" / "python").write_text("theirs")
    (theirs / course.OWNER_FILE).write_text("/some/other/checkout\n")
    assert course._reset_unprivileged_venv(theirs, ROOT) is False
    assert (theirs / "bin" / "python").read_text() == "theirs"
    unowned = tmp_path / "unowned"
    unowned.mkdir()
    assert course._reset_unprivileged_venv(unowned, ROOT) is False and unowned.exists()
    ours = tmp_path / "ours"
    ours.mkdir()
    (ours / course.OWNER_FILE).write_text(str(ROOT) + "\n")
    assert course._reset_unprivileged_venv(ours, ROOT) is True and not ours.exists()
    assert course._reset_unprivileged_venv(tmp_path / "absent", ROOT) is True


def test_kinegrade_unprivileged_python_names_one_outright(tmp_path, monkeypatch):
    course = load_course()
    assert course.unprivileged_python({"KINEGRADE_UNPRIVILEGED_PYTHON": "/opt/py/bin/python"}) == \
        Path("/opt/py/bin/python")
    assert course.unprivileged_python({}, root=tmp_path, base=tmp_path) is None           # none built here
    built = course.unprivileged_venv(tmp_path, tmp_path) / "bin" / "python"
    built.parent.mkdir(parents=True)
    built.write_text("")
    assert course.unprivileged_python({}, root=tmp_path, base=tmp_path) == built
    # set-up builds none when it is named (course.py test's children, a caller with its own)
    monkeypatch.setenv("KINEGRADE_UNPRIVILEGED_PYTHON", "/opt/py/bin/python")
    monkeypatch.setattr(course.subprocess, "run", never_called)
    monkeypatch.setattr(course, "run", never_called)
    course.ensure_unprivileged_python()
    # and course.py test hands it to the tests
    runs = []
    for name in ("setup", "ensure_chromium", "ensure_browser_driver"):
        monkeypatch.setattr(course, name, lambda: None)
    monkeypatch.setattr(course, "run", lambda cmd, env, **kw: runs.append(env["KINEGRADE_UNPRIVILEGED_PYTHON"]) or 0)
    assert course.main(["test"]) == 0
    assert set(runs) == {"/opt/py/bin/python"}


def test_apt_get_waits_for_the_dpkg_lock_and_says_so(monkeypatch, capsys):
    course = load_course()
    cmd = course.apt_get("install", "-y", "bubblewrap")
    assert cmd[:3] == ["apt-get", "-o", f"DPkg::Lock::Timeout={course.APT_LOCK_TIMEOUT}"]
    assert cmd[3:] == ["install", "-y", "bubblewrap"] and course.APT_LOCK_TIMEOUT > 0
    seen = []
    monkeypatch.setattr(course, "run", lambda cmd, env=None, **kw: seen.append((cmd, env["DEBIAN_FRONTEND"])) or 0)
    assert course.run_apt("update", "-qq") == 0
    assert seen == [(course.apt_get("update", "-qq"), "noninteractive")]
    assert f"waiting up to {course.APT_LOCK_TIMEOUT} s" in capsys.readouterr().out
    # every apt-get course.py runs goes through it
    source = (ROOT / "course.py").read_text()
    assert source.count('["apt-get"') == 1 and "run_apt(" in source
