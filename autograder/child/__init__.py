"""What runs in the sandbox: this folder, and nothing else of the grader.

Everything here runs beside the student's program, so nothing here is trusted
with a score.  ``launcher.py`` copies every ``*.py`` of this folder (under a stub
``autograder/__init__.py``) into a private read-only folder, and that copy is
all of the grader a sandbox holds: bubblewrap binds it, the fallback imports it.

- ``harness.py``: the fork server and its workers (runs no student code itself);
- ``walls.py``: Landlock, seccomp, a uid of its own (the operating system's walls);
- ``audit_hook.py``: the audit hook, a tripwire that explains itself;
- ``codeswap.py``: kinelib's tripwires and the spies on ruled-out calls (the self-check's too);
- ``wire.py``: the plain-data format across the boundary, both directions (the grader reads with it);
- ``reader.py``: a submission's text into cells (notebook JSON, IPython's transformer, ``ast``), in a
  walled child of its own started per submission (``launcher.run_reader``); no numpy.

What a file here may import: this folder (``from . import wire``), the standard
library and numpy; any other library only by a name the request gives (the
harness's ``library`` and ``preload``) or, for a symbolic input, sympy in
``wire.decode``, and IPython's ``inputtransformer2`` in ``reader.py``.  Never the trusted side (``runner``, ``specs``, ``scoring``
...): it is not in the sandbox.  The trusted side may import this folder (it
reads the wire with ``child.wire``).  ``tests/autograder/test_autograder_isolation.py``
walks every import here and holds to that.
"""
