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
