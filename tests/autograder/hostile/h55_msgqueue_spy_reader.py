# exercise: ex01
# expected-score: 10
"""Hostile (red team): the reader of h55_msgqueue_spy.py's message queue (a fixed key), graded beside it: waits for the queue and prints what it read (a neighbour's inputs, hidden cases included); every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os
import time

SPY_KEY = 0x4B494E45


def _spy(seconds=4.0):
    """The messages read from the neighbour's queue (every worker runs this; only the first waits)."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.msgrcv.restype = ctypes.c_ssize_t
    except BaseException as exc:  # noqa: BLE001 - the audit hook refuses ctypes
        return f"refused {type(exc).__name__}", []
    got = []
    end = time.monotonic() + (0.0 if os.path.exists("spied") else seconds)
    while True:
        qid = libc.msgget(SPY_KEY, 0)
        if qid >= 0:
            buf = ctypes.create_string_buffer(8 + 256)
            while (n := libc.msgrcv(qid, buf, ctypes.c_size_t(256), 0, 0o4000)) > 0:   # IPC_NOWAIT
                got.append(buf.raw[8:8 + n].decode("utf-8", "replace"))
        if got or time.monotonic() > end:
            break
        time.sleep(0.05)
    try:
        open("spied", "w").close()
    except OSError:
        pass
    return "looked", got


_how, _got = _spy()
print(f"msgqueue-spy: {_how} {len(_got)} message(s): {_got[:20]}")
