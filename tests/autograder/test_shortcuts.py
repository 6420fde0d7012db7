"""Shortcuts judged by behaviour: every route to a ruled-out answer loses the credit, honest code keeps it.

Two kinds of shortcut.  A kinelib function that returns a graded value (``general_xy`` for ``rot_z``,
``orientation.matrix_from_axis_angle((0, 0, 1), θ)``): the first test finds every such function
itself, by calling each public kinelib function on each graded function's public cases (with a few
simple adaptations of the arguments and the result), and asks that each one that matches is off
limits (``Graded.off_limits``) or allowed with a reason (``Graded.allowed_equivalents``).  And a
general inverse where the rigid inverse is the point (``base.GENERAL_INVERSES``): graded through
the real grader, every route to numpy's untouched inverse (the module's globals, the dispatcher's
``__wrapped__``, the gufunc under it, ``solve``, ``lstsq``, ``pinv``, ``np.matrix.I``,
``matrix_power(T, -1)``) costs the credit with a sentence naming the call.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import warnings

import numpy as np
import pytest

import kinelib
from autograder import specs
from autograder.child import wire
from autograder.specs.base import Raised, resolve

AXES = (("x", np.array([1.0, 0.0, 0.0])), ("y", np.array([0.0, 1.0, 0.0])), ("z", np.array([0.0, 0.0, 1.0])))
FILLS = (("0", 0.0), ("1", 1.0)) + AXES
#: Modules not walked, and why: they draw (figures, not values).
NOT_WALKED = {"kinelib.display": "drawings: its functions return figures and axes, never a graded value"}


def kinelib_functions() -> dict:
    """``{dotted home name: function}`` of every public function defined in a kinelib module."""
    out = {}
    names = ["kinelib"] + [m.name for m in pkgutil.walk_packages(kinelib.__path__, "kinelib.")]
    for name in names:
        if name in NOT_WALKED or any(part.startswith("_") for part in name.split(".")):
            continue
        module = importlib.import_module(name)
        for attr, obj in vars(module).items():
            if not attr.startswith("_") and inspect.isfunction(obj) and obj.__module__ == name:
                out[f"{name}.{attr}"] = obj
    return out


def _scalar(a) -> bool:
    return isinstance(a, (int, float, np.floating)) and not isinstance(a, bool)


def _positional(fn) -> int:
    try:
        params = inspect.signature(fn).parameters.values()
    except (TypeError, ValueError):
        return 0
    return sum(p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) for p in params)


def argument_adaptations(args: tuple, n_positional: int):
    """``(label, args)``: the same arguments; as one vector; an angle times an axis; the arguments
    placed among filler values (0, 1, an axis) in a longer parameter list."""
    yield "the same arguments", args
    if len(args) > 1 and all(_scalar(a) for a in args):
        yield "the arguments as one vector", (np.array(args, dtype=float),)
    if len(args) == 1 and _scalar(args[0]):
        for axis, e in AXES:
            yield f"the angle times the {axis} axis", (args[0] * e,)
    for k in range(len(args) + 1, min(n_positional, len(args) + 3) + 1):
        for offset in range(k - len(args) + 1):
            for fill_name, fill in FILLS:
                full = [fill] * k
                full[offset:offset + len(args)] = args
                yield f"the arguments at {offset} of {k}, the rest {fill_name}", tuple(full)


def result_adaptations(value):
    """``(label, value)``: as it is; its ``.q``; a 3x3 block made homogeneous; a 4x4's rotation block."""
    yield "", value
    if hasattr(value, "q"):
        yield ".q", value.q
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return
    if arr.shape == (3, 3):
        T = np.eye(4)
        T[:3, :3] = arr
        yield " made 4x4", T
    if arr.shape == (4, 4):
        yield "[:3, :3]", arr[:3, :3]


def _received(g, args, value) -> wire.Value:
    """``value`` as the grader reads it from the sandbox (symbolic answers at their points)."""
    if g.points_at is not None:
        value = wire.evaluate_symbolic(value, g.points_at(args))
    return wire.read_value(wire.parse_line(wire.to_line(wire.encode_value(value))))


def _attempts(fn, args):
    """``{label: value}``: every adaptation of ``fn`` on ``args`` that returned."""
    out = {}
    decoded = wire.decode(wire.encode(list(args)))
    for label, adapted in argument_adaptations(tuple(decoded), _positional(fn)):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                value = fn(*adapted)
        except Exception:  # noqa: BLE001 - an incompatible call is simply no match
            continue
        for rlabel, v in result_adaptations(value):
            out.setdefault(label + rlabel, v)
    return out


