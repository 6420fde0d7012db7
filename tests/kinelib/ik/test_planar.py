"""Planar solvers: judged by forward kinematics and dense search, never by hard-coded angles."""

import math

import numpy as np
import pytest

from kinelib import ik
from kinelib.ik import planar_fk

LIM = [(0.0, math.pi / 2), (-math.pi / 2, math.pi / 2)]


def same_angle(a, b, tol=1e-7):
    return np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))) < tol


@pytest.fixture
def rng():
    return np.random.default_rng(5)


def test_two_link_round_trip_every_branch(rng):
    L1, L2 = 1.3, 0.7
    t0, t1 = rng.uniform(-math.pi, math.pi, (2, 3000))
    x, y = planar_fk([t0, t1], [L1, L2])
    for i in range(3000):
        sols = ik.two_link(x[i], y[i], L1, L2)
        assert len(sols) == 2 and sols.success
        for a, b in sols:
            px, py = planar_fk([a, b], [L1, L2])
            assert math.hypot(px - x[i], py - y[i]) < 1e-9
        # the configuration the target came from is one of the branches
        assert any(same_angle(a, t0[i], 1e-6) and same_angle(b, t1[i], 1e-6) for a, b in sols)
        # elbow down (s2 >= 0) first
        assert math.sin(sols[0][1]) >= -1e-12 and math.sin(sols[1][1]) <= 1e-12


def test_two_link_is_a_plain_list_of_tuples():
    sols = ik.two_link(0.5, 0.5, 1.0, 1.0)
    assert isinstance(sols, list) and all(isinstance(s, tuple) and len(s) == 2 for s in sols)
    assert sols == [tuple(s) for s in sols]
    assert all(type(v) is float for s in sols for v in s)
    assert ik.two_link(3.0, 0.0, 1.0, 1.0) == []
    assert not ik.two_link(3.0, 0.0, 1.0, 1.0)


def test_two_link_boundary_gives_two_equal_entries(rng):
    for t0 in rng.uniform(-math.pi, math.pi, 50):
        for fold in (0.0, math.pi):  # outer and inner boundary
            x, y = planar_fk([t0, fold], [1.0, 0.6])
            sols = ik.two_link(x, y, 1.0, 0.6)
            assert len(sols) == 2
            assert np.allclose(sols[0], sols[1], atol=1e-6)
            px, py = planar_fk(sols[0], [1.0, 0.6])
            assert math.hypot(px - x, py - y) < 1e-9


def test_two_link_boundary_branches_are_the_same_numbers(rng):
    """On the boundary s2 = +0 for both branches: the same floats, θ1 = π folded (never −π), in a batch too."""
    t0 = rng.uniform(-math.pi, math.pi, 50)
    for fold in (0.0, math.pi):
        x, y = planar_fk([t0, np.full(50, fold)], [1.0, 0.6])
        r = ik.two_link(x, y, 1.0, 0.6)
        assert r.valid.all()
        assert np.array_equal(r[0][0], r[1][0]) and np.array_equal(r[0][1], r[1][1])
        assert np.all(r[0][1] == fold)


def test_two_link_vectorised_matches_scalar_and_never_nan(rng):
    x, y = rng.uniform(-2.5, 2.5, (2, 2000))
    r = ik.two_link(x, y, 1.2, 0.8)
    assert r.valid.shape == (2, 2000)
    for arr in [*r[0], *r[1], r.residual, *r.q.values()]:
        assert np.all(np.isfinite(arr))
    for i in range(0, 2000, 37):
        s = ik.two_link(x[i], y[i], 1.2, 0.8)
        assert bool(r.success[i]) == s.success
        kept = [(r[k][0][i], r[k][1][i]) for k in range(2) if r.valid[k, i]]
        assert np.allclose(kept, s) if s else kept == []
    reach = np.hypot(x, y)
    assert np.array_equal(r.success, (reach <= 2.0 + 1e-12) & (reach >= 0.4 - 1e-12))


def test_two_link_limits_keep_only_branches_inside(rng):
    t0 = rng.uniform(-0.3, 1.9, 3000)
    t1 = rng.uniform(-1.9, 1.9, 3000)
    x, y = planar_fk([t0, t1], [1.0, 1.0])
    r = ik.two_link(x, y, 1.0, 1.0, limits=LIM)
    inside = (t0 >= 0) & (t0 <= math.pi / 2) & (t1 >= -math.pi / 2) & (t1 <= math.pi / 2)
    assert np.all(r.success[inside])
    for k in range(2):
        v = r.valid[k]
        a, b = r[k][0][v], r[k][1][v]
        assert np.all((a >= 0) & (a <= math.pi / 2) & (b >= -math.pi / 2) & (b <= math.pi / 2))
        px, py = planar_fk([a, b], [1.0, 1.0])
        assert np.max(np.hypot(px - x[v], py - y[v]), initial=0) < 1e-9
    # a branch is dropped exactly when it breaks a limit
    un = ik.two_link(x, y, 1.0, 1.0)
    for k in range(2):
        a, b = un[k]
        ok = (a >= -1e-9) & (a <= math.pi / 2 + 1e-9) & (b >= -math.pi / 2 - 1e-9) & (b <= math.pi / 2 + 1e-9)
        assert np.array_equal(r.valid[k], ok & un.valid[k])


def dense_min(x, y, L1, L2, lim, n=801):
    a = np.linspace(*lim[0], n) if lim else np.linspace(-math.pi, math.pi, n)
    b = np.linspace(*lim[1], n) if lim else np.linspace(-math.pi, math.pi, n)
    A, B = np.meshgrid(a, b, indexing="ij")
    px, py = planar_fk([A, B], [L1, L2])
    return np.min(np.hypot(px - x, py - y))


