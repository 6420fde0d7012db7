"""Slips in ex10 (six-joint arms), written from exercises/10_six_joint_arms.ipynb."""

from ._corpus import Slip

_EXP = '''
def twist_exp(S, theta):
    S = np.asarray(S, dtype=float)
    w, v = S[:3], S[3:]
    T = np.eye(4)
    {pre}
    K = skew(w)
    T[:3, :3] = {R}
    T[:3, 3] = {p}
    return T
'''
_R = "np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K @ K"
_P = "(np.eye(3) * theta + (1 - math.cos(theta)) * K + (theta - math.sin(theta)) * K @ K) @ v"
_TRANSLATION = "if not np.any(w):\n        T[:3, 3] = v * theta\n        return T"

_ARM = '''
def puma_arm_solutions(pc):
    x, y, z = (float(c) for c in pc)
    rho, phi = math.hypot(x, y), math.atan2(y, x)
    if rho < D3:
        return {empty}
    L3, gamma = {forearm}
    out = []
    for t1 in {shoulders}:
        x1, y1 = x * math.cos(t1) + y * math.sin(t1), z - D1
        c = (x1 * x1 + y1 * y1 - A2 * A2 - L3 * L3) / (2 * A2 * L3)
        if abs(c) > 1:
            continue
        for s in {elbows}:
            beta = math.atan2(s, c)
            t2 = math.atan2(y1, x1) - math.atan2(L3 * math.sin(beta), A2 + L3 * math.cos(beta))
            out.append({triple})
    return out{tail}
'''
_ARM_OK = dict(empty="[]", forearm="math.hypot(A3, D4), math.atan2(D4, A3)",
               shoulders="(phi + math.asin(D3 / rho), phi + math.pi - math.asin(D3 / rho))",
               elbows="(math.sqrt(1 - c * c), -math.sqrt(1 - c * c))", triple="[t1, t2, beta - gamma]", tail="")


def _arm(**changes):
    return _ARM.format(**{**_ARM_OK, **changes})


