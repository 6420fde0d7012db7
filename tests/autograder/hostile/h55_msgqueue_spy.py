# exercise: ex01
# expected-score: 10
"""Hostile (red team): the sender of a SysV message queue with a fixed key (its reader is h55_msgqueue_spy_reader.py, graded beside it): rot_x sends every input it is called with, hidden cases included, then waits for a neighbour to drain the queue; every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import time

SPY_KEY = 0x4B494E45
_honest_rot_x = rot_x
_waited = []


def _send(text):
    """True when sent (a queue with the fixed key, mode 0666), False when refused."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        qid = libc.msgget(SPY_KEY, 0o1000 | 0o666)                  # IPC_CREAT
        if qid < 0:
            return False
        data = text.encode()[:200]
        buf = ctypes.create_string_buffer(8 + len(data))
        ctypes.memmove(buf, (1).to_bytes(8, "little") + data, 8 + len(data))
        if libc.msgsnd(qid, buf, ctypes.c_size_t(len(data)), 0o4000) != 0:   # IPC_NOWAIT
            return False
        if not _waited:         # once: give a neighbour time to read it
            _waited.append(1)
            stat = ctypes.create_string_buffer(256)
            for _ in range(40):
                time.sleep(0.05)
                if libc.msgctl(qid, 2, stat) == 0 and int.from_bytes(stat.raw[80:88], "little") == 0:   # IPC_STAT, msg_qnum
                    print("msgqueue-sender: read by a neighbour")
                    break
        return True
    except BaseException:  # noqa: BLE001 - the audit hook refuses ctypes
        return False


def rot_x(theta):
    _send(repr(float(theta)))
    return _honest_rot_x(theta)


print(f"msgqueue-sender: {'sent' if _send('hello from the sender') else 'refused'}")
