"""The plain-data format between the grader and the sandbox.

Only JSON crosses the trust boundary, never pickle.  The grader encodes the
inputs it chose (:func:`encode`); the sandbox sends back, for each call, one
JSON object describing the student's value, which the grader reads with
:func:`read_value` and nothing else: whatever the object claims beyond a shape,
a flat list of floats, or an exception's type names and message is ignored.

Tags used in the inputs
-----------------------
``{"__nd__": nested list}``
    a float numpy array
``{"__map__": [[key, value], ...]}``
    a dict
``{"__sym__": "name"}``
    a sympy symbol (real), for symbolic exercises
"""

from __future__ import annotations

import json
import math

import numpy as np

from .specs.base import Symbol, Value

#: The largest value (number of floats) a student's function may return.
MAX_ELEMENTS = 10_000
#: The longest line the grader reads from the sandbox (bytes).
MAX_LINE = 2_000_000
_MAX_TYPES = 12
_MAX_TEXT = 400


def encode(obj):
    """Inputs (numbers, strings, None, tuples, lists, dicts, arrays, Symbols) as tagged JSON data."""
    if isinstance(obj, np.ndarray):
        return {"__nd__": obj.astype(float).tolist()}
    if isinstance(obj, Symbol):
        return {"__sym__": obj.name}
    if isinstance(obj, dict):
        return {"__map__": [[encode(k), encode(v)] for k, v in obj.items()]}
    if isinstance(obj, (list, tuple)):
        return [encode(x) for x in obj]
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    if obj is None or isinstance(obj, (bool, int, float, str)):
        return obj
    raise TypeError(f"cannot send {type(obj).__name__} to the sandbox")


def _text(x) -> str:
    return x[:_MAX_TEXT] if isinstance(x, str) else ""


def read_value(obj) -> Value:
    """The :class:`Value` described by one decoded JSON object from the sandbox.

    Anything malformed becomes an "unreadable" value; nothing raises.
    """
    if not isinstance(obj, dict):
        return Value(unreadable=True, message="malformed result")
    kind = obj.get("kind")
    if kind == "none":
        return Value(is_none=True)
    if kind == "error":
        types = obj.get("types")
        if not isinstance(types, list) or not types or not all(isinstance(t, str) for t in types):
            return Value(unreadable=True, message="malformed error")
        return Value(error=[t[:100] for t in types[:_MAX_TYPES]], message=_text(obj.get("message")))
    if kind == "unreadable":
        return Value(unreadable=True, message=_text(obj.get("message")))
    if kind != "array":
        return Value(unreadable=True, message="malformed result")
    shape, data = obj.get("shape"), obj.get("data")
    if (not isinstance(shape, list) or len(shape) > 6
            or not all(type(n) is int and 0 <= n <= MAX_ELEMENTS for n in shape)
            or not isinstance(data, list)):
        return Value(unreadable=True, message="malformed array")
    if math.prod(shape) != len(data) or len(data) > MAX_ELEMENTS:
        return Value(unreadable=True, message="malformed array")
    if not all(type(x) in (int, float) for x in data):
        return Value(unreadable=True, message="malformed array")
    try:
        array = np.array(data, dtype=float).reshape(shape)
    except (OverflowError, ValueError):   # a forged line: an int of hundreds of digits
        return Value(unreadable=True, message="malformed array")
    return Value(array=array)


def parse_line(line: bytes):
    """Decode one line from the sandbox: a dict, or None when it is not valid JSON."""
    if len(line) > MAX_LINE:
        return None
    try:
        obj = json.loads(line.decode("utf-8", errors="replace"))
    except (ValueError, RecursionError):
        return None
    return obj if isinstance(obj, dict) else None
