"""The centre-of-rotation estimator on synthetic pivots with a known centre."""

import numpy as np
import pytest

from cocarry.planning.centred_proactive_follower import CentredProactiveFollower
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import PlannerObservation
from cocarry.planning.planner_parameters import FollowerParameters, TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.proactive_follower import ProactiveFollower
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


def _slow_turn(follower, rate=0.1, seconds=3.0):
    """The partner turns the table at ``rate`` (under the paper's 0.15 rad/s motion
    threshold) about X, with no force past the force thresholds; the primitives guessed."""
    follower.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
    seen = set()
    for k in range(int(seconds / PERIOD)):
        t = k * PERIOD
        position = np.array([0.0, 0.0, 0.0, rate * t])
        velocity = np.array([0.0, 0.0, 0.0, rate])
        follower.step(PlannerObservation(t, position, velocity, np.zeros(4)))
        seen.add(follower.primitive)
    return seen


def test_the_centred_follower_reads_a_slow_turn_the_paper_misses():
    template, thresholds = TemplateParameters(), FollowerParameters()
    paper = ProactiveFollower(template, thresholds, PERIOD)
    centre = RotationCentreParameters(mode="estimated")
    centred = CentredProactiveFollower(template, thresholds, centre, PERIOD)
    assert _slow_turn(paper) == {Primitive.STOP}
    assert Primitive.TURN in _slow_turn(centred)
    # Not turning at all would leave 0.30 rad after 3 s; it lags 0.054 rad (measured).
    assert centred.heading_lag_rad < 0.1


def test_the_centred_follower_is_selectable_by_name():
    from cocarry.scenario import load_scenario
    from cocarry.scenario.builders import build_follower

    follower = build_follower(load_scenario("turn_in_place"), "centred", None)
    assert isinstance(follower, CentredProactiveFollower)
    assert follower.name == "centred"


def test_the_pose_cues_switch_off_at_zero():
    # With the three lag times at 0 only the estimated centre is left: the slow turn about X
    # (where the centre is already right) is missed, as by the paper's follower.
    template, thresholds = TemplateParameters(), FollowerParameters()
    centre = RotationCentreParameters(
        mode="estimated", heading_lag_s=0.0, frontal_lag_s=0.0, lateral_lag_s=0.0
    )
    follower = CentredProactiveFollower(template, thresholds, centre, PERIOD)
    assert _slow_turn(follower) == {Primitive.STOP}
