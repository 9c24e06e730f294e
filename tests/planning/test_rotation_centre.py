"""The centre-of-rotation estimator on synthetic pivots with a known centre."""

import numpy as np
import pytest

from cocarry.planning.adaptive_parameters import IntentionEstimatorParameters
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
LEVER = 1.2


def _pivot(centre_m, rate=0.3, seconds=6.0, seed=0, robot_centre=None, walk=0.0, lag=0.8):
    """A partner turns the table about ``centre_m`` ahead of X (and walks at ``walk``), its
    grasp and wrist pulling through the nominal impedance of the intention filter (delay
    included) towards its intended pose; the robot turns at ``lag`` times the partner's
    rate, about its own estimate (``robot_centre`` None) or about ``robot_centre``."""
    rng = np.random.default_rng(seed)
    m = IntentionEstimatorParameters()
    params = RotationCentreParameters(mode="estimated", method="intention")
    est = RotationCentreEstimator(params, PERIOD, LEVER)
    e_f = e_g = e_yaw = 0.0
    for k in range(int(seconds / PERIOD)):
        w_int = rate if (k * PERIOD) % 4.0 < 3.0 else -rate  # turn, then back
        intended = (walk, -w_int * centre_m, w_int)
        d_robot = est.offset_m if robot_centre is None else robot_centre
        w = lag * w_int
        u = (walk, -w * d_robot, w)
        # The partner's channels: frontal, lateral at its grasp, yaw.
        u_g, v_g = u[1] + LEVER * u[2], intended[1] + LEVER * intended[2]
        e_f += (intended[0] - u[0]) * PERIOD
        e_g += (v_g - u_g) * PERIOD
        e_yaw += (intended[2] - u[2]) * PERIOD
        k_d = m.partner_delay_s
        f_f = m.partner_stiffness * (e_f + k_d * u[0]) + m.partner_damping * (intended[0] - u[0])
        f_g = m.partner_stiffness * (e_g + k_d * u_g) + m.partner_damping * (v_g - u_g)
        tau_p = m.partner_stiffness_yaw * (e_yaw + k_d * u[2]) + m.partner_damping_yaw * (
            intended[2] - u[2]
        )
        f_g += rng.normal(0.0, 0.5)
        # The robot's force balances the partner's (quasi-statically), torque about X.
        est.update(u, (-f_f, -f_g, -tau_p - LEVER * f_g))
    return est.offset_m


@pytest.mark.parametrize("centre", [0.0, 0.3, 0.6, 1.0])
def test_the_estimate_converges_to_a_known_pivot(centre):
    assert _pivot(centre, seconds=12.0) == pytest.approx(centre, abs=0.08)


@pytest.mark.parametrize("centre", [0.0, 0.6])
def test_the_estimate_does_not_feed_on_the_robots_own_turn(centre):
    # The robot turns (and walks) about another point than the partner's: the estimate still
    # finds the partner's centre (the first, lateral-force version ran away in the dyad).
    found = _pivot(centre, seconds=12.0, robot_centre=1.0 - centre, walk=0.2, lag=0.6)
    assert found == pytest.approx(centre, abs=0.1)


def test_the_first_version_converges_on_its_own_synthetic_pivot():
    # lateral_force: the partner's arm pulls X sideways by the gap w (d - d_hat) t.
    params = RotationCentreParameters(mode="estimated", method="lateral_force")
    est = RotationCentreEstimator(params, PERIOD)
    rng = np.random.default_rng(0)
    gap = 0.0
    for k in range(int(12.0 / PERIOD)):
        w = 0.3 if (k * PERIOD) % 4.0 < 3.0 else -0.3
        gap = 0.995 * (gap - w * (0.6 - est.offset_m) * PERIOD)
        est.update((0.0, 0.0, w), (0.0, -20.0 * gap + rng.normal(0.0, 0.5), 0.0))
    assert est.offset_m == pytest.approx(0.6, abs=0.08)


@pytest.mark.parametrize("method", ["intention", "lateral_force"])
def test_no_turn_no_change_and_slow_forgetting(method):
    params = RotationCentreParameters(mode="estimated", method=method)
    est = RotationCentreEstimator(params, PERIOD, LEVER)
    est.offset_m = 0.6
    for _ in range(200):  # 1 s without turning, with a lateral force
        est.update((0.0, 0.0, 0.0), (0.0, 10.0, 0.0))
    assert 0.5 < est.offset_m < 0.6


def test_the_estimate_stays_between_the_grasps():
    # A lateral pull at the grasp with no turn of the partner's wrist reads as a pivot far
    # behind the partner: the estimate stops at the partner's grasp (the lever, 1.0 m here,
    # shorter than max_offset_m).
    params = RotationCentreParameters(mode="estimated", method="intention", max_offset_m=1.2)
    est = RotationCentreEstimator(params, PERIOD, lever_m=1.0)
    assert _pivot_far(est, 3.0) == pytest.approx(1.0)
    assert _pivot_far(est, -1.0) == 0.0


def _pivot_far(est, centre_m):
    rng = np.random.default_rng(1)
    for _ in range(int(4.0 / PERIOD)):
        w = 0.3
        # The partner's intention already met (only noise): the motion itself is a turn about
        # centre_m; the estimate reads the intended velocity, here the measured one.
        est.update((0.0, -w * centre_m, w), tuple(rng.normal(0.0, 0.2, 3)))
    return est.offset_m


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


def test_the_first_version_stays_between_the_grasps():
    params = RotationCentreParameters(mode="estimated", method="lateral_force", max_offset_m=1.2)
    est = RotationCentreEstimator(params, PERIOD, lever_m=1.0)
    for _ in range(4000):
        est.update((0.0, 0.0, 0.5), (0.0, 50.0, 0.0))
    assert est.offset_m == pytest.approx(1.0)
    for _ in range(4000):
        est.update((0.0, 0.0, 0.5), (0.0, -50.0, 0.0))
    assert est.offset_m == 0.0
