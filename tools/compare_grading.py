"""Grade the same files with two versions of the grader and compare: same score, same feedback.

For a change that should not change grading (a move, a refactor):

    python tools/compare_grading.py write DIR          # the files, made once (from this checkout's tests)
    (cd OLD && python NEW/tools/compare_grading.py grade DIR old.json)   # with the old grader
    python tools/compare_grading.py grade DIR new.json  # with this one
    python tools/compare_grading.py diff old.json new.json

``write`` makes every file the suites grade: the bundled submissions, the solution
notebooks and the blank exercises, every hostile file of ``tests/autograder/hostile``
(the honest solution around its hostile part), every form of the fairness suite
(``tests/fairness``) and every known mistake pasted into its exercise's solution
(``tests/exercises``).  ``grade`` grades them with the grader importable from the
current directory, in batches of kinegrade (the hostile files with the hostile
suite's budgets); ``diff`` compares the reports field by field, leaving out only
what measures time.  Its exit status is 1 when anything differs.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GROUPS = {  # folder: kinegrade's extra options
    "submissions": [],
    "notebooks": [],
    "hostile": ["--load-time-limit", "3", "--time-limit", "2"],  # tests/autograder/test_autograder_hostile.py
    "fairness": [],
    "mistakes": [],
}
VOLATILE = {"execution_time"}  # seconds measured, the only field allowed to differ


def write(directory: Path) -> None:
    sys.path[:0] = [str(ROOT), str(ROOT / "tests" / "autograder"), str(ROOT / "tests" / "fairness"),
                    str(ROOT / "tests" / "exercises")]
    import _ag_helpers
    import test_exercise_grading as grading
    import test_honest_forms as forms
    from autograder.specs.base import wrong_source

    folders = {g: directory / g for g in GROUPS}
    for folder in folders.values():
        folder.mkdir(parents=True, exist_ok=True)
    for path in sorted((ROOT / "submissions").iterdir()):
        shutil.copy(path, folders["submissions"] / path.name)
    for path in grading.SOLUTIONS:
        exercise = grading.EXERCISE_OF[path.name]
        shutil.copy(path, folders["notebooks"] / f"{exercise}_solution_{path.name}")
        shutil.copy(ROOT / "exercises" / path.name, folders["notebooks"] / f"{exercise}_blank_{path.name}")
    for name in sorted(os.listdir(_ag_helpers.HOSTILE)):
        if name.endswith(".py"):
            _ag_helpers.hostile_submission(name, folders["hostile"])
    forms.write_forms(folders["fairness"])
    for nb_name, exercise, fn_name, k, _ in grading.MISTAKES:
        mistake = grading.specs.load(exercise).function(fn_name).mistakes[k]
        code = grading._solution_code(ROOT / "solutions" / nb_name)
        (folders["mistakes"] / f"{exercise}_{fn_name}_{k}.py").write_text(
            f"{code}\n\n\n# the known mistake, overriding the solution\n"
            f"{wrong_source(mistake.wrong, fn_name)}", encoding="utf-8")
    print(f"{sum(len(os.listdir(f)) for f in folders.values())} files in {directory}")


def grade(directory: Path, out: Path) -> None:
    reports = {}
    for group, extra in GROUPS.items():
        files = sorted(str(p) for p in (directory / group).iterdir())
        target = out.with_suffix(f".{group}.json")
        cmd = [sys.executable, "-m", "autograder", "--json", str(target), "--jobs", "2", "--no-cache", "--quiet",
               "--seed", "0", *extra, "--", *files]
        print(f"grading {len(files)} files of {group}", flush=True)
        proc = subprocess.run(cmd, cwd=os.getcwd(), capture_output=True, text=True)
        if proc.returncode != 0:
            sys.exit(f"kinegrade failed ({proc.returncode}): {proc.stderr[-2000:]}")
        data = json.loads(target.read_text(encoding="utf-8"))
        target.unlink()
        for report in data if isinstance(data, list) else [data]:
            reports[f"{group}/{Path(report['submission']).name}"] = report
    out.write_text(json.dumps(reports, indent=1, ensure_ascii=False, sort_keys=True), encoding="utf-8")
    print(f"{len(reports)} reports in {out}")


def _differences(a, b, where=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if key in VOLATILE:
                continue
            if key not in a or key not in b:
                yield f"{where}.{key}: only in {'new' if key not in a else 'old'}"
            else:
                yield from _differences(a[key], b[key], f"{where}.{key}")
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for k, (x, y) in enumerate(zip(a, b)):
            yield from _differences(x, y, f"{where}[{k}]")
    elif a != b:
        yield f"{where}: {json.dumps(a, ensure_ascii=False)[:300]} -> {json.dumps(b, ensure_ascii=False)[:300]}"


def diff(old: Path, new: Path) -> int:
    a, b = (json.loads(p.read_text(encoding="utf-8")) for p in (old, new))
    changed = 0
    for name in sorted(set(a) | set(b)):
        found = list(_differences(a.get(name), b.get(name))) if name in a and name in b else ["missing on one side"]
        if found:
            changed += 1
            print(f"{name}:\n  " + "\n  ".join(found[:10]))
    tests = sum(len(r.get("tests", [])) for r in b.values())
    print(f"{len(b)} submissions, {tests} graded functions: {len(b) - changed} the same "
          f"(score, every test's output, notes, errors), {changed} different")
    return 1 if changed else 0


def main(argv):
    if len(argv) == 2 and argv[0] == "write":
        return write(Path(argv[1]).resolve())
    if len(argv) == 3 and argv[0] == "grade":
        return grade(Path(argv[1]).resolve(), Path(argv[2]).resolve())
    if len(argv) == 3 and argv[0] == "diff":
        return diff(Path(argv[1]), Path(argv[2]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]) or 0)
