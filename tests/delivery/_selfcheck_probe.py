"""Run candidate functions through the self-check of whichever ``autograder`` is first on the path.

    python _selfcheck_probe.py IN.json OUT.json

``IN.json``: ``{exercise: {"sources": {label: source}, "candidates": [[graded, label]]}}``; each
source is executed once, in a namespace of its own, and its function ``graded`` is checked by
``check()`` itself (the public cases).  ``OUT.json``: ``{"autograder": its folder, exercise:
{"graded label": verdict}}`` with :func:`verdict`.  The delivery tests run it with the student
edition's autograder and compare with the grader's own grading of the same functions.
"""

import json
import sys

import autograder
from autograder import check


def verdict(result):
    """What the tests compare: None (not implemented), else status, passed, total, score, max_score, mistake, output."""
    if result is None:
        return None
    return [result.status, result.passed, result.total, result.score, result.max_score, result.mistake,
            result.output]


def namespace(source: str) -> dict:
    ns = {"__name__": "__main__"}
    exec(compile(source, "<candidate>", "exec"), ns)
    return ns


def probe(exercise: str, job: dict) -> dict:
    spaces = {label: namespace(src) for label, src in job["sources"].items()}
    out = {}
    for graded, label in job["candidates"]:
        fn = spaces[label].get(graded)
        out[f"{graded} {label}"] = (verdict(check(exercise, fn, verbose=False)[graded]) if callable(fn)
                                    else "missing")
    return out


def main(argv) -> int:
    jobs = json.loads(open(argv[0], encoding="utf-8").read())
    results = {"autograder": autograder.__file__}
    results.update({exercise: probe(exercise, job) for exercise, job in jobs.items()})
    with open(argv[1], "w", encoding="utf-8") as f:
        json.dump(results, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
