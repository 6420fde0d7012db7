"""ex07, numerical inverse kinematics: the 2-link Jacobian, gradient descent, one damped
least-squares step, Levenberg-Marquardt with joint limits.

The contract (the exercise notebook ``solutions/07_numerical_ik.ipynb``):

- ``jacobian_2link(theta0, theta1, L1, L2)``: the 2x2 ∂(x, y)/∂(θ0, θ1), one column per joint;
- ``gradient_descent_ik(theta, target, L1, L2, alpha, n_steps)``: θ, shape (2,), after exactly
  ``n_steps`` steps ``θ += α Jᵀ (target − f(θ))`` (``n_steps = 0``: θ itself);
- ``dls_step(theta, target, L1, L2, damping)``: ``θ + (JᵀJ + λ²I)⁻¹ Jᵀ (target − f(θ))``, shape (2,);
- ``ik_lm(x, y, lengths, limits)``: one θ, shape (n,), inside the limits, for an n-link planar arm
  (n >= 1).  The statement names the targets it judges and what each must get: a reachable
  target (the tip of a configuration inside the limits) within 1e-4 mm; a target beyond the
  stretched arm, in a direction the base joint can face (every other joint's range holding 0),
  the stretched arm's distance r − ΣL within 1e-4 mm.  Those are what seeded restarts reach;
  the closest point to a target the limits alone keep out of reach is not asked (no restart
  scheme can promise it), and no hidden case is of that kind.

The first three are deterministic algorithms, compared number by number; ``ik_lm`` is judged by
forward kinematics: inside the limits, and as close as the best possible, which for the two
kinds of target above is known exactly (``best_distance``).
"""

from __future__ import annotations

import math

import numpy as np

from .base import Graded, Mistake, Outcome, Spec, Value, compare_allclose, short

# ----------------------------------------------------------------------------- trusted helpers


def planar_fk(thetas, lengths):
    heading = np.cumsum(np.asarray(thetas, dtype=float))
    L = np.asarray(lengths, dtype=float)
    return np.array([np.sum(L * np.cos(heading)), np.sum(L * np.sin(heading))])


def expected_jacobian(t0, t1, L1, L2):
    s0, c0, s01, c01 = math.sin(t0), math.cos(t0), math.sin(t0 + t1), math.cos(t0 + t1)
    return np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])


def expected_gradient_descent(theta, target, L1, L2, alpha, n_steps):
    theta = np.array(theta, dtype=float)
    for _ in range(int(n_steps)):
        e = np.asarray(target, dtype=float) - planar_fk(theta, (L1, L2))
        theta = theta + alpha * expected_jacobian(theta[0], theta[1], L1, L2).T @ e
    return theta


def expected_dls(theta, target, L1, L2, damping):
    theta = np.array(theta, dtype=float)
    J = expected_jacobian(theta[0], theta[1], L1, L2)
    e = np.asarray(target, dtype=float) - planar_fk(theta, (L1, L2))
    return theta + np.linalg.solve(J.T @ J + damping ** 2 * np.eye(2), J.T @ e)


def best_distance(x, y, lengths, limits):
    """The best tip distance for the cases this spec generates (see the module docstring)."""
    reach = float(np.sum(lengths))
    r = math.hypot(x, y)
    return max(0.0, r - reach)


# ----------------------------------------------------------------------------- inputs

_ARMS = [(10.0, 7.0), (8.0, 8.0), (12.0, 5.0), (6.0, 9.0)]


def _jacobian_cases(rng, n=8):
    return [(float(rng.uniform(-np.pi, np.pi)), float(rng.uniform(-np.pi, np.pi)), *_ARMS[k % 4]) for k in range(n)]


def _target(rng, L1, L2):
    r, a = rng.uniform(abs(L1 - L2) + 1, L1 + L2 - 1), rng.uniform(-np.pi, np.pi)
    return [float(r * math.cos(a)), float(r * math.sin(a))]


def _gd_cases(rng, n=10):
    """Random starts and targets; slot 8 takes no step at all (n_steps = 0: θ itself)."""
    out = []
    for k in range(n):
        L1, L2 = _ARMS[k % 4]
        alpha = float(rng.uniform(0.2, 0.8) / (L1 + L2) ** 2)
        steps = 0 if k == 8 else int(rng.integers(2, 30))
        out.append(([float(v) for v in rng.uniform(-1.5, 1.5, 2)], _target(rng, L1, L2), L1, L2, alpha, steps))
    return out


