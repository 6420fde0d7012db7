"""kinegrade: the course's autograder.

- ``kinegrade SUBMISSION...`` / ``python -m autograder``: grade notebooks and
  ``.py`` files in a sandbox (see ``autograder/README.md``).
- ``from autograder import check``: the one-line self-check of the exercise
  notebooks (public cases, in the student's own kernel).

Importing this package is cheap: nothing heavy loads until it is used.
"""

__all__ = ["check", "grade"]


def check(exercise, *functions, verbose=True):
    """Check your functions on the public cases and print the grader's feedback.

    See :func:`autograder.selfcheck.check`.
    """
    from .selfcheck import check as _check

    return _check(exercise, *functions, verbose=verbose, _depth=2)


def grade(path, exercise=None, seed=0, **kwargs):
    """Grade one submission file in the sandbox; see :func:`autograder.runner.grade`."""
    from .runner import grade as _grade

    return _grade(path, exercise=exercise, seed=seed, **kwargs)
