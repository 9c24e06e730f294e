"""Parameters, the step timing machine, the swing trajectory and the solver backends."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.walking import (
    TRANSITIONS,
    BodyFollowsHandsParameters,
    FootSide,
    StepTiming,
    SwingTrajectory,
    TimingPhase,
    TimingState,
    WalkingParameters,
    WalkingPatternGenerator,
    make_qp_solver,
)


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("sampling_period_s", 0.0),
        ("horizon_samples", 1),
        ("step_duration_s", 0.75),
        ("double_support_duration_s", 0.8),
        ("zmp_margin_x_m", 0.2),
        ("zmp_margin_y_m", 0.07),
        ("step_lateral_min_m", 0.1),
        ("feet_spacing_m", 0.6),
        ("max_relative_yaw_rad", 2.0),
        ("jerk_weight", 0.0),
        ("qp_solver", "cplex"),
        ("landing_freeze_s", 0.7),
        ("step_corner_cut_m", 0.37),
        ("step_corner_cut_m", -0.1),
        ("hip_yaw_inward_max_rad", 0.0),
        ("hip_yaw_outward_max_rad", -0.5),
        ("max_angular_acceleration_rad_s2", 0.0),
        ("first_swing_foot", "both"),
    ],
)
def test_invalid_walking_parameter_raises(key, value) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(InvalidParameter) as info:
        WalkingParameters.from_dict({key: value}, source="scenario.toml")
    assert "scenario.toml" in str(info.value)


def test_unknown_key_and_regulator_parameters() -> None:
    with pytest.raises(InvalidParameter):
        WalkingParameters.from_dict({"com_heigth_m": 0.8})
    with pytest.raises(InvalidParameter):
        BodyFollowsHandsParameters.from_dict({"gain_x": -1.0})
    assert WalkingParameters.from_dict({"com_height_m": 0.75}).com_height_m == 0.75


def test_control_period_must_divide_the_sampling_period() -> None:
    with pytest.raises(InvalidParameter):
        WalkingPatternGenerator(control_period_s=0.03)
    with pytest.raises(InvalidParameter):
        WalkingPatternGenerator(initial_pose=(0.0, float("nan"), 0.0))


def test_timing_never_takes_a_transition_outside_the_table() -> None:
    params = WalkingParameters()
    timing = StepTiming(params)
    allowed = {(a, b) for a, _, b, _ in TRANSITIONS}
    rng = np.random.default_rng(3)
    state = TimingState()
    for _ in range(3000):
        walking = bool(rng.random() < 0.6)
        nxt = timing.on_request(timing.following(state, walking), walking, FootSide.RIGHT)
        if nxt.phase is not state.phase:
            assert (state.phase, nxt.phase) in allowed or (
                # an elapsed then an immediate transition in the same sample
                any(
                    (state.phase, mid) in allowed and (mid, nxt.phase) in allowed
                    for mid in TimingPhase
                )
            )
        state = nxt


def test_stop_takes_extra_steps_and_closing_needs_a_free_step_first() -> None:
    timing = StepTiming(WalkingParameters())
    # Stop requested during a transfer: one free swing, then the closing swing.
    state = TimingState(TimingPhase.TRANSFER, 1, FootSide.LEFT, 3)
    states = timing.preview(state, False, 20)
    phases = [s.phase for s in states]
    first_closing = phases.index(TimingPhase.CLOSING_SWING)
    assert TimingPhase.SWING in phases[:first_closing]
    assert phases[-1] is TimingPhase.STANDING


def test_swing_reaches_the_target_at_rest_with_lift() -> None:
    swing = SwingTrajectory(0.05)
    swing.start(np.array([0.0, 0.1, 0.0]), 0.7)
    poses = [swing.step(np.array([0.3, 0.1, 0.2]), 0.005) for _ in range(140)]
    np.testing.assert_allclose(poses[-1], [0.3, 0.1, 0.0, 0.2], atol=1e-12)
    np.testing.assert_allclose(swing.velocity, 0.0, atol=1e-12)
    assert max(p[2] for p in poses) == pytest.approx(0.05, rel=1e-3)


@pytest.mark.parametrize("name", ["daqp", "proxsuite", "quadprog"])
def test_solver_backends_agree_on_a_small_qp(name) -> None:  # type: ignore[no-untyped-def]
    H = np.array([[2.0, 0.5], [0.5, 1.0]])
    g = np.array([-1.0, -1.0])
    A = np.array([[1.0, 1.0]])
    result = make_qp_solver(name).solve(H, g, A, np.array([-np.inf]), np.array([0.5]))
    assert result.success
    # Active constraint x1 + x2 = 0.5; KKT by hand: 1.5 x1 = 0.5 x2, so x = (1/8, 3/8).
    np.testing.assert_allclose(result.x, [0.125, 0.375], atol=1e-6)


def test_infeasible_qp_is_reported_not_raised() -> None:
    H = np.eye(1)
    A = np.array([[1.0], [1.0]])
    for name in ("daqp", "proxsuite", "quadprog"):
        result = make_qp_solver(name).solve(
            H, np.zeros(1), A, np.array([1.0, -np.inf]), np.array([np.inf, 0.0])
        )
        assert not result.success
        assert np.isnan(result.x).all()


@pytest.mark.parametrize(("chosen", "swing"), [("left", "left"), ("right", "right")])
def test_the_first_swing_foot_can_be_chosen(chosen: str, swing: str) -> None:
    # The turn is to the side of the other foot, which would swing first by default; the
    # choice overrides it.
    gen = WalkingPatternGenerator(WalkingParameters(first_swing_foot=chosen))
    for _ in range(200):
        state = gen.step((0.1, 0.0, -0.3 if swing == "left" else 0.3))
        if state.timing_phase == "swing":
            break
    lifted = "left" if state.left_foot_pose[2] > 0 else "right"
    assert state.timing_phase == "swing"
    assert lifted == swing


def test_the_yaw_rate_reference_is_acceleration_limited_and_bounded_by_the_feet() -> None:
    p = WalkingParameters(max_relative_yaw_rad=0.2, max_angular_acceleration_rad_s2=0.5)
    gen = WalkingPatternGenerator(p)
    rates = [gen.step((0.0, 0.0, 10.0)).reference_velocity_local[2] for _ in range(400)]
    steps = np.diff([0.0, *rates])
    assert steps.max() <= 0.5 * gen.control_period_s + 1e-12
    # the feet turn by at most 0.2 rad per 0.8 s step: the body may not turn faster
    assert max(rates) == pytest.approx(min(p.max_angular_velocity_rad_s, 0.2 / 0.8))
