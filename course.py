#!/usr/bin/env python3
"""Set up and run the course from a fresh machine that has only Python.

    python3 course.py lab          # install (first time), open the course in JupyterLab
    python3 course.py test         # install (first time), run every test (pytest + nbval)
    python3 course.py grade [...]  # install (first time), grade submissions (default: submissions/)
    python3 course.py exercises    # re-execute solutions/ and regenerate exercises/ (after editing a solution)
    python3 course.py gradescope ex01 --out ex01.zip  # a Gradescope autograder zip (docs/gradescope.md);
                                   # --all --out DIR: DIR/exNN.zip for every exercise; --hidden-visibility V
    python3 course.py release DIR  # the student edition into DIR, or an update of the edition there
                                   # (docs/instructors.md); --git: commit it (a new repo for a new DIR)
    python3 course.py setup        # install only

Everything goes into ``.venv`` beside this file; the install is redone only
when ``pyproject.toml`` changes.  A Python that already has the course (a
JupyterHub or Binder image) is used as it is when there is no ``.venv``
(``KINELIB_COURSE_ENV=system`` or ``=venv`` decides; ``tools/courselab.py``).
Every command runs with this checkout first on ``PYTHONPATH``: its own
``kinelib`` and ``autograder``, whatever else is installed.  On a JupyterHub
(``JUPYTERHUB_SERVICE_PREFIX`` or ``JUPYTERHUB_API_URL`` set), ``lab`` starts
no second server: it says where the hub's own JupyterLab shows the course.
On Linux, when run as root with apt-get at
hand, set-up also installs bubblewrap, the sandbox the autograder runs
student code in (without it the autograder falls back to rlimits and says so),
and for ``test`` and ``setup`` Debian's chromium, the browser of the browser
test (tests/browser, which skips without it); apt-get waits up to
:data:`APT_LOCK_TIMEOUT` seconds for the dpkg lock another apt holds.  As
root it also makes a venv of the system Python for the grader's tests as an
ordinary user, at a path of this checkout's own (:func:`unprivileged_venv`),
unless ``KINEGRADE_UNPRIVILEGED_PYTHON`` names one already.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import time
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
FIRST = "lectures/01_homogeneous_coordinates.ipynb"
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PY = BIN / ("python.exe" if os.name == "nt" else "python")

sys.path.insert(0, str(ROOT / "tools"))
import courselab  # noqa: E402  (standard library only: which Python, and JupyterLab on it)

# The test command (the README's): library, autograder and exercise tests,
# then strict nbval over lectures and solutions, lax nbval over the blank exercises.
STRICT_NBVAL = ["-m", "pytest", "--nbval", "--nbval-sanitize-with", "tests/nbval_sanitize.cfg",
                "--nbval-current-env", "-p", "no:cacheprovider", "lectures", "solutions"]
TEST_RUNS = [
    ["-m", "pytest", "tests"],
    STRICT_NBVAL,
    ["-m", "pytest", "--nbval-lax", "--nbval-current-env", "-p", "no:cacheprovider", "exercises"],
]
# Then the numbers again on another OpenBLAS kernel: no test and no committed output may depend on
# the last bits of floating point, which another CPU's kernel changes (Prescott is the plainest x86
# kernel, and differs from the one OpenBLAS picks on any CPU of the last fifteen years).
OTHER_KERNEL = {"OPENBLAS_CORETYPE": "Prescott"}
OTHER_KERNEL_RUNS = [
    ["-m", "pytest", "-p", "no:cacheprovider", "tests/kinelib"],
    STRICT_NBVAL,
]


def other_kernel_runs(environ) -> list:
    """The runs to repeat under :data:`OTHER_KERNEL`; none where the environment pins that kernel already.

    (Some machines pin it because older OpenBLAS builds fail on their CPU: then the
    first runs used it, and no other kernel is safe to choose for them.)
    """
    pinned = environ.get("OPENBLAS_CORETYPE", "")
    if pinned.lower() == OTHER_KERNEL["OPENBLAS_CORETYPE"].lower():
        return []
    return OTHER_KERNEL_RUNS


def cores() -> int:
    """The CPUs this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def run_tests(extra) -> int:
    """The README's test command: every run of :data:`TEST_RUNS`, then :func:`other_kernel_runs`.

    With two CPUs or more, the notebook runs and the second kernel's go one after another beside the
    first (pytest over ``tests/``, the longest), each into a log printed when it ends; the tests'
    budgets are CPU time, so sharing the machine changes no result.
    """
    again = other_kernel_runs(os.environ)
    if not again:
        say(f"OPENBLAS_CORETYPE={os.environ['OPENBLAS_CORETYPE']} is set already: no second kernel to compare")
    runs = [(a, {}) for a in TEST_RUNS] + [(a, OTHER_KERNEL) for a in again]

    def one(args, kernel, out=None):
        env = dict(os.environ, **kernel)
        if kernel:
            say(f"again with OPENBLAS_CORETYPE={kernel['OPENBLAS_CORETYPE']} (another BLAS kernel, "
                f"other last bits)", file=out)
        unprivileged = unprivileged_python(env)
        if unprivileged is not None:
            env[UNPRIVILEGED_ENV] = str(unprivileged)
        if "--nbval" in args or "--nbval-lax" in args:
            env.pop("MPLBACKEND", None)  # the kernel's inline backend draws the committed figures
        else:
            env["MPLBACKEND"] = "Agg"  # no windows from the library tests
        start = time.monotonic()
        code = run([PY, *args, *extra], env=env, out=out)
        say(f"({time.monotonic() - start:.0f} s, exit {code})", file=out)
        return 0 if code == 5 else code  # 5 = nothing collected (a folder still without notebooks)

    if cores() >= 2 and len(runs) > 1:
        import tempfile
        import threading
        logs = [tempfile.TemporaryFile("w+", encoding="utf-8") for _ in runs[1:]]
        later = []

        def the_others():
            for (a, k), log in zip(runs[1:], logs):
                try:
                    later.append(one(a, k, log))
                except Exception as e:  # (a run that could not start) is a failed run, said in its log
                    say(f"could not run {' '.join(a)}: {e}", file=log)
                    later.append(1)

        beside = threading.Thread(target=the_others, daemon=True)
        say(f"the other {len(runs) - 1} runs (notebooks, another BLAS kernel) go beside the first, on a second "
            f"core; their output follows it")
        beside.start()
        codes = [one(*runs[0])]
        beside.join()
        codes += later
        for log in logs:
            log.seek(0)
            sys.stdout.write(log.read())
            log.close()
        sys.stdout.flush()
    else:
        codes = [one(a, k) for a, k in runs]
    for (args, kernel), code in zip(runs, codes):
        if code:
            say(f"FAILED (exit {code}): {' '.join(args)}" + (f" with OPENBLAS_CORETYPE={kernel['OPENBLAS_CORETYPE']}"
                                                            if kernel else ""))
    status = next((c for c in codes if c), 0)
    say("all tests passed" if status == 0 else f"tests FAILED (exit {status})")
    return status