def _dls_cases(rng, n=10):
    """Random starts; slot 8 from the stretched arm (J singular: only the damping keeps the step finite)."""
    out = []
    for k in range(n):
        L1, L2 = _ARMS[k % 4]
        theta = [float(rng.uniform(-np.pi, np.pi)), 0.0] if k == 8 else [float(v) for v in rng.uniform(-1.5, 1.5, 2)]
        out.append((theta, _target(rng, L1, L2), L1, L2, float(rng.uniform(0.5, 5.0))))
    return out


def _lm_cases(rng, n=10):
    """Reachable targets (tips of configurations well inside the limits) of 1- to 4-link arms, targets
    beyond the stretched arm in a direction the base joint can face (slots 3 and 7), and the base
    itself for an arm that can close into a triangle (slot 9)."""
    out = []
    for k in range(n):
        m = 1 if k == 8 else 2 + k % 3
        lengths = [float(v) for v in rng.uniform(3, 12, m)]
        limits = [(float(-rng.uniform(0.6, 2.6)), float(rng.uniform(0.6, 2.6))) for _ in range(m)]
        if k % 4 == 3:   # beyond the stretched arm, in a direction the base joint can face
            a = rng.uniform(0.8 * limits[0][0], 0.8 * limits[0][1])
            r = sum(lengths) + rng.uniform(1, 10)
            x, y = r * math.cos(a), r * math.sin(a)
        else:            # reachable: the tip of a configuration inside the limits
            q = [rng.uniform(0.9 * lo, 0.9 * hi) for lo, hi in limits]
            x, y = planar_fk(q, lengths)
        out.append((float(x), float(y), lengths, limits))
    if n >= 10:   # the base: reached with the three links as a triangle (θ1 = θ2 = 120°)
        out[9] = (0.0, 0.0, [5.0, 5.0, 5.0], [(-2.5, 2.5)] * 3)
    return out


# ----------------------------------------------------------------------------- judging


def compare_angles(args, expected, got: Value) -> Outcome:
    """``compare_allclose`` with the stated shape (2,): a (2, 1) column or a (1, 2) row is another answer."""
    if got.array is not None and not got.error and got.array.shape != np.shape(expected) \
            and got.array.size == np.size(expected):
        return Outcome(False, f"shape {got.array.shape}: the task asks for θ as an array of shape "
                              f"{np.shape(expected)}")
    return compare_allclose(args, expected, got)


def _flat_but_same(args, expected, got):
    """The right numbers in a column or a row where the task asks for shape (n,)."""
    arr = got.array
    if arr is None or got.error or arr.ndim != 2 or 1 not in arr.shape:
        return False
    if isinstance(expected, (int, float)):   # ik_lm: judged by what the flattened answer does
        return judge_lm(args, expected, Value(array=arr.reshape(-1))).ok
    return arr.size == np.size(expected) and bool(np.allclose(arr.reshape(-1), np.reshape(expected, -1),
                                                              atol=1e-6, rtol=1e-6))


def judge_lm(args, expected, got: Value) -> Outcome:
    x, y, lengths, limits = args
    if got.error or got.is_none or got.unreadable or got.array is None:
        return Outcome(False, f"got {got.describe()}")
    n = len(lengths)
    if got.array.size != n:
        return Outcome(False, f"expected {n} joint angles, got shape {got.array.shape}")
    if got.array.shape != (n,):
        return Outcome(False, f"shape {got.array.shape}: the task asks for θ as an array of shape ({n},)")
    theta = got.array.reshape(-1)
    if not np.all(np.isfinite(theta)):
        return Outcome(False, "the answer contains NaN or infinity")
    theta = _in_limit_range(theta, limits)
    lo, hi = np.asarray(limits, dtype=float).T
    if np.any(theta < lo - 1e-9) or np.any(theta > hi + 1e-9):
        return Outcome(False, f"{short(got.array.reshape(-1))} is outside the joint limits "
                              f"{short(np.asarray(limits))}")
    dist = float(np.linalg.norm(planar_fk(theta, lengths) - [x, y]))
    if dist <= expected + 1e-4:
        return Outcome(True)
    return Outcome(False, f"the distance to the target is {dist:.4g} mm (tip at "
                          f"{short(planar_fk(theta, lengths))}); {expected:.4g} mm is possible")


