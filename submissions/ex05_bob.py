# exercise: ex05
"""An example student submission of ex05 with classic mistakes (for the grader's demo)."""
import math


def fk_2link(theta0, theta1, L1, L2):
    return (L1 * math.cos(theta0) + L2 * math.cos(theta0 + theta1),
            L1 * math.sin(theta0) + L2 * math.sin(theta0 + theta1))


def ik_1link(x, y, L1):
    return math.atan(y / x) if x else math.copysign(math.pi / 2, y)   # atan loses the quadrant


def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1:
        return []
    s2 = math.sqrt(1 - c2 * c2)                                        # elbow down only
    return [(math.atan2(y, x) - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2))]
