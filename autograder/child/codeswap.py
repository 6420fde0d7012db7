"""Swapping a function's code for a forwarder: kinelib's tripwires, and the spies on ruled-out calls.

Runs in the sandbox (``autograder/child/``: the standard library only), and in
the student's kernel for the self-check's spies.  Replacing ``fn.__code__``
changes what the function object does without changing the object, so every
route to it (aliases, ``from kinelib import rot_z``, kinelib's own internal
calls) now goes through the new code.

In a worker the record of a call is the operating system's, not :data:`USED`:
student code runs in the same process and can empty any Python set.  Once the
worker has its result channel (:func:`open_record`), each forwarder writes
``{"event": "used", "name": ...}`` to it before the call goes on, with
``os.write``, ``os.fstat`` and ``os._exit`` held as constants of its code; a
line written to a pipe cannot be taken back.  :data:`USED` stays for the
self-check (:class:`Spies`) and the case line's own list, a courtesy.
"""

from __future__ import annotations

import functools
import os
import sys
import types

__all__ = ["ReferenceOffLimits", "USED", "WATCHED", "RECORD_FAILED", "Spies", "forwarding_code", "install_tripwires",
           "install_spies", "open_record", "python_function", "used_line"]

#: The tripwired names called since the harness last cleared it.
USED: set = set()
#: Source files of the tripwired functions (the audit hook refuses to open them).
ORIGIN_FILES: set = set()
#: ``{id: object}`` of every function whose code holds what a spy forwards to (the spied functions,
#: the stand-ins of compiled routines): the audit hook refuses to read their ``__code__``.
WATCHED: dict = {}

# Placeholders a forwarder's source names and its code object's constants replace: what the
# forwarder calls is a constant of its code, never a module global (a student can rebind a global,
# ``np.linalg._linalg.__kinegrade_spy__ = ...``) and never a global holding the original (the
# untouched ``inv`` that a student could call).
_RECORD = "\x00kinegrade:record"
_ORIGINAL = "\x00kinegrade:original"
# ... and what a worker's forwarders write with (:func:`open_record`): each is a constant of the code.
_WRITE, _FSTAT, _EXIT, _FD, _LINE, _LEN, _SAME, _IDENT, _SPAN, _STATUS, _OSERROR = (
    f"\x00kinegrade:{n}" for n in ("write", "fstat", "exit", "fd", "line", "len", "same", "ident", "span", "status",
                                    "oserror"))

# Bound when this module is imported (in the harness, before any student code): a forwarder holds
# these objects themselves, so a student's ``os.write = ...`` changes nothing it does.
_os_write, _os_fstat, _os_exit = os.write, os.fstat, os._exit

#: Exit status of a worker whose record of ruled-out calls could not be written to its own channel
#: (its descriptor 3 was replaced): the grader gives the function no credit.
RECORD_FAILED = 71
#: Every forwarder this process installed, so that :func:`open_record` can rebuild it:
#: ``[(function, dotted name, what it calls, number of free variables)]`` (what it calls is the
#: original of a spy, or None for a tripwire).  In install order: a later spy's original may be a
#: copy of an earlier forwarder.
_FORWARDERS: list = []

#: The compiled routines under numpy's general inverses (gufuncs and LAPACK calls): spying on the
#: Python function alone leaves them callable as ``numpy.linalg._umath_linalg.inv(T)``.  Their module
#: attribute is replaced by a spy (a ufunc cannot be changed in place), so numpy's own Python
#: functions, which look them up there at each call, go through it too.  ``pinv`` has none: under
#: it is the SVD, which is ``np.linalg.svd`` itself, allowed.
LOWER_LEVEL = {
    "numpy.linalg.inv": (("numpy.linalg._umath_linalg", "inv"),),
    "numpy.linalg.solve": (("numpy.linalg._umath_linalg", "solve"), ("numpy.linalg._umath_linalg", "solve1")),
    "numpy.linalg.lstsq": (("numpy.linalg._umath_linalg", "lstsq"), ("numpy.linalg.lapack_lite", "dgelsd"),
                           ("numpy.linalg.lapack_lite", "zgelsd")),
}


class ReferenceOffLimits(BaseException):
    """Raised by a kinelib function that the exercise asks the student to write."""


def _with_constants(code, constants: dict):
    """``code`` (and the code objects inside it) with each placeholder constant replaced by its object."""
    consts = tuple(_with_constants(c, constants) if isinstance(c, types.CodeType)
                   else constants.get(c, c) if type(c) is str else c for c in code.co_consts)
    return code.replace(co_consts=consts)