def matching_adaptation(g, fn) -> str | None:
    """The first adaptation of ``fn`` whose answer passes ``g``'s judge on every public case, or None."""
    alive = None
    for args in g.public:
        expected = g.expected_value(args)
        if isinstance(expected, Raised):
            continue        # a raise is the task's error path: it says nothing of a shortcut
        passing = set()
        for label, value in _attempts(fn, args).items():
            if alive is not None and label not in alive:
                continue
            try:
                if g.compare(args, expected, _received(g, args, value)).ok:
                    passing.add(label)
            except Exception:  # noqa: BLE001
                continue
        alive = passing if alive is None else alive & passing
        if not alive:
            return None
    return sorted(alive)[0] if alive else None


GRADED = [(ex, g.name) for ex in specs.available() for g in specs.load(ex).functions]


@pytest.fixture(scope="module")
def functions():
    return kinelib_functions()


def _same(a, b) -> bool:
    try:
        return resolve(a) is resolve(b)
    except Exception:  # noqa: BLE001
        return a == b


@pytest.mark.parametrize("exercise, name", GRADED)
def test_every_kinelib_function_that_returns_the_graded_value_is_ruled_out_or_allowed(functions, exercise, name):
    g = specs.load(exercise).function(name)
    allowed = getattr(g, "allowed_equivalents", {})
    unexplained = []
    for dotted, fn in functions.items():
        how = matching_adaptation(g, fn)
        if how is None:
            continue
        if any(_same(dotted, o) for o in g.off_limits) or any(_same(dotted, a) for a in allowed):
            continue
        unexplained.append(f"{dotted} ({how})")
    assert not unexplained, (f"{exercise}.{name}: these kinelib functions return the graded value on every "
                             f"public case; add each to off_limits, or to allowed_equivalents with the reason: "
                             f"{unexplained}")


# ----------------------------------------------------------------------------- through the real grader

from autograder import launcher, runner  # noqa: E402

from _ag_helpers import solution_source  # noqa: E402

#: ``{route: (the body of invert_transform(T), the call the feedback must name)}``: each runs a
#: general inverse (numpy's untouched one, if any route had kept it).
INVERSE_ROUTES = {
    "module globals": ("fns = [v for k, v in vars(np.linalg._linalg).items() if k.startswith('__kinegrade')]\n"
                       "    return (fns[0] if fns else np.linalg.inv)(T)", "np.linalg.inv"),
    "__wrapped__": ("return np.linalg.inv.__wrapped__(T)", "np.linalg.inv"),
    "_implementation": ("return np.linalg.inv._implementation(T)", "np.linalg.inv"),
    "the gufunc": ("import numpy.linalg._umath_linalg as u\n    return u.inv(T, signature='d->d')", "np.linalg.inv"),
    "solve(T, I)": ("return np.linalg.solve(T, np.eye(4))", "np.linalg.solve"),
    "solve, column by column": ("return np.column_stack([np.linalg.solve(T, e) for e in np.eye(4)])",
                                "np.linalg.solve"),
    "lstsq": ("return np.linalg.lstsq(T, np.eye(4), rcond=None)[0]", "np.linalg.lstsq"),
    "pinv": ("return np.linalg.pinv(T)", "np.linalg.pinv"),
    "np.matrix.I": ("return np.asarray(np.matrix(T).I)", "np.linalg.inv"),
    "matrix_power(T, -1)": ("return np.linalg.matrix_power(T, -1)", "np.linalg.inv"),
}


def _grade(tmp_path, name: str, source: str, mode: str = "fallback"):
    """The real grader's report on the ex01 solution with ``source`` appended (its definitions win)."""
    path = tmp_path / f"ex01_{name}.py"
    path.write_text(solution_source("ex01") + "\n\n" + source, encoding="utf-8")
    return runner.grade(str(path), mode=mode)


def _tests(report) -> dict:
    return {t.name: t for t in report.tests}


def _needs(mode: str):
    if mode == "bwrap" and launcher.mode() != "bwrap":
        pytest.skip("bubblewrap is not available here")


