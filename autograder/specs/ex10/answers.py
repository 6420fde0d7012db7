"""ex10's grader-only part: the hidden-case generators, the expected values (kinelib's: ``kinelib.screws``,
``kinelib.ik.puma560``) and the wrong versions, in plain numpy (see ``autograder/specs/README.md``)."""

from __future__ import annotations

import math

import numpy as np

from ..base import WrongVersions, random_pose, random_rotation
from . import public

WRONG = WrongVersions()

#: The Puma 560's arm, mm (``public.PUMA``), as plain constants the wrong versions can carry.
D1, A2, A3, D3, D4 = 671.83, 431.8, 20.3, 150.05, 431.8

# ----------------------------------------------------------------------------- hidden cases


def _unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def _revolute(rng):
    w = _unit(rng)
    return np.concatenate([w, -np.cross(w, rng.uniform(-200.0, 200.0, 3))])


def twist_exp_cases(rng):
    """Revolute screws through random points (any θ, θ = 0 twice, |θ| > π twice) and pure translations."""
    cases = [(_revolute(rng), float(rng.uniform(-math.pi, math.pi))) for _ in range(4)]
    cases += [(_revolute(rng), 0.0) for _ in range(2)]
    cases += [(np.concatenate([np.zeros(3), _unit(rng)]), float(rng.uniform(-80.0, 80.0))) for _ in range(2)]
    cases += [(_revolute(rng), float(rng.choice([-1, 1]) * rng.uniform(3.5, 6.0))) for _ in range(2)]
    return cases


def screw_axis_cases(rng):
    """Axes of random length (0.2 to 5, none of length 1) through random points."""
    return [(_unit(rng) * float(rng.uniform(0.2, 5.0)), rng.uniform(-200.0, 200.0, 3)) for _ in range(8)]


def _random_arm(rng):
    """3 to 6 joints, revolute screws through random points and one prismatic; a random M."""
    n = int(rng.integers(3, 7))
    S = np.array([_revolute(rng) for _ in range(n)])
    k = int(rng.integers(n))
    S[k] = np.concatenate([np.zeros(3), _unit(rng)])
    q = rng.uniform(-math.pi, math.pi, n)
    q[k] = rng.uniform(-100.0, 100.0)
    return random_pose(rng, 300.0), S, q


def _tree_case(table, rng):
    from kinelib import standard_to_tree
    from kinelib.screws import screws_from_dh
    M, S = screws_from_dh(standard_to_tree(table))
    return np.asarray(M, dtype=float), np.asarray(S, dtype=float)[:6], rng.uniform(-math.pi, math.pi, 6)


def poe_cases(rng):
    """The Puma 560 and the UR5 (kinelib's screws of their DH tables) at random angles, and random arms."""
    from kinelib.dh import PUMA560_STANDARD_DH, UR5_STANDARD_DH
    cases = [_tree_case(PUMA560_STANDARD_DH, rng) for _ in range(3)]
    cases += [_tree_case(UR5_STANDARD_DH, rng) for _ in range(2)]
    cases += [_random_arm(rng) for _ in range(5)]
    return cases


def poe_body_cases(rng):
    """:func:`poe_cases` with the screws in the tool frame."""
    return [public.body_case(*c) for c in poe_cases(rng)]


def wrist_cases(rng):
    """Random flange poses and d6 from 10 to 200 mm."""
    return [(random_pose(rng, 600.0), float(rng.uniform(10.0, 200.0))) for _ in range(8)]


def arm_cases(rng):
    """Wrist centres the arm reaches (at random angles), one too far, one inside the shoulder offset."""
    cases = [(public.puma_wrist(rng.uniform(-math.pi, math.pi, 3)),) for _ in range(8)]
    a = rng.uniform(-math.pi, math.pi)
    cases.append((np.array([1400.0 * math.cos(a), 1400.0 * math.sin(a), float(rng.uniform(0, 1200))]),))
    cases.append((np.array([100.0 * math.cos(a), 100.0 * math.sin(a), float(rng.uniform(0, 1200))]),))
    return cases


# ----------------------------------------------------------------------------- expected values


def expected_wrist_centre(T, d6):
    """p − d6·z (Craig §4.7; Siciliano §2.12.2): kinelib's ``ik.puma560`` step 1, written out."""
    T = np.asarray(T, dtype=float)
    return T[:3, 3] - d6 * T[:3, 2]


