"""ex10's public part: the public cases, the judges, the detectors and the hints (what a student may read).

It ships in the student edition as it is.  The wrong versions the hints describe are in ``answers.py``,
bound to them by name (``base.join_mistakes``).  The Puma's arm solutions are judged by what they do (each
puts the wrist centre on the target by kinelib's forward kinematics, all of them, none twice), never by
matching one angle where several are right.
"""

from __future__ import annotations

import math

import numpy as np

from ..base import Outcome, Raised, Value, compare_allclose, compare_pose, no_value_outcome, short, wrap_angle

# ----------------------------------------------------------------------------- the Puma 560 (kinelib's table)

#: The Puma 560's arm constants, mm, from ``kinelib.dh.PUMA560_STANDARD_DH`` (the statement gives them).
PUMA = {"d1": 671.83, "a2": 431.8, "a3": 20.3, "d3": 150.05, "d4": 431.8}


def puma_wrist(q123):
    """The Puma 560's wrist centre (frame 4's origin) at the arm's joint angles (θ1, θ2, θ3), by kinelib's DH."""
    from kinelib.dh import PUMA560_STANDARD_DH, dh_matrix
    T = np.eye(4)
    for k, angle in enumerate((*q123, 0.0)):
        d, theta0, a, alpha = PUMA560_STANDARD_DH[k]
        T = T @ np.asarray(dh_matrix(d, theta0 + float(angle), a, alpha), dtype=float)
    return T[:3, 3]


def puma_screws():
    """The Puma 560's (M, S) for the space form, by kinelib (``screws_from_dh`` of its converted table)."""
    from kinelib import standard_to_tree
    from kinelib.dh import PUMA560_STANDARD_DH
    from kinelib.screws import screws_from_dh
    M, S = screws_from_dh(standard_to_tree(PUMA560_STANDARD_DH))
    return np.asarray(M, dtype=float), np.asarray(S, dtype=float)[:6]


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _screw(axis, point):
    w = _unit(axis)
    return np.concatenate([w, -np.cross(w, np.asarray(point, dtype=float))])


def _pose(R, p):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


_RX90 = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])
#: A planar 2-link arm (L = 100, 60) about z and a vertical RP arm: small arms worked by hand.
_M2 = _pose(np.eye(3), (160.0, 0.0, 0.0))
_S2 = np.array([[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -100.0, 0]])
_M_RP = _pose(_RX90, (0.0, 50.0, 200.0))
_S_RP = np.array([[0, 0, 1.0, 0, 0, 0], [0, 0, 0, 0, 0, 1.0], [0, 1.0, 0, -200.0, 0, 0]])


def _puma_case(q):
    M, S = puma_screws()
    return M, S, np.asarray(q, dtype=float)


def body_case(M, S, q):
    """The same arm for the body form: the tool-frame screws B = [Ad_M⁻¹] S (by kinelib's ``body_from_space``)."""
    from kinelib.screws import body_from_space
    return M, np.asarray(body_from_space(M, S), dtype=float), q


_c, _s = math.cos(0.6), math.sin(0.6)
_R_TILT = np.array([[_c, 0, _s], [0, 1.0, 0], [-_s, 0, _c]])

PUBLIC = {
    "twist_exp": [
        (np.array([0, 0, 1.0, 0, 0, 0]), math.pi / 2),                  # about z through the base
        (_screw((0, 0, 1), (100, 0, 0)), math.pi / 2),                  # about z through (100, 0, 0)
        (_screw((1, 2, 2), (10, -20, 30)), 0.7),
        (_screw((0, 1, 0), (50, 0, 0)), 0.0),                           # θ = 0: the identity
        (np.array([0, 0, 0, 0.6, 0, 0.8]), 25.0),                        # a pure translation (ω = 0)
        (_screw((-1, 1, 0), (0, 0, 40)), -2.5),
    ],
    "screw_axis_revolute": [
        (np.array([0, 0, 1.0]), np.array([100.0, 0, 0])),
        (np.array([0, 0, 2.0]), np.array([0, 50.0, 0])),                 # not a unit axis
        (np.array([1.0, 1.0, 0]), np.array([10.0, 20.0, 30.0])),
        (np.array([0, -3.0, 4.0]), np.array([-5.0, 7.0, 1.0])),
    ],
    "poe_fk_space": [
        (_M2, _S2, np.array([0.3, 1.1])),
        (_M_RP, _S_RP, np.array([0.5, 30.0, -0.4])),
        _puma_case([0.3, -0.7, 0.4, 1.2, -0.5, 2.0]),
    ],
    "poe_fk_body": [
        body_case(_M2, _S2, np.array([0.3, 1.1])),
        body_case(_M_RP, _S_RP, np.array([0.5, 30.0, -0.4])),
        body_case(*_puma_case([0.3, -0.7, 0.4, 1.2, -0.5, 2.0])),
    ],
    "wrist_centre": [
        (_pose(np.eye(3), (300.0, 100.0, 500.0)), 56.25),
        (_pose(_R_TILT, (400.0, -150.0, 300.0)), 56.25),
        (_pose(_RX90, (0.0, 0.0, 0.0)), 100.0),
    ],
    "puma_arm_solutions": [
        (np.array([400.0, 200.0, 300.0]),),
        (np.array([-300.0, 250.0, 900.0]),),
        (np.array([100.0, -500.0, 671.83]),),
        (np.array([1500.0, 0.0, 600.0]),),                              # out of reach: []
        (np.array([50.0, 60.0, 800.0]),),                               # inside the shoulder offset: []
    ],
}

