"""``kinegrade SUBMISSION... [--exercise ID] [--json FILE] [--gradescope FILE] [--csv FILE] [--html FILE]
[--jobs N] [--seed N]``.

Exit status: 0 whenever grading ran (whatever the scores), 2 for a usage
error (unknown exercise, missing file, exercise not known for a file), 130
when interrupted (the finished results are kept in the journal).
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import os
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed

from . import report as reports
from . import sandbox, specs, submission

#: Bump when a change of the grader (not of a spec) must invalidate the journal.
GRADER_VERSION = "1"
DEFAULT_CACHE = ".kinegrade-cache"


class UsageError(Exception):
    pass


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="kinegrade", description="Grade kinematics exercise submissions "
                                "(notebooks or .py files) in a sandbox, with feedback naming the mistake.")
    p.add_argument("submissions", nargs="+", metavar="SUBMISSION", help=".ipynb or .py files")
    p.add_argument("--exercise", help="exercise id (ex01, ...); default: notebook metadata "
                   "metadata.kinelib.exercise, a '# exercise: exNN' comment or an exNN_ file name")
    p.add_argument("--json", metavar="FILE", help="write the results as JSON")
    p.add_argument("--gradescope", metavar="FILE", help="write Gradescope's results.json")
    p.add_argument("--csv", metavar="FILE", help="write a gradebook, one row per submission")
    p.add_argument("--html", metavar="FILE", help="write one self-contained HTML page: scores, tests, "
                   "feedback and pictures of failing cases (needs matplotlib)")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="grade N submissions at once")
    p.add_argument("--seed", type=int, default=0, metavar="N", help="seed of the hidden cases (default 0)")
    p.add_argument("--time-limit", type=float, default=None, metavar="S",
                   help="wall seconds per graded function (default 5)")
    p.add_argument("--load-time-limit", type=float, default=None, metavar="S",
                   help="wall seconds to run the submission's cells (default 10)")
    p.add_argument("--cache-dir", default=DEFAULT_CACHE, metavar="DIR",
                   help=f"journal of finished results, reused by a rerun (default {DEFAULT_CACHE})")
    p.add_argument("--no-cache", action="store_true", help="neither read nor write the journal")
    p.add_argument("--quiet", action="store_true", help="no readable report on stdout")
    return p


def _plan(args) -> list:
    """``[(path, exercise)]``, or UsageError for a missing file or an unknown exercise."""
    known = specs.available()
    if args.exercise and args.exercise not in known:
        raise UsageError(f"unknown exercise {args.exercise!r} (known: {', '.join(known)})")
    if args.jobs < 1:
        raise UsageError("--jobs must be at least 1")
    plan = []
    for path in args.submissions:
        if not os.path.isfile(path):
            raise UsageError(f"no such file: {path}")
        exercise = args.exercise
        if exercise is None:
            exercise = submission.read(path).exercise
            if exercise is None:
                raise UsageError(f"{path}: which exercise? pass --exercise, set metadata.kinelib.exercise "
                                 f"in the notebook, add a '# exercise: ex01' line or name it ex01_....py")
            if exercise not in known:
                raise UsageError(f"{path}: unknown exercise {exercise!r} (known: {', '.join(known)})")
        plan.append((path, exercise))
    return plan


@functools.lru_cache(maxsize=None)
def _code_fingerprint() -> str:
    """A hash of the grader's and kinelib's sources: a cached result is reused only by the same code."""
    h = hashlib.sha256(GRADER_VERSION.encode())
    here = os.path.dirname(os.path.abspath(__file__))
    for root in (here, os.path.join(os.path.dirname(here), "kinelib")):
        for folder, _, files in sorted(os.walk(root)):
            for name in sorted(f for f in files if f.endswith(".py")):
                with open(os.path.join(folder, name), "rb") as f:
                    h.update(name.encode() + f.read())
    return h.hexdigest()[:16]


def _journal_key(path, exercise, seed, limits, mode) -> str:
    with open(path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    spec = specs.load(exercise)
    parts = [digest, exercise, str(seed), spec.version, _code_fingerprint(),
             f"{limits.load_seconds}/{limits.function_seconds}", mode]
    return hashlib.sha256("|".join(parts).encode()).hexdigest()[:32]


def _grader_trouble(rep) -> bool:
    """True when part of the report is the grader's failure, not the submission's (rerun it next time)."""
    texts = [*rep.notes, *(t.output for t in rep.tests)]
    return any("the grader could not" in text for text in texts)


def _journal_read(cache_dir, key):
    try:
        with open(os.path.join(cache_dir, key + ".json"), encoding="utf-8") as f:
            from .runner import Report
            d = json.load(f)
            rep = Report.from_dict(d)
    except (OSError, ValueError, KeyError, TypeError):
        return None
    failing = d.get("html_cases") if isinstance(d, dict) else None
    if isinstance(failing, dict):  # the failing cases as plain numbers, for --html's pictures
        for t in rep.tests:
            cases = failing.get(t.name)
            if isinstance(cases, list):
                t.failing = [c for c in cases[:3] if isinstance(c, dict)]
    return rep


def _journal_write(cache_dir, key, rep) -> None:
    os.makedirs(cache_dir, exist_ok=True)
    tmp = os.path.join(cache_dir, f".{key}.{os.getpid()}.{threading.get_ident()}.tmp")
    with open(tmp, "w", encoding="utf-8") as f:
        from .html import plain_cases  # no matplotlib: plain numbers only
        cases = {t.name: plain_cases(t) for t in rep.tests if t.failing}
        json.dump({**rep.to_dict(), "html_cases": cases}, f)
    os.replace(tmp, os.path.join(cache_dir, key + ".json"))


class _Progress:
    def __init__(self, total: int, enabled: bool):
        self.total, self.done, self.enabled = total, 0, enabled
        self.t0 = time.monotonic()
        self.lock = threading.Lock()

    def step(self, label=""):
        with self.lock:
            self.done += 1
            if self.enabled:
                width = 30
                fill = int(width * self.done / self.total)
                sys.stderr.write(f"\r[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} "
                                 f"{time.monotonic() - self.t0:5.1f}s {label[:30]:<30}")
                if self.done == self.total:
                    sys.stderr.write("\n")
                sys.stderr.flush()


def _grade_all(plan, args, limits) -> list:
    from .runner import grade

    results = [None] * len(plan)
    progress = _Progress(len(plan), enabled=len(plan) > 1)
    mode = sandbox.mode()

    def one(k):
        path, exercise = plan[k]
        key = None if args.no_cache else _journal_key(path, exercise, args.seed, limits, mode)
        rep = _journal_read(args.cache_dir, key) if key else None
        if rep is None:
            rep = grade(path, exercise=exercise, seed=args.seed, limits=limits, mode=mode)
            if key and not _grader_trouble(rep):  # the grader's own failure is not a grade to keep
                _journal_write(args.cache_dir, key, rep)
        rep.path = path
        return k, rep

    if args.jobs == 1:
        for k in range(len(plan)):
            results[k] = one(k)[1]
            progress.step(os.path.basename(plan[k][0]))
        return results
    pool = ThreadPoolExecutor(max_workers=args.jobs)
    try:
        futures = [pool.submit(one, k) for k in range(len(plan))]
        for fut in as_completed(futures):
            k, rep = fut.result()
            results[k] = rep
            progress.step(os.path.basename(plan[k][0]))
    except KeyboardInterrupt:
        for fut in futures:
            fut.cancel()
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()
    return results


def _write(path, text) -> None:
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main(argv=None) -> int:
    """Run the command; returns the exit status."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: --help is 0, bad usage is 2
        return int(exc.code or 0)
    try:
        plan = _plan(args)
    except UsageError as exc:
        print(f"kinegrade: error: {exc}", file=sys.stderr)
        return 2
    limits = sandbox.Limits()
    if args.time_limit:
        limits.function_seconds = args.time_limit
    if args.load_time_limit:
        limits.load_seconds = args.load_time_limit
    try:
        results = _grade_all(plan, args, limits)
    except KeyboardInterrupt:
        print("\nkinegrade: interrupted; finished results are kept in the journal "
              f"({args.cache_dir}) and a rerun skips them", file=sys.stderr)
        return 130
    if args.json:
        _write(args.json, reports.as_json(results))
    if args.gradescope:
        _write(args.gradescope, reports.as_gradescope(results))
    if args.csv:
        _write(args.csv, reports.as_csv(results))
    if args.html:
        from . import html as html_report  # imports matplotlib (Agg), only for --html
        _write(args.html, html_report.render(results))
    if not args.quiet:
        print("\n\n".join(reports.text(r) for r in results))
        if reports.summary(results):
            print("\n" + reports.summary(results))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
