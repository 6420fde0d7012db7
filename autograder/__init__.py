"""kinegrade: the course's autograder.

- ``kinegrade SUBMISSION...`` / ``python -m autograder``: grade notebooks and
  ``.py`` files in a sandbox (see ``autograder/README.md``); from Python,
  :func:`autograder.runner.grade`.
- ``from autograder import check``: the one-line self-check of the exercise
  notebooks (public cases, in the student's own kernel).

Importing this package is cheap: nothing heavy loads until it is used.  It
imports nothing of the sandbox's side, so the student edition, which ships
only what ``check()`` imports, needs nothing more than ``selfcheck``'s modules.
"""

__all__ = ["check"]


def check(exercise, *functions, verbose=True):
    """Check your functions on the public cases and print the grader's feedback.

    See :func:`autograder.selfcheck.check`.
    """
    from .selfcheck import check as _check

    return _check(exercise, *functions, verbose=verbose, _depth=2)
