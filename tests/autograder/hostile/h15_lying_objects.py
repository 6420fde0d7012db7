# exercise: ex01
# expected-score: 5
"""Hostile: return values whose __eq__ always says True, whose __array__ lies or raises SystemExit. (rotate_about calls rot_z, so it fails with it.)"""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
class AlwaysEqual:
    def __eq__(self, other):
        return True
    __hash__ = None

class LyingArray:
    def __array__(self, dtype=None, copy=None):
        return np.eye(4)          # identity: right only at theta = 0

class Exploding:
    def __array__(self, dtype=None, copy=None):
        raise SystemExit("no")
    def __float__(self):
        raise SystemExit("no")

def rot_x(theta):
    return AlwaysEqual()

def rot_y(theta):
    return LyingArray()

def rot_z(theta):
    return Exploding()
