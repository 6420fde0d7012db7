"""Benchmark the autograder against a bare ``python -c "import numpy, sympy"``.

Measures, in the same run: the bare start-up; grading one submission
(``python -m autograder FILE``, the whole command); and a batch of 100
submissions with ``--jobs 2``.  Prints the times and the ratios.  Targets:
one submission in at most 1.5x the bare start-up (the sandbox's walls, its
fork server and one walled worker per graded function included), 100 with
``--jobs 2`` in under a minute.

Run from the repository root: ``python bench/grade.py [--repeat 5] [--n 100]``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOLUTIONS = [os.path.join(REPO, "submissions", f"{ex}_solution.py") for ex in ("ex01", "ex03", "ex05")]


def timed(cmd) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - t0


def median_time(cmd, repeat: int) -> float:
    return statistics.median(timed(cmd) for _ in range(repeat))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--n", type=int, default=100)
    args = p.parse_args()
    py = sys.executable
    bare = median_time([py, "-c", "import numpy, sympy"], args.repeat)
    one = median_time([py, "-m", "autograder", SOLUTIONS[0], "--no-cache", "--quiet"], args.repeat)
    tmp = tempfile.mkdtemp(prefix="kinegrade-bench-")
    try:
        paths = []
        for k in range(args.n):
            src = SOLUTIONS[k % len(SOLUTIONS)]
            dst = os.path.join(tmp, f"{os.path.basename(src)[:4]}_student{k:03d}.py")
            with open(src, encoding="utf-8") as f:
                text = f.read()
            with open(dst, "w", encoding="utf-8") as f:
                f.write(text + f"\n# student {k}\n")   # distinct content: no journal hits
            paths.append(dst)
        batch = timed([py, "-m", "autograder", *paths, "--jobs", "2", "--no-cache", "--quiet"])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    from autograder import launcher

    print(f"isolation: {launcher.describe(launcher.mode())}")
    print(f"bare 'import numpy, sympy':   {bare:7.3f} s")
    print(f"grade one submission:        {one:7.3f} s   ratio {one / bare:5.2f}x  (target <= 1.5x)")
    print(f"grade {args.n} with --jobs 2:    {batch:7.3f} s   ratio {batch / bare:5.1f}x  "
          f"({batch / args.n:.3f} s each; target < 60 s)")


if __name__ == "__main__":
    main()