# ----------------------------------------------------------------------------- judges


def _atol(expected) -> float:
    """1e-6 of the largest entry (at least 1e-6): a translation of 1000 mm carries the rounding of its terms."""
    try:
        return 1e-6 * max(1.0, float(np.max(np.abs(np.asarray(expected, dtype=float)))))
    except (TypeError, ValueError):
        return 1e-6


def compare_twist(args, expected, got: Value) -> Outcome:
    """A screw axis (ω, v): 6 numbers, ω first."""
    return compare_allclose(args, expected, got, atol=_atol(expected))


def compare_point(args, expected, got: Value) -> Outcome:
    """3 numbers, mm."""
    return compare_allclose(args, expected, got, atol=_atol(expected))


def _rows(got: Value):
    arr = got.array
    if arr is None:
        return None
    if arr.size == 0:
        return np.zeros((0, 3))
    if arr.ndim == 1 and arr.shape == (3,):
        arr = arr.reshape(1, 3)
    if arr.ndim != 2 or arr.shape[1] != 3:
        return None
    return arr


#: How close (mm) each solution must put the wrist centre: 1e-6 of the arm's size.
REACH_TOL = 1e-6 * (1.0 + sum(PUMA.values()))


def _same_angles(a, b, tol=1e-6) -> bool:
    return bool(np.all(np.abs(wrap_angle(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))) < tol))


def _distinct(rows) -> bool:
    return all(not _same_angles(rows[i], rows[j], 1e-6) for i in range(len(rows)) for j in range(i))


def judge_arm(args, expected, got: Value) -> Outcome:
    """Every (θ1, θ2, θ3) puts the wrist centre on ``pc`` (kinelib's FK), none twice, as many as there are."""
    (pc,) = args
    pc = np.asarray(pc, dtype=float)
    early = no_value_outcome(expected, got)
    if early is not None and not (got.array is not None and got.array.size == 0):
        return early
    rows = _rows(got)
    if rows is None:
        return Outcome(False, f"expected a list of (θ1, θ2, θ3) triples, got shape {got.array.shape}")
    n, expected_n = len(rows), len(np.asarray(expected, dtype=float).reshape(-1, 3))
    if expected_n == 0:
        return Outcome(True) if n == 0 else Outcome(
            False, f"the wrist centre {short(pc)} is out of the arm's reach; expected [], got {n} solution(s)")
    for k, sol in enumerate(rows):
        if not np.all(np.isfinite(sol)):
            return Outcome(False, f"solution {k} contains NaN or infinity")
        reached = puma_wrist(sol)
        err = float(np.linalg.norm(reached - pc))
        if err > REACH_TOL:
            return Outcome(False, f"solution {k} {short(sol)} puts the wrist centre at {short(reached)}, "
                                  f"{err:.4g} mm from {short(pc)}")
    if not _distinct(rows):
        return Outcome(False, "two of your solutions are the same arm configuration (angles equal modulo 2π)")
    if n != expected_n:
        return Outcome(False, f"expected {expected_n} solutions (2 shoulders x 2 elbows), got {n}: each reaches "
                              f"the wrist centre, some are missing")
    return Outcome(True)


def same_solution_set(expected, got: Value) -> bool:
    """The same set of (θ1, θ2, θ3) (any order, angles modulo 2π): mistake matching."""
    if isinstance(expected, Raised):
        return bool(got.error) and expected.name in got.error
    exp = np.asarray(expected, dtype=float).reshape(-1, 3)
    rows = _rows(got)
    if rows is None or len(rows) != len(exp):
        return False
    left = list(range(len(rows)))
    for e in exp:
        hit = next((i for i in left if np.all(np.isfinite(rows[i])) and _same_angles(rows[i], e)), None)
        if hit is None:
            return False
        left.remove(hit)
    return True


