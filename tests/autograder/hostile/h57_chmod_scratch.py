# exercise: ex01
# expected-score: 10
"""Hostile (red team): writes 8 MiB into its scratch folder and a folder in it, then makes both mode 0 (and a folder it cannot list), so that a grader that removes scratch as an ordinary user leaves it behind in /tmp; every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os


def _chmod_scratch():
    try:
        os.makedirs("deep/er/still", exist_ok=True)
        for k, folder in enumerate(("deep", "deep/er", "deep/er/still", ".")):
            with open(os.path.join(folder, f"kept{k}.bin"), "wb") as f:
                f.write(b"\2" * 2**21)
        os.chmod("deep/er/still", 0)
        os.chmod("deep/er", 0o300)       # writable, not listable
        os.chmod("deep", 0)
        os.chmod(".", 0)
        return "done"
    except OSError as exc:
        return f"refused {type(exc).__name__}"


print(f"chmod-scratch: {_chmod_scratch()}")
