"""The wrong-version corpus (``tests/corpus/exNN.py``) through the grader's scoring.

Every slip must

- lose points: at least two hidden cases fail (every stated rule has two
  hidden cases, so a slip that breaks one cannot slip through on luck), and
  at least one public case fails unless the slip is a hard-coded public case
  (every stated rule has a public case, so the self-check can show it);
- be named by the feedback when the corpus says which mistake it is.

At least 90% of the corpus must be named; the share is printed at the end of
the run (``pytest_terminal_summary`` in ``tests/conftest.py``).
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from autograder import specs  # noqa: E402

from ._corpus import grade, names_given  # noqa: E402

EXERCISES = [e for e in specs.available() if (HERE / f"{e}.py").exists()]
SLIPS = [(e, s) for e in EXERCISES for s in importlib.import_module(f"{__package__}.{e}").SLIPS]
NAMED_SHARE = 0.9
TALLY: dict = {}    # (exercise, function, slip) -> named?, read by tests/conftest.py's summary


@pytest.mark.parametrize("exercise, s", SLIPS, ids=[f"{e}-{s.function}-{s.slip}" for e, s in SLIPS])
def test_slip_loses_points_and_is_named(exercise, s):
    r = grade(exercise, s)
    assert r is not None, "the slip raises NotImplementedError"
    hidden_failing = (r.total - r.public) - (r.passed - r.public_passed)
    public_failing = r.public - r.public_passed
    TALLY[(exercise, s.function, s.slip)] = s.named is not None and s.named in names_given(r)
    assert r.score < r.max_score, r.output
    assert hidden_failing >= 2, f"only {hidden_failing} hidden case(s) show it\n{r.output}"
    if s.passes_public:
        assert public_failing == 0, "a hard-coded public case should pass the public cases"
    else:
        assert public_failing >= 1, f"no public case shows it\n{r.output}"
    if s.named is not None:
        assert s.named in names_given(r), f"expected the mistake {s.named!r}, named {names_given(r)}\n{r.output}"


def test_the_corpus_is_large_and_mostly_named():
    assert len(SLIPS) >= 200, f"{len(SLIPS)} slips; the corpus wants at least 200"
    named = sum(s.named is not None for _, s in SLIPS)
    assert named >= NAMED_SHARE * len(SLIPS), f"{named}/{len(SLIPS)} slips have a named mistake"
    per_exercise = {e: sum(1 for x, _ in SLIPS if x == e) for e in EXERCISES}
    assert all(n >= 10 for n in per_exercise.values()), per_exercise
