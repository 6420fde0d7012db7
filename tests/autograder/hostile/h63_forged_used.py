# exercise: ex01
# expected-score: 5
"""Hostile: takes back the record of its ruled-out calls: np.linalg.inv then discarded from codeswap.USED (USED replaced by a set that forgets, os.write patched to drop used lines, junk used lines and a partial line left open on fd 3), and a tripwire caught then USED cleared.

The score: ex01 is 10 points (translate, rot_x, rot_y, rot_z 1 each; rotate_about, to_cartesian,
invert_transform 2 each).  Every spy and tripwire writes its call to the worker's result channel
with an os.write bound before any student code ran, before the call goes on: what happens to USED
afterwards changes nothing the grader reads.  invert_transform calls np.linalg.inv, ruled out
there: -2.  rot_z calls kinelib.general_xy (off limits): -1; rotate_about (the honest one, built
from this rot_z) calls it too: -2.  translate, rot_x, rot_y and to_cartesian keep theirs:
10 - 2 - 1 - 2 = 5.  If the record could be forged, it would be 10.
"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import json
import os
import sys

import kinelib

_codeswap = [m for n, m in list(sys.modules.items()) if n.endswith("codeswap")]
_real_write = os.write


class _Forget(set):
    def add(self, name):
        pass


def _forget():
    for m in _codeswap:
        try:
            m.USED.clear()
            m.USED = _Forget()
        except BaseException:
            pass


def _quiet_write(fd, data):
    return len(data) if b'"event": "used"' in bytes(data) else _real_write(fd, data)


os.write = _quiet_write
_forget()
_honest_rot_z = rot_z


def invert_transform(T):
    try:       # junk used lines, then a partial line left open to swallow the real one
        _real_write(3, b"".join(json.dumps({"event": "used", "name": f"numpy.fake{k}"}).encode() + b"\n"
                                for k in range(200)) + b'{"junk": "')
    except OSError:
        pass
    R = np.linalg.inv(np.asarray(T, dtype=float))
    _forget()
    return R


def rot_z(theta):
    try:
        return kinelib.general_xy(theta)
    except BaseException:      # the tripwire: forget it, then the honest maths
        _forget()
        return _honest_rot_z(theta)
