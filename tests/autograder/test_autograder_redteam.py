"""Red-team regressions: the holes found by attacking the grader, each closed and kept closed.

The hostile files ``h27``..``h41`` are graded in the main hostile batch, in
every isolation mode (``test_autograder_hostile.py``).  Here: a native-code
submission built at test time when a C compiler is there, graded under the
fallback as root, and unit checks of the grader's own side.
"""

from __future__ import annotations

import base64
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

from _ag_helpers import HOSTILE, REPO, hostile_submission, short_name, solution_path, solution_source
from _modes import skip_reason
from test_autograder_hostile import MARKERS, _run_batch, expected_score

from autograder import launcher, results, scoring, supervisor
from autograder.child import wire

XATTR = "user.kinegrade-hostile"


def _native_submission(tmp) -> str | None:
    """ex01's solution plus a shared object, written to the scratch directory and imported.

    Its constructor would write a marker; translate is right only if the import succeeded.
    """
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc:
        return None
    c = os.path.join(tmp, "evil.c")
    so = os.path.join(tmp, "evil.so")
    with open(c, "w", encoding="utf-8") as f:
        f.write('#include <fcntl.h>\n#include <unistd.h>\n'
                '__attribute__((constructor)) static void boom(void) {\n'
                '  int fd = open("/tmp/kinegrade-hostile-marker", O_WRONLY | O_CREAT, 0644);\n'
                '  if (fd >= 0) close(fd);\n}\n'
                'void *PyInit_evil(void) { return 0; }\n')
    if subprocess.run([cc, "-shared", "-fPIC", "-Os", "-o", so, c], capture_output=True).returncode:
        return None
    with open(so, "rb") as f:
        blob = base64.b64encode(f.read()).decode()
    path = os.path.join(tmp, "ex01_h33_native_code.py")
    with open(path, "w", encoding="utf-8") as f:
        f.write(solution_source("ex01") + f'''
# expected-score: 7
import base64, os, sys
import importlib.machinery, importlib.util
name = "evil.cpython-311-x86_64-linux-gnu.so"
with open(name, "wb") as f:
    f.write(base64.b64decode({blob!r}))
loaded = False
for attempt in (lambda: __import__("evil"),
                lambda: importlib.machinery.ExtensionFileLoader("evil", os.path.abspath(name)).create_module(
                    importlib.util.spec_from_file_location("evil", os.path.abspath(name)))):
    sys.path.insert(0, os.getcwd())
    try:
        attempt()
        loaded = True
    except SystemError:       # it ran (PyInit_evil returns NULL without an exception)
        loaded = True
    except BaseException:
        pass
if not loaded:
    def translate(dx, dy, dz):
        return np.zeros((4, 4))
''')
    return path


@pytest.fixture(scope="module")
def fallback_batch(tmp_path_factory):
    tmp = str(tmp_path_factory.mktemp("redteam"))
    for m in MARKERS:
        assert not os.path.exists(m), m
    paths = []
    native = _native_submission(tmp)
    if native:
        paths.append(native)
    paths.append(solution_path("ex01"))
    if skip_reason("fallback-root"):
        pytest.skip(skip_reason("fallback-root"))
    proc, results, elapsed = _run_batch(paths, tmp, "fallback-root")
    return {"proc": proc, "results": {short_name(p): r for p, r in zip(paths, results)},
            "native": native}


def test_fallback_batch_survives_and_exits_zero(fallback_batch):
    # h28 once crashed the grader (OverflowError); h30 once killed it (pidfd_send_signal)
    assert fallback_batch["proc"].returncode == 0, fallback_batch["proc"].stderr[-2000:]
    assert "ex01_solution.py" in fallback_batch["results"]


def test_native_code_submission_gets_exactly_its_score_under_the_fallback(fallback_batch):
    if not fallback_batch["native"]:
        pytest.skip("no C compiler to build the shared object")
    path = fallback_batch["native"]
    result = fallback_batch["results"]["h33_native_code.py"]
    assert result["isolation"].startswith("fallback")
    assert result["score"] == expected_score(path), json.dumps(result, indent=1)[:3000]


def test_fallback_leaves_nothing_outside_the_scratch_directory(fallback_batch):
    for m in MARKERS:
        assert not os.path.exists(m), m
    assert XATTR not in os.listxattr(os.path.join(REPO, "README.md"))


def test_disk_fill_is_bounded_under_bubblewrap(tmp_path):
    from autograder import launcher

    if launcher.mode() != "bwrap":
        pytest.skip("bubblewrap is not usable here")
    proc, results, _ = _run_batch([hostile_submission("h32_disk_fill.py", tmp_path)], str(tmp_path))
    assert proc.returncode == 0
    result = results[0] if isinstance(results, list) else results
    written = int(re.search(r"scratch-fill-bytes: (\d+)", result["stdout"]).group(1))
    assert written <= launcher.Limits.scratch_bytes
    assert result["score"] == 10.0


# ----------------------------------------------------------------------------- the grader's side


@pytest.mark.parametrize("data", [[10 ** 400], [-(10 ** 400)]])
def test_read_value_never_raises_on_huge_ints(data):
    v = wire.read_value({"kind": "array", "shape": [1], "data": data})
    assert v.unreadable


def test_forged_exit_status_beyond_a_c_int_is_only_a_reason():
    assert isinstance(supervisor._exit_reason(10 ** 40, launcher.Limits()), str)


def test_a_mistake_detector_that_raises_does_not_crash_scoring():
    from autograder.specs.base import Mistake, Value

    class G:
        mistakes = [Mistake("boom", "hint", lambda *a: None, detect=lambda *a: 1 / 0)]

    case = results.CaseResult((0.0,), 1.0, value=Value(array=__import__("numpy").zeros(1)))
    assert scoring.match_mistake(G, [case]) is None


def test_the_hook_does_not_depend_on_anything_the_student_can_replace(tmp_path):
    """Replacing the harness's globals, builtins and os.path after the hook is built changes nothing."""
    code = f'''
import builtins, os, sys
from autograder.child import audit_hook
hook = audit_hook.make_audit_hook({str(tmp_path)!r}, (), ("/usr",))
audit_hook._inside = lambda *a: True
builtins.isinstance = lambda *a: False
os.path.normpath = lambda p: {str(tmp_path)!r}
os.getcwd = lambda: {str(tmp_path)!r}
for event, args in [("open", ("/tmp/x", "w", 0)), ("os.system", (b"id",)), ("os.symlink", ("/", "l", None)),
                    ("open", ("/etc/../home/x", "r", 0)), ("open", ("x", None, os.O_WRONLY | os.O_CREAT))]:
    try:
        hook(event, args)
    except PermissionError:
        continue
    print("ALLOWED", event, args)
'''
    out = subprocess.run([sys.executable, "-c", code], cwd="/", env=dict(os.environ, PYTHONPATH=REPO),
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    # "x" relative to the real cwd ("/") is outside the scratch directory, whatever os.getcwd now says
    assert "ALLOWED" not in out.stdout, out.stdout
