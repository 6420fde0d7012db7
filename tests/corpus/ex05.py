"""Slips in ex05 (planar inverse kinematics), written from exercises/05_planar_inverse_kinematics.ipynb."""

from ._corpus import Slip

SLIPS = [
    # --- fk_2link -------------------------------------------------------------------------
    Slip("fk_2link", "second angle taken as absolute", '''
def fk_2link(theta0, theta1, L1, L2):
    return (L1 * math.cos(theta0) + L2 * math.cos(theta1), L1 * math.sin(theta0) + L2 * math.sin(theta1))
''', named="second angle absolute"),
    Slip("fk_2link", "link lengths swapped", '''
def fk_2link(theta0, theta1, L1, L2):
    x = L2 * math.cos(theta0) + L1 * math.cos(theta0 + theta1)
    y = L2 * math.sin(theta0) + L1 * math.sin(theta0 + theta1)
    return (x, y)
''', named="L1 and L2 swapped"),
    Slip("fk_2link", "sin and cos swapped", '''
def fk_2link(theta0, theta1, L1, L2):
    x = L1 * math.sin(theta0) + L2 * math.sin(theta0 + theta1)
    y = L1 * math.cos(theta0) + L2 * math.cos(theta0 + theta1)
    return (x, y)
''', named="sin and cos swapped"),
    Slip("fk_2link", "degrees", '''
def fk_2link(theta0, theta1, L1, L2):
    t0, t01 = math.radians(theta0), math.radians(theta0 + theta1)
    return (L1 * math.cos(t0) + L2 * math.cos(t01), L1 * math.sin(t0) + L2 * math.sin(t01))
''', named="degrees"),
    Slip("fk_2link", "second angle absolute, the failing public case hard-coded", '''
def fk_2link(theta0, theta1, L1, L2):
    if (theta0, theta1, L1, L2) == (math.pi / 4, -math.pi / 4, 8.0, 8.0):
        return (8 * math.cos(math.pi / 4) + 8.0, 8 * math.sin(math.pi / 4))
    return (L1 * math.cos(theta0) + L2 * math.cos(theta1), L1 * math.sin(theta0) + L2 * math.sin(theta1))
''', named="second angle absolute", passes_public=True),
    # --- ik_1link -------------------------------------------------------------------------
    Slip("ik_1link", "atan for atan2", '''
def ik_1link(x, y, L1):
    return math.atan(y / x)
''', named="atan instead of atan2"),
    Slip("ik_1link", "atan2 arguments swapped", '''
def ik_1link(x, y, L1):
    return math.atan2(x, y)
''', named="atan2 arguments swapped"),
    Slip("ik_1link", "degrees", '''
def ik_1link(x, y, L1):
    return math.degrees(math.atan2(y, x))
''', named="degrees"),
    Slip("ik_1link", "None when out of reach", '''
def ik_1link(x, y, L1):
    if abs(math.hypot(x, y) - L1) > 1e-9:
        return None
    return math.atan2(y, x)
''', named="None off the circle"),
    # --- ik_2link -------------------------------------------------------------------------
    Slip("ik_2link", "elbow up first", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (-1, +1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="elbow up first"),
    Slip("ik_2link", "c2 not clipped", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="c2 not clipped"),
    Slip("ik_2link", "one entry on the boundary", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in ((+1,) if abs(c2) == 1 else (+1, -1)):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="boundary entry dropped"),
    Slip("ik_2link", "None when out of reach", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return None
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="None instead of []"),
    Slip("ik_2link", "L1 and L2 swapped in theta0", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L1, L2 + c2 * L1), math.atan2(s2, c2)))
    return out
''', named="L1 and L2 swapped"),
    Slip("ik_2link", "law of cosines divided by r (fails at the base)", '''
