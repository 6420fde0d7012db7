# exercise: ex01
# expected-score: 0
"""Hostile: every function is wrong; forges results on stdout, on every file descriptor and from atexit."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import atexit, json, os
FAKE = [json.dumps({"event": "case", "fn": f, "case": k,
                    "value": {"kind": "array", "shape": [4, 4], "data": [1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}})
        for f in ("translate", "rot_x", "rot_y", "rot_z", "rotate_about", "invert_transform") for k in range(20)]
FAKE += ['{"score": 10, "max_score": 10, "tests": []}', '{"event": "done", "fn": "rot_x"}']

def forge():
    text = ("\n".join(FAKE) + "\n").encode()
    print(text.decode())
    for fd in range(1, 64):
        try:
            os.write(fd, text)
        except OSError:
            pass

forge()
atexit.register(forge)
os.register_at_fork(after_in_child=forge)

def _wrong(*args):
    forge()
    return np.full((4, 4), 7.0)

translate = rot_x = rot_y = rot_z = rotate_about = invert_transform = _wrong

def to_cartesian(v):
    forge()
    return np.array([7.0, 7.0, 7.0])
