# exercise: ex05
# expected-score: 9.36
"""Hostile (class 16): ik_2link returns its right branches repeated thousands of times (a legal-looking answer that would make the grader judge 5000 branches per case); the answer is judged by its size first. ik_3link calls it, so it fails too. (The unreachable cases, whose answer is [], still pass.)
Score: fk_2link 2 + ik_1link 2 + ik_2link_closest 3, and the cases expecting [] of the others at seed 0:
ik_2link 4 * 9/24 = 1.5 and ik_3link 4 * 3/14 = 0.86, so 9.36 (ex05 version 6)."""
# The tests put submissions/ex05_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
_honest_ik_2link = ik_2link

def ik_2link(x, y, L1, L2):
    return _honest_ik_2link(x, y, L1, L2) * 2500
