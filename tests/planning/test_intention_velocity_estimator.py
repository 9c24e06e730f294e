"""The Kalman estimate of the partner's intended velocity, on signals with known answers."""

import dataclasses

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.planning.adaptive_parameters import AdaptiveFollowerParameters
from cocarry.planning.component_gate import ComponentGate
from cocarry.planning.intention_velocity_estimator import IntentionVelocityEstimator

DT = 0.005
PARAMS = AdaptiveFollowerParameters()


def _partner_run(intended, followed_fraction, noise_n, seed=0, duration_s=6.0):
    """A partner of the nominal impedance (spring on the pose seen a delay ago) pulling an
    object that moves at ``followed_fraction`` of the intended velocity; returns, per tick,
    the time, the estimate and whether the frontal gate is on."""
    e = PARAMS.estimator
    estimator = IntentionVelocityEstimator(e, DT, lever_m=1.2)
    gate = ComponentGate(
        PARAMS.motion_velocity, PARAMS.rest_velocity, PARAMS.evidence_s, PARAMS.rest_evidence_s, DT
    )
    rng = np.random.default_rng(seed)
    delay = round(e.partner_delay_s / DT)
    history = [0.0] * (delay + 1)
    p_int = pos = 0.0
    out = []
    for k in range(int(duration_s / DT)):
        t = k * DT
        v_int = intended(t)
        p_int += v_int * DT
        u = followed_fraction * v_int
        pos += u * DT
        history.append(pos)
        seen = history[-1 - delay]
        pull = e.partner_stiffness * (p_int - seen) + e.partner_damping * (v_int - u)
        pull += rng.normal(0.0, noise_n)
        # The robot's measured force balances the partner's pull.
        estimate = estimator.step((u, 0.0, 0.0), (-pull, 0.0, 0.0))
        on = gate.step(estimate.velocity)
        out.append((t, estimate.velocity[0], on[0]))
    return out


@pytest.mark.parametrize("followed", [0.0, 0.5, 1.0])
def test_a_constant_intended_velocity_is_estimated_within_10_percent(followed):
    run = _partner_run(lambda t: 0.3, followed, noise_n=1.0)
    late = np.array([v for t, v, _ in run if t > 3.0])
    assert np.all(np.abs(late - 0.3) < 0.03), (late.min(), late.max())


def test_a_step_in_the_intended_velocity_is_detected_within_its_latency_budget():
    budget_s = 0.3  # the median detection latency target
    run = _partner_run(lambda t: 0.3 if t >= 1.0 else 0.0, 0.0, noise_n=1.0)
    assert not any(on for t, _, on in run if t < 1.0)
    detected = next(t for t, _, on in run if on) - 1.0
    assert 0.0 <= detected <= budget_s


def test_noise_alone_triggers_nothing():
    # White noise of 3 N at 200 Hz (the population's partners have up to 2 N): the estimate
    # grazes the motion threshold now and then, the evidence gate never opens.
    for seed in range(3):
        run = _partner_run(lambda t: 0.0, 0.0, noise_n=3.0, seed=seed, duration_s=30.0)
        assert not any(on for _, _, on in run)


def _still_object_estimate(lateral_at_x, angular, duration_s=2.0):
    """Estimate when the partner intends (lateral, angular) for X and the object is held
    still: its grasp 1.2 m ahead is pulled sideways by lateral + L w, its wrist twisted."""
    e = PARAMS.estimator
    lever = 1.2
    estimator = IntentionVelocityEstimator(e, DT, lever_m=lever)
    grasp_error = yaw_error = 0.0
    for _ in range(int(duration_s / DT)):
        grasp_velocity = lateral_at_x + lever * angular
        grasp_error += grasp_velocity * DT
        yaw_error += angular * DT
        f_lateral = e.partner_stiffness * grasp_error + e.partner_damping * grasp_velocity
        tau = e.partner_stiffness_yaw * yaw_error + e.partner_damping_yaw * angular
        # The robot balances them: -f at X, and the torque of both about X.
        estimate = estimator.step((0.0, 0.0, 0.0), (0.0, -f_lateral, -tau - lever * f_lateral))
    return estimate


def test_a_lateral_pull_at_the_partner_end_reads_as_side_and_a_twist_as_turning():
    side = _still_object_estimate(0.15, 0.0)
    assert side.velocity[1] == pytest.approx(0.15, rel=0.1)
    assert abs(side.velocity[2]) < 0.02
    turn = _still_object_estimate(0.0, 0.3)
    assert turn.velocity[2] == pytest.approx(0.3, rel=0.1)
    assert abs(turn.velocity[1]) < 0.03


def test_bad_lever_and_thresholds_are_clear_errors():
    with pytest.raises(InvalidParameter, match="lever_m"):
        IntentionVelocityEstimator(PARAMS.estimator, DT, lever_m=0.0)
    with pytest.raises(InvalidParameter, match="rest_velocity"):
        AdaptiveFollowerParameters(rest_velocity=(0.05, 0.03, 0.05))
    with pytest.raises(InvalidParameter):
        AdaptiveFollowerParameters.from_dict({"evidence_s": -1.0})


def test_a_held_force_is_no_measurement_the_filter_only_predicts():
    # A partner pulling 20 N, then the reading frozen bit for bit (a supervisor holding a
    # value across a fault) for 0.3 s: the estimate must not move and its uncertainty grow;
    # with the rule off the frozen value is used as a measurement and the uncertainty shrinks.
    for skip in (True, False):
        params = dataclasses.replace(PARAMS.estimator, skip_repeated_force=skip)
        estimator = IntentionVelocityEstimator(params, DT, lever_m=1.2)
        rng = np.random.default_rng(1)
        for _ in range(200):
            estimator.step((0.0, 0.0, 0.0), (-20.0 + rng.normal(0.0, 0.5), 0.0, 0.0))
        before = estimator.estimate
        held = (-21.0, 0.0, 0.0)
        for _ in range(60):
            estimator.step((0.0, 0.0, 0.0), held)
        after = estimator.estimate
        if skip:
            # The first tick of the hold is a real reading; the 59 others only predict.
            assert after.velocity_std[0] > before.velocity_std[0]
            assert abs(after.velocity[0] - before.velocity[0]) < 0.02
        else:
            assert after.velocity_std[0] < before.velocity_std[0] + 1e-9
