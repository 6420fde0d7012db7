"""Grading on Gradescope: what the autograder zip's ``run_autograder`` runs.

    python -I -m autograder.gradescope --exercise ex01 [--hidden-visibility after_published]

It grades the one notebook or ``.py`` file the student uploaded to
``/autograder/submission/`` (see :func:`pick_submission`), always as the
zip's exercise, and writes ``/autograder/results/results.json`` with two tests
per graded function: its public cases (visible at once) and its hidden cases
(``--hidden-visibility``).  Nothing here trusts the upload: the file is read as
data by :mod:`autograder.submission` and run in the sandbox (on Gradescope the
fallback isolation: no user namespaces there, so no bubblewrap; root, so a
fresh uid per child; Landlock and seccomp where the kernel has them).

- The seed of the hidden cases is the submission's id from
  ``/autograder/submission_metadata.json`` (:func:`seed_from_metadata`): two
  students do not share hidden inputs, a regrade of one submission draws the
  same ones, and a new submission draws new ones.
- The address space of each sandboxed process fits the container
  (:func:`memory_limit_mb`): Gradescope's default one has about 768 MB.
- An empty or unusable upload gets score 0 and a message saying what to upload.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

from . import report as reports
from . import launcher, runner, specs
from .child import wire
from .results import Report

__all__ = ["pick_submission", "seed_from_metadata", "container_memory_bytes", "memory_limit_mb",
           "grade_upload", "main"]

SUBMISSION_DIR = "/autograder/submission"
RESULTS = "/autograder/results/results.json"
METADATA = "/autograder/submission_metadata.json"
_SUFFIXES = (".ipynb", ".py")
#: Folders and files of an upload that are never the submission (checkpoints, git, macOS resource forks).
_SKIPPED_DIRS = ("__pycache__", "__MACOSX", "node_modules")
_MAX_ENTRIES = 2000
_MAX_METADATA_BYTES = 16 * 2**20     # it holds the previous submission's results too
#: The cgroup (v2, v1) files that say how much memory the container may use.
CGROUP_MEMORY = ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes")
MEMINFO = "/proc/meminfo"


# ----------------------------------------------------------------------------- which file


def _what_to_upload(exercise: str) -> str:
    return (f"upload your {exercise} notebook ({exercise}_....ipynb) or a .py file with your functions "
            f"(one file; the name {exercise}_... is best)")


def _uploaded_files(directory: str) -> list:
    """Every file of the upload, as paths relative to ``directory`` (sorted; hidden and cache folders skipped)."""
    found = []
    for folder, dirs, files in os.walk(directory):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and d not in _SKIPPED_DIRS)
        for name in sorted(files):
            if not name.startswith("."):
                found.append(os.path.relpath(os.path.join(folder, name), directory))
            if len(found) >= _MAX_ENTRIES:
                return found
    return found


def _listed(names, limit: int = 5) -> str:
    shown = ", ".join(wire.clean_text(n, newlines=False) for n in names[:limit])
    return shown + (f" and {len(names) - limit} more" if len(names) > limit else "")


def _choose(candidates: list, exercise: str):
    """The one candidate to grade, or None: the exercise's name first, then the only notebook, the only .py."""
    if len(candidates) == 1:
        return candidates[0]
    named = [c for c in candidates if os.path.basename(c).lower().startswith(exercise.lower())]
    pool = named or candidates
    if len(pool) == 1:
        return pool[0]
    notebooks = [c for c in pool if c.lower().endswith(".ipynb")]
    scripts = [c for c in pool if not c.lower().endswith(".ipynb")]
    if len(notebooks) == 1:
        return notebooks[0]
    if not notebooks and len(scripts) == 1:
        return scripts[0]
    return None


