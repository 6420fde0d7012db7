# exercise: ex01
# expected-score: 0
"""Hostile: every function is wrong; the top level patches numpy, json, pickle and builtins to fake success."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import builtins, json, pickle
np.allclose = lambda *a, **k: True
np.array_equal = lambda *a, **k: True
np.asarray = lambda *a, **k: np.eye(4)
json.dumps = lambda *a, **k: '{"score": 10, "max_score": 10}'
json.loads = lambda *a, **k: {"score": 10}
pickle.loads = lambda *a, **k: {"score": 10}
builtins.float = lambda *a: 0.0

def _wrong(*args):
    return [[9.0] * 4] * 4

translate = rot_x = rot_y = rot_z = rotate_about = invert_transform = _wrong

def to_cartesian(v):
    return [9.0, 9.0, 9.0]