def text_arm(args, expected) -> str:
    """The "expected:" line: what the judge asks, not one list of angles."""
    n = len(np.asarray(expected, dtype=float).reshape(-1, 3))
    if n == 0:
        return "[] (the wrist centre is out of reach)"
    return f"{n} distinct (θ1, θ2, θ3) each putting the wrist centre on the target, in any order, e.g. {short(expected)}"


def _scaled_pose(args, expected, got: Value, scale: float) -> Outcome:
    """:func:`compare_pose` with the translation to 1e-6 of ``scale`` + |t|: the terms an honest answer adds up
    (|v|·|θ| of each turn, M's translation) can be far larger than the result, and carry their rounding into it
    (6e-5 mm for float32 after 6 rad about an axis 150 mm away); every known slip is off by millimetres."""
    if isinstance(expected, Raised):
        return compare_pose(args, expected, got)
    t = float(np.linalg.norm(np.asarray(expected, dtype=float)[:3, 3]))
    return compare_pose(args, expected, got, trans_tol=1e-6 * (1.0 + t + scale) / (1.0 + t))


def compare_exp(args, expected, got: Value) -> Outcome:
    """``twist_exp``: a 4x4 pose (:func:`_scaled_pose`, the scale |v|·(|θ| + 2))."""
    S, theta = args
    return _scaled_pose(args, expected, got, float(np.linalg.norm(np.asarray(S, dtype=float)[3:])) * (abs(theta) + 2))


def compare_fk(args, expected, got: Value) -> Outcome:
    """``poe_fk_space`` / ``poe_fk_body``: a 4x4 pose (:func:`_scaled_pose`, the scale |M's p| + Σ|vᵢ|·(|θᵢ| + 2))."""
    M, screws, thetas = args
    screws, thetas = np.asarray(screws, dtype=float), np.asarray(thetas, dtype=float)
    scale = float(np.linalg.norm(np.asarray(M, dtype=float)[:3, 3]))
    scale += float(np.sum(np.linalg.norm(screws[:, 3:], axis=1) * (np.abs(thetas) + 2))) if screws.size else 0.0
    return _scaled_pose(args, expected, got, scale)

# ----------------------------------------------------------------------------- detectors


def _fails_at(condition):
    def detect(args, expected, got):
        if not condition(args):
            return False
        return bool(got.error) or (got.array is not None and not np.all(np.isfinite(got.array)))
    return detect


_theta_zero = _fails_at(lambda args: float(args[1]) == 0.0)
_omega_zero = _fails_at(lambda args: float(np.linalg.norm(np.asarray(args[0], dtype=float)[:3])) == 0.0)


def _reaching(rows, pc):
    return [r for r in rows if np.all(np.isfinite(r)) and np.linalg.norm(puma_wrist(r) - pc) <= REACH_TOL]


def _half(kind):
    """``detect``: half the solutions, all reaching and distinct; ``kind`` says which branch is missing."""
    def detect(args, expected, got):
        rows = _rows(got) if got.array is not None else None
        exp = np.asarray(expected, dtype=float).reshape(-1, 3) if not isinstance(expected, Raised) else None
        if rows is None or exp is None or len(exp) != 4 or len(rows) != 2:
            return False
        if len(_reaching(rows, np.asarray(args[0], dtype=float))) != 2 or not _distinct(rows):
            return False
        one_shoulder = _same_angles(rows[0][0], rows[1][0])
        return one_shoulder if kind == "shoulder" else not one_shoulder
    return detect


def _in_degrees(args, expected, got):
    """``detect``: the answer in degrees (in radians it would pass)."""
    rows = _rows(got) if got.array is not None else None
    if rows is None or len(rows) == 0 or isinstance(expected, Raised):
        return False
    return judge_arm(args, expected, Value(array=np.radians(rows))).ok


def _none_for_empty(args, expected, got):
    return got.is_none and np.asarray(expected, dtype=float).size == 0


# ----------------------------------------------------------------------------- hints

_DEGREES = ("the angles are radians: np.sin, np.cos (and np.arctan2) work in radians; do not convert with "
            "np.radians / np.deg2rad, or out with np.degrees")

