"""Timing shared by the benchmarks (run by hand; no timed unit tests)."""

import math
import time


def best_of(repeat, fn):
    """The fastest of ``repeat`` runs of ``fn()`` (seconds) and its last result."""
    best, out = math.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def interleaved(repeat, runs, items, chunk=25):
    """Time every run of ``runs`` (``{name: fn}``, ``fn(items[a:b])``) on the same items, taking turns.

    The items go in chunks; on each chunk every function runs once per round,
    ``repeat`` rounds, and its fastest round counts.  So a busy moment of the
    machine (a few milliseconds) slows every contender alike, instead of one of
    them.  Returns ``{name: (seconds, [result of each chunk])}``, the seconds
    summed over the chunks.
    """
    total = {name: 0.0 for name in runs}
    results = {name: [] for name in runs}
    for start in range(0, len(items), chunk):
        part = items[start:start + chunk]
        best = {name: (math.inf, None) for name in runs}
        for _ in range(repeat):
            for name, fn in runs.items():
                t, out = best_of(1, lambda: fn(part))
                best[name] = (min(t, best[name][0]), out)
        for name, (t, out) in best.items():
            total[name] += t
            results[name].append(out)
    return {name: (total[name], results[name]) for name in runs}
