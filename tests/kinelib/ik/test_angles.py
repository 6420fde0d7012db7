"""The one angle module: kinelib.ik.wrap_angle, used by kinelib's solvers and by the grader's specs."""

import math
import warnings

import numpy as np
import pytest

from kinelib import ik
from kinelib.ik import _angles


def test_wrap_angle_lands_in_the_half_open_interval_by_whole_turns():
    rng = np.random.default_rng(21)
    theta = np.concatenate([rng.uniform(-4 * math.pi, 4 * math.pi, 2000), rng.uniform(-1e6, 1e6, 200)])
    w = ik.wrap_angle(theta)
    assert w.shape == theta.shape
    assert np.all((w > -math.pi) & (w <= math.pi))
    turns = (theta - w) / (2 * math.pi)  # a whole number of turns was taken off
    assert np.allclose(turns, np.round(turns), atol=1e-9 * np.maximum(1, np.abs(theta)))
    assert np.allclose(np.cos(w), np.cos(theta), atol=1e-9) and np.allclose(np.sin(w), np.sin(theta), atol=1e-9)


@pytest.mark.parametrize("theta, expected", [
    (math.pi, math.pi), (-math.pi, math.pi), (3 * math.pi, math.pi), (0.0, 0.0), (1.5 * math.pi, -0.5 * math.pi),
    (-2.5 * math.pi, -0.5 * math.pi), (7.0, 7.0 - 2 * math.pi), (-7.0, 2 * math.pi - 7.0),
])
def test_wrap_angle_by_hand(theta, expected):
    got = ik.wrap_angle(theta)
    assert np.ndim(got) == 0 and float(got) == pytest.approx(expected, abs=1e-12)


def test_wrap_angle_of_nan_and_inf_is_nan_quietly():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        out = ik.wrap_angle([np.nan, np.inf, -np.inf, 0.5])
    assert np.isnan(out[:3]).all() and out[3] == 0.5


def test_one_function_for_kinelib_and_the_grader():
    from autograder.specs import base

    assert ik.wrap_angle is _angles.wrap_angle is _angles.wrap  # the solvers' short name is the same function
    rng = np.random.default_rng(22)
    theta = rng.uniform(-50, 50, 500)
    assert np.array_equal(base.wrap_angle(theta), ik.wrap_angle(theta))
    assert base.angles_close(0.25, 0.25 + 4 * math.pi) and not base.angles_close(0.25, 0.25 + math.pi)
    assert float(base.wrap_angle(-math.pi)) == math.pi


def test_solve_reports_an_unlimited_joint_in_the_half_open_interval():
    from kinelib.robots import planar_arm

    arm = planar_arm([1.0, 1.0])  # no limits: the answers' angles are wrapped
    for target in ([-1.0, -1.2, 0.0], [-1.9, 0.1, 0.0], [0.3, -1.5, 0.0]):
        r = ik.solve(arm, "J2", target, q0={"J0": 9.0, "J1": -8.0})
        assert r.success and all(-math.pi < r.q[j] <= math.pi for j in ("J0", "J1"))
        assert np.allclose(arm.position("J2", r.q), target, atol=1e-6)
