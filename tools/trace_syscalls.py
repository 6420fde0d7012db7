"""The system calls the sandboxed workers make, measured: where seccomp's allow-list comes from.

    python tools/trace_syscalls.py [--groups submissions,notebooks,fairness] [--keep DIR] [--options 'OPTS']
    python tools/trace_syscalls.py --groups hostile --options '--load-time-limit 3 --time-limit 2'  # refusals
    python tools/trace_syscalls.py --numbers        # the allow-list's numbers, from the kernel's headers

It writes the files the suites grade (``tools/compare_grading.py write``: the
bundled submissions, the solution and blank notebooks, the fairness suite's
honest forms) and a probe of its own (matplotlib drawing a PNG into scratch,
sympy, numpy's linear algebra, a thread), grades them with ``kinegrade`` in
the fallback (``KINEGRADE_SANDBOX=fallback``) under ``strace -f``, and prints
every system call a *worker* makes after its seccomp filter is installed
(the ``prctl(PR_SET_SECCOMP, ...)`` line marks the point; threads the worker
starts after it count too), with how often, and how often it failed.
Before any worker runs, the harness imports numpy, kinelib and the preloaded
libraries; those calls are not the workers' and are left out.

A call the filter refuses still shows (strace sees it before seccomp answers,
``= -1 ENOSYS``): a name in the output that ``walls._ALLOW`` lacks is a call
an honest submission made and the filter refused; look at whether it should
be allowed.  ``--numbers`` prints, for each name of ``walls._ALLOW``, its
number on x86-64 (``asm/unistd_64.h``) and aarch64 (``asm-generic/unistd.h``)
as this machine's headers give them, and the names where ``walls`` differs.

Needs Linux, root or ptrace rights, and ``strace``.  Slow (ptrace): minutes.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

HEADERS = {"x86_64": "/usr/include/x86_64-linux-gnu/asm/unistd_64.h",
           "aarch64": "/usr/include/asm-generic/unistd.h"}

PROBE = '''

# the trace's probe: what an honest cell may do beyond the solution
import threading
import numpy as np
import sympy
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

_fig, _ax = plt.subplots()
_ax.plot([0, 1, 2], [0, 1, 4], label="ok")
_ax.set_title("a probe")
_ax.legend()
_fig.savefig("probe.png", dpi=50)
plt.close(_fig)
_t = sympy.Symbol("t")
_f = sympy.lambdify(_t, sympy.simplify(sympy.sin(_t) ** 2 + sympy.cos(_t) ** 2))
_u, _s, _vt = np.linalg.svd(np.random.default_rng(0).normal(size=(60, 60)) @ np.eye(60))
_box = []
_th = threading.Thread(target=lambda: _box.append(np.linalg.inv(np.eye(3) * 2.0)))
_th.start()
_th.join()
print("probe", _f(0.3), float(_s[0]) > 0, len(_box))
'''

_LINE = re.compile(r"^(\d+)\s+(?:<\.\.\. (\w+) resumed>|(\w+)\()(.*)$")
_RESULT = re.compile(r"\)\s+=\s+(-?\d+|\?|0x[0-9a-f]+)(?:\s+(E[A-Z0-9]+))?")


def write_files(directory: Path, groups) -> list[Path]:
    """The files to grade: ``compare_grading``'s groups, and the probe (ex01's solution + ``PROBE``)."""
    sys.path.insert(0, str(ROOT / "tools"))
    import compare_grading

    compare_grading.write(directory)
    files = [p for g in groups for p in sorted((directory / g).iterdir())]
    probe = directory / "ex01_probe.py"
    probe.write_text((ROOT / "submissions" / "ex01_solution.py").read_text(encoding="utf-8") + PROBE,
                     encoding="utf-8")
    return files + [probe]


def trace(files, log: Path, options=()) -> int:
    """Grade ``files`` in the fallback under ``strace -f`` (``options``: kinegrade's); its exit status."""
    env = dict(os.environ, KINEGRADE_SANDBOX="fallback")
    cmd = [shutil.which("strace") or "/usr/bin/strace", "-f", "-qq", "-s", "0", "-o", str(log),
           sys.executable, "-m", "autograder", "--no-cache", "--quiet", "--jobs", "1", "--json",
           str(log.with_suffix(".json")), *options, "--", *map(str, files)]
    return subprocess.run(cmd, cwd=ROOT, env=env).returncode


def walled_calls(log: Path):
    """``(Counter of calls, Counter of failed calls)`` made by walled workers and their threads."""
    walled = set()
    calls, failed = collections.Counter(), collections.Counter()
    with open(log, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = _LINE.match(line)
            if not m:
                continue
            pid, name, rest = m.group(1), m.group(2) or m.group(3), m.group(4)
            if m.group(3) and name == "prctl" and rest.startswith("PR_SET_SECCOMP"):
                walled.add(pid)
                continue
            if pid not in walled:
                continue
            if m.group(3):
                calls[name] += 1                  # counted where it starts, finished or not
            if "<unfinished ...>" in rest:
                continue
            found = _RESULT.findall(rest)
            result = found[-1] if found else None
            if result and result[1]:
                failed[f"{name} {result[1]}"] += 1
            if name in ("clone", "clone3") and result and result[0].isdigit():
                walled.add(result[0])             # a thread the worker started: walled too
    return calls, failed


def below_full_marks(reports: Path) -> list[str]:
    """The file names whose report is not full marks (or that could not be graded)."""
    try:
        data = json.loads(reports.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return ["(no reports)"]
    return [f"{Path(r['submission']).name} {r['score']}/{r['max_score']}" for r in data
            if r.get("error") or r["score"] != r["max_score"]]


def header_numbers(machine: str) -> dict:
    """``{name: number}`` from this machine's kernel header for ``machine`` (64-bit names for aarch64)."""
    text = Path(HEADERS[machine]).read_text()
    plain = {n: int(v) for n, v in re.findall(r"#define __NR_(\w+)\s+(\d+)\b", text)}
    wide = {n: int(v) for n, v in re.findall(r"#define __NR3264_(\w+)\s+(\d+)\b", text)}
    for name, target in re.findall(r"#define __NR_(\w+)\s+__NR3264_(\w+)", text):
        if target in wide:                        # the 64-bit branch comes first in the header
            plain.setdefault(name, wide[target])
    return plain


def check_numbers() -> int:
    """Compare every number of ``walls._NR`` with this machine's headers; 1 if any differs."""
    from autograder.child import walls

    wrong = 0
    for machine, table in walls._NR.items():
        if not os.path.exists(HEADERS[machine]):
            print(f"{machine}: no {HEADERS[machine]} here; install the kernel headers (linux-libc-dev)")
            continue
        numbers = header_numbers(machine)
        for name, nr in sorted(table.items(), key=lambda kv: kv[1]):
            if numbers.get(name) != nr:
                wrong += 1
                print(f"{machine}: {name} is {nr} in walls.py, {numbers.get(name)} in {HEADERS[machine]}")
        named = {n for group in walls._ALLOWED.values() for n in group} | set(walls._REFUSED)
        absent = sorted(n for n in named if n not in table and n in numbers)
        if absent:
            wrong += len(absent)
            print(f"{machine}: the header has {', '.join(absent)}, walls._NR lacks them")
        print(f"{machine}: {len(table)} numbers checked against {HEADERS[machine]}, "
              f"{len(walls._ALLOW[machine])} allowed, {len(walls._DENY[machine])} refused with EPERM")
    return 1 if wrong else 0


def _verdict(name: str, machine: str, walls) -> str:
    """What the filter answers ``name``: allowed, allowed on its arguments, or refused (and how)."""
    if name in walls._ALLOW[machine]:
        return "allowed"
    if name in walls._SELF_ONLY[machine] or name in ("clone", "prctl"):
        return "allowed on its arguments (walls._program)"
    if name == "clone3":
        return "refused on purpose (ENOSYS: the C library falls back to clone, which the filter can read)"
    if name in walls._DENY[machine]:
        return "REFUSED with EPERM: an honest submission made it"
    return "REFUSED with ENOSYS (not in walls._ALLOW): an honest submission made it"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--groups", default="submissions,notebooks,fairness",
                   help="compare_grading's groups to grade (default: submissions,notebooks,fairness)")
    p.add_argument("--options", default="", metavar="'OPTS'",
                   help="kinegrade's options (the hostile group: '--load-time-limit 3 --time-limit 2')")
    p.add_argument("--keep", metavar="DIR", help="keep the files and the strace log in DIR")
    p.add_argument("--numbers", action="store_true", help="check walls' numbers against the kernel headers")
    args = p.parse_args(argv)
    if args.numbers:
        return check_numbers()
    from autograder.child import walls

    directory = Path(args.keep or tempfile.mkdtemp(prefix="kinegrade-trace-")).resolve()
    directory.mkdir(parents=True, exist_ok=True)
    files = write_files(directory / "files", args.groups.split(","))
    log = directory / "strace.log"
    print(f"grading {len(files)} files under strace (log: {log})", flush=True)
    status = trace(files, log, args.options.split())
    calls, failed = walled_calls(log)
    machine = walls.platform.machine()
    allowed = set(walls._ALLOW[machine]) | set(walls._SELF_ONLY[machine]) | {"clone", "prctl"}
    for name, count in sorted(calls.items()):
        print(f"{name:24} {count:9}   {_verdict(name, machine, walls)}")
    print("failed:", ", ".join(f"{k} x{v}" for k, v in sorted(failed.items())) or "none")
    print(f"{len(calls)} distinct calls by the workers; kinegrade exited {status}")
    print("below full marks (blank notebooks and ex01_alice, ex05_bob are meant to be):",
          ", ".join(below_full_marks(log.with_suffix(".json"))) or "none")
    if not args.keep:
        shutil.rmtree(directory, ignore_errors=True)
    return 0 if status == 0 and set(calls) <= allowed | {"clone3"} else 1


if __name__ == "__main__":
    sys.exit(main())
