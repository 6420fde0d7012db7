"""Honest float32 answers of ex03, ex08 and ex06: the example solution with every graded function
computing in, or returning, float32 (numpy's float32 arrays and scalars).

``source(exercise)`` is a submission's text (the solution's code cells, then the float32 wrappers),
for the in-process grading (``exec``) and for the sandbox (written to ``exNN_float32.py``).  In ex03
and ex06 the inputs are rounded to float32 too (the whole computation starts from float32 data); in
ex08 the targets stay as given (a target rounded to float32 moves by up to 3e-5 mm, off the
boundary of the reach it was chosen on) and the answers are float32.
"""

from __future__ import annotations

from pathlib import Path

import _solution
import nbformat

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = {nbformat.read(p, 4).metadata["kinelib"]["exercise"]: p
             for p in sorted((ROOT / "solutions").glob("[0-9][0-9]_*.ipynb"))}

GRADED = {
    "ex03": ("dh_matrix", "chain_fk", "frame_to_frame", "standard_to_tree"),
    "ex08": ("lift_angle_for_z", "head_angle_to_look_at", "turn_and_drive", "calliope_look_at", "calliope_arm_ik"),
    "ex06": ("matrix_from_axis_angle", "rotation_vector_from_matrix", "matrix_from_rpy", "rpy_from_matrix",
             "matrix_from_quaternion", "quaternion_slerp", "orientation_error"),
}

_WRAPPERS = '''

import numpy as _np


def _to32(x):
    """Inputs as float32: numbers and arrays of numbers; dicts (a tree's matrices) entry by entry."""
    if isinstance(x, dict):
        return {k: _to32(v) for k, v in x.items()}
    if isinstance(x, str) or x is None:
        return x
    try:
        arr = _np.asarray(x, dtype=_np.float32)
    except (TypeError, ValueError):
        return x
    return arr if arr.ndim else _np.float32(arr)


def _out32(value):
    """The answer as float32, in the form the solution gives it (an array, a tuple, a list of tuples)."""
    if isinstance(value, list):
        return [_out32(v) for v in value]
    if isinstance(value, tuple):
        return tuple(_np.float32(v) for v in value)
    arr = _np.asarray(value, dtype=_np.float32)
    return arr if arr.ndim else _np.float32(arr)


def _float32(fn, inputs):
    def wrapped(*args):
        return _out32(fn(*(_to32(a) for a in args) if inputs else args))
    wrapped.__name__ = fn.__name__
    return wrapped

'''


def source(exercise: str) -> str:
    """The float32 submission of ``exercise``: solution cells (no pictures, no checks), then the wrappers."""
    inputs = exercise != "ex08"
    wraps = "\n".join(f"{name} = _float32({name}, {inputs})" for name in GRADED[exercise])
    return _solution.code(NOTEBOOKS[exercise], drop=("from autograder",)) + _WRAPPERS + wraps + "\n"


def functions(exercise: str) -> dict:
    """``{graded name: float32 function}``, defined by executing :func:`source` here."""
    ns: dict = {"__name__": f"float32_{exercise}"}
    exec(compile(source(exercise), f"<{exercise} float32>", "exec"), ns)
    return {name: ns[name] for name in GRADED[exercise]}