@pytest.mark.parametrize("lim", [None, LIM, [(-2.5, -1.0), (0.3, 2.8)], [None, (-0.5, 0.5)]])
def test_closest_is_provably_closest_against_dense_search(rng, lim):
    L1, L2 = 1.0, 0.7
    for x, y in rng.uniform(-2.5, 2.5, (40, 2)):
        a, b = ik.two_link_closest(x, y, L1, L2, limits=lim)
        if lim is not None:
            for t, l in zip((a, b), lim):
                assert l is None or l[0] - 1e-12 <= t <= l[1] + 1e-12
        px, py = planar_fk([a, b], [L1, L2])
        mine = math.hypot(px - x, py - y)
        grid_lim = None if lim is None else [l or (-math.pi, math.pi) for l in lim]
        best = dense_min(x, y, L1, L2, grid_lim)
        assert mine <= best + 1e-9  # never worse than any configuration on the grid
        assert mine >= best - 0.01  # and the grid (step ~0.004 rad) comes close to it


def test_closest_is_exact_when_reachable_and_unreachable_reports_it(rng):
    for x, y in rng.uniform(-1, 1, (200, 2)):
        sols = ik.two_link(x, y, 1.0, 0.8)
        a, b = ik.two_link_closest(x, y, 1.0, 0.8)
        px, py = planar_fk([a, b], [1.0, 0.8])
        if sols:
            assert math.hypot(px - x, py - y) < 1e-9
        else:
            assert sols.residual == pytest.approx(math.hypot(px - x, py - y), abs=1e-9)
            assert sols.residual > 0 and sols.reason
    r = ik.two_link(0.0, 5.0, 2.0, 1.0)
    assert r == [] and not r.success and r.residual == pytest.approx(2.0)


def test_one_link(rng):
    for x, y in rng.uniform(-3, 3, (500, 2)):
        t = ik.one_link(x, y, 1.0)
        assert isinstance(t, float)
        px, py = planar_fk([t], [1.0])
        # the tip is the closest point of the circle to the target
        assert math.hypot(px - x, py - y) == pytest.approx(abs(math.hypot(x, y) - 1.0), abs=1e-12)
    assert ik.one_link(-1.0, 0.5, 2.0, limits=(0.0, 1.0)) == 1.0


def test_three_link_round_trip_and_tool_angle(rng):
    L = [1.0, 0.8, 0.4]
    q = rng.uniform(-math.pi, math.pi, (3, 2000))
    x, y = planar_fk(q, L)
    phi = q.sum(axis=0)
    r = ik.three_link(x, y, phi, *L)
    assert np.all(r.success)
    for k in range(2):
        assert np.allclose(r[k][0] + r[k][1] + r[k][2], phi)
        px, py = planar_fk(r[k], L)
        assert np.max(np.hypot(px - x, py - y)) < 1e-9
    # the generating configuration is among the branches
    hit = np.zeros(2000, bool)
    for k in range(2):
        hit |= np.all(same_angle(np.array(r[k]), q, 1e-6), axis=0)
    assert hit.all()
    s = ik.three_link(x[0], y[0], phi[0], *L)
    assert isinstance(s, list) and len(s) == 2 and math.sin(s[0][1]) >= 0
    assert ik.three_link(5.0, 0.0, 0.0, *L) == []


def test_three_link_limits(rng):
    L = [1.0, 0.8, 0.4]
    lim = [(-1.0, 1.5), (-2.0, 2.0), (-1.0, 1.0)]
    q = np.array([rng.uniform(lo, hi, 1000) for lo, hi in lim])
    x, y = planar_fk(q, L)
    r = ik.three_link(x, y, q.sum(axis=0), *L, limits=lim)
    assert np.all(r.success)
    for k in range(2):
        v = r.valid[k]
        for j, (lo, hi) in enumerate(lim):
            assert np.all((r[k][j][v] >= lo) & (r[k][j][v] <= hi))


def test_three_link_free_searches_phi(rng):
    L = [1.0, 0.8, 0.4]
    lim = [(-1.0, 1.5), (-2.0, 2.0), (-1.0, 1.0)]
    for _ in range(100):
        q = [rng.uniform(lo, hi) for lo, hi in lim]
        x, y = planar_fk(q, L)
        r = ik.three_link_free(x, y, *L, limits=lim)
        assert r.success and len(r) >= 1
        for s in r:
            px, py = planar_fk(s, L)
            assert math.hypot(px - x, py - y) < 1e-9
            assert all(lo <= v <= hi for v, (lo, hi) in zip(s, lim))
    far = ik.three_link_free(5.0, 0.0, *L)
    assert far == [] and not far.success and far.residual == pytest.approx(2.8, abs=1e-3)


@pytest.mark.parametrize("call, err", [
    (lambda: ik.two_link(1, 1, -1, 1), ValueError),
    (lambda: ik.two_link(1, 1, 0, 1), ValueError),
    (lambda: ik.two_link(1, 1, "a", 1), TypeError),
    (lambda: ik.two_link([1, 2], [1, 2, 3], 1, 1), ValueError),
    (lambda: ik.two_link(np.nan, 1, 1, 1), ValueError),
    (lambda: ik.two_link(1, 1, 1, 1, limits=[(0, 1)]), ValueError),
    (lambda: ik.two_link(1, 1, 1, 1, limits=[(1, 0), None]), ValueError),
    (lambda: ik.three_link(1, 1, 0, 1, 1, math.inf), ValueError),
    (lambda: ik.three_link_free([1, 2], [1, 2], 1, 1, 1), ValueError),
    (lambda: planar_fk([1, 2], [1]), ValueError),
])
def test_error_paths(call, err):
    with pytest.raises(err):
        call()