def expected_arm(pc):
    """The distinct (θ1, θ2, θ3) of kinelib's ``ik.puma560`` for a flange at ``pc`` (the table's d6 is 0)."""
    from kinelib.ik import puma560, wrap_angle
    T = np.eye(4)
    T[:3, 3] = pc
    out = []
    for q in puma560(T).branches:
        arm = np.asarray(wrap_angle(np.asarray(q[:3], dtype=float)), dtype=float)
        if not any(np.allclose(wrap_angle(arm - o), 0, atol=1e-9) for o in out):
            out.append(arm)
    return np.array(sorted(out, key=tuple)) if out else np.zeros((0, 3))


# ----------------------------------------------------------------------------- wrong versions: twist_exp


def _skew(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def _exp6(S, theta, degrees=False, by_norm=False, normalise=False, p_is_vtheta=False, minus=False):
    """e^[S]θ, the slip an argument: ``by_norm`` the general form that divides by φ = |ωθ|; ``normalise`` ω/|ω|
    first; ``p_is_vtheta`` the translation vθ; ``minus`` the rotation by −θ."""
    S = np.asarray(S, dtype=float)
    w, v = S[:3], S[3:]
    if degrees:
        theta = math.radians(theta)
    if normalise:
        w = w / np.linalg.norm(w)
    T = np.eye(4)
    if by_norm:
        phi = np.linalg.norm(w * theta)
        K = _skew(w * theta)
        T[:3, :3] = np.eye(3) + np.sin(phi) / phi * K + (1 - np.cos(phi)) / phi ** 2 * K @ K
        T[:3, 3] = (np.eye(3) + (1 - np.cos(phi)) / phi ** 2 * K + (phi - np.sin(phi)) / phi ** 3 * K @ K) @ (v * theta)
        return T
    K = _skew(w)
    s = -math.sin(theta) if minus else math.sin(theta)
    T[:3, :3] = np.eye(3) + s * K + (1 - math.cos(theta)) * K @ K
    if p_is_vtheta:
        T[:3, 3] = v * theta
    else:
        T[:3, 3] = (np.eye(3) * theta + (1 - math.cos(theta)) * K + (theta - math.sin(theta)) * K @ K) @ v
    return T


@WRONG("twist_exp", "degrees")
def twist_exp_degrees(S, theta):
    return _exp6(S, theta, degrees=True)


@WRONG("twist_exp", "θ = 0 divides by zero")
def twist_exp_by_norm(S, theta):
    with np.errstate(all="ignore"):
        return _exp6(S, theta, by_norm=True)


@WRONG("twist_exp", "ω = 0 not handled")
def twist_exp_normalised(S, theta):
    with np.errstate(all="ignore"):
        return _exp6(S, theta, normalise=True)


@WRONG("twist_exp", "p = vθ")
def twist_exp_p_vtheta(S, theta):
    return _exp6(S, theta, p_is_vtheta=True)


@WRONG("twist_exp", "rotation by −θ")
def twist_exp_minus(S, theta):
    return _exp6(S, theta, minus=True)


# ----------------------------------------------------------------------------- wrong versions: screw_axis_revolute


@WRONG("screw_axis_revolute", "v = +ω × q")
def screw_axis_plus(omega, q):
    w = np.asarray(omega, dtype=float) / np.linalg.norm(omega)
    return np.concatenate([w, np.cross(w, q)])


@WRONG("screw_axis_revolute", "ω not normalised")
def screw_axis_raw(omega, q):
    w = np.asarray(omega, dtype=float)
    return np.concatenate([w, -np.cross(w, q)])


@WRONG("screw_axis_revolute", "v from the unnormalised ω")
def screw_axis_raw_v(omega, q):
    w = np.asarray(omega, dtype=float)
    return np.concatenate([w / np.linalg.norm(w), -np.cross(w, q)])


@WRONG("screw_axis_revolute", "(v, ω) order")
def screw_axis_v_first(omega, q):
    w = np.asarray(omega, dtype=float) / np.linalg.norm(omega)
    return np.concatenate([-np.cross(w, q), w])


# ----------------------------------------------------------------------------- wrong versions: PoE


def _product(screws, thetas, reverse=False, degrees=False):
    T = np.eye(4)
    pairs = list(zip(np.asarray(screws, dtype=float), np.asarray(thetas, dtype=float)))
    for S, t in (pairs[::-1] if reverse else pairs):
        T = T @ _exp6(S, float(t), degrees=degrees)
    return T


@WRONG("poe_fk_space", "body form (M first)")
def poe_fk_space_m_first(M, screws, thetas):
    return np.asarray(M, dtype=float) @ _product(screws, thetas)


@WRONG("poe_fk_space", "product in reverse order")
def poe_fk_space_reversed(M, screws, thetas):
    return _product(screws, thetas, reverse=True) @ np.asarray(M, dtype=float)


@WRONG("poe_fk_space", "degrees")
def poe_fk_space_degrees(M, screws, thetas):
    return _product(screws, thetas, degrees=True) @ np.asarray(M, dtype=float)


@WRONG("poe_fk_space", "M left out")
def poe_fk_space_no_m(M, screws, thetas):
    return _product(screws, thetas)


@WRONG("poe_fk_body", "space form (M last)")
def poe_fk_body_m_last(M, screws, thetas):
    return _product(screws, thetas) @ np.asarray(M, dtype=float)


@WRONG("poe_fk_body", "product in reverse order")
def poe_fk_body_reversed(M, screws, thetas):
    return np.asarray(M, dtype=float) @ _product(screws, thetas, reverse=True)


# ----------------------------------------------------------------------------- wrong versions: wrist_centre


@WRONG("wrist_centre", "+d6")
def wrist_centre_plus(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] + d6 * T[:3, 2]


@WRONG("wrist_centre", "x axis for z")
def wrist_centre_x(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] - d6 * T[:3, 0]


@WRONG("wrist_centre", "row for column")
def wrist_centre_row(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] - d6 * T[2, :3]


@WRONG("wrist_centre", "the base's z for the flange's")
def wrist_centre_base_z(T, d6):
    T = np.asarray(T, dtype=float)
    return T[:3, 3] - np.array([0.0, 0.0, d6])


# ----------------------------------------------------------------------------- wrong versions: the Puma's arm


def _arm(pc, shoulders=(0, 1), elbows=(1, -1), offset=None, a3=None, degrees=False, mirrored=False):
    """The Puma's (θ1, θ2, θ3) for the wrist centre ``pc``, the slip an argument (``offset`` and ``a3`` default
    to D3 and A3, read in the body so that the pasted chunk carries them)."""
    offset = D3 if offset is None else offset
    a3 = A3 if a3 is None else a3
    x, y, z = (float(c) for c in pc)
    rho, phi = math.hypot(x, y), math.atan2(y, x)
    if rho < abs(offset) or rho == 0:
        return []
    L3, gamma = math.hypot(a3, D4), math.atan2(D4, a3)
    out = []
    for k in shoulders:
        t1 = phi + math.asin(offset / rho) if k == 0 else (
            phi - math.asin(offset / rho) if mirrored else phi + math.pi - math.asin(offset / rho))
        x1, y1 = x * math.cos(t1) + y * math.sin(t1), z - D1
        c = (x1 * x1 + y1 * y1 - A2 * A2 - L3 * L3) / (2 * A2 * L3)
        if abs(c) > 1:
            continue
        for sign in elbows:
            beta = math.atan2(sign * math.sqrt(1 - c * c), c)
            t2 = math.atan2(y1, x1) - math.atan2(L3 * math.sin(beta), A2 + L3 * math.cos(beta))
            out.append([t1, t2, beta - gamma])
    return np.degrees(out).tolist() if degrees else out


@WRONG("puma_arm_solutions", "only one shoulder branch")
def puma_arm_right_only(pc):
    return _arm(pc, shoulders=(0,))


@WRONG("puma_arm_solutions", "only one elbow branch")
def puma_arm_one_elbow(pc):
    return _arm(pc, elbows=(1,))


@WRONG("puma_arm_solutions", "degrees")
def puma_arm_degrees(pc):
    return _arm(pc, degrees=True)


@WRONG("puma_arm_solutions", "shoulder offset left out")
def puma_arm_no_offset(pc):
    return _arm(pc, offset=0.0)


@WRONG("puma_arm_solutions", "forearm without a3")
def puma_arm_no_a3(pc):
    return _arm(pc, a3=0.0)


@WRONG("puma_arm_solutions", "second shoulder as φ − asin(D/ρ)")
def puma_arm_mirrored(pc):
    return _arm(pc, mirrored=True)


@WRONG("puma_arm_solutions", "None when out of reach")
def puma_arm_none(pc):
    return _arm(pc) or None