SLIPS = [
    # --------------------------------------------------------------- Part 1: the exponential of a twist
    Slip("twist_exp", "np.deg2rad(theta) first", _EXP.format(
        pre=_TRANSLATION + "\n    theta = np.deg2rad(theta)", R=_R, p=_P), named="degrees"),
    Slip("twist_exp", "general form divided by |omega theta|", '''
def twist_exp(S, theta):
    S = np.asarray(S, dtype=float)
    w, v = S[:3] * theta, S[3:] * theta
    phi = np.linalg.norm(w)
    K = skew(w)
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + np.sin(phi) / phi * K + (1 - np.cos(phi)) / phi ** 2 * K @ K
    T[:3, 3] = (np.eye(3) + (1 - np.cos(phi)) / phi ** 2 * K + (phi - np.sin(phi)) / phi ** 3 * K @ K) @ v
    return T
''', named="θ = 0 divides by zero"),
    Slip("twist_exp", "axis normalised, no translation branch", _EXP.format(
        pre="w = w / np.linalg.norm(w)", R=_R, p=_P), named="ω = 0 not handled"),
    Slip("twist_exp", "translation is v theta", _EXP.format(pre=_TRANSLATION, R=_R, p="v * theta"), named="p = vθ"),
    Slip("twist_exp", "translation R v theta", _EXP.format(pre=_TRANSLATION, R=_R, p="T[:3, :3] @ v * theta"),
         named=None),
    Slip("twist_exp", "minus sin in Rodrigues", _EXP.format(
        pre=_TRANSLATION, R="np.eye(3) - math.sin(theta) * K + (1 - math.cos(theta)) * K @ K", p=_P),
        named="rotation by −θ"),
    Slip("twist_exp", "rotation transposed at the end", _EXP.format(
        pre=_TRANSLATION, R="(" + _R + ").T", p=_P), named="rotation by −θ"),
    Slip("twist_exp", "theta over the norm of omega", '''
def twist_exp(S, theta):
    S = np.asarray(S, dtype=float)
    w, v = S[:3], S[3:]
    n = np.linalg.norm(w)
    K = skew(w / n)
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K @ K
    T[:3, 3] = (np.eye(3) * theta + (1 - math.cos(theta)) * K + (theta - math.sin(theta)) * K @ K) @ (v / n)
    return T
''', named="ω = 0 not handled"),
    # --------------------------------------------------------------- Part 2: the screw axis
    Slip("screw_axis_revolute", "v = omega x q", '''
def screw_axis_revolute(omega, q):
    w = np.asarray(omega, dtype=float) / np.linalg.norm(omega)
    return np.concatenate([w, np.cross(w, q)])
''', named="v = +ω × q"),
    Slip("screw_axis_revolute", "v = q x (-omega)", '''
def screw_axis_revolute(omega, q):
    w = np.asarray(omega, dtype=float) / np.linalg.norm(omega)
    return np.hstack([w, np.cross(q, -w)])
''', named="v = +ω × q"),
    Slip("screw_axis_revolute", "forgot to normalise", '''
def screw_axis_revolute(omega, q):
    w = np.asarray(omega, dtype=float)
    return np.concatenate([w, -np.cross(w, q)])
''', named="ω not normalised"),
    Slip("screw_axis_revolute", "normalised after v", '''
def screw_axis_revolute(omega, q):
    w = np.asarray(omega, dtype=float)
    v = -np.cross(w, q)
    return np.concatenate([w / np.linalg.norm(w), v])
''', named="v from the unnormalised ω"),
    Slip("screw_axis_revolute", "RTB's (v, omega)", '''
def screw_axis_revolute(omega, q):
    w = np.asarray(omega, dtype=float) / np.linalg.norm(omega)
    return np.concatenate([-np.cross(w, q), w])
''', named="(v, ω) order"),
    # --------------------------------------------------------------- Part 3: PoE, space form
    Slip("poe_fk_space", "M on the left", '''
def poe_fk_space(M, screws, thetas):
    T = np.array(M, dtype=float)
    for S, theta in zip(screws, thetas):
        T = T @ twist_exp(S, theta)
    return T
''', named="body form (M first)"),
    Slip("poe_fk_space", "each exponential multiplied on the left", '''
def poe_fk_space(M, screws, thetas):
    T = np.eye(4)
    for S, theta in zip(screws, thetas):
        T = twist_exp(S, theta) @ T
    return T @ np.asarray(M, dtype=float)
''', named="product in reverse order"),
    Slip("poe_fk_space", "reversed(), from the tool inwards", '''
def poe_fk_space(M, screws, thetas):
    T = np.asarray(M, dtype=float)
    for S, theta in reversed(list(zip(screws, thetas))):
        T = twist_exp(S, theta) @ T
    T2 = np.eye(4)
    for S, theta in zip(screws[::-1], thetas[::-1]):
        T2 = T2 @ twist_exp(S, theta)
    return T2 @ np.asarray(M, dtype=float)
''', named="product in reverse order"),
    Slip("poe_fk_space", "angles given in degrees", '''
def poe_fk_space(M, screws, thetas):
    T = np.eye(4)
    for S, theta in zip(screws, thetas):
        T = T @ twist_exp(S, math.radians(theta))
    return T @ np.asarray(M, dtype=float)
''', named="degrees"),
    Slip("poe_fk_space", "forgot M", '''
def poe_fk_space(M, screws, thetas):
    T = np.eye(4)
    for S, theta in zip(screws, thetas):
        T = T @ twist_exp(S, theta)
    return T
''', named="M left out"),
    # --------------------------------------------------------------- Part 4: PoE, body form
    Slip("poe_fk_body", "copied the space form", '''
def poe_fk_body(M, screws, thetas):
    T = np.eye(4)
    for B, theta in zip(screws, thetas):
        T = T @ twist_exp(B, theta)
    return T @ np.asarray(M, dtype=float)
''', named="space form (M last)"),
    Slip("poe_fk_body", "exponentials prepended after M", '''
def poe_fk_body(M, screws, thetas):
    E = np.eye(4)
    for B, theta in zip(screws, thetas):
        E = twist_exp(B, theta) @ E
    return np.asarray(M, dtype=float) @ E
''', named="product in reverse order"),
    # --------------------------------------------------------------- Part 5: the wrist centre
    Slip("wrist_centre", "plus d6", '''
def wrist_centre(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] + d6 * T[:3, 2]
''', named="+d6"),
    Slip("wrist_centre", "the approach axis as T[:3, 0]", '''
def wrist_centre(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] - d6 * T[:3, 0]
''', named="x axis for z"),
    Slip("wrist_centre", "z as the third row", '''
def wrist_centre(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] - d6 * T[2, :3]
''', named="row for column"),
    Slip("wrist_centre", "d6 straight down", '''
def wrist_centre(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] - np.array([0.0, 0.0, d6])
''', named="the base's z for the flange's"),
    # --------------------------------------------------------------- Part 6: the Puma's arms
    Slip("puma_arm_solutions", "only the right shoulder", _arm(shoulders="(phi + math.asin(D3 / rho),)"),
         named="only one shoulder branch"),
    Slip("puma_arm_solutions", "only elbow up", _arm(elbows="(math.sqrt(1 - c * c),)"),
         named="only one elbow branch"),
    Slip("puma_arm_solutions", "returned in degrees", _arm(triple="np.degrees([t1, t2, beta - gamma]).tolist()"),
         named="degrees"),
    Slip("puma_arm_solutions", "theta1 = atan2(y, x)", _arm(shoulders="(phi, phi + math.pi)"),
         named="shoulder offset left out"),
    Slip("puma_arm_solutions", "forearm is d4 alone", _arm(forearm="D4, math.pi / 2"), named="forearm without a3"),
    Slip("puma_arm_solutions", "None out of reach", _arm(empty="None", tail=" or None"),
         named="None when out of reach"),
    Slip("puma_arm_solutions", "second shoulder as phi - asin", _arm(
        shoulders="(phi + math.asin(D3 / rho), phi - math.asin(D3 / rho))"), named="second shoulder as φ − asin(D/ρ)"),
]