def say(msg, file=None):
    print(f"[course] {msg}", flush=True, file=file)


def run(cmd, cwd=ROOT, env=None, out=None, **kw):
    """Run ``cmd`` with this checkout first on ``PYTHONPATH`` (in ``env``, default ``os.environ``).

    ``out``: a file for the command line and the output (default: this terminal).
    """
    say(" ".join(str(c) for c in cmd), file=out)
    if out is not None:
        kw.update(stdout=out, stderr=subprocess.STDOUT)
    return subprocess.call([str(c) for c in cmd], cwd=cwd, env=courselab.course_environment(ROOT, env), **kw)


#: Seconds apt-get waits for the dpkg lock (another apt-get, unattended-upgrades) before it gives up.
APT_LOCK_TIMEOUT = 300


def apt_get(*args) -> list:
    """The apt-get command line for ``args``: it waits up to :data:`APT_LOCK_TIMEOUT` s for the dpkg lock."""
    return ["apt-get", "-o", f"DPkg::Lock::Timeout={APT_LOCK_TIMEOUT}", *args]


def run_apt(*args) -> int:
    say(f"apt-get {args[0]} (waiting up to {APT_LOCK_TIMEOUT} s if another process holds the dpkg lock)")
    return run(apt_get(*args), env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))


def ensure_bwrap():
    if not sys.platform.startswith("linux") or shutil.which("bwrap"):
        return
    if os.geteuid() != 0 or not shutil.which("apt-get"):
        say("bubblewrap (bwrap) is missing: the autograder will use its rlimit fallback. "
            "Install the 'bubblewrap' package for the full sandbox.")
        return
    say("installing bubblewrap (the autograder's sandbox)")
    if run_apt("install", "-y", "-qq", "bubblewrap") != 0:
        run_apt("update", "-qq")
        if run_apt("install", "-y", "-qq", "bubblewrap") != 0:
            say("could not install bubblewrap; the autograder will use its rlimit fallback")


