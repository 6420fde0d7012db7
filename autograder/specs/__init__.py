"""Exercise specifications, one package per exercise: ``exNN/`` whose ``__init__.py`` defines ``SPEC``.

Adding an exercise is dropping in one package (see ``autograder/specs/README.md``): ``exNN/__init__.py``
(the :class:`~autograder.specs.base.Spec`), ``exNN/public.py`` (what a student may read) and
``exNN/answers.py`` (what only the grader knows).  The registry below finds every package whose
name is ``ex`` followed by two digits, so nothing else needs to change.
"""

from __future__ import annotations

import importlib
import pkgutil
import re

from .base import Spec

_ID = re.compile(r"^ex\d\d$")


def available() -> list[str]:
    """The exercise ids that have a spec package ``exNN/``, sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if m.ispkg and _ID.match(m.name))


def load(exercise: str) -> Spec:
    """The :class:`~autograder.specs.base.Spec` of ``exercise`` (e.g. ``"ex01"``).

    Raises
    ------
    KeyError
        When there is no spec for that id.
    """
    if not _ID.match(exercise or "") or exercise not in available():
        raise KeyError(exercise)
    spec = importlib.import_module(f"{__name__}.{exercise}").SPEC
    if spec.exercise != exercise:
        raise ValueError(f"specs/{exercise} defines SPEC for {spec.exercise!r}")
    return spec