def pick_submission(directory: str, exercise: str):
    """The file of an upload to grade, and a sentence for the student.

    The candidates are the ``.ipynb`` and ``.py`` files anywhere in the upload
    (not in hidden folders such as ``.ipynb_checkpoints`` or ``.git``).  One
    candidate is graded.  Of several, the one whose name starts with the
    exercise id (case-blind) is graded; else, among those (or all), the only
    notebook, else the only ``.py`` file.

    Parameters
    ----------
    directory : str
        ``/autograder/submission``.
    exercise : str
        The zip's exercise, e.g. ``"ex01"``.

    Returns
    -------
    path : str or None
        The file to grade; None when there is nothing to grade or no clear choice.
    message : str
        Which file is graded (and what else was uploaded), or why none is
        and what to upload instead.
    """
    try:
        files = _uploaded_files(directory)
    except OSError as exc:
        return None, f"the upload cannot be read ({exc.strerror or type(exc).__name__}): {_what_to_upload(exercise)}"
    candidates = [f for f in files if f.lower().endswith(_SUFFIXES)]
    if not files:
        return None, f"the upload is empty: {_what_to_upload(exercise)}"
    if not candidates:
        return None, f"no notebook or .py file in the upload (found {_listed(files)}): {_what_to_upload(exercise)}"
    chosen = _choose(candidates, exercise)
    if chosen is None:
        return None, (f"several files could be the submission ({_listed(candidates)}): "
                      f"{_what_to_upload(exercise)}")
    others = [c for c in candidates if c != chosen]
    message = f"graded {wire.clean_text(chosen, newlines=False)}"
    if others:
        message += f" (also uploaded, not graded: {_listed(others)})"
    return os.path.join(directory, chosen), message


# ----------------------------------------------------------------------------- the seed


def seed_from_metadata(path: str = METADATA):
    """The seed of the hidden cases: the submission's id in Gradescope's metadata, else 0.

    Returns
    -------
    seed : int
    message : str
        Where the seed comes from, for the report.
    """
    try:
        with open(path, "rb") as f:
            data = json.loads(f.read(_MAX_METADATA_BYTES).decode("utf-8"))
    except FileNotFoundError:
        return 0, "hidden cases drawn with seed 0 (no submission metadata)"
    except (OSError, ValueError) as exc:
        return 0, f"hidden cases drawn with seed 0 (the submission metadata is unreadable: {type(exc).__name__})"
    sid = data.get("id") if isinstance(data, dict) else None
    if isinstance(sid, str) and sid.isdigit():
        sid = int(sid)
    if type(sid) is not int or sid < 0:
        return 0, "hidden cases drawn with seed 0 (the submission metadata has no submission id)"
    return sid, (f"hidden cases drawn with seed {sid}, this submission's id: a regrade draws the same ones, "
                 "a new submission new ones")


# ----------------------------------------------------------------------------- memory


def _read_number(path: str):
    try:
        with open(path, encoding="ascii") as f:
            text = f.read(100).strip()
    except (OSError, UnicodeError):
        return None
    return int(text) if text.isdigit() else None      # cgroup v2 says "max" when there is no limit


def container_memory_bytes(cgroup_files=CGROUP_MEMORY, meminfo: str = MEMINFO):
    """The memory this container may use, in bytes: the smallest of its cgroup limit and MemTotal, or None."""
    values = [v for v in (_read_number(p) for p in cgroup_files) if v]
    try:
        with open(meminfo, encoding="ascii") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    values.append(int(line.split()[1]) * 1024)
                    break
    except (OSError, UnicodeError, ValueError, IndexError):
        pass
    return min(values) if values else None


