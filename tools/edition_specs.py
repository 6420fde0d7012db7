"""The student edition's exercise specifications: the instructor's specs without any answer.

The self-check (``from autograder import check``) needs ``autograder/specs/``: the public cases,
the comparisons and the known mistakes.  A spec package ``exNN/`` keeps them apart from the
answers (``autograder/specs/README.md``), so :func:`write_specs` copies its ``__init__.py`` and
``public.py`` as they are and writes an ``answers.py`` of recorded values in place of the
instructor's (:func:`answers_source`): the same names that ``__init__.py`` takes from answers.py,
each a look-up of what it gives on the public cases (``tools/edition/recorded.py``, shipped as
``autograder/specs/_recorded.py``):

- a generator of hidden cases (``generate=``) returns none;
- an ``expected=`` callable returns the recorded expected values;
- the wrong versions (a :class:`~autograder.specs.base.WrongVersions`) return their recorded
  values (a symbolic one: its numbers at the case's points);
- the pictures (``Spec.draw``) are None.

Anything else ``__init__.py`` takes from answers.py stops the release (:class:`SpecError`).

A spec that is still a module ``exNN.py`` (the older layout) is rewritten instead, as before:
``expected=`` and the known mistakes become recorded values, ``generate=`` and ``draw=`` go,
the helpers the comparisons still need are rewritten on kinelib (:data:`OVERRIDES`), and what is
left must be exactly the reviewed list :data:`KEPT`.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent / "edition"))

import recorded  # noqa: E402  (the codec; shipped as autograder/specs/_recorded.py)

#: Helpers that the edition's comparisons still use, rewritten on kinelib (or on the recorded values).
OVERRIDES = {}

#: What each edition module keeps besides the recorded mistakes (reviewed: comparisons, judges,
#: detectors, public inputs, constants, imports).  A change here is a review of the new code.
KEPT = {}

#: Names of the statements the edition adds to every module.
_ADDED = {"_recorded", "_REC"}


class SpecError(ValueError):
    """A spec module has a shape the edition cannot rewrite safely (or an unreviewed change)."""


# ----------------------------------------------------------------------------- recording


def _result(call):
    """``{"value": ...}`` or ``{"raises": class name}`` of ``call()``."""
    try:
        return {"value": recorded.encode(call())}
    except Exception as exc:  # noqa: BLE001 - a known mistake may raise, as the student's code would
        return {"raises": type(exc).__name__}


def _numbers_at_points(fn, args, points_at):
    """A symbolic function's numbers at a case's points, as the instructor's ex02 ``_detector`` computes them."""
    import sympy

    symbols = [sympy.Symbol(a.name, real=True) for a in args]
    value = fn(*symbols)
    numbers = []
    for point in points_at(args):
        mapping = {s: point[s.name] for s in symbols}
        numbers.append(np.asarray(sympy.Matrix(value).subs(mapping).evalf(), dtype=float))
    return np.array(numbers)


def wrong_functions(spec, module) -> dict:
    """``{name: function}`` of every known mistake; each must be a module-level function of ``module``."""
    out = {}
    for g in spec.functions:
        for m in g.mistakes:
            name = getattr(m.wrong, "__name__", "")
            if getattr(module, name, None) is not m.wrong:
                raise SpecError(f"{spec.exercise}.{g.name}: mistake {m.name!r} is not a module-level function "
                                f"(the edition records mistakes by their function's name)")
            out[name] = m.wrong
    return out


def record(spec, module) -> dict:
    """The data of the edition's module: expected values, mistakes' values and public cases (public cases only)."""
    data = {"exercise": spec.exercise, "expected": {}, "wrong": {}, "public": {}}
    for g in spec.functions:
        cases = [tuple(a) for a in g.public]
        data["public"][g.name] = [recorded.encode(a) for a in cases]
        for a, back in zip(cases, data["public"][g.name]):
            if recorded.key(recorded.decode(back)) != recorded.key(a):
                raise SpecError(f"{spec.exercise}.{g.name}: a public case that does not survive recording: {a!r}")
        data["expected"][g.name] = {recorded.key(a): {"value": recorded.encode(g.expected_value(a))} for a in cases}
        for m in g.mistakes:
            if g.points_at is not None and m.detect is None:
                raise SpecError(f"{spec.exercise}.{g.name}: a symbolic mistake without detect= cannot be recorded")
            table = data["wrong"].setdefault(m.wrong.__name__, {})
            for a in cases:
                if g.points_at is not None:
                    table[recorded.key(a)] = _result(lambda: _numbers_at_points(m.wrong, a, g.points_at))
                else:
                    table[recorded.key(a)] = _result(lambda: m.wrong(*a))
    return data


