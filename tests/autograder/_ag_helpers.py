"""Shared helpers of the autograder tests: building submissions from specs."""

from __future__ import annotations

import inspect
import os
import textwrap

from autograder import specs

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SUBMISSIONS = os.path.join(REPO, "submissions")
HOSTILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hostile")


def solution_path(exercise: str) -> str:
    return os.path.join(SUBMISSIONS, f"{exercise}_solution.py")


def solution_source(exercise: str) -> str:
    with open(solution_path(exercise), encoding="utf-8") as f:
        return f.read()


def mistake_source(exercise: str, function: str, mistake) -> str:
    """The reference solution with ``function`` replaced by the mistake's wrong version."""
    wrong = textwrap.dedent(inspect.getsource(mistake.wrong))
    return (solution_source(exercise) + "\n\n" + wrong + f"\n\n{function} = {mistake.wrong.__name__}\n")


def solved_exercises():
    """The exercises that have a spec module *and* a bundled solution ``submissions/exNN_solution.py``."""
    return [e for e in specs.available() if os.path.exists(solution_path(e))]


def all_mistakes():
    """``[(exercise, function, mistake)]`` for every known mistake of every solved spec."""
    out = []
    for exercise in solved_exercises():
        for g in specs.load(exercise).functions:
            for m in g.mistakes:
                out.append((exercise, g.name, m))
    return out
