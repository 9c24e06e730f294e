"""The bias detector on the sensor's input: a step bias is found with the robot moving, a
partner's real push or sudden stop of the same size is not taken for one."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from cocarry.runner import simulate
from cocarry.safety import SafetyParameters, SensorMonitor
from cocarry.scenario import load_scenario
from cocarry.scenario.fault import Fault
from cocarry.simulation.dyad.force_sensor import ForceSensor

PERIOD = 0.005
CUTOFF_HZ = 3.0
WEIGHT = 10.0 * 9.80665


def _walk(faults: list[Fault]):
    scenario = dataclasses.replace(
        load_scenario("straight_walk"), duration_s=11.0, faults=tuple(faults)
    )
    return simulate(scenario).frame


def test_a_30_n_step_bias_is_found_at_once_and_compensated_while_the_robot_walks():
    frame = _walk([Fault("force_bias", 6.0, 100.0, 30.0, "x")])
    assert np.hypot(frame.dX_x, frame.dX_y)[(frame.t > 5.8) & (frame.t < 6.0)].min() > 0.2
    flagged = frame.t[frame.sensor_spike > 0]
    assert 6.0 <= flagged.min() <= 6.02  # the tick after the step reaches the reading
    assert 27.0 <= frame.sensor_bias.iloc[-1] <= 33.0
    # The law never sees it: the partner feels no more than in the run without the fault.
    clean = _walk([])
    late = frame.t > 6.0
    partner = np.hypot(frame.Fh_x, frame.Fh_y)[late].max()
    assert partner <= np.hypot(clean.Fh_x, clean.Fh_y)[late].max() + 3.0


def test_a_partner_stopping_dead_is_a_real_change_not_a_bias():
    # The frozen partner's force jumps by ~40 N at the sensor's input in one tick, like a
    # bias step; the reading then moves on as the robot walks into them: judged real.
    frame = _walk([Fault("partner_freeze", 6.0, 1.0)])
    assert frame.sensor_spike.sum() > 0  # the step was seen and judged
    assert frame.sensor_bias.max() < 1.0


def _sensor(seed: int) -> ForceSensor:
    return ForceSensor(
        np.array([0.5, 0.5, 0.5, 0.1]),
        PERIOD,
        CUTOFF_HZ,
        PERIOD,
        np.random.default_rng(seed),
        np.array([0.0, 0.0, WEIGHT / 2, 0.0]),
    )


def _feed(wrench, bias):
    """The monitor's verdicts on a sensed wrench(t) with bias(t) added at the sensor's input."""
    sensor, clean = _sensor(3), _sensor(3)  # the same noise: ``clean`` never sees the bias
    monitor = SensorMonitor(SafetyParameters(), PERIOD, CUTOFF_HZ)
    checks, truths = [], []
    for k in range(int(6.0 / PERIOD)):
        t = k * PERIOD
        truth = wrench(t)
        sensor.push(truth + np.array([bias(t), 0.0, 0.0, 0.0]))
        clean.push(truth)
        checks.append(monitor.check(t, sensor.read(), taring=t < 1.0))
        truths.append(float(clean.read()[0]))
    return checks, np.array(truths)


def _push(t: float) -> np.ndarray:
    """A partner's push of 30 N on x, rising over 0.3 s (a brisk human push), while the
    table sways with the gait (1.5 N at 1 Hz: within the dyad's normal 3.4 N per 0.05 s)."""
    s = min(max((t - 3.0) / 0.3, 0.0), 1.0)
    rise = 30.0 * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
    swing = 1.5 * math.sin(2.0 * math.pi * 1.0 * t) if t > 1.0 else 0.0
    return np.array([rise + swing, 0.0, WEIGHT / 2, 0.0])


def test_a_real_push_of_30_n_is_never_flagged_and_passes_unchanged():
    checks, truth = _feed(_push, lambda t: 0.0)
    assert not any(c.spike for c in checks)
    assert max(c.bias_n for c in checks) == 0.0
    used = np.array([c.force[0] for c in checks])
    np.testing.assert_array_equal(used[300:], truth[300:])


def test_the_same_push_with_a_30_n_bias_step_is_told_apart():
    checks, truth = _feed(_push, lambda t: 30.0 if t >= 4.0 else 0.0)
    used = np.array([c.force[0] for c in checks])
    assert 28.0 <= checks[-1].bias_n <= 32.0
    # Compensated through the sensor's filter from the first tick: the reading the law gets is
    # the one it would have had without the bias (the same noise), to 0.07 N measured.
    assert np.abs(used[int(4.0 / PERIOD) :] - truth[int(4.0 / PERIOD) :]).max() < 0.5


def test_a_spike_steps_back_and_leaves_no_bias():
    checks, truth = _feed(_push, lambda t: 300.0 if 4.0 <= t < 4.1 else 0.0)
    used = np.array([c.force[0] for c in checks])
    assert checks[-1].bias_n == 0.0
    assert any(c.spike for c in checks)
    assert np.abs(used[int(4.0 / PERIOD) :] - truth[int(4.0 / PERIOD) :]).max() < 3.0


def test_a_slow_drift_is_the_known_limit_never_mistaken_for_steps():
    # 30 N over 20 s (0.0075 N per tick) is never a step of the sensor's input: it is neither
    # flagged nor compensated (docs/safety.md: it cannot be told from the partner's force),
    # and the noise of the drifting reading triggers no false step either.
    sensor = _sensor(5)
    monitor = SensorMonitor(SafetyParameters(), PERIOD, CUTOFF_HZ)
    checks = []
    for k in range(int(22.0 / PERIOD)):
        t = k * PERIOD
        drift = 30.0 * min(max((t - 2.0) / 20.0, 0.0), 1.0)
        sensor.push(_push(t) + np.array([0.0, drift, 0.0, 0.0]))
        checks.append(monitor.check(t, sensor.read(), taring=t < 1.0))
    assert not any(c.spike for c in checks)
    assert checks[-1].bias_n == 0.0
    assert checks[-1].force[1] > 25.0  # the drift reaches the law as it is


def test_a_noisy_partner_is_never_taken_for_steps_but_a_bias_still_is():
    # A partner whose force carries 4 N of white noise per tick (the slow noisy partner of
    # issue 10): one-tick changes of the input of 5.7 N standard deviation, beyond 20 N
    # every few seconds. The threshold rises with the input's own noise, so 60 s of it give
    # no step and no bias; a 40 N bias step stands out of that noise and is still found. The
    # noise comes in with the grasp, over 0.5 s, as the partner's whole wrench does.
    rng = np.random.default_rng(11)
    for bias_n, expected in ((0.0, 0.0), (40.0, 40.0)):
        sensor = _sensor(7)
        monitor = SensorMonitor(SafetyParameters(), PERIOD, CUTOFF_HZ)
        checks = []
        for k in range(int(60.0 / PERIOD)):
            t = k * PERIOD
            grip = min(max((t - 1.0) / 0.5, 0.0), 1.0)
            noise = grip * rng.normal(0.0, 4.0, 2)
            bias = bias_n if t >= 40.0 else 0.0
            sensor.push(np.array([noise[0] + bias, noise[1], WEIGHT / 2, 0.0]))
            checks.append(monitor.check(t, sensor.read(), taring=t < 1.0))
        before = checks[: int(40.0 / PERIOD)]
        assert not any(c.spike for c in before)
        assert abs(checks[-1].bias_n - expected) < 3.0
