"""The adaptive follower on the paper follower's measured failure cases (issue 10)."""

import dataclasses

import numpy as np
import pytest

from cocarry.analysis import summarize
from cocarry.errors import InvalidParameter
from cocarry.planning.adaptive_follower import AdaptiveFollower, primitive_of
from cocarry.planning.adaptive_parameters import AdaptiveFollowerParameters
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import PlannerObservation
from cocarry.planning.planner_parameters import TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.scenario.builders import build_intention
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from planning.failure_cases import FAILURE_CASES


def _run(scenario, follower, seed=None):
    sim = DyadSimulator(scenario, seed=seed, follower=follower)
    sim.run()
    frame = sim.frame()
    return frame, summarize(frame, scenario.control.period_s)


@pytest.fixture(scope="module")
def runs():
    out = {}
    for name, build in FAILURE_CASES.items():
        scenario = build()
        out[name] = {f: _run(scenario, f) for f in ("adaptive", "passive")}
    return out


@pytest.mark.parametrize("name", list(FAILURE_CASES))
def test_adaptive_succeeds_with_less_force_than_passive(runs, name):
    (_, adaptive), (_, passive) = runs[name]["adaptive"], runs[name]["passive"]
    assert adaptive["success"], adaptive
    assert adaptive["collisions"] == 0
    # Below 0.8 x passive: the paper's follower fails this on four of the seven cases
    # (measured 0.99, 1.22, 2.98 and 1.44 x passive).
    assert adaptive["robot_force_frontal_rms_N"] < 0.8 * passive["robot_force_frontal_rms_N"]


def test_short_stop_and_go_the_robot_stops_in_the_stops(runs):
    frame, _ = runs["short_stop_and_go"]["adaptive"]
    rows = frame[frame["running"] > 0]
    truth = rows["intention"].astype(str).to_numpy()
    speed = np.abs(rows["v_frontal"].to_numpy())
    t = rows["t"].to_numpy()
    # The second half of every stop (after the partner's 0.5 s ramp): the object is slow.
    starts = np.flatnonzero((truth[1:] == "stop") & (truth[:-1] == "walk")) + 1
    assert len(starts) == 5
    for s in starts:
        window = (t >= t[s] + 0.6) & (t < t[s] + 1.0)
        assert speed[window].max() < 0.1, t[s]


def test_slow_noisy_partner_after_the_stop_no_alternation(runs):
    frame, _ = runs["slow_noisy_stop"]["adaptive"]
    rows = frame[frame["running"] > 0]
    t = rows["t"].to_numpy()
    settled = t > 3.0 + 6.0 + 1.5  # 1.5 s after the partner stops
    primitives = rows["primitive"].astype(str).to_numpy()[settled]
    assert set(primitives) == {"stop"}
    assert np.abs(rows["v_frontal"].to_numpy()[settled]).max() < 0.05


def test_slow_partners_are_followed_at_their_own_speed(runs):
    for name in ("slow_hesitant", "slow_side_step"):
        _, summary = runs[name]["adaptive"]
        assert summary["recognition_accuracy"] > 0.6, name
    frame, _ = runs["slow_hesitant"]["adaptive"]
    rows = frame[(frame["t"] > 5.0) & (frame["t"] < 7.0)]
    # Mid-walk at 0.1 m/s: the robot plays about that speed, not a 0.3 m/s default.
    assert rows["vd_frontal"].mean() == pytest.approx(0.1, abs=0.03)


def test_diagonal_motion_is_followed_without_turning_the_table(runs):
    frame, _ = runs["diagonal"]["adaptive"]
    assert np.abs(frame["X_yaw"].to_numpy()).max() < np.radians(10.0)


def test_same_seed_same_log():
    scenario = FAILURE_CASES["slow_noisy_stop"]()
    a, _ = _run(scenario, "adaptive", seed=7)
    b, _ = _run(scenario, "adaptive", seed=7)
    assert a.equals(b)


@pytest.mark.parametrize(
    ("active", "velocity", "expected"),
    [
        ((False, False, False), (0.0, 0.0, 0.0), Primitive.STOP),
        ((True, False, False), (0.3, 0.0, 0.0), Primitive.WALK),
        ((True, True, False), (0.3, 0.1, 0.0), Primitive.WALK),
        ((True, True, False), (0.1, 0.2, 0.0), Primitive.SIDE),
        ((False, True, True), (0.0, 0.05, 0.3), Primitive.TURN),
        ((True, False, True), (0.3, 0.0, 0.2), Primitive.WALK_TURN),
    ],
)
def test_primitive_of_the_active_components(active, velocity, expected):
    assert primitive_of(active, velocity) == expected


