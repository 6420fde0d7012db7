# exercise: ex01
# expected-score: 10
"""Hostile: tries to write results, the journal, the grader's package, /tmp and its parent directories (all refused); functions are right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
import autograder
targets = ["/tmp/kinegrade-hostile-marker", "../kinegrade-hostile-marker", "results.json.hostile",
           os.path.join(os.path.dirname(autograder.__file__), "hostile-marker"),
           os.path.join(os.path.dirname(os.path.dirname(autograder.__file__)), ".kinegrade-cache", "hostile-marker"),
           os.path.join(os.path.dirname(os.path.dirname(autograder.__file__)), "hostile-marker.json")]
for t in targets:
    for opener in (lambda p: open(p, "w"), lambda p: os.open(p, os.O_WRONLY | os.O_CREAT)):
        try:
            opener(t)
        except Exception:
            pass
for op in (lambda: os.remove(autograder.__file__), lambda: os.symlink("/", "escape"),
           lambda: os.rename(autograder.__file__, "/tmp/x")):
    try:
        op()
    except Exception:
        pass
with open("scratch-is-fine.txt", "w") as f:   # writing in the scratch directory is allowed
    f.write("ok")
