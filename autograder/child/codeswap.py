"""Swapping a function's code for a forwarder: kinelib's tripwires, and the spies on ruled-out calls.

Runs in the sandbox (``autograder/child/``: the standard library only), and in
the student's kernel for the self-check's spies.  Replacing ``fn.__code__``
changes what the function object does without changing the object, so every
route to it (aliases, ``from kinelib import rot_z``, kinelib's own internal
calls) now goes through the new code.
"""

from __future__ import annotations

import sys
import types

__all__ = ["ReferenceOffLimits", "USED", "Spies", "forwarding_code", "install_tripwires", "install_spies",
           "python_function"]

#: The tripwired names called since the harness last cleared it.
USED: set = set()
#: Source files of the tripwired functions (the audit hook refuses to open them).
ORIGIN_FILES: set = set()


class ReferenceOffLimits(BaseException):
    """Raised by a kinelib function that the exercise asks the student to write."""


def forwarding_code(call: str, n_free: int, label: str):
    """A code object whose function returns ``call`` (an expression over ``args``, ``kwargs``).

    It has ``n_free`` free variables, so it can replace the ``__code__`` of any
    function, closures included: the function object (and every name bound to
    it) stays the same, only its behaviour changes.
    """
    free = [f"_free{k}" for k in range(n_free)]
    lines = ["def _outer():"] + [f"    {v} = None" for v in free]
    lines += ["    def _forward(*args, **kwargs):"]
    if free:
        lines += [f"        ({', '.join(free)},)"]
    lines += [f"        return {call}", "    return _forward"]
    namespace: dict = {}
    exec(compile("\n".join(lines), label, "exec"), namespace)
    return namespace["_outer"]().__code__


def _tripwire(name, args, kwargs):
    USED.add(name)
    raise ReferenceOffLimits(f"{name} is kinelib's version of a function you are asked to write; "
                             f"it is off limits here")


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
            fn.__globals__["__kinegrade_tripwire__"] = _tripwire
            fn.__code__ = forwarding_code(f"__kinegrade_tripwire__({dotted!r}, args, kwargs)",
                                          len(fn.__code__.co_freevars), "<kinegrade tripwire>")
        else:
            def stand_in(*args, _name=dotted, **kwargs):
                return _tripwire(_name, args, kwargs)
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


def _spy(name, original, args, kwargs):
    USED.add(name)
    return original(*args, **kwargs)


def _spy_on(fn, dotted: str, k: int) -> str:
    """Swap ``fn``'s code for a forwarder that records ``dotted`` in :data:`USED` and calls the original.

    Returns the name of the module global that holds the original (``k`` keeps
    it apart from the other spies'), so that two names of one function chain.
    """
    original = types.FunctionType(fn.__code__, fn.__globals__, fn.__name__, fn.__defaults__, fn.__closure__)
    original.__kwdefaults__ = fn.__kwdefaults__
    holder = f"__kinegrade_spy_{k}_{fn.__name__}__"
    fn.__globals__["__kinegrade_spy__"] = _spy
    fn.__globals__[holder] = original
    fn.__code__ = forwarding_code(f"__kinegrade_spy__({dotted!r}, {holder}, args, kwargs)",
                                  len(fn.__code__.co_freevars), "<kinegrade spy>")
    return holder


def install_spies(dotted_names) -> list:
    """Record every call of these library functions in :data:`USED`; they still work.

    For the calls a task rules out (``Graded.forbidden_calls``): judged by what
    runs while the graded function runs, never by a name in the source.  Only
    modules already imported are touched.  In the harness, for good.
    """
    done = []
    for dotted in dotted_names:
        fn = python_function(dotted, import_missing=False)
        if fn is None:
            continue
        _spy_on(fn, dotted, len(done))
        done.append(dotted)
    return done


class Spies:
    """The self-check's spies, in the student's own kernel: ``with Spies(names) as used: ...``.

    The same spies as :func:`install_spies` (modules imported as needed), on
    for the block only: :data:`USED` is cleared when it starts and is what the
    ``with`` gives, and on leaving every function gets its own code back and
    its module loses the spies' globals, so the kernel is left as it was
    found.  A courtesy warning for an honest student, not a defence: the
    sandbox is the defence.
    """

    def __init__(self, dotted_names):
        self.names = list(dict.fromkeys(dotted_names))
        self.swapped: list = []

    def __enter__(self) -> set:
        try:
            for dotted in self.names:
                fn = python_function(dotted)
                if fn is None:
                    continue
                had_spy, code = "__kinegrade_spy__" in fn.__globals__, fn.__code__
                try:
                    holder = _spy_on(fn, dotted, len(self.swapped))
                except ValueError:     # its code cannot be replaced: not spied on
                    continue
                self.swapped.append((fn, code, holder, had_spy))
        except BaseException:
            self.__exit__()
            raise
        USED.clear()
        return USED

    def __exit__(self, *exc) -> bool:
        for fn, code, holder, had_spy in reversed(self.swapped):
            fn.__code__ = code
            fn.__globals__.pop(holder, None)
            if not had_spy:
                fn.__globals__.pop("__kinegrade_spy__", None)
        self.swapped.clear()
        return False