# ----------------------------------------------------------------------------- rewriting the source


class _Scrub(ast.NodeTransformer):
    """``Graded(expected=..., generate=...)`` and ``Spec(draw=...)`` without the code they name."""

    def visit_Call(self, node):
        self.generic_visit(node)
        name = node.func.id if isinstance(node.func, ast.Name) else getattr(node.func, "attr", None)
        if name == "Graded":
            if node.args:
                raise SpecError("Graded(...) with positional arguments: use keywords")
            for kw in node.keywords:
                if kw.arg == "expected":
                    kw.value = ast.Attribute(ast.Name("_REC", ast.Load()), "recorded_below", ast.Load())
                elif kw.arg == "generate":
                    kw.value = ast.Attribute(ast.Name("_REC", ast.Load()), "no_hidden_cases", ast.Load())
        elif name == "Spec":
            for kw in node.keywords:
                if kw.arg == "draw":
                    kw.value = ast.Constant(None)
        return node


def _bound(stmt) -> set:
    """The names a top-level statement binds."""
    if isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
        return {stmt.name}
    if isinstance(stmt, ast.ImportFrom) and stmt.module == "__future__":
        return {"__future__"}
    if isinstance(stmt, (ast.Import, ast.ImportFrom)):
        return {(a.asname or a.name).split(".")[0] for a in stmt.names}
    if isinstance(stmt, (ast.Assign, ast.AnnAssign)):
        targets = stmt.targets if isinstance(stmt, ast.Assign) else [stmt.target]
        return {n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name)}
    return set()


def _used(stmt) -> set:
    """Every name a statement mentions (an over-approximation: it only keeps more)."""
    return {n.id for n in ast.walk(stmt) if isinstance(n, ast.Name)}


def _live(body: list) -> list:
    """``body`` without the statements (and imported names) that nothing reachable from ``SPEC`` uses."""
    roots = [s for s in body if "SPEC" in _bound(s) or isinstance(s, ast.ImportFrom) and s.module == "__future__"]
    live, kept = set(), {id(s) for s in roots}
    for s in roots:
        live |= _used(s)
    changed = True
    while changed:
        changed = False
        for s in body:
            if id(s) not in kept and _bound(s) & live:
                kept.add(id(s))
                live |= _used(s)
                changed = True
    out = []
    for s in body:
        if id(s) not in kept:
            continue
        future = isinstance(s, ast.ImportFrom) and s.module == "__future__"
        if isinstance(s, (ast.Import, ast.ImportFrom)) and not future:
            s.names = [a for a in s.names if (a.asname or a.name).split(".")[0] in live]
        out.append(s)
    return out


def _override(exercise: str, name: str, text: str) -> list:
    stmts = ast.parse(text.strip() + "\n").body
    if name not in set().union(*(_bound(s) for s in stmts)):
        raise SpecError(f"{exercise}: the override of {name} does not define {name}")
    return stmts


def edition_source(exercise: str, source: str, wrong_names, data: dict, overrides=None) -> str:
    """The edition's text of spec module ``exercise`` (see the module's docstring)."""
    overrides = OVERRIDES.get(exercise, {}) if overrides is None else overrides
    tree = _Scrub().visit(ast.parse(source))
    body = list(tree.body)
    doc = ast.get_docstring(tree)
    if doc is not None:
        body = body[1:]
    if any(not _bound(s) for s in body):
        raise SpecError(f"{exercise}: a top-level statement that binds no name (the edition cannot tell its use)")
    missing = set(overrides) - set().union(*(_bound(s) for s in body))
    if missing:
        raise SpecError(f"{exercise}: OVERRIDES name {sorted(missing)}, which the module no longer defines")
    new_body = []
    for s in body:
        replaced = sorted(_bound(s) & set(overrides))
        if isinstance(s, ast.FunctionDef) and s.name in wrong_names:
            new_body += ast.parse(f"{s.name} = _REC.wrong({s.name!r})").body
        elif replaced:
            new_body += [stmt for name in replaced for stmt in _override(exercise, name, overrides[name])]
        else:
            new_body.append(s)
        if "SPEC" in _bound(s):
            new_body += ast.parse("SPEC = _REC.freeze(SPEC)").body
    last_import = max(k for k, s in enumerate(new_body) if isinstance(s, (ast.Import, ast.ImportFrom)))
    text = json.dumps(data, sort_keys=True)
    new_body[last_import + 1:last_import + 1] = ast.parse(
        f"from . import _recorded\n_REC = _recorded.Recorded({text!r})\n").body
    body = _live(new_body)
    kept = set().union(*(_bound(s) for s in body)) - set(wrong_names) - _ADDED - {"__future__"}
    if exercise in KEPT and kept != KEPT[exercise]:
        raise SpecError(f"{exercise}: the student edition would keep {sorted(kept - KEPT[exercise])} and drop "
                        f"{sorted(KEPT[exercise] - kept)}; review them (answers?) and update KEPT or OVERRIDES "
                        f"in tools/edition_specs.py")
    title = (doc or exercise).strip().split("\n\n")[0]   # the summary paragraph
    tree.body = [ast.Expr(ast.Constant(f"{title}\n\nThe student edition's spec (generated by tools/release.py from the "
                                       f"instructor's): public cases only, expected values and known mistakes "
                                       f"recorded (autograder/specs/_recorded.py).\n"))] + body
    out = ast.unparse(ast.fix_missing_locations(tree)) + "\n"
    compile(out, f"{exercise}.py", "exec")
    return f"# Generated by tools/release.py for the student edition; do not edit.\n{out}"


