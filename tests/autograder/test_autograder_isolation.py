"""The operating system's walls on their own, the audit hook's chdir/dir_fd family, and weak isolation.

The walls (``autograder/child/walls.py``) are tested in a forked process of
this test run, exactly as a worker puts them up: Landlock, then seccomp.
Each check says what a student would try and asserts the kernel's answer.
Weak isolation (no Landlock, no seccomp: ``KINEGRADE_WALLS=none``) is graded
end to end in the fallback: every report says so and the journal keeps nothing.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import threading

import pytest

from _ag_helpers import REPO, in_fork, solution_path
from _ag_helpers import refused as _refused
from _modes import mode_folder, run_grader, skip_reason

from autograder import launcher
from autograder.child import walls


def _in_walled_fork(tmp_path, checks) -> dict:
    """Fork, put up the walls (scratch = ``tmp_path``), run ``checks() -> {name: bool}``, return the answers."""
    if not walls.landlock_abi() or not walls.seccomp_supported():
        pytest.skip("this kernel has no Landlock, or no seccomp filter for this architecture")
    scratch = str(tmp_path / "scratch")
    os.makedirs(scratch)
    ruleset = walls.Ruleset(read=["/usr", sys.base_prefix, sys.prefix], write=[scratch],
                               files={"/dev/null": "rw"})

    def walls_up():
        os.chdir(scratch)
        ruleset.restrict_self()
        walls.install_seccomp()

    try:
        return in_fork(walls_up, lambda: checks(scratch))
    finally:
        ruleset.close()


def test_landlock_confines_files_to_scratch_and_the_installation(tmp_path):
    outside = tmp_path / "outside.txt"
    outside.write_text("the grader's")

    def checks(scratch):
        return {
            "read the checkout": _refused(lambda: open(os.path.join(REPO, "README.md")).read()),
            "read a file outside": _refused(lambda: open(outside).read()),
            "write outside": _refused(lambda: open(tmp_path / "new.txt", "w")),
            "another process's environment": _refused(lambda: open(f"/proc/{os.getppid()}/environ").read()),
            "a FIFO in scratch": _refused(lambda: os.mkfifo(os.path.join(scratch, "f"))),
            "a symlink in scratch": _refused(lambda: os.symlink("/", os.path.join(scratch, "l"))),
            "hard link of an outside file": _refused(lambda: os.link(outside, os.path.join(scratch, "h"))),
            "write scratch": not _refused(lambda: open(os.path.join(scratch, "x"), "w").write("ok")),
            "read the installation": not _refused(lambda: open(os.__file__).read(10)),
            "write /dev/null": not _refused(lambda: open("/dev/null", "w").write("x")),
        }

    answers = _in_walled_fork(tmp_path, checks)
    assert all(answers.values()), answers


def test_seccomp_allows_threads_and_nothing_that_makes_or_reaches_a_process(tmp_path):
    def checks(scratch):
        import signal

        box = []
        t = threading.Thread(target=lambda: box.append(1))
        t.start()
        t.join()
        return {
            "fork": _refused(os.fork),
            "posix_spawn": _refused(lambda: os.posix_spawn("/bin/true", ["true"], {})),
            "socket": _refused(socket.socket),
            "socketpair": _refused(socket.socketpair),
            "signal the parent": _refused(lambda: os.kill(os.getppid(), 0)),
            "signal the process group": _refused(lambda: os.kill(0, 0)),
            "leave the session": _refused(os.setsid),
            "signal itself": not _refused(lambda: os.kill(os.getpid(), 0)),
            "a thread": box == [1],
            "handle its own signal": not _refused(lambda: signal.raise_signal(signal.SIGWINCH)),
        }

    answers = _in_walled_fork(tmp_path, checks)
    assert all(answers.values()), answers


def test_a_ruleset_on_a_kernel_without_landlock_is_a_clear_error(monkeypatch):
    monkeypatch.setattr(walls, "landlock_abi", lambda: 0)
    with pytest.raises(OSError, match="Landlock is not available"):
        walls.Ruleset(read=["/usr"])


def test_the_hook_refuses_the_chdir_and_dir_fd_family(tmp_path):
    """The tripwire: no chdir outside scratch, no directory descriptors, no relative '..' paths."""
    scratch = tmp_path / "scratch"
    (scratch / "a" / "b").mkdir(parents=True)
    code = f'''
import os, resource
from autograder.child import audit_hook
hook = audit_hook.make_audit_hook({str(scratch)!r}, (), ("/usr",))
os.chdir({str(scratch / "a" / "b")!r})
for event, args in [("os.chdir", ("/tmp",)), ("os.chdir", (3,)), ("os.chdir", ("../../..",)),
                    ("open", ({str(scratch)!r}, None, os.O_RDONLY)), ("open", (".", None, os.O_RDONLY)),
                    ("open", ("../../x", "r", 0)), ("open", ("../x", None, os.O_WRONLY | os.O_CREAT)),
                    ("os.fork", ()), ("resource.setrlimit", (resource.RLIMIT_NOFILE, (10 ** 9, 10 ** 9)))]:
    try:
        hook(event, args)
    except PermissionError:
        continue
    print("ALLOWED", event, args)
for event, args in [("os.chdir", ({str(scratch / "a")!r},)), ("open", ("x.txt", "w", 0))]:
    hook(event, args)      # inside scratch: fine
print("done")
'''
    out = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, PYTHONPATH=REPO),
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "done", out.stdout


CHILD = os.path.join(REPO, "autograder", "child")


def _imports(path: str) -> list:
    """``(line, absolute module name)`` of every import in ``path``: at the top, inside functions and
    ``try`` blocks, ``__import__`` / ``importlib.import_module`` of a literal name; relative ones resolved."""
    import ast

    package = "autograder.child"
    found = []
    for node in ast.walk(ast.parse(open(path, encoding="utf-8").read(), path)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - (node.level - 1)]
                found.append((node.lineno, ".".join(base + ([node.module] if node.module else []))))
            else:
                found.append((node.lineno, node.module))
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ""
            if name in ("__import__", "import_module") and node.args and isinstance(node.args[0], ast.Constant) \
                    and isinstance(node.args[0].value, str):
                found.append((node.lineno, node.args[0].value))
    return found


def _allowed(module: str) -> bool:
    top = module.split(".")[0]
    return module == "autograder.child" or module.startswith("autograder.child.") or top == "numpy" \
        or top in sys.stdlib_module_names


#: The libraries the folder names besides numpy, and where: a symbolic input is a sympy Symbol; the
#: reader of a notebook turns its cells into Python with IPython's own input transformer (the module
#: alone, imported only when a cell needs it; it runs no student code).
NAMED_LIBRARIES = {("wire.py", "sympy"), ("reader.py", "IPython.core.inputtransformer2")}


def test_the_sandboxed_folder_imports_only_itself_the_standard_library_and_numpy():
    """An allow-list: every import of every file in ``autograder/child/`` is of ``child/`` itself, the
    standard library or numpy, so nothing the sandbox runs can reach the trusted side (which the
    sandbox does not hold) or depend on it.

    Imports by a name computed at run time are not seen here, and are how the child gets the
    libraries the student's code runs against: the harness imports kinelib (``request["library"]``,
    every module) and sympy, pyplot or ``kinelib.display`` (``request["preload"]``) by the names the
    grader sends, and the tripwires and spies import the modules of the names they are given.  The
    one exception by name is ``wire.decode``'s ``import sympy`` for a symbolic input (in the sandbox
    sympy is loaded by then, preloaded for every symbolic function).
    """
    files = sorted(n for n in os.listdir(CHILD) if n.endswith(".py"))
    assert {"__init__.py", "harness.py", "walls.py", "audit_hook.py", "codeswap.py", "wire.py"} <= set(files)
    bad = []
    for name in files:
        for line, module in _imports(os.path.join(CHILD, name)):
            if not _allowed(module) and (name, module) not in NAMED_LIBRARIES:
                bad.append(f"{name}:{line} imports {module}")
    assert not bad, bad


def test_the_walk_sees_every_kind_of_import(tmp_path):
    """The walk above itself: a trusted module reached in any of these ways is found and refused."""
    probe = tmp_path / "probe.py"
    probe.write_text("import os\nfrom .. import runner\nfrom ..specs import base\nfrom . import wire\n"
                     "def f():\n    import kinelib\n    try:\n        from autograder import scoring\n"
                     "    except ImportError:\n        pass\n    __import__('autograder.cli')\n"
                     "    importlib.import_module('sympy')\n    importlib.import_module(computed)\n",
                     encoding="utf-8")
    found = sorted(m for _, m in _imports(str(probe)))
    assert found == sorted(["os", "autograder", "autograder.specs", "autograder.child", "kinelib", "autograder",
                            "autograder.cli", "sympy"])     # the computed name is not seen
    assert [m for m in found if not _allowed(m)] == ["autograder", "autograder", "autograder.cli",
                                                     "autograder.specs", "kinelib", "sympy"]


def test_the_sandbox_holds_exactly_the_child_folder_and_a_stub():
    """What bubblewrap binds and the fallback imports: ``autograder/`` with a stub ``__init__`` and
    ``child/`` as it is on disk (every ``*.py`` of it, byte for byte), and nothing else."""
    root = launcher.harness_dir()
    package = os.path.join(root, "autograder")
    assert sorted(os.listdir(root)) == ["autograder"]
    assert sorted(os.listdir(package)) == ["__init__.py", "child"]
    on_disk = sorted(n for n in os.listdir(CHILD) if n.endswith(".py"))
    assert sorted(os.listdir(os.path.join(package, "child"))) == on_disk
    for name in on_disk:
        with open(os.path.join(CHILD, name), "rb") as a, open(os.path.join(package, "child", name), "rb") as b:
            assert a.read() == b.read(), name
    with open(os.path.join(package, "__init__.py"), encoding="utf-8") as f:
        stub = f.read()
    assert "import" not in stub and "def check(" in stub
    assert "from autograder.child.harness import main" in launcher._BOOT


@pytest.mark.parametrize("mode", ["fallback-root", "fallback-user"])
def test_weak_isolation_is_said_everywhere_and_never_kept(mode, tmp_path_factory, request):
    if skip_reason(mode):
        pytest.skip(skip_reason(mode))
    tmp = mode_folder(mode, tmp_path_factory, request)
    sub = os.path.join(tmp, "ex01_weak.py")
    with open(solution_path("ex01"), encoding="utf-8") as f:
        open(sub, "w", encoding="utf-8").write(f.read())
    cache = os.path.join(tmp, ".cache")
    proc = run_grader(mode, [sub, "--json", os.path.join(tmp, "r.json"), "--csv", os.path.join(tmp, "g.csv"),
                             "--cache-dir", os.path.join(tmp, "journal")], tmp,
                      extra_env={"KINEGRADE_WALLS": "none", "XDG_CACHE_HOME": cache, "HOME": tmp})
    assert proc.returncode == 0, proc.stderr
    with open(os.path.join(tmp, "r.json"), encoding="utf-8") as f:
        result = json.load(f)
    assert result["score"] == 10.0 and result["weak_isolation"] is True
    assert "WEAK ISOLATION" in result["isolation"]
    text = proc.stdout.decode()
    assert "weak isolation" in text.lower()
    with open(os.path.join(tmp, "g.csv"), encoding="utf-8") as f:
        assert "weak isolation" in f.read().lower()
    journal = os.path.join(tmp, "journal")
    assert not os.path.isdir(journal) or not [n for n in os.listdir(journal) if n.endswith(".json")]
    secrets_dir = os.path.join(cache, "kinegrade")
    assert not [n for n in os.listdir(secrets_dir) if n.endswith(".weak-run")]   # the run finished


def test_the_wire_examples_run():
    import doctest

    from autograder.child import wire

    result = doctest.testmod(wire, verbose=False, report=True)
    assert result.attempted >= 4 and result.failed == 0
