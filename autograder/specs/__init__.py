"""Exercise specifications, one module per exercise: ``exNN.py`` defining ``SPEC``.

Adding an exercise is dropping in one file (see ``autograder/README.md``,
"Adding a spec module"): the registry below finds every module whose name is
``ex`` followed by two digits, so nothing else needs to change.
"""

from __future__ import annotations

import importlib
import pkgutil
import re

from .base import Spec

_ID = re.compile(r"^ex\d\d$")


def available() -> list[str]:
    """The exercise ids that have a spec module, sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if _ID.match(m.name))


def load(exercise: str) -> Spec:
    """The :class:`~autograder.specs.base.Spec` of ``exercise`` (e.g. ``"ex01"``).

    Raises
    ------
    KeyError
        When there is no spec module for that id.
    """
    if not _ID.match(exercise or "") or exercise not in available():
        raise KeyError(exercise)
    spec = importlib.import_module(f"{__name__}.{exercise}").SPEC
    if spec.exercise != exercise:
        raise ValueError(f"specs/{exercise}.py defines SPEC for {spec.exercise!r}")
    return spec