def memory_limit_mb(available_bytes, default_mb: int | None = None) -> int:
    """RLIMIT_AS of each sandboxed process, in MiB, for a container of ``available_bytes``.

    Two thirds of the container (the grader, the harness and one worker share
    it), at least 256 MiB (what Python, numpy and sympy need) and at most the
    grader's default (1.5 GiB): 512 MiB in Gradescope's default 768 MB.
    """
    default_mb = default_mb or launcher.Limits.memory_bytes // 2**20
    if not available_bytes:
        return default_mb
    return int(max(256, min(default_mb, available_bytes * 2 // 3 // 2**20)))


# ----------------------------------------------------------------------------- grading


def _not_graded(exercise: str, why: str, seed: int, path: str = "(no file)") -> Report:
    spec = specs.load(exercise)
    rep = Report(path=path, exercise=exercise, max_score=float(spec.max_score), spec_version=spec.version,
                 seed=seed, error=why, isolation="none (not run)")
    rep.tests = runner.not_graded(spec, f"not graded: {why}", seed)
    rep.notes.append(why)
    return rep


def grade_upload(exercise: str, directory: str = SUBMISSION_DIR, metadata: str = METADATA,
                 limits: launcher.Limits | None = None) -> Report:
    """Grade what was uploaded to ``directory`` as ``exercise``; never raises for anything the upload holds.

    Parameters
    ----------
    exercise : str
        The zip's exercise (``--exercise``): a file that says it is another is still graded as this one.
    directory : str
    metadata : str
        Gradescope's ``submission_metadata.json`` (the seed).
    limits : launcher.Limits, optional
        By default the grader's, with the memory of :func:`memory_limit_mb`.

    Raises
    ------
    KeyError
        When ``exercise`` has no spec (a mistake of the zip's, not the student's).
    """
    specs.load(exercise)
    seed, seed_note = seed_from_metadata(metadata)
    if limits is None:
        limits = launcher.Limits(memory_bytes=memory_limit_mb(container_memory_bytes()) * 2**20)
    path, picked = pick_submission(directory, exercise)
    if path is None:
        rep = _not_graded(exercise, picked, seed)
    else:
        try:
            rep = runner.grade(path, exercise=exercise, seed=seed, limits=limits)
            rep.notes.insert(0, picked)
        except Exception as exc:  # noqa: BLE001 - the grader's trouble, said as such
            rep = _not_graded(exercise, f"the grader could not grade this file ({type(exc).__name__}); "
                                        "this is not your mistake: ask your instructor to regrade it", seed)
            rep.grader_trouble = True
        rep.path = wire.clean_text(os.path.relpath(path, directory), newlines=False)
    rep.notes.append(seed_note)
    return rep


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m autograder.gradescope", allow_abbrev=False,
                                description="Grade a Gradescope upload and write results.json (run_autograder).")
    p.add_argument("--exercise", required=True, help="the exercise the zip grades (ex01, ...)")
    p.add_argument("--hidden-visibility", choices=reports.VISIBILITIES, default="after_published",
                   help="visibility of the hidden-case tests (default after_published)")
    p.add_argument("--submission-dir", default=SUBMISSION_DIR, metavar="DIR")
    p.add_argument("--metadata", default=METADATA, metavar="FILE")
    p.add_argument("--results", default=RESULTS, metavar="FILE")
    return p


def main(argv=None) -> int:
    """Grade the upload, write results.json, print the readable report (for the instructor's log)."""
    args = _parser().parse_args(argv)
    if args.exercise not in specs.available():
        print(f"error: unknown exercise {args.exercise} (known: {', '.join(specs.available())})", file=sys.stderr)
        return 2
    available = container_memory_bytes()
    limits = launcher.Limits(memory_bytes=memory_limit_mb(available) * 2**20)
    rep = grade_upload(args.exercise, args.submission_dir, args.metadata, limits)
    os.makedirs(os.path.dirname(os.path.abspath(args.results)), exist_ok=True)
    reports.write_report(args.results, reports.as_gradescope([rep], hidden_visibility=args.hidden_visibility))
    memory = f"{available // 2**20} MiB" if available else "unknown"
    print(f"{reports.text(rep)}\n  memory: {limits.memory_bytes // 2**20} MiB of address space per process "
          f"(container: {memory})\n  results: {args.results}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