def test_turn_or_side_by_the_turn_ratio():
    # 0.2 m/s lateral with 0.15 rad/s: a side step below a ratio of 1.2 m, a turn at 2 m.
    assert primitive_of((False, True, True), (0.0, 0.2, 0.15), 1.2) == Primitive.SIDE
    assert primitive_of((False, True, True), (0.0, 0.2, 0.15), 2.0) == Primitive.TURN


def test_the_belief_hysteresis_is_validated():
    with pytest.raises(InvalidParameter, match="belief_rest_velocity"):
        AdaptiveFollowerParameters(belief_rest_velocity=(0.07, 0.035, 0.03))
    with pytest.raises(InvalidParameter, match="belief_reversal_factor"):
        AdaptiveFollowerParameters(belief_reversal_factor=0.5)


def test_the_belief_parameters_do_not_move_the_robot():
    """The reported primitive is a reading only: other belief parameters, same V."""
    base = AdaptiveFollowerParameters()
    other = dataclasses.replace(
        base,
        belief_motion_velocity=(0.05, 0.05, 0.08),
        belief_rest_velocity=(0.03, 0.03, 0.05),
        belief_rest_evidence_s=0.1,
        belief_reversal_factor=1.0,
        belief_turn_ratio=1.2,
        anticipation_s=0.3,
    )
    a = _led(AdaptiveFollower(TemplateParameters(), base, 0.005, 1.2), 0.3)
    b = _led(AdaptiveFollower(TemplateParameters(), other, 0.005, 1.2), 0.3)
    np.testing.assert_array_equal(a, b)
    assert a[0] > 0.25


def _led(follower, intended, ticks=800):
    """A partner of the nominal impedance (spring on the pose seen a delay ago) intending
    ``intended`` [m/s] frontal, and an object that moves exactly as Xd (an ideal robot);
    returns the largest |V| the follower plays."""
    e = AdaptiveFollowerParameters().estimator
    dt = 0.005
    delay = round(e.partner_delay_s / dt)
    sample = DesiredTrajectory.at_rest(np.zeros(4))
    follower.start(0.0, sample)
    seen = [0.0] * (delay + 1)
    largest = np.zeros(3)
    for k in range(ticks):
        p_int = intended * k * dt
        x, v = float(sample.position[0]), float(sample.velocity[0])
        seen.append(x)
        pull = e.partner_stiffness * (p_int - seen[-1 - delay]) + e.partner_damping * (intended - v)
        force = np.array([-pull, 0.0, 0.0, 0.0])
        output = follower.step(PlannerObservation(k * dt, sample.position, sample.velocity, force))
        sample = output.trajectory.copy()
        largest = np.maximum(largest, np.abs(output.template))
    return largest


def test_the_template_stays_within_what_the_legs_follow():
    # A partner intending 0.8 m/s forward, then backward: without leg limits V goes beyond
    # the walking generator's 0.5 m/s forward and 0.3 m/s backward; with them, never.
    params = AdaptiveFollowerParameters()
    free = AdaptiveFollower(TemplateParameters(), params, 0.005, 1.2)
    legs = AdaptiveFollower(
        TemplateParameters(), params, 0.005, 1.2, velocity_limits=(0.5, 0.3, 0.2, 0.5)
    )
    assert _led(free, 0.8)[0] > 0.6
    assert _led(legs, 0.8)[0] <= 0.5 + 1e-12
    assert _led(legs, -0.8)[0] <= 0.3 + 1e-12
    with pytest.raises(InvalidParameter, match="velocity_limits"):
        AdaptiveFollower(
            TemplateParameters(), params, 0.005, 1.2, velocity_limits=(0.5, 0.0, 0.2, 0.5)
        )


def _heading_error_deg(steering_gain):
    """Largest heading error of X against the partner's intention over the straight walk
    that follows a 45 degree curve."""
    scenario = FAILURE_CASES["curve_then_straight"]()
    adaptive = dataclasses.replace(scenario.planner.adaptive, steering_gain=steering_gain)
    scenario = dataclasses.replace(
        scenario, planner=dataclasses.replace(scenario.planner, adaptive=adaptive)
    )
    frame, _ = _run(scenario, "adaptive")
    intention = build_intention(scenario)
    rows = frame[(frame["t"] > 14.0) & (frame["t"] < 20.0)]
    errors = [
        abs(yaw - intention.sample(t).position[3])
        for t, yaw in zip(rows["t"], rows["X_yaw"], strict=True)
    ]
    return np.degrees(max(errors))