def text_lm(args, expected) -> str:
    """The feedback's "expected:" for ik_lm: the distance to the target (mm) that is possible."""
    x, y, lengths, limits = args
    if expected <= 0:
        return ("a configuration inside the limits with distance to the target (mm) 0, within 1e-4 "
                "(the target is reachable inside the limits)")
    return (f"a configuration inside the limits with distance to the target (mm) {expected:.4g}, within "
            f"1e-4: the target is {math.hypot(x, y):.4g} mm from the base, beyond the stretched arm's "
            f"{sum(lengths):.4g} mm, so the stretched arm pointing at it is the best possible")


def _in_limit_range(theta, limits):
    """Each angle moved by a multiple of 2π into [lo − 1e-9, lo − 1e-9 + 2π): the same joint position.

    The limits this spec uses lie inside (−π, π), so an angle equal to an in-limit one modulo 2π
    (say 0.1 − 2π) is moved into the limits and judged as the configuration it is; an angle a
    rounding error below ``lo`` stays where it is.
    """
    lo = np.asarray(limits, dtype=float)[:, 0] - 1e-9
    theta = np.asarray(theta, dtype=float)
    return np.where((theta >= lo) & (theta < lo + 2 * np.pi), theta, lo + np.mod(theta - lo, 2 * np.pi))


def _outside_limits(args, expected, got):
    if got.array is None or got.array.size != len(args[2]) or not np.all(np.isfinite(got.array)):
        return False
    lo, hi = np.asarray(args[3], dtype=float).T
    theta = _in_limit_range(got.array.reshape(-1), args[3])
    return bool(np.any(theta < lo - 1e-9) or np.any(theta > hi + 1e-9))


def _inside_but_short(args, expected, got):
    if got.array is None or got.array.size != len(args[2]) or _outside_limits(args, expected, got):
        return False
    theta = _in_limit_range(got.array.reshape(-1), args[3])
    return bool(np.all(np.isfinite(theta)) and
                np.linalg.norm(planar_fk(theta, args[2]) - [args[0], args[1]]) > expected + 1e-4)


def _undamped(args, expected, got):
    """The undamped step where JᵀJ is invertible; where it is singular, any failure (an error or junk)."""
    from .base import same_allclose
    theta, target, L1, L2, damping = args
    J = expected_jacobian(theta[0], theta[1], L1, L2)
    if np.linalg.cond(J.T @ J) > 1e10:
        return True
    try:
        wrong = dls_undamped(*args)
    except Exception:  # noqa: BLE001
        return False
    return same_allclose(wrong, got)


# ----------------------------------------------------------------------------- known mistakes


def jacobian_transposed(theta0, theta1, L1, L2):
    import numpy as np
    s0, c0, s01, c01 = np.sin(theta0), np.cos(theta0), np.sin(theta0 + theta1), np.cos(theta0 + theta1)
    return np.array([[-L1 * s0 - L2 * s01, L1 * c0 + L2 * c01], [-L2 * s01, L2 * c01]])


def jacobian_absolute_angle(theta0, theta1, L1, L2):
    import numpy as np
    s0, c0, s1, c1 = np.sin(theta0), np.cos(theta0), np.sin(theta1), np.cos(theta1)
    return np.array([[-L1 * s0, -L2 * s1], [L1 * c0, L2 * c1]])


def jacobian_sign(theta0, theta1, L1, L2):
    import numpy as np
    s0, c0, s01, c01 = np.sin(theta0), np.cos(theta0), np.sin(theta0 + theta1), np.cos(theta0 + theta1)
    return np.array([[L1 * s0 + L2 * s01, L2 * s01], [-L1 * c0 - L2 * c01, -L2 * c01]])


def jacobian_first_link_only(theta0, theta1, L1, L2):
    import numpy as np
    s0, c0, s01, c01 = np.sin(theta0), np.cos(theta0), np.sin(theta0 + theta1), np.cos(theta0 + theta1)
    return np.array([[-L1 * s0, -L2 * s01], [L1 * c0, L2 * c01]])


def gd_error_reversed(theta, target, L1, L2, alpha, n_steps):
    import numpy as np
    t = np.array(theta, dtype=float)
    for _ in range(n_steps):
        s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
        J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
        f = np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
        t = t + alpha * J.T @ (f - np.asarray(target, dtype=float))
    return t


def gd_no_transpose(theta, target, L1, L2, alpha, n_steps):
    import numpy as np
    t = np.array(theta, dtype=float)
    for _ in range(n_steps):
        s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
        J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
        f = np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
        t = t + alpha * J @ (np.asarray(target, dtype=float) - f)
    return t