def ensure_browser_driver():
    """For ``test`` and ``setup`` only: Playwright (the ``browser`` extra), the browser test's driver.

    Students' environments do without it; without it that test skips.  It drives the
    system's chromium, so Playwright's own browser download is never wanted.
    """
    if not VENV.exists():
        return
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()[:16]
    stamp = VENV / f".browser-{digest}"
    if stamp.exists():
        return
    env = dict(os.environ, PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD="1")
    if run([PY, "-m", "pip", "install", "-q", "--disable-pip-version-check", "-e", ".[course,browser]"],
           env=env) != 0:
        say("could not install playwright; the browser test will be skipped")
        return
    for old in VENV.glob(".browser-*"):
        old.unlink()
    stamp.touch()


def ensure_chromium():
    """Root on Linux with apt-get only: Debian's chromium, for the browser test (tests/browser)."""
    if not sys.platform.startswith("linux") or shutil.which("chromium"):
        return
    if os.geteuid() != 0 or not shutil.which("apt-get"):
        say("chromium is missing: the browser test (tests/browser) will be skipped. "
            "Install the 'chromium' package to run it.")
        return
    say("installing chromium (the browser test's browser)")
    install = ("install", "-y", "-qq", "--no-install-recommends", "chromium")
    if run_apt(*install) != 0:
        run_apt("update", "-qq")
        if run_apt(*install) != 0:
            say("could not install chromium; the browser test will be skipped")


#: A second environment, for the autograder's tests as an ordinary user (uid 65534): that user
#: cannot enter a Python under /root (pyenv as root), so it gets the system Python with numpy,
#: sympy and IPython (the grader reads notebooks with it), outside the checkout (a clone under /root
#: would be out of its reach too).  One per checkout, so that two checkouts on one machine never
#: rebuild each other's.
UNPRIVILEGED_ENV = "KINEGRADE_UNPRIVILEGED_PYTHON"
UNPRIVILEGED_BASE = Path("/var/tmp")
#: The file in that venv naming the checkout it belongs to.
OWNER_FILE = ".kinegrade-checkout"


def unprivileged_venv(root: Path = ROOT, base: Path = UNPRIVILEGED_BASE) -> Path:
    """This checkout's ordinary-user venv: ``base/kinegrade-unprivileged-<first 12 hex of sha256(root)>``."""
    digest = hashlib.sha256(str(Path(root).resolve()).encode("utf-8")).hexdigest()[:12]
    return Path(base) / f"kinegrade-unprivileged-{digest}"


def unprivileged_python(environ=None, root: Path = ROOT, base: Path = UNPRIVILEGED_BASE) -> Path | None:
    """The ordinary user's Python for the tests: ``$KINEGRADE_UNPRIVILEGED_PYTHON``, else this checkout's venv's, if any."""
    environ = os.environ if environ is None else environ
    if environ.get(UNPRIVILEGED_ENV):
        return Path(environ[UNPRIVILEGED_ENV])
    py = unprivileged_venv(root, base) / "bin" / "python"
    return py if py.exists() else None


def _reset_unprivileged_venv(where: Path, root: Path = ROOT) -> bool:
    """Empty ``where`` for a rebuild, only when it is this checkout's (its owner file says so) or absent."""
    if where.exists():
        owner = where / OWNER_FILE
        if not owner.is_file() or owner.read_text(encoding="utf-8").strip() != str(Path(root).resolve()):
            say(f"{where} is not this checkout's venv (no {OWNER_FILE} naming {root}): left alone; "
                f"set {UNPRIVILEGED_ENV} to a Python that any uid can run, or remove {where}")
            return False
        shutil.rmtree(where)
    return True