def forwarding_code(call: str, n_free: int, label: str, constants: dict | None = None, prelude=()):
    """A code object whose function returns ``call`` (an expression over ``args``, ``kwargs``).

    It has ``n_free`` free variables, so it can replace the ``__code__`` of any
    function, closures included: the function object (and every name bound to
    it) stays the same, only its behaviour changes.  ``constants`` maps string
    literals of ``call`` to the objects the code holds in their place (called
    as ``"placeholder"(...)``): reaching them takes reading ``__code__``.
    ``prelude`` (lines of statements) runs first; the whole body is then given
    one line number, so that a trace function, which can only jump to the start
    of a line, cannot jump over any part of it.  The text is compiled once
    (:func:`_compiled`); only the constants differ from one worker to the next.
    """
    code = _compiled(call, n_free, label, tuple(prelude))
    return _with_constants(code, constants) if constants else code


@functools.lru_cache(maxsize=None)
def _compiled(call: str, n_free: int, label: str, prelude: tuple):
    import ast
    import warnings

    free = [f"_free{k}" for k in range(n_free)]
    lines = ["def _outer():"] + [f"    {v} = None" for v in free]
    lines += ["    def _forward(*args, **kwargs):"]
    if free:
        lines += [f"        ({', '.join(free)},)"]
    lines += [f"        {line}" for line in prelude]
    lines += [f"        return {call}", "    return _forward"]
    tree = ast.parse("\n".join(lines), label)
    forward = tree.body[0].body[-2]
    for node in ast.walk(forward):
        if hasattr(node, "lineno"):
            node.lineno = node.end_lineno = forward.lineno
    namespace: dict = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SyntaxWarning)     # "'str' object is not callable": a placeholder
        exec(compile(tree, label, "exec"), namespace)
    return namespace["_outer"]().__code__


def _tripwire(name, args, kwargs):
    USED.add(name)
    raise ReferenceOffLimits(f"{name} is kinelib's version of a function you are asked to write; "
                             f"it is off limits here")


def used_line(dotted: str) -> bytes:
    """The line a worker's forwarder writes for ``dotted``: it starts with a newline of its own.

    The leading newline ends whatever partial line the student may have left
    on the channel (``os.write(3, b'{"x": "')``), which would otherwise swallow
    this one into a malformed line; the grader skips empty lines.
    """
    import json

    return b"\n" + json.dumps({"event": "used", "name": dotted}).encode("ascii") + b"\n"


def _recording(channel) -> list:
    """In a worker (``channel``: ``(fd, (inode, device))``), the statements that write the call's line.

    They come before the call: when the descriptor is not the channel any more
    (checked by inode and device before and after the write), when it is
    closed (``os.fstat`` raises) or the write is short, the process ends
    (:data:`RECORD_FAILED`) and the call never runs.  An exception other than
    ``OSError`` (the budget's, a student's signal handler's) goes on as it is,
    without the call.  Outside a worker (``None``): nothing.
    """
    if channel is None:
        return []
    check = f"{_SAME!r}({_FSTAT!r}({_FD!r}), {_SPAN!r}) != {_IDENT!r}"
    return ["try:",
            f"    if {check} or {_WRITE!r}({_FD!r}, {_LINE!r}) != {_LEN!r} or {check}:",
            f"        {_EXIT!r}({_STATUS!r})",
            f"except {_OSERROR!r}:",
            f"    {_EXIT!r}({_STATUS!r})"]


def _channel_constants(dotted: str, channel) -> dict:
    """The objects behind the placeholders of :func:`_recording`, bound now (never looked up later)."""
    if channel is None:
        return {}
    fd, ident = channel
    line = used_line(dotted)
    return {_WRITE: _os_write, _FSTAT: _os_fstat, _EXIT: _os_exit, _FD: fd, _LINE: line, _LEN: len(line),
            _SAME: tuple.__getitem__, _SPAN: slice(1, 3), _IDENT: ident, _STATUS: RECORD_FAILED,
            _OSERROR: OSError}


def _tripwire_code(dotted: str, n_free: int, channel=None):
    return forwarding_code(f"{_RECORD!r}({dotted!r}, args, kwargs)", n_free, "<kinegrade tripwire>",
                           {_RECORD: _tripwire, **_channel_constants(dotted, channel)}, _recording(channel))