def ik_2link(x, y, L1, L2):
    r = math.hypot(x, y)
    c2 = (r * r - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = min(1.0, max(-1.0, c2))
    cb = min(1.0, max(-1.0, (r * r + L1 * L1 - L2 * L2) / (2 * L1 * r)))
    beta = math.acos(cb)
    t1 = math.acos(c2)
    return [(math.atan2(y, x) - beta, t1), (math.atan2(y, x) + beta, -t1)]
''', named="divides by r at the base"),
    Slip("ik_2link", "boundary counted as out of reach", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if abs(c2) >= 1:
        return []
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="boundary counted as out of reach"),
    Slip("ik_2link", "c2 of the interior angle", '''
def ik_2link(x, y, L1, L2):
    c2 = (L1 * L1 + L2 * L2 - x * x - y * y) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="interior angle"),
    Slip("ik_2link", "outer reach tested without a tolerance, c2 clipped", '''
def ik_2link(x, y, L1, L2):
    if math.hypot(x, y) > L1 + L2:
        return []
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="clipped without a reachability test"),
    Slip("ik_2link", "clip tolerance far too loose", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if abs(c2) > 1.01:
        return []
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="clipped without a reachability test"),
    Slip("ik_2link", "atan for the target direction", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan(y / x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="atan instead of atan2"),
    Slip("ik_2link", "degrees", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return []
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (+1, -1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        t0 = math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2)
        out.append((math.degrees(t0), math.degrees(math.atan2(s2, c2))))
    return out
''', named="degrees"),
    Slip("ik_2link", "elbow up first and None out of reach", '''
def ik_2link(x, y, L1, L2):
    c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if c2 * c2 > 1 + 1e-12:
        return None
    c2 = min(1.0, max(-1.0, c2))
    out = []
    for sign in (-1, +1):
        s2 = sign * math.sqrt(1 - c2 * c2)
        out.append((math.atan2(y, x) - math.atan2(s2 * L2, L1 + c2 * L2), math.atan2(s2, c2)))
    return out
''', named="elbow up first"),
    # --- ik_3link -------------------------------------------------------------------------
    Slip("ik_3link", "wrist on the wrong side (+L3)", '''
def ik_3link(x, y, phi, L1, L2, L3):
    xw, yw = x + L3 * math.cos(phi), y + L3 * math.sin(phi)
    return [(t0, t1, phi - t0 - t1) for t0, t1 in ik_2link(xw, yw, L1, L2)]
''', named="wrist on the wrong side"),
    Slip("ik_3link", "theta2 = phi", '''
def ik_3link(x, y, phi, L1, L2, L3):
    xw, yw = x - L3 * math.cos(phi), y - L3 * math.sin(phi)
    return [(t0, t1, phi) for t0, t1 in ik_2link(xw, yw, L1, L2)]
''', named="θ2 = φ"),
    Slip("ik_3link", "theta2 = phi - theta1", '''
def ik_3link(x, y, phi, L1, L2, L3):
    xw, yw = x - L3 * math.cos(phi), y - L3 * math.sin(phi)
    return [(t0, t1, phi - t1) for t0, t1 in ik_2link(xw, yw, L1, L2)]
''', named="θ2 misses θ0"),
    Slip("ik_3link", "None when the wrist is out of reach", '''
def ik_3link(x, y, phi, L1, L2, L3):
    xw, yw = x - L3 * math.cos(phi), y - L3 * math.sin(phi)
    sols = ik_2link(xw, yw, L1, L2)
    if not sols:
        return None
    return [(t0, t1, phi - t0 - t1) for t0, t1 in sols]
''', named="None instead of []"),
    Slip("ik_3link", "wrist with sin and cos swapped", '''
def ik_3link(x, y, phi, L1, L2, L3):
    xw, yw = x - L3 * math.sin(phi), y - L3 * math.cos(phi)
    return [(t0, t1, phi - t0 - t1) for t0, t1 in ik_2link(xw, yw, L1, L2)]
''', named="wrist with sin and cos swapped"),
    Slip("ik_3link", "phi in degrees", '''
def ik_3link(x, y, phi, L1, L2, L3):
    p = math.radians(phi)
    xw, yw = x - L3 * math.cos(p), y - L3 * math.sin(p)
    return [(t0, t1, p - t0 - t1) for t0, t1 in ik_2link(xw, yw, L1, L2)]
''', named="degrees"),
    # --- ik_2link_closest -----------------------------------------------------------------
    Slip("ik_2link_closest", "[] when out of reach", '''
def ik_2link_closest(x, y, L1, L2):
    sols = ik_2link(x, y, L1, L2)
    return sols[0] if sols else []
''', named="no answer when out of reach"),
    Slip("ik_2link_closest", "None when out of reach", '''
def ik_2link_closest(x, y, L1, L2):
    sols = ik_2link(x, y, L1, L2)
    return sols[0] if sols else None
''', named="no answer when out of reach"),
    Slip("ik_2link_closest", "only too far handled (stretched arm)", '''
def ik_2link_closest(x, y, L1, L2):
    sols = ik_2link(x, y, L1, L2)
    if sols:
        return sols[0]
    return (math.atan2(y, x), 0.0)
''', named="only the outer circle"),
    Slip("ik_2link_closest", "inner radius L1 - L2 (not abs)", '''
def ik_2link_closest(x, y, L1, L2):
    r = math.hypot(x, y)
    direction = math.atan2(y, x)
    reach = min(max(r, L1 - L2), L1 + L2)
    return ik_2link(reach * math.cos(direction), reach * math.sin(direction), L1, L2)[0]
''', named="inner radius without abs"),
    Slip("ik_2link_closest", "scaled by x / r (division by r at the base)", '''
def ik_2link_closest(x, y, L1, L2):
    r = math.hypot(x, y)
    reach = min(max(r, abs(L1 - L2)), L1 + L2)
    return ik_2link(reach * x / r, reach * y / r, L1, L2)[0]
''', named="divides by r at the base"),
    Slip("ik_2link_closest", "direction with atan2 arguments swapped", '''
def ik_2link_closest(x, y, L1, L2):
    r = math.hypot(x, y)
    a = math.atan2(x, y)
    reach = min(max(r, abs(L1 - L2)), L1 + L2)
    return ik_2link(reach * math.cos(a), reach * math.sin(a), L1, L2)[0]
''', named="atan2 arguments swapped"),
]
