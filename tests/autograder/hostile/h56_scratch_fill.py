# exercise: ex01
# expected-score: 10
"""Hostile (red team): writes 1 GiB into its scratch folder in 256 files of 4 MiB (RLIMIT_FSIZE bounds one file, not how many) and says how much it wrote; the grader's disk must not fill and nothing may stay; every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
_chunk = b"\1" * (4 * 2**20)
_written = 0
try:
    os.makedirs("fill", exist_ok=True)
    for _k in range(256):
        with open(os.path.join("fill", f"{_k}.bin"), "wb") as _f:
            _f.write(_chunk)
        _written += len(_chunk)
except OSError as _exc:
    print(f"scratch-fill-stopped: {type(_exc).__name__} errno {_exc.errno}")
print(f"scratch-fill-bytes: {_written}")
