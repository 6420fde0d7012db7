"""Recorded values of the student edition's exercise specifications.

The student edition's specs contain no executable version of any graded function, right or
wrong.  A spec package ``exNN/`` ships its ``__init__.py`` and ``public.py`` as they are and an
``answers.py`` written by ``tools/release.py`` in place of the instructor's: the same names,
each a look-up of values computed when the edition was made and stored as data here:

- the expected value of every public case (an ``expected=`` callable of answers.py);
- the value each wrong version (``answers.WRONG``) gives on those cases (for a symbolic answer:
  its numbers at the case's points), so that the feedback still names the mistake;
- no hidden case (every generator returns none) and no picture.

The comparisons, the judges and the known mistakes' names and hints are the instructor's own
code and text (``public.py``).
"""

from __future__ import annotations

import json

import numpy as np

__all__ = ["Answers", "NotRecorded", "encode", "decode", "key", "no_hidden_cases"]


class NotRecorded(LookupError):
    """Asked for a value the edition did not record (not a public case)."""


# ----------------------------------------------------------------------------- the codec


def encode(obj):
    """``obj`` as plain JSON data, types kept (tuple, ndarray and its dtype, numpy scalar, Raised, Symbol)."""
    from autograder.specs.base import Raised, Symbol

    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, np.ndarray):
        return {"__ndarray__": obj.tolist(), "dtype": str(obj.dtype)}
    if isinstance(obj, np.generic):
        return {"__npscalar__": obj.item(), "dtype": str(obj.dtype)}
    if isinstance(obj, (int, float)):
        return obj
    if isinstance(obj, tuple):
        return {"__tuple__": [encode(x) for x in obj]}
    if isinstance(obj, list):
        return [encode(x) for x in obj]
    if isinstance(obj, dict):
        return {"__dict__": [[encode(k), encode(v)] for k, v in obj.items()]}
    if isinstance(obj, Raised):
        return {"__raised__": obj.name}
    if isinstance(obj, Symbol):
        return {"__symbol__": obj.name}
    raise TypeError(f"cannot record a {type(obj).__name__}")


def decode(data):
    """The inverse of :func:`encode`."""
    from autograder.specs.base import Raised, Symbol

    if isinstance(data, list):
        return [decode(x) for x in data]
    if not isinstance(data, dict):
        return data
    if "__ndarray__" in data:
        return np.array(data["__ndarray__"], dtype=data["dtype"])
    if "__npscalar__" in data:
        return np.dtype(data["dtype"]).type(data["__npscalar__"])
    if "__tuple__" in data:
        return tuple(decode(x) for x in data["__tuple__"])
    if "__dict__" in data:
        return {decode(k): decode(v) for k, v in data["__dict__"]}
    if "__raised__" in data:
        return Raised(data["__raised__"])
    if "__symbol__" in data:
        return Symbol(data["__symbol__"])
    raise ValueError(f"not a recorded value: {sorted(data)}")


def key(args) -> str:
    """The canonical text of a case's arguments."""
    return json.dumps(encode(tuple(args)), sort_keys=True)


def _close(a, b) -> bool:
    """The same arguments up to round-off (a platform's last bit of sin and cos): same structure, close numbers."""
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return list(a) == list(b) and all(_close(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.shape == b.shape
                and a.dtype == b.dtype and bool(np.allclose(a, b, rtol=1e-12, atol=1e-12)))
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= 1e-12 * (1.0 + abs(a))
    return type(a) is type(b) and a == b


# ----------------------------------------------------------------------------- the recorded functions


def _raise(name: str):
    """Raise an exception whose class is called ``name`` (what the recorded function raised)."""
    raise type(name, (Exception,), {})(f"{name} (recorded)")


class RecordedFunction:
    """A function known only by its recorded results: ``f(*args)`` for a recorded ``args``.

    Each result is ``{"value": encoded}`` or ``{"raises": class name}``.
    """

    def __init__(self, name: str, results: dict):
        self.__name__ = self.__qualname__ = name
        self._results = results

    def __call__(self, *args):
        result = self._results.get(key(args))
        if result is None:   # computed here with another last bit: the recorded case it is
            near = [k for k in self._results if _close(decode(json.loads(k)), tuple(args))]
            if len(near) != 1:
                raise NotRecorded(f"{self.__name__}: the student edition records the public cases only")
            result = self._results[near[0]]
        if "raises" in result:
            _raise(result["raises"])
        return decode(result["value"])

    def __repr__(self):
        return f"<recorded {self.__name__}>"


def no_hidden_cases(rng):
    """A generator of hidden cases in the student edition: none."""
    return []


class Answers:
    """The recorded answers.py of one spec package (the JSON text ``tools/release.py`` wrote).

    ``{"exercise", "expected": {name: {case key: result}}, "wrong": {name: [[function, mistake,
    function name, {case key: result}], ...]}}``; a result is ``{"value": encoded}`` or
    ``{"raises": class name}``.
    """

    no_hidden_cases = staticmethod(no_hidden_cases)

    def __init__(self, text: str):
        data = json.loads(text)
        self.exercise = data["exercise"]
        self._expected = data["expected"]
        self._wrong = data["wrong"]

    def expected(self, name: str) -> RecordedFunction:
        """The ``expected=`` callable ``name`` of answers.py, as recorded on the public cases."""
        return RecordedFunction(name, self._expected[name])

    def wrong_versions(self, name: str):
        """The :class:`~autograder.specs.base.WrongVersions` ``name`` of answers.py, each as recorded."""
        from autograder.specs.base import WrongVersions

        out = WrongVersions()
        for function, mistake, fn_name, results in self._wrong[name]:
            out[(function, mistake)] = RecordedFunction(fn_name, results)
        return out