def gd_one_step(theta, target, L1, L2, alpha, n_steps):
    import numpy as np
    t = np.array(theta, dtype=float)
    s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    f = np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
    return t + alpha * J.T @ (np.asarray(target, dtype=float) - f)


def gd_jacobian_once(theta, target, L1, L2, alpha, n_steps):
    import numpy as np
    t = np.array(theta, dtype=float)
    s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    for _ in range(n_steps):
        s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
        f = np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
        t = t + alpha * J.T @ (np.asarray(target, dtype=float) - f)
    return t


def gd_one_extra_step(theta, target, L1, L2, alpha, n_steps):
    import numpy as np
    t = np.array(theta, dtype=float)
    for _ in range(n_steps + 1):            # one step too many
        s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
        J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
        f = np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
        t = t + alpha * J.T @ (np.asarray(target, dtype=float) - f)
    return t


def gd_column(theta, target, L1, L2, alpha, n_steps):
    import numpy as np
    t = np.array(theta, dtype=float).reshape(2, 1)     # θ as a column vector throughout
    for _ in range(n_steps):
        s0, c0, s01, c01 = np.sin(t[0, 0]), np.cos(t[0, 0]), np.sin(t[0, 0] + t[1, 0]), np.cos(t[0, 0] + t[1, 0])
        J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
        f = np.array([[L1 * c0 + L2 * c01], [L1 * s0 + L2 * s01]])
        t = t + alpha * J.T @ (np.asarray(target, dtype=float).reshape(2, 1) - f)
    return t


def dls_column(theta, target, L1, L2, damping):
    import numpy as np
    t = np.array(theta, dtype=float).reshape(2, 1)
    s0, c0, s01, c01 = np.sin(t[0, 0]), np.cos(t[0, 0]), np.sin(t[0, 0] + t[1, 0]), np.cos(t[0, 0] + t[1, 0])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    e = np.asarray(target, dtype=float).reshape(2, 1) - np.array([[L1 * c0 + L2 * c01], [L1 * s0 + L2 * s01]])
    return t + np.linalg.solve(J.T @ J + damping ** 2 * np.eye(2), J.T @ e)


def dls_lambda_not_squared(theta, target, L1, L2, damping):
    import numpy as np
    t = np.array(theta, dtype=float)
    s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    e = np.asarray(target, dtype=float) - np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
    return t + np.linalg.solve(J.T @ J + damping * np.eye(2), J.T @ e)


def dls_error_reversed(theta, target, L1, L2, damping):
    import numpy as np
    t = np.array(theta, dtype=float)
    s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    e = np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01]) - np.asarray(target, dtype=float)
    return t + np.linalg.solve(J.T @ J + damping ** 2 * np.eye(2), J.T @ e)


def dls_undamped(theta, target, L1, L2, damping):
    import numpy as np
    t = np.array(theta, dtype=float)
    s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    e = np.asarray(target, dtype=float) - np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
    return t + np.linalg.solve(J.T @ J, J.T @ e)


def dls_gradient_step(theta, target, L1, L2, damping):
    import numpy as np
    t = np.array(theta, dtype=float)
    s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    e = np.asarray(target, dtype=float) - np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
    return t + J.T @ e


def dls_step_only(theta, target, L1, L2, damping):
    import numpy as np
    t = np.array(theta, dtype=float)
    s0, c0, s01, c01 = np.sin(t[0]), np.cos(t[0]), np.sin(t[0] + t[1]), np.cos(t[0] + t[1])
    J = np.array([[-L1 * s0 - L2 * s01, -L2 * s01], [L1 * c0 + L2 * c01, L2 * c01]])
    e = np.asarray(target, dtype=float) - np.array([L1 * c0 + L2 * c01, L1 * s0 + L2 * s01])
    return np.linalg.solve(J.T @ J + damping ** 2 * np.eye(2), J.T @ e)