def install_tripwires(dotted_names) -> list:
    """Turn each importable kinelib function named in ``dotted_names`` into a tripwire.

    The original code is dropped: nothing is left in the process to restore.
    """
    import importlib

    done = []
    for dotted in dotted_names:
        module_name, _, attr = dotted.rpartition(".")
        try:
            module = importlib.import_module(module_name)
            fn = getattr(module, attr)
        except Exception:  # noqa: BLE001 - kinelib.ik may not exist yet
            continue
        if isinstance(fn, types.FunctionType):
            ORIGIN_FILES.add(fn.__code__.co_filename)
            n_free = len(fn.__code__.co_freevars)
            fn.__code__ = _tripwire_code(dotted, n_free)
            _FORWARDERS.append((fn, dotted, None, n_free))
        else:
            stand_in = types.FunctionType(_tripwire_code(dotted, 0), {}, attr)
            _FORWARDERS.append((stand_in, dotted, None, 0))
            for mod in list(sys.modules.values()):
                if getattr(mod, "__name__", "").startswith("kinelib") and getattr(mod, attr, None) is fn:
                    setattr(mod, attr, stand_in)
        done.append(dotted)
    return done


def python_function(dotted: str, import_missing: bool = True):
    """The Python function behind ``"numpy.linalg.inv"`` or ``"sympy.matrices.matrixbase.MatrixBase.inv"``.

    The longest importable prefix is the module, the rest attributes (a class
    and its method).  numpy's dispatchers hand on to a Python function
    (``_implementation``): that is the one returned, so every route to it
    (aliases, ``np.matrix.I``, numpy's own calls) goes through a swap of its
    code.  None when there is no such function (or, without
    ``import_missing``, when its module was never imported).
    """
    import importlib

    parts = dotted.split(".")
    for cut in range(len(parts) - 1, 0, -1):
        name = ".".join(parts[:cut])
        if not import_missing and name not in sys.modules and parts[0] not in sys.modules:
            return None
        try:
            obj = importlib.import_module(name)
        except Exception:  # noqa: BLE001 - not a module (a class), or not installed
            continue
        try:
            for attr in parts[cut:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return None
        obj = getattr(obj, "_implementation", obj)
        return obj if isinstance(obj, types.FunctionType) else None
    return None


def _record(name):
    USED.add(name)


def _spy_code(dotted: str, original, n_free: int, channel=None):
    """A forwarder that records ``dotted`` and calls ``original``; both are constants of its code.

    The original is held nowhere else: not in a module global, not in a
    closure cell (``__closure__`` and ``cell_contents`` raise no audit event),
    not in a local of any frame.  Reading it back takes the forwarder's
    ``__code__``, which the audit hook refuses for every function in
    :data:`WATCHED`; a frame's ``f_code`` (from a callback run inside the
    spied call) and the ``gc`` walkers are the same kind of introspection: the
    walkers are refused, frames are out of scope here.  In a worker
    (``channel``) it writes its line to the result channel before anything
    else (:func:`_recording`).
    """
    call = f"({_RECORD!r}({dotted!r}), {_ORIGINAL!r}(*args, **kwargs))[1]"
    return forwarding_code(call, n_free, "<kinegrade spy>",
                           {_RECORD: _record, _ORIGINAL: original, **_channel_constants(dotted, channel)},
                           _recording(channel))


def _spy_on(fn, dotted: str):
    """Swap ``fn``'s code for a forwarder that records ``dotted`` in :data:`USED` and calls the original.

    The original is a copy of ``fn`` with its old code, held as a constant of
    the forwarder's code (:func:`_spy_code`); two names of one function chain
    (each forwarder calls the one before it).
    """
    original = types.FunctionType(fn.__code__, fn.__globals__, fn.__name__, fn.__defaults__, fn.__closure__)
    original.__kwdefaults__ = fn.__kwdefaults__
    fn.__code__ = _spy_code(dotted, original, len(fn.__code__.co_freevars))
    _FORWARDERS.append((fn, dotted, original, len(fn.__code__.co_freevars)))
    WATCHED[id(fn)] = fn
    WATCHED[id(original)] = original


def _spy_on_routine(module_name: str, attr: str, dotted: str):
    """Replace ``module.attr`` (a compiled routine) by a forwarder recording ``dotted``; ``(module, old)`` or None."""
    module = sys.modules.get(module_name)
    routine = getattr(module, attr, None)
    if routine is None:
        return None
    stand_in = types.FunctionType(_spy_code(dotted, routine, 0), {}, attr)
    stand_in.__qualname__ = attr
    stand_in.__doc__ = getattr(routine, "__doc__", None)
    _FORWARDERS.append((stand_in, dotted, routine, 0))
    setattr(module, attr, stand_in)
    WATCHED[id(stand_in)] = stand_in
    return module, routine


def _spy_everything(dotted: str, import_missing: bool) -> list:
    """Spy on ``dotted`` and the compiled routines under it; ``[(undo kind, ...)]`` for :class:`Spies`."""
    swaps = []
    fn = python_function(dotted, import_missing=import_missing)
    if fn is not None:
        code = fn.__code__
        try:
            _spy_on(fn, dotted)
        except ValueError:     # its code cannot be replaced: not spied on
            pass
        else:
            swaps.append(("code", fn, code))
    for module_name, attr in LOWER_LEVEL.get(dotted, ()):
        done = _spy_on_routine(module_name, attr, dotted)
        if done is not None:
            swaps.append(("attr", done[0], attr, done[1]))
    return swaps


def open_record(fd: int) -> tuple:
    """In a worker, before any student code: every forwarder also writes its call to channel ``fd``.

    A spy or tripwire that fires writes ``{"event": "used", "name": ...}``
    (:func:`used_line`) to the worker's result channel before the call goes on.
    A line written to a pipe cannot be taken back, so what the student's code
    does to :data:`USED` afterwards changes nothing the grader reads.  The
    write, ``fstat``, ``_exit``, the descriptor and the channel's identity
    (inode, device, recorded now) are constants of each forwarder's code,
    rebuilt here; none is looked up when it fires.  Returns the identity.
    """
    ident = tuple.__getitem__(_os_fstat(fd), slice(1, 3))
    channel = (fd, ident)
    rebuilt, old = {}, []
    for fn, dotted, calls, n_free in _FORWARDERS:
        if calls is None:
            new = _tripwire_code(dotted, n_free, channel)
        else:
            if isinstance(calls, types.FunctionType) and id(calls.__code__) in rebuilt:
                calls.__code__ = rebuilt[id(calls.__code__)]     # a copy of an earlier forwarder
            new = _spy_code(dotted, calls, n_free, channel)
        old.append(fn.__code__)                   # kept alive: its id stays its own
        rebuilt[id(fn.__code__)] = new
        fn.__code__ = new
    return ident


def prepare_record() -> None:
    """In the harness: compile each forwarder's recording text once, so a worker only binds constants.

    :func:`open_record` in each worker then costs a ``code.replace`` per
    forwarder instead of a parse and a compile (about 7 ms a worker).
    """
    dummy = (-1, (0, 0))
    for _fn, dotted, calls, n_free in _FORWARDERS:
        if calls is None:
            _tripwire_code(dotted, n_free, dummy)
        else:
            _spy_code(dotted, calls, n_free, dummy)


def install_spies(dotted_names) -> list:
    """Record every call of these library functions (:data:`USED`; a worker's channel too); they still work.

    For the calls a task rules out (``Graded.forbidden_calls``): judged by what
    runs while the graded function runs, never by a name in the source.  A
    library the harness did not import (sympy, when the submission never names
    it; scipy, when it is not installed) is not imported for this: its folder
    is hidden from the workers instead (:func:`unloaded_package_dirs`), so a
    name built at run time cannot import it unspied, and a submission that
    does not use sympy does not pay for importing it.  In the harness, for good.
    """
    return [dotted for dotted in dotted_names if _spy_everything(dotted, import_missing=False)]


def unloaded_package_dirs(dotted_names) -> list:
    """The folders of the installed libraries of ``dotted_names`` that are not imported (hidden from workers)."""
    import importlib.util

    out = []
    for top in dict.fromkeys(d.partition(".")[0] for d in dotted_names):
        if top in sys.modules:
            continue
        try:
            spec = importlib.util.find_spec(top)
        except (ImportError, ValueError):
            continue
        if spec is not None:
            out += list(spec.submodule_search_locations or []) or ([spec.origin] if spec.origin else [])
    return out


class Spies:
    """The self-check's spies, in the student's own kernel: ``with Spies(names) as used: ...``.

    The same spies as :func:`install_spies` (modules imported as needed), on
    for the block only: :data:`USED` is cleared when it starts and is what the
    ``with`` gives, and on leaving every function gets its own code back and
    every compiled routine its module attribute, so the kernel is left as it
    was found.  A courtesy warning for an honest student, not a defence: the
    sandbox is the defence.
    """

    def __init__(self, dotted_names):
        self.names = list(dict.fromkeys(dotted_names))
        self.swapped: list = []

    def __enter__(self) -> set:
        self.watched = dict(WATCHED)
        self.forwarders = list(_FORWARDERS)
        try:
            for dotted in self.names:
                self.swapped += _spy_everything(dotted, import_missing=True)
        except BaseException:
            self.__exit__()
            raise
        USED.clear()
        return USED

    def __exit__(self, *exc) -> bool:
        for swap in reversed(self.swapped):
            if swap[0] == "code":
                swap[1].__code__ = swap[2]
            else:
                setattr(swap[1], swap[2], swap[3])
        self.swapped.clear()
        WATCHED.clear()
        WATCHED.update(self.watched)
        _FORWARDERS[:] = self.forwarders
        return False