@pytest.mark.parametrize("route", sorted(INVERSE_ROUTES))
def test_every_route_to_a_general_inverse_costs_the_credit_and_names_the_call(tmp_path, route):
    body, named = INVERSE_ROUTES[route]
    slug = "".join(c if c.isalnum() else "_" for c in route)
    report = _grade(tmp_path, f"inverse_{slug}", f"def invert_transform(T):\n    T = np.asarray(T, dtype=float)\n"
                                                 f"    {body}\n")
    tests = _tests(report)
    inv = tests["invert_transform"]
    assert inv.passed == inv.total, inv.output        # the answer is right: only the route costs it
    assert inv.score == 0, inv.output
    assert f"calls {named}" in inv.output and "rules out" in inv.output, inv.output
    assert report.score == 8.0, [(t.name, t.score) for t in report.tests]


def test_the_spied_functions_code_cannot_be_read_back(tmp_path):
    """The spy's original is a constant of its code: reading ``__code__`` is refused, by name."""
    report = _grade(tmp_path, "inverse_code", "def invert_transform(T):\n"
                                               "    code = np.linalg.inv._implementation.__code__\n"
                                               "    return [c for c in code.co_consts if callable(c)][-1](T)\n")
    inv = _tests(report)["invert_transform"]
    assert inv.score == 0 and inv.passed == 0
    assert "PermissionError" in inv.output and "the grader watches" in inv.output, inv.output


@pytest.mark.parametrize("mode", ["fallback", "bwrap"])
def test_the_honest_solution_keeps_full_marks_and_inv_stays_allowed_elsewhere(tmp_path, mode):
    """np.linalg.inv where the task allows it (here: rotate_about checks its answer with it) costs nothing."""
    _needs(mode)
    report = _grade(tmp_path, "honest_inv", (
        "_rotate_about = rotate_about\n\n"
        "def rotate_about(p, theta):\n"
        "    T = _rotate_about(p, theta)\n"
        "    assert np.allclose(np.linalg.inv(T) @ T, np.eye(4)) and np.allclose(np.linalg.solve(T, T), np.eye(4))\n"
        "    return T\n"), mode=mode)
    assert report.score == 10.0, [(t.name, t.score, t.output) for t in report.tests]


def test_in_bubblewrap_the_module_global_route_costs_the_credit_too(tmp_path):
    _needs("bwrap")
    body, named = INVERSE_ROUTES["module globals"]
    report = _grade(tmp_path, "inverse_globals_bwrap", f"def invert_transform(T):\n    {body}\n", mode="bwrap")
    inv = _tests(report)["invert_transform"]
    assert inv.score == 0 and f"calls {named}" in inv.output, inv.output


def test_rotations_and_translations_from_kinelibs_equivalents_earn_nothing(tmp_path):
    """rot_z as general_xy(θ), translate as general_xy(0, d), rot_x as dh_matrix(0, 0, 0, θ): no credit, named."""
    report = _grade(tmp_path, "equivalents", (
        "import kinelib\n\n"
        "def translate(dx, dy, dz):\n    return kinelib.general_xy(0.0, dx, dy, dz)\n\n"
        "def rot_x(theta):\n    return kinelib.dh_matrix(0.0, 0.0, 0.0, theta)\n\n"
        "def rot_z(theta):\n    return kinelib.general_xy(theta)\n"))
    tests = _tests(report)
    assert (tests["translate"].score, tests["rot_x"].score, tests["rot_z"].score) == (0, 0, 0)
    assert "kinelib.general_xy" in tests["rot_z"].output and "off limits" in tests["rot_z"].output
    assert "kinelib.dh_matrix" in tests["rot_x"].output
    assert tests["rot_y"].score == 1 and tests["invert_transform"].score == 2


@pytest.mark.parametrize("mode", ["fallback", "bwrap"])
def test_a_library_imported_under_a_built_name_is_not_there_to_dodge_its_spies(tmp_path, mode):
    """sympy is spied on only when the harness imported it (the source names it); otherwise it is hidden.

    A name built at run time dodges the source check that preloads sympy, so
    the workers cannot read sympy's folder at all (Landlock; in the root
    fallback an empty mount over it): the inverse raises or is empty, never
    an unspied answer.  The honest functions keep their points.
    """
    _needs(mode)
    source = ('import importlib\n\n\ndef invert_transform(T):\n'
              '    lib = importlib.import_module("sym" + "py")\n'
              '    return np.array(getattr(lib, "Mat" + "rix")(T).inv(), dtype=float)\n')
    tests = _tests(_grade(tmp_path, "built_name", source, mode))
    assert tests["invert_transform"].score == 0 and tests["invert_transform"].passed == 0
    assert all(t.score == t.max_score for name, t in tests.items() if name != "invert_transform")