# ----------------------------------------------------------------------------- spec packages

#: The files of a spec package; the edition copies the first two and writes the third.
PACKAGE_FILES = ("__init__.py", "public.py", "answers.py")


def answers_names(init_source: str, exercise: str = "") -> list[str]:
    """The names an ``exNN/__init__.py`` takes from ``answers``, in order (``answers.X`` or ``from .answers import X``)."""
    tree = ast.parse(init_source)
    aliases, names = set(), []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module is None:
            aliases |= {a.asname or a.name for a in node.names if a.name == "answers"}
        elif isinstance(node, ast.ImportFrom) and node.level == 1 and node.module == "answers":
            for a in node.names:
                if a.asname not in (None, a.name):
                    raise SpecError(f"{exercise}: from .answers import {a.name} as {a.asname}: keep the name")
                names.append(a.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)) and "answers" in ast.unparse(node):
            raise SpecError(f"{exercise}: __init__.py imports answers in a way the edition cannot follow")
    attributes = sorted((n.lineno, n.col_offset, n.attr, id(n.value)) for n in ast.walk(tree)
                        if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id in aliases)
    through = {ident for *_, ident in attributes}
    if any(isinstance(n, ast.Name) and n.id in aliases and id(n) not in through for n in ast.walk(tree)):
        raise SpecError(f"{exercise}: __init__.py uses the module answers itself; take names from it")
    names += [attr for _, _, attr, _ in attributes]
    return list(dict.fromkeys(names))


def _kind(spec, name: str, obj) -> str:
    """What ``answers.<name>`` is to ``spec``: "wrong", "generate", "expected" or "draw"."""
    from autograder.specs.base import WrongVersions

    if isinstance(obj, WrongVersions):
        return "wrong"
    if obj is not None and obj is spec.draw:
        return "draw"
    uses = {kind for g in spec.functions for kind, fn in (("generate", g.generate), ("expected", g.expected))
            if fn is obj}
    if len(uses) == 1:
        return uses.pop()
    raise SpecError(f"{spec.exercise}: __init__.py takes answers.{name} ({type(obj).__name__}), which is not a "
                    f"generator, an expected= callable, the WrongVersions or draw of SPEC: the edition cannot "
                    f"record it (move it to public.py if a student may read it)")


def record_answers(spec, answers, names) -> tuple[dict, dict]:
    """``(kinds, data)``: what each name of answers.py is, and the values the edition's answers.py records."""
    kinds = {name: _kind(spec, name, getattr(answers, name)) for name in names}
    data = {"exercise": spec.exercise, "expected": {}, "wrong": {}}
    graded = {g.name: g for g in spec.functions}
    for name, kind in kinds.items():
        obj = getattr(answers, name)
        if kind == "expected":
            table = data["expected"][name] = {}
            for g in spec.functions:
                if g.expected is obj:
                    for a in (tuple(c) for c in g.public):
                        table[recorded.key(a)] = {"value": recorded.encode(g.expected_value(a))}
        elif kind == "wrong":
            rows = data["wrong"][name] = []
            for (function, mistake), fn in obj.items():
                if function not in graded:
                    raise SpecError(f"{spec.exercise}: answers.{name} has a wrong version of {function}, "
                                    f"which is not graded")
                cases = [tuple(c) for c in graded[function].public]
                rows.append([function, mistake, getattr(fn, "__name__", mistake),
                             {recorded.key(a): _result(lambda: fn(*a)) for a in cases}])
    for g in spec.functions:   # every public case survives recording
        for a in (tuple(c) for c in g.public):
            if recorded.key(recorded.decode(recorded.encode(a))) != recorded.key(a):
                raise SpecError(f"{spec.exercise}.{g.name}: a public case that does not survive recording: {a!r}")
    return kinds, data