def ensure_unprivileged_python():
    """Root on Linux only: a venv of the system Python that any uid can run (for the isolation tests)."""
    system_python = Path("/usr/bin/python3")
    if not sys.platform.startswith("linux") or os.geteuid() != 0 or not system_python.exists():
        return
    if os.environ.get(UNPRIVILEGED_ENV):
        return  # the caller has one
    where = unprivileged_venv()
    py = where / "bin" / "python"
    versions = subprocess.run([PY, "-c", "import numpy, sympy, IPython; "
                               "print(numpy.__version__, sympy.__version__, IPython.__version__)"],
                              capture_output=True, text=True).stdout.split()
    if len(versions) != 3:
        return
    want = [f"numpy=={versions[0]}", f"sympy=={versions[1]}", f"ipython=={versions[2]}"]
    stamp = where / (".installed-" + "-".join(want).replace("==", ""))
    if stamp.exists():
        return
    say(f"creating {where} (the system Python, for the grader's tests as an ordinary user; this checkout's)")
    if not _reset_unprivileged_venv(where):
        return
    if run([system_python, "-m", "venv", where]) != 0 or \
            run([py, "-m", "pip", "install", "-q", "--disable-pip-version-check", *want]) != 0:
        # numpy may have no wheel for that Python: the newest that installs will do
        if run([py, "-m", "pip", "install", "-q", "--disable-pip-version-check", "numpy", "sympy",
                "ipython"]) != 0:
            say("could not build it; the tests as an ordinary user will be skipped")
            return
    (where / OWNER_FILE).write_text(str(ROOT) + "\n", encoding="utf-8")
    for folder, dirs, files in os.walk(where):
        os.chmod(folder, 0o755)
    stamp.touch()


def setup():
    global PY
    choice = courselab.choose_environment(PY)
    if choice.kind == "system":  # a JupyterHub or Binder image: nothing to install
        PY = choice.python
        say(f"using {PY}: {choice.why}")
        ensure_bwrap()
        ensure_unprivileged_python()
        return
    if not PY.exists():
        say(f"creating {VENV.name}/")
        try:
            venv.EnvBuilder(with_pip=True).create(VENV)
        except Exception as exc:  # Debian and Ubuntu ship venv's pip separately
            shutil.rmtree(VENV, ignore_errors=True)
            sys.exit(f"[course] could not create {VENV.name}/ ({exc}); on Debian or Ubuntu install "
                     f"the python3-venv package first")
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()[:16]
    stamp = VENV / f".installed-{digest}"
    if not stamp.exists():
        say("installing the course (numpy, sympy, matplotlib, jupyterlab, nbval, pytest, ...)")
        if run([PY, "-m", "pip", "install", "-q", "--disable-pip-version-check", "-e", ".[course]"]) != 0:
            sys.exit("[course] pip install failed")
        for old in VENV.glob(".installed-*"):
            old.unlink()
        stamp.touch()
    ensure_bwrap()
    ensure_unprivileged_python()


def grade_command(args) -> list:
    """kinegrade with the caller's ``args``; when they name no submission, kinegrade grades submissions/.

    Whether they do is kinegrade's own parser's call (``--bundled DIR``: DIR's files
    when no SUBMISSION is given), so course.py keeps no copy of its options.
    """
    return [PY, "-m", "autograder", "--bundled", ROOT / "submissions", *args]


def main(argv):
    command = argv[0] if argv else "help"
    if command in ("help", "-h", "--help"):
        print(__doc__)
        return 0
    if command not in ("setup", "lab", "test", "grade", "exercises", "gradescope", "release"):
        print(f"unknown command {command!r}\n{__doc__}", file=sys.stderr)
        return 2
    if command == "lab" and courselab.hub_prefix() is not None:
        say(courselab.hub_message(ROOT, FIRST).replace("\n", "\n[course] "))
        return 0
    setup()
    if command in ("setup", "test"):
        ensure_chromium()  # only the browser test (tests/browser) needs them
        ensure_browser_driver()
    if command == "lab":
        # the whole course in the file browser, opening on lecture 1; ending course.py ends JupyterLab
        lab = courselab.lab_command(PY, ROOT, FIRST, argv[1:])
        say(" ".join(lab))
        return courselab.run_foreground(lab, cwd=ROOT, env=courselab.lab_environment(ROOT, pythonpath=True))
    if command == "exercises":
        return run([PY, "tools/make_exercises.py", *argv[1:]])
    if command == "gradescope":  # --out is the caller's path
        return run([PY, ROOT / "tools" / "gradescope_zip.py", *argv[1:]], cwd=os.getcwd())
    if command == "grade":
        # paths (submissions, --csv/--json/--html files) are the caller's, relative to where they stand
        return run(grade_command(argv[1:]), cwd=os.getcwd())
    if command == "release":  # DIR is the caller's path
        return run([PY, ROOT / "tools" / "release.py", *argv[1:]], cwd=os.getcwd())
    if command == "test":
        return run_tests(argv[1:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
