"""The centre-of-rotation estimator on synthetic pivots with a known centre."""

import numpy as np
import pytest

from cocarry.planning.rotation_centre_estimator import (
    RotationCentreEstimator,
    RotationCentreParameters,
)

PERIOD = 0.005


def _pivot(centre_m, rate=0.3, seconds=6.0, seed=0, stiffness=20.0, noise=0.5):
    """A partner turns the table about ``centre_m`` ahead of X while the robot turns about its
    estimate: the partner's arm, of lateral stiffness ``stiffness`` (N/m), pulls X sideways
    by the accumulated gap ``w (d - d_hat) t`` between the two turns."""
    rng = np.random.default_rng(seed)
    est = RotationCentreEstimator(RotationCentreParameters(mode="estimated"), PERIOD)
    gap = 0.0
    for k in range(int(seconds / PERIOD)):
        w = rate if (k * PERIOD) % 4.0 < 3.0 else -rate  # turn, then back
        # X should move sideways at -w d; it moves at -w d_hat: the gap grows by the difference.
        gap += -w * (centre_m - est.offset_m) * PERIOD
        gap *= 0.995  # the partner's arm gives a little (it is not a rigid constraint)
        # The robot holds X against that pull: its force on the object points the other way.
        force = -stiffness * gap + rng.normal(0.0, noise)
        est.update(force, w)
    return est.offset_m


@pytest.mark.parametrize("centre", [0.0, 0.3, 0.6, 1.0])
def test_the_estimate_converges_to_a_known_pivot(centre):
    assert _pivot(centre, seconds=12.0) == pytest.approx(centre, abs=0.08)


def test_no_turn_no_change_and_slow_forgetting():
    est = RotationCentreEstimator(RotationCentreParameters(mode="estimated"), PERIOD)
    est.offset_m = 0.6
    for _ in range(200):  # 1 s without turning, with a lateral force
        est.update(10.0, 0.0)
    assert 0.5 < est.offset_m < 0.6


def test_the_estimate_stays_on_the_table():
    params = RotationCentreParameters(mode="estimated", max_offset_m=1.2)
    est = RotationCentreEstimator(params, PERIOD)
    for _ in range(4000):
        est.update(50.0, 0.5)
    assert est.offset_m == pytest.approx(1.2)
    for _ in range(4000):
        est.update(-50.0, 0.5)
    assert est.offset_m == 0.0
