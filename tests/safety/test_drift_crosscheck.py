"""A slow drift of the wrist sensor, found by the cross-check with a second estimate (issue 12).

On the humanoid the soles give a second estimate of the hands' force; the supervisor compares
it with the wrist's, finds a drift and subtracts it. On the dyad (no second sensor) the check
is absent: its columns are NaN.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.runner import simulate
from cocarry.safety.legs_status import LegsStatus
from cocarry.safety.safety_mode import SafetyMode
from cocarry.safety.safety_parameters import SafetyParameters
from cocarry.safety.wrench_crosscheck import WrenchCrossCheck
from cocarry.scenario import load_scenario
from cocarry.scenario.builders import build_controller, build_intention
from cocarry.scenario.fault import Fault
from cocarry.sensing.hands_force_from_soles import HandsForceFromSoles

PERIOD = 0.005
PARAMS = SafetyParameters()


def _partner_force(t: float) -> float:
    # a partner's force that changes slowly and by much more than the threshold
    return 25.0 * math.sin(0.4 * t)


def _run_check(drift_rate_n_s: float, seconds: float = 35.0, start_s: float = 5.0):
    """The check over a synthetic carry: both estimates see the partner; the wrist drifts."""
    check = WrenchCrossCheck(PARAMS, PERIOD, 1.0)
    rng = np.random.default_rng(3)
    found_at = None
    drift = 0.0
    t = 0.0
    for k in range(round(seconds / PERIOD)):
        t = k * PERIOD
        drift = min(30.0, max(0.0, t - start_s) * drift_rate_n_s)  # then it stays
        true = _partner_force(t)
        # the soles' estimate: the same force with the footfalls' ripple
        second = true + 40.0 * rng.standard_normal()
        wrist = true + drift + 0.5 * rng.standard_normal()
        check.step(t, (wrist, 0.5 * true), (second, 0.5 * true))
        if check.detected and found_at is None:
            found_at = t
    return check, found_at, drift


def test_no_drift_is_never_detected_even_with_a_noisy_second_estimate():
    check, found_at, _ = _run_check(0.0)
    assert found_at is None
    assert check.residual_n < 0.5 * PARAMS.drift_threshold_n


def test_a_slow_drift_is_found_and_its_size_estimated():
    check, found_at, drift = _run_check(1.5)
    assert found_at is not None
    # the threshold is reached at 5 s + threshold / 1.5 N/s; the two low-pass stages lag a
    # ramp by 2 tau
    expected = 5.0 + PARAMS.drift_threshold_n / 1.5 + 2.0 * PARAMS.drift_filter_s
    assert found_at <= expected + 0.5
    cx, cy = check.correction
    assert drift == 30.0
    assert cx == pytest.approx(drift, abs=3.0)
    assert abs(cy) < 3.0


def test_the_drift_parameters_are_checked():
    with pytest.raises(InvalidParameter, match="drift_release_n"):
        SafetyParameters(drift_threshold_n=5.0, drift_release_n=6.0)
    with pytest.raises(InvalidParameter, match="drift_max_n"):
        SafetyParameters(drift_threshold_n=20.0, drift_max_n=10.0)


def test_the_hands_force_from_newton_for_the_whole_robot():
    estimate = HandsForceFromSoles(100.0, PERIOD)
    assert estimate.step((0.0, 0.0), (0.0, 0.0)) is None
    # the robot accelerates at 1 m/s^2 on x with 30 N from the floor: the hands pull 70 N
    fx, fy = estimate.step((30.0, 5.0), (PERIOD * 1.0, 0.0)) or (math.nan, math.nan)
    assert fx == pytest.approx(30.0 - 100.0 * 1.0)
    assert fy == pytest.approx(5.0)
    with pytest.raises(InvalidParameter, match="robot_mass_kg"):
        HandsForceFromSoles(0.0, PERIOD)


def test_the_supervisor_subtracts_a_drift_and_logs_it_at_start_and_end():
    scenario = load_scenario("straight_walk")
    controller = build_controller(scenario, build_intention(scenario))
    safety = controller.safety
    assert safety is not None
    weight = scenario.table.mass_kg * 9.80665
    used = []
    for k in range(round(60.0 / PERIOD)):
        t = k * PERIOD
        # the drift grows from 5 s to 25 s (30 N), stays, then goes from 40 s to 45 s
        drift = 30.0 * min(1.0, max(0.0, t - 5.0) / 20.0, max(0.0, 45.0 - t) / 5.0)
        noise = 0.01 * math.sin(7.0 * t)  # never bit-identical (not "stuck")
        # the robot weighs the table alone at start-up, then the partner takes half
        load = weight if t < scenario.control.startup_s else 0.5 * weight
        force = np.array([drift + noise, noise, load + noise, 0.0])
        out = controller.step(t, force, legs=LegsStatus((0.0, 0.0), False, (0.0, 0.0)))
        used.append((t, float(out.force_used[0])))
        if t > scenario.control.startup_s + 1.0:
            assert safety.mode == SafetyMode.ENGAGED, t  # compliant, never held
    names = [(e.name, e.started) for e in safety.events if e.name == "sensor_drift"]
    assert names[:2] == [("sensor_drift", True), ("sensor_drift", False)]
    start = next(e.time_s for e in safety.events if e.name == "sensor_drift" and e.started)
    assert 5.0 < start < 5.0 + PARAMS.drift_threshold_n / 1.5 + 2.0 * PARAMS.drift_filter_s + 0.5
    # once found, the law sees at most the filter's lag on the ramp (2 tau x 1.5 N/s), and
    # nothing once the drift has stopped growing
    during = [f for t, f in used if start + PARAMS.drift_ramp_s < t < 40.0]
    assert max(abs(f) for f in during) < 2.0 * PARAMS.drift_filter_s * 1.5 + 0.5
    steady = [f for t, f in used if 25.0 + 5.0 * PARAMS.drift_filter_s < t < 40.0]
    assert max(abs(f) for f in steady) < 1.0


def test_a_drift_beyond_its_largest_holds_the_hands():
    scenario = load_scenario("straight_walk")
    controller = build_controller(scenario, build_intention(scenario))
    safety = controller.safety
    assert safety is not None
    weight = scenario.table.mass_kg * 9.80665
    modes = []
    for k in range(round(30.0 / PERIOD)):
        t = k * PERIOD
        drift = 4.0 * max(0.0, t - 5.0)  # 100 N at 30 s
        noise = 0.01 * math.sin(7.0 * t)
        # the robot weighs the table alone at start-up, then the partner takes half
        load = weight if t < scenario.control.startup_s else 0.5 * weight
        force = np.array([drift + noise, noise, load + noise, 0.0])
        controller.step(t, force, legs=LegsStatus((0.0, 0.0), False, (0.0, 0.0)))
        modes.append((t, drift, safety.mode))
    held = [t for t, _, mode in modes if mode == SafetyMode.HOLD]
    assert held, "never held"
    # held once the estimated drift passes drift_max_n, not before (2 tau of lag at 4 N/s)
    first = held[0]
    assert 5.0 + PARAMS.drift_max_n / 4.0 <= first <= 5.0 + PARAMS.drift_max_n / 4.0 + 5.0
    assert modes[-1][2] == SafetyMode.HOLD


def test_on_the_dyad_the_check_is_absent():
    scenario = load_scenario("sensor_drift")
    result = simulate(dataclasses.replace(scenario, duration_s=8.0))
    frame = result.frame
    for column in ("sensor_drift", "drift_residual", "second_force_x", "second_force_y"):
        assert frame[column].isna().all(), column


# ------------------------------------------------------------------- the MuJoCo humanoid
# slow: two short humanoid runs (20 s and 12 s of simulated time)
DRIFT = Fault("force_drift", 4.0, 6.0, 30.0, "x")  # 5 N/s, then 30 N to the end


def _humanoid(duration_s: float, *faults: Fault):
    scenario = load_scenario("straight_walk")
    scenario = dataclasses.replace(scenario, duration_s=duration_s, faults=faults)
    result = simulate(scenario, backend="mujoco")
    assert result.summary["failure"] is None
    return result.frame


def test_on_the_humanoid_a_drift_is_found_within_its_stated_time_and_subtracted():
    frame = _humanoid(20.0, DRIFT)
    found = frame[frame.sensor_drift > 0]
    assert len(found) > 0
    delay = float(found.t.iloc[0]) - DRIFT.start_s
    # the threshold's worth of drift (at 5 N/s) plus the two stages' lag on a ramp (2 tau)
    assert delay <= PARAMS.drift_threshold_n / 5.0 + 2.0 * PARAMS.drift_filter_s + 0.5
    # 5 tau after the drift stopped growing, what is subtracted is the drift
    assert float(frame.sensor_drift.iloc[-1]) == pytest.approx(30.0, abs=PARAMS.drift_threshold_n)
    # the law's force is the wrist's less the drift: on average the true force again (the
    # uncorrected reading is 30 N off)
    late = frame[frame.t > 15.0]
    assert abs(float((late.F_x - late.Ftrue_x).mean())) < PARAMS.drift_threshold_n / 2


def test_on_the_humanoid_no_fault_is_no_drift():
    frame = _humanoid(12.0)
    engaged = frame[frame.running > 0]
    assert np.isfinite(engaged.drift_residual).all()
    assert (engaged.sensor_drift == 0).all()
    assert engaged.drift_residual.max() < 0.75 * PARAMS.drift_threshold_n