def answers_source(exercise: str, kinds: dict, data: dict) -> str:
    """The text of the edition's ``exNN/answers.py``: every name of ``kinds``, a look-up of ``data``."""
    lines = [
        "# Generated by tools/release.py for the student edition; do not edit.",
        f'"""The answers of {exercise} in the student edition: none, only values recorded on the public cases.',
        "",
        "The instructor's answers.py holds the hidden cases, the expected values, the wrong versions",
        "and the pictures; this one has the same names, each a look-up of what it gave on the public",
        "cases when the edition was made (autograder/specs/_recorded.py): no hidden case, no picture.",
        '"""',
        "",
        "from .._recorded import Answers",
        "",
        f"_RECORDED = Answers({json.dumps(data, sort_keys=True)!r})",
        "",
    ]
    for name, kind in kinds.items():
        lines.append({"wrong": f"{name} = _RECORDED.wrong_versions({name!r})",
                      "expected": f"{name} = _RECORDED.expected({name!r})",
                      "generate": f"{name} = _RECORDED.no_hidden_cases",
                      "draw": f"{name} = None"}[kind])
    text = "\n".join(lines) + "\n"
    compile(text, f"{exercise}/answers.py", "exec")
    return text


def write_package(exercise: str, source: Path, dest: Path) -> None:
    """The edition's ``exNN/``: ``__init__.py`` and ``public.py`` as they are, ``answers.py`` recorded."""
    extra = sorted(p.name for p in source.glob("*.py") if p.name not in PACKAGE_FILES)
    missing = [name for name in PACKAGE_FILES if not (source / name).is_file()]
    if extra or missing:
        raise SpecError(f"{exercise}: a spec package is {', '.join(PACKAGE_FILES)}"
                        + (f"; {', '.join(extra)} too" if extra else "") + (f"; no {', '.join(missing)}" if missing else ""))
    public = (source / "public.py").read_text(encoding="utf-8")
    if any(isinstance(n, ast.ImportFrom) and "answers" in (n.module or "") + " ".join(a.name for a in n.names)
           or isinstance(n, ast.Import) and any("answers" in a.name for a in n.names)
           for n in ast.walk(ast.parse(public))):
        raise SpecError(f"{exercise}: public.py imports answers (what a student may read never does)")
    init = (source / "__init__.py").read_text(encoding="utf-8")
    spec = importlib.import_module(f"autograder.specs.{exercise}").SPEC
    answers = importlib.import_module(f"autograder.specs.{exercise}.answers")
    kinds, data = record_answers(spec, answers, answers_names(init, exercise))
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "__init__.py").write_text(init, encoding="utf-8")
    (dest / "public.py").write_text(public, encoding="utf-8")
    (dest / "answers.py").write_text(answers_source(exercise, kinds, data), encoding="utf-8")


def write_specs(dest: Path) -> list[str]:
    """Write the edition's ``autograder/specs/`` into ``dest`` (``__init__``, ``base``, ``_recorded``, ``exNN``)."""
    from autograder import specs

    dest.mkdir(parents=True, exist_ok=True)
    source_dir = ROOT / "autograder" / "specs"
    for name in ("__init__.py", "base.py"):
        (dest / name).write_text((source_dir / name).read_text(encoding="utf-8"), encoding="utf-8")
    (dest / "_recorded.py").write_text(Path(recorded.__file__).read_text(encoding="utf-8"), encoding="utf-8")
    written = []
    for exercise in specs.available():
        if (source_dir / exercise).is_dir():
            write_package(exercise, source_dir / exercise, dest / exercise)
            written.append(exercise)
            continue
        if exercise not in KEPT:
            raise SpecError(f"{exercise}: a new spec module; review it and add it to KEPT in tools/edition_specs.py")
        module = importlib.import_module(f"autograder.specs.{exercise}")
        spec = specs.load(exercise)
        wrongs = wrong_functions(spec, module)
        text = edition_source(exercise, inspect.getsource(module), wrongs, record(spec, module))
        (dest / f"{exercise}.py").write_text(text, encoding="utf-8")
        written.append(exercise)
    return written
