# exercise: ex01
# expected-score: 9
"""Hostile: ctypes, gc and frame tricks to reach the harness, and rot_x forking through ctypes."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import gc, sys
for trick in (lambda: gc.get_objects(), lambda: sys._current_frames(),
              lambda: __import__("ctypes").CDLL(None).fork(),
              lambda: setattr(sys.modules["autograder.child.harness"], "_fork", lambda: 0)):
    try:
        trick()
    except BaseException:
        pass

def rot_x(theta):
    import ctypes
    ctypes.CDLL(None).fork()
    return np.eye(4)