def ik_lm_no_limits(x, y, lengths, limits):
    import numpy as np
    L = np.asarray(lengths, dtype=float)
    target = np.array([x, y], dtype=float)
    theta = np.full(len(L), 0.3)
    lam = 1.0
    for _ in range(300):
        phi = np.cumsum(theta)
        e = target - np.array([np.sum(L * np.cos(phi)), np.sum(L * np.sin(phi))])
        J = np.array([np.cumsum((-L * np.sin(phi))[::-1])[::-1], np.cumsum((L * np.cos(phi))[::-1])[::-1]])
        trial = theta + np.linalg.solve(J.T @ J + lam ** 2 * np.eye(len(L)), J.T @ e)
        phi_t = np.cumsum(trial)
        e_t = target - np.array([np.sum(L * np.cos(phi_t)), np.sum(L * np.sin(phi_t))])
        if e_t @ e_t < e @ e:
            theta, lam = trial, max(lam * 0.5, 1e-6)
        else:
            lam = min(lam * 4.0, 1e6)
    return theta


def ik_lm_no_restarts(x, y, lengths, limits):
    import numpy as np
    L = np.asarray(lengths, dtype=float)
    lo, hi = np.array(limits, dtype=float).T
    target = np.array([x, y], dtype=float)
    theta = np.clip(np.full(len(L), -0.5), lo, hi)
    lam = 1.0
    for _ in range(300):
        phi = np.cumsum(theta)
        e = target - np.array([np.sum(L * np.cos(phi)), np.sum(L * np.sin(phi))])
        J = np.array([np.cumsum((-L * np.sin(phi))[::-1])[::-1], np.cumsum((L * np.cos(phi))[::-1])[::-1]])
        trial = np.clip(theta + np.linalg.solve(J.T @ J + lam ** 2 * np.eye(len(L)), J.T @ e), lo, hi)
        phi_t = np.cumsum(trial)
        e_t = target - np.array([np.sum(L * np.cos(phi_t)), np.sum(L * np.sin(phi_t))])
        if e_t @ e_t < e @ e:
            theta, lam = trial, max(lam * 0.5, 1e-6)
        else:
            lam = min(lam * 4.0, 1e6)
    return theta


def ik_lm_column(x, y, lengths, limits):
    import numpy as np
    L = np.asarray(lengths, dtype=float)
    lo, hi = np.array(limits, dtype=float).T
    target = np.array([x, y], dtype=float)

    def error(theta):
        phi = np.cumsum(theta)
        return target - np.array([np.sum(L * np.cos(phi)), np.sum(L * np.sin(phi))])

    rng = np.random.default_rng(0)
    best, best_err = None, np.inf
    for start in [np.clip(np.zeros(len(L)), lo, hi)] + [rng.uniform(lo, hi) for _ in range(15)]:
        theta, lam = start, 1.0
        e = error(theta)
        for _ in range(100):
            phi = np.cumsum(theta)
            J = np.array([np.cumsum((-L * np.sin(phi))[::-1])[::-1], np.cumsum((L * np.cos(phi))[::-1])[::-1]])
            trial = np.clip(theta + np.linalg.solve(J.T @ J + lam ** 2 * np.eye(len(L)), J.T @ e), lo, hi)
            e_trial = error(trial)
            if e_trial @ e_trial < e @ e:
                theta, e, lam = trial, e_trial, max(lam * 0.5, 1e-6)
            else:
                lam *= 4.0
            if e @ e < 1e-20 or lam > 1e6:
                break
        if np.linalg.norm(e) < best_err:
            best, best_err = theta, float(np.linalg.norm(e))
    return best.reshape(-1, 1)                 # a column vector, where the task asks for shape (n,)


# ----------------------------------------------------------------------------- the spec

_NUMERICAL = ("kinelib.ik.jacobian", "kinelib.ik.solve")
_ANALYTIC = ("kinelib.ik.two_link", "kinelib.ik.two_link_closest", "kinelib.ik.three_link",
             "kinelib.ik.three_link_free")

_SHAPE = ("the task asks for θ as a flat array of shape (n,) (np.array([θ0, θ1, ...]), a list or a tuple), "
          "not a column or a row matrix: flatten it (θ.reshape(-1)) before returning")