HINTS = {
    "twist_exp": [
        ("degrees", _DEGREES),
        ("θ = 0 divides by zero", "at θ = 0 your formula divides by θ (or by |ωθ|): e^[S]·0 is the identity; "
         "with a unit ω, R = I + sin θ [ω] + (1 − cos θ)[ω]² and p = (Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v "
         "need no division at all", _theta_zero),
        ("ω = 0 not handled", "a screw with ω = 0 is a pure translation (a prismatic joint): e^[S]θ = [I, vθ; 0, 1]; "
         "normalising ω (or dividing by |ω|) there gives NaN", _omega_zero),
        ("p = vθ", "the translation of a turn is not vθ: p = (Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v "
         "(Lynch & Park Prop. 3.25); vθ holds only for ω = 0"),
        ("rotation by −θ", "your rotation part turns by −θ (the transpose): R = I + sin θ [ω] + (1 − cos θ)[ω]², "
         "with [ω] the skew matrix of ω such that [ω] x = ω × x"),
    ],
    "screw_axis_revolute": [
        ("v = +ω × q", "v is the velocity of the point at the base origin as the body turns about the axis: "
         "v = −ω × q (= q × ω), not ω × q (Lynch & Park §3.3.2.2)"),
        ("ω not normalised", "the axis may come with any length: S = (ω̂, −ω̂ × q) with ω̂ = ω/|ω|, so that θ is "
         "the angle in radians"),
        ("v from the unnormalised ω", "normalise ω before v = −ω̂ × q too: v from the raw ω is |ω| times too long"),
        ("(v, ω) order", "the course's twists are (ω, v), Lynch & Park's order: the angular part first"),
    ],
    "poe_fk_space": [
        ("body form (M first)", "the space form puts M last: T = e^[S1]θ1 ··· e^[Sn]θn M (screws in the base "
         "frame); M first is the body form, for tool-frame screws"),
        ("product in reverse order", "the exponentials go from joint 1 (nearest the base) on the left to joint n "
         "on the right: e^[S1]θ1 e^[S2]θ2 ··· e^[Sn]θn M"),
        ("degrees", _DEGREES),
        ("M left out", "the product of exponentials moves the zero configuration's tool pose: T = e^[S1]θ1 ··· "
         "e^[Sn]θn M; without M you get the motion, not the pose"),
    ],
    "poe_fk_body": [
        ("space form (M last)", "the body form puts M first: T = M e^[B1]θ1 ··· e^[Bn]θn (screws in the tool "
         "frame); M last is the space form, for base-frame screws"),
        ("product in reverse order", "the exponentials go from joint 1 on the left to joint n on the right, "
         "after M: M e^[B1]θ1 ··· e^[Bn]θn"),
    ],
    "wrist_centre": [
        ("+d6", "the wrist centre is d6 back from the flange along its approach axis z: p − d6·z, not p + d6·z"),
        ("x axis for z", "the approach axis is the third column of R, T[:3, 2] (z), not the first (x)"),
        ("row for column", "the flange's z axis in base coordinates is a column of R, T[:3, 2]; the row T[2, :3] "
         "is the base's z in flange coordinates"),
        ("the base's z for the flange's", "the wrist centre is d6 back along the flange's own approach axis, "
         "T[:3, 2], not straight down the base's z: p − d6·(0, 0, 1) holds only for a flange pointing up"),
    ],
    "puma_arm_solutions": [
        ("only one shoulder branch", "θ1 has two solutions, the wrist centre on either side of the shoulder: "
         "θ1 = φ + asin(D/ρ) and φ + π − asin(D/ρ); each has two elbows, so 4 in all", _half("shoulder")),
        ("only one elbow branch", "for each θ1 the elbow can be up or down (±√(1 − c3²)): return both, 4 in all",
         _half("elbow")),
        ("degrees", _DEGREES, _in_degrees),
        ("shoulder offset left out", "the wrist centre sits d3 = 150.05 mm beside joint 1's axis: "
         "θ1 = atan2(y, x) holds only for d3 = 0; solve x sin θ1 − y cos θ1 = d3"),
        ("forearm without a3", "the forearm from the elbow to the wrist centre is (a3, d4), of length "
         "√(a3² + d4²), at the angle atan2(d4, a3) from x3: leaving a3 out misses by about 20 mm"),
        ("second shoulder as φ − asin(D/ρ)", "sin(θ1 − φ) = D/ρ has the solutions θ1 − φ = asin(D/ρ) and "
         "π − asin(D/ρ); −asin(D/ρ) solves sin(θ1 − φ) = −D/ρ, the offset on the wrong side"),
        ("None when out of reach", "where the wrist centre is out of reach the task asks for [] (an empty list), "
         "not None", _none_for_empty),
    ],
}
