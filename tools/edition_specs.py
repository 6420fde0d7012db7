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

Anything else ``__init__.py`` takes from answers.py, a ``public.py`` that imports answers, or a
spec that is not such a package stops the release (:class:`SpecError`).  Nothing is rewritten:
what a student reads of a spec is the instructor's own text.
"""

from __future__ import annotations

import ast
import importlib
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent / "edition"))

import recorded  # noqa: E402  (the codec; shipped as autograder/specs/_recorded.py)

#: The files of a spec package; the edition copies the first two and writes the third.
PACKAGE_FILES = ("__init__.py", "public.py", "answers.py")


class SpecError(ValueError):
    """A spec has a shape the edition cannot ship without its answers."""


def _result(call):
    """``{"value": ...}`` or ``{"raises": class name}`` of ``call()``."""
    try:
        return {"value": recorded.encode(call())}
    except Exception as exc:  # noqa: BLE001 - a known mistake may raise, as the student's code would
        return {"raises": type(exc).__name__}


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
    """Write the edition's ``autograder/specs/`` into ``dest`` (``__init__``, ``base``, ``_recorded``, ``exNN/``)."""
    from autograder import specs

    dest.mkdir(parents=True, exist_ok=True)
    source_dir = ROOT / "autograder" / "specs"
    for name in ("__init__.py", "base.py"):
        (dest / name).write_text((source_dir / name).read_text(encoding="utf-8"), encoding="utf-8")
    (dest / "_recorded.py").write_text(Path(recorded.__file__).read_text(encoding="utf-8"), encoding="utf-8")
    written = []
    for exercise in specs.available():
        if not (source_dir / exercise).is_dir():
            raise SpecError(f"{exercise}: a spec is a package exNN/ ({', '.join(PACKAGE_FILES)}; "
                            f"autograder/specs/README.md)")
        write_package(exercise, source_dir / exercise, dest / exercise)
        written.append(exercise)
    return written