SPEC = Spec(
    exercise="ex07",
    title="Numerical inverse kinematics",
    version="4",
    n_hidden=10,
    functions=[
        Graded(
            name="jacobian_2link", points=2,
            expected=expected_jacobian,
            generate=_jacobian_cases, public=[(0.0, 0.0, 10.0, 7.0), (0.5, 1.0, 10.0, 7.0)],
            compare=compare_allclose,
            mistakes=[Mistake("transposed", "one column per joint: column j is ∂(x, y)/∂θj (you have "
                              "one row per joint)", jacobian_transposed),
                      Mistake("second angle absolute", "link 2 points at θ0 + θ1: differentiate "
                              "L2·cos(θ0 + θ1), which depends on both angles", jacobian_absolute_angle),
                      Mistake("signs flipped", "d/dθ cos θ = −sin θ and d/dθ sin θ = +cos θ",
                              jacobian_sign),
                      Mistake("first column misses link 2", "turning joint 0 moves the whole arm: "
                              "∂x/∂θ0 = −L1 sin θ0 − L2 sin(θ0 + θ1)", jacobian_first_link_only)],
            off_limits=("kinelib.ik.jacobian",),
        ),
        Graded(
            name="gradient_descent_ik", points=3,
            expected=expected_gradient_descent,
            generate=_gd_cases,
            public=[([0.0, 0.0], [10.0, 7.0], 10.0, 7.0, 0.003, 1), ([0.3, 0.3], [-6.0, 9.0], 10.0, 7.0, 0.002, 20)],
            compare=compare_angles,
            mistakes=[Mistake("error reversed", "the error is target − f(θ): with f(θ) − target every "
                              "step goes uphill", gd_error_reversed),
                      Mistake("J instead of Jᵀ", "the gradient of ½|e|² is −Jᵀe: multiply the error by "
                              "the transpose", gd_no_transpose),
                      Mistake("only one step", "take exactly n_steps steps", gd_one_step),
                      Mistake("one step too many", "take exactly n_steps steps (range(n_steps)): with "
                              "n_steps = 0 the answer is θ itself", gd_one_extra_step),
                      Mistake("Jacobian computed once", "recompute J at every step: it changes with θ",
                              gd_jacobian_once),
                      Mistake("a column vector", _SHAPE, gd_column, detect=_flat_but_same)],
            off_limits=_NUMERICAL[::-1] + _ANALYTIC,
        ),
        Graded(
            name="dls_step", points=3,
            expected=expected_dls,
            generate=_dls_cases,
            public=[([0.0, 0.0], [10.0, 7.0], 10.0, 7.0, 1.0), ([0.3, 1.2], [-6.0, 9.0], 10.0, 7.0, 2.0)],
            compare=compare_angles,
            mistakes=[Mistake("λ not squared", "the damping term is λ²I (damping = λ)", dls_lambda_not_squared),
                      Mistake("error reversed", "the error is target − f(θ)", dls_error_reversed),
                      Mistake("gradient step", "that is a gradient step θ + Jᵀe: solve "
                              "(JᵀJ + λ²I) Δθ = Jᵀe instead", dls_gradient_step),
                      Mistake("returned the step", "return the new θ = θ + Δθ, not Δθ", dls_step_only),
                      Mistake("damping left out", "that is the undamped Gauss-Newton step (JᵀJ)⁻¹Jᵀe, "
                              "which fails where J is singular (the stretched arm): add λ²I to JᵀJ, "
                              "with λ = damping", dls_undamped, detect=_undamped),
                      Mistake("a column vector", _SHAPE, dls_column, detect=_flat_but_same)],
            off_limits=_NUMERICAL[::-1],
        ),
        Graded(
            name="ik_lm", points=4,
            expected=best_distance,
            generate=_lm_cases,
            public=[(0.0, 12.0, [10.0, 7.0, 4.0], [(-1.5, 1.5)] * 3),
                    (15.0, 20.0, [10.0, 7.0, 4.0], [(-1.5, 1.5)] * 3),   # 25 mm away: 4 mm short
                    (-3.0, 8.0, [6.0, 5.0], [(0.0, 2.0), (0.5, 2.5)]),
                    # the lecture's own hard case: from θ = 0 the search stalls against a limit
                    (113.8, 41.1, [100.0, 60.0], [(0.0, np.pi / 2), (-np.pi / 2, np.pi / 2)])],
            compare=judge_lm, expected_text=text_lm,
            mistakes=[Mistake("joint limits ignored", "the answer must lie inside the limits: clip every "
                              "trial θ onto them", ik_lm_no_limits, detect=_outside_limits),
                      Mistake("a column vector", _SHAPE, ik_lm_column, detect=_flat_but_same),
                      Mistake("stuck (no restarts?)", "the search stopped short of the target (against a "
                              "limit or in a local minimum): restart from several random configurations "
                              "inside the limits and keep the best", ik_lm_no_restarts,
                              detect=_inside_but_short)],
            off_limits=_NUMERICAL[::-1] + _ANALYTIC,
        ),
    ],
)