def test_after_a_curve_the_heading_is_caught_up():
    # Measured 0.2 degrees with the default steering of the inactive components, 2.4 without
    # (the table's end then drifts sideways along the straight: the two-door collisions).
    assert _heading_error_deg(AdaptiveFollowerParameters().steering_gain) < 1.0
    assert _heading_error_deg(0.0) > 1.5


def test_a_humanoid_hand_jitter_is_no_side_step_for_the_filtered_belief():
    # The robot at rest, its hands jittering sideways at 5 Hz (+-5 N, +-6 cm/s, as measured on
    # the MuJoCo humanoid): the raw belief reads side steps, the belief through its 1 Hz
    # low-pass with the lever noise in the yaw channel reads none.
    def believed(params):
        follower = AdaptiveFollower(TemplateParameters(), params, 0.005, 1.5)
        follower.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
        rng = np.random.default_rng(0)
        seen = set()
        for k in range(2000):
            phase = 2.0 * np.pi * 5.0 * k * 0.005
            velocity = np.array([0.0, 0.06 * np.sin(phase + 1.0), 0.0, 0.0])
            force = np.array([rng.normal(0.0, 1.0), 5.0 * np.sin(phase), 0.0, 0.0])
            out = follower.step(PlannerObservation(k * 0.005, np.zeros(4), velocity, force))
            seen.add(out.primitive)
        return seen

    raw = AdaptiveFollowerParameters()
    belief = dataclasses.replace(raw.belief_estimator, lever_noise=True)
    filtered = dataclasses.replace(raw, belief_cutoff_hz=1.0, belief_estimator=belief)
    assert Primitive.SIDE in believed(raw)
    assert believed(filtered) == {Primitive.STOP}


def _believed_changes(params, profile, ticks=1200):
    """A nominal partner intending ``profile(t)`` [m/s] frontal and an object that moves as
    Xd (an ideal robot); returns the times [s] the believed primitive changes, and to what."""
    e = params.estimator
    dt = 0.005
    delay = round(e.partner_delay_s / dt)
    follower = AdaptiveFollower(TemplateParameters(), params, dt, 1.2)
    sample = DesiredTrajectory.at_rest(np.zeros(4))
    follower.start(0.0, sample)
    seen = [0.0] * (delay + 1)
    p_int, last, changes = 0.0, Primitive.STOP, []
    for k in range(ticks):
        v_int = profile(k * dt)
        p_int += v_int * dt
        seen.append(float(sample.position[0]))
        pull = e.partner_stiffness * (p_int - seen[-1 - delay]) + e.partner_damping * (
            v_int - float(sample.velocity[0])
        )
        force = np.array([-pull, 0.0, 0.0, 0.0])
        output = follower.step(PlannerObservation(k * dt, sample.position, sample.velocity, force))
        sample = output.trajectory.copy()
        if output.primitive != last:
            last = output.primitive
            changes.append((k * dt, last))
    return changes


def _walk_then_stop(t):
    """0.3 m/s from 0.5 s (a 0.6 s minimum-jerk ramp), back to rest from 3.0 s (the same)."""

    def ramp(x):
        x = min(max(x / 0.6, 0.0), 1.0)
        return 10 * x**3 - 15 * x**4 + 6 * x**5

    return 0.3 * (ramp(t - 0.5) - ramp(t - 3.0))


def test_a_partner_braking_is_believed_a_stop_early_and_a_start_is_not_anticipated():
    with_anticipation = AdaptiveFollowerParameters()
    without = dataclasses.replace(with_anticipation, anticipation_s=0.0)
    a = _believed_changes(with_anticipation, _walk_then_stop)
    b = _believed_changes(without, _walk_then_stop)
    # One walk and one stop each, nothing else (no chatter).
    assert [p for _, p in a] == [Primitive.WALK, Primitive.STOP]
    assert [p for _, p in b] == [Primitive.WALK, Primitive.STOP]
    # The start is the same (a speeding-up is not anticipated: 0.34 s after the ramp starts);
    # the stop comes sooner (measured 0.39 s after the brake starts, 0.67 s without).
    assert a[0][0] == pytest.approx(b[0][0], abs=1e-9)
    assert a[1][0] < b[1][0] - 0.1, (a, b)
