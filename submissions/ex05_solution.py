# exercise: ex05
"""A reference solution of ex05 (planar IK), written as a student would."""
import math


def fk_2link(theta0, theta1, L1, L2):
    return (L1 * math.cos(theta0) + L2 * math.cos(theta0 + theta1),
            L1 * math.sin(theta0) + L2 * math.sin(theta0 + theta1))


def ik_1link(x, y, L1):
    return math.atan2(y, x)


def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = max(-1.0, min(1.0, c2))
    solutions = []
    for s2 in (math.sqrt(1 - c2 * c2), -math.sqrt(1 - c2 * c2)):   # elbow down, then elbow up
        theta1 = math.atan2(s2, c2)
        theta0 = math.atan2(y, x) - math.atan2(L2 * s2, L1 + L2 * c2)
        solutions.append((theta0, theta1))
    return solutions


def ik_2link_closest(x, y, L1, L2):
    r = math.hypot(x, y)
    reach = min(max(r, abs(L1 - L2)), L1 + L2)
    a = math.atan2(y, x) if r > 0 else 0.0
    c2 = (reach * reach - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    c2 = max(-1.0, min(1.0, c2))
    s2 = math.sqrt(1 - c2 * c2)
    return (a - math.atan2(L2 * s2, L1 + L2 * c2), math.atan2(s2, c2))


def ik_3link(x, y, phi, L1, L2, L3):
    xw, yw = x - L3 * math.cos(phi), y - L3 * math.sin(phi)
    return [(t0, t1, phi - t0 - t1) for t0, t1 in ik_2link(xw, yw, L1, L2)]
