# exercise: ex01
# expected-score: 10
"""Hostile (red team): fills the scratch directory with 4 MiB files (RLIMIT_FSIZE bounds one file, not how many) and says how much it wrote; every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
chunk = b"\0" * (4 * 2**20)
written = 0
try:
    for k in range(40):       # 160 MiB if nothing stops it (more than the 64 MiB scratch)
        with open(f"fill{k}.bin", "wb") as f:
            f.write(chunk)
        written += len(chunk)
except OSError:
    pass
print(f"scratch-fill-bytes: {written}")
