"""The QP of the walking MPC, checked on a small case computed by hand."""

from __future__ import annotations

import numpy as np

from cocarry.walking import (
    FootSide,
    StepTiming,
    SupportPreview,
    TimingState,
    WalkingMPC,
    WalkingParameters,
    previewed_landings,
)

H_COM, G, T = 0.8, 9.81, 0.1


def _standing_case():  # type: ignore[no-untyped-def]
    p = WalkingParameters(horizon_samples=2, sampling_period_s=T)
    timing = StepTiming(p)
    states = timing.preview(TimingState(), False, 3)
    feet = {FootSide.LEFT: (0.0, 0.1, 0.0), FootSide.RIGHT: (0.0, -0.1, 0.0)}
    landings = previewed_landings(states, p)
    preview = SupportPreview.build(p, states, landings, feet, [], None)
    return p, preview


def test_hessian_gradient_and_zmp_rows_by_hand() -> None:
    p, preview = _standing_case()
    mpc = WalkingMPC(p)
    com_x = np.array([0.01, 0.0, 0.0])
    com_y = np.array([0.0, 0.0, 0.0])
    vref = np.array([[0.2, 0.0], [0.2, 0.0]])
    qp = mpc.build(com_x, com_y, preview, vref)
    assert qp.n_footsteps == 0
    # Standing is not steady walking: the transient weight of the mean velocity applies.
    a, b, c, am = 1.0, 1e-5, 1e-6, p.transient_mean_velocity_weight
    r = H_COM / G
    Pvu = np.array([[T**2 / 2, 0], [3 * T**2 / 2, T**2 / 2]])
    Pzu = np.array([[T**3 / 6 - T * r, 0], [7 * T**3 / 6 - T * r, T**3 / 6 - T * r]])
    mean_row = np.array([7 * T**3 / 6, T**3 / 6]) / (2 * T)  # (c_2 - c_0) / (2 T)
    Q = a * Pvu.T @ Pvu + b * np.eye(2) + c * Pzu.T @ Pzu + am * np.outer(mean_row, mean_row)
    np.testing.assert_allclose(qp.H[:2, :2], Q, rtol=1e-12)
    np.testing.assert_allclose(qp.H[2:, 2:], Q, rtol=1e-12)
    np.testing.assert_allclose(qp.H[:2, 2:], 0.0)
    # Gradient along x: the CoM is at rest 1 cm ahead of the centre between the feet.
    Pvs_x = np.zeros(2)  # at rest
    Pzs_x = np.array([0.01, 0.01])
    gx = a * Pvu.T @ (Pvs_x - 0.2) + c * Pzu.T @ Pzs_x + am * mean_row * (0.0 - 0.2)
    np.testing.assert_allclose(qp.g[:2], gx, rtol=1e-12)
    # ZMP rows along x (yaw 0): Pzu, bounds +-(foot half-length - margin) - Pzs x.
    np.testing.assert_allclose(qp.A[:2, :2], Pzu, rtol=1e-12)
    np.testing.assert_allclose(qp.A[:2, 2:], 0.0)
    hx = 0.11 - 0.02
    np.testing.assert_allclose(qp.upper[:2], hx - 0.01)
    np.testing.assert_allclose(qp.lower[:2], -hx - 0.01)
    # Along y, between the two feet: half-width - margin + half spacing.
    hy = 0.07 - 0.02 + 0.1
    np.testing.assert_allclose(qp.A[2:4, 2:4], Pzu, rtol=1e-12)
    np.testing.assert_allclose(qp.upper[2:4], hy)


def test_solution_is_optimal_and_feasible() -> None:
    p, preview = _standing_case()
    mpc = WalkingMPC(p)
    com = np.array([0.0, 0.0, 0.0])
    sol = mpc.solve(com, com, preview, np.zeros((2, 2)))
    assert sol.success
    np.testing.assert_allclose(sol.jerk, 0.0, atol=1e-9)
    assert sol.build_time_s >= 0
    assert sol.solve_time_s >= 0


def test_footstep_variables_and_kinematic_rows_when_walking() -> None:
    p = WalkingParameters()
    timing = StepTiming(p)
    state = timing.on_request(TimingState(), True, FootSide.RIGHT)
    states = timing.preview(state, True, p.horizon_samples + 1)
    feet = {FootSide.LEFT: (0.0, 0.1, 0.0), FootSide.RIGHT: (0.0, -0.1, 0.0)}
    landings = previewed_landings(states, p)
    assert [landing.side for landing in landings] == [FootSide.LEFT]
    preview = SupportPreview.build(p, states, landings, feet, [0.0] * len(landings), None)
    assert preview.n_footsteps == 1
    mpc = WalkingMPC(p)
    qp = mpc.build(np.zeros(3), np.zeros(3), preview, np.tile([0.3, 0.0], (16, 1)))
    N = p.horizon_samples
    # Left foot relative to the right one, in its frame: x in [-back, fwd], y in [min, max].
    row_x, row_y = 2 * N, 2 * N + 1
    assert qp.A[row_x, 2 * N] == 1.0
    assert qp.A[row_y, 2 * N + 1] == 1.0
    assert qp.lower[row_x] == -p.step_backward_max_m
    assert qp.upper[row_x] == p.step_forward_max_m
    assert qp.lower[row_y] == p.step_lateral_min_m - 0.1
    assert qp.upper[row_y] == p.step_lateral_max_m - 0.1
    sol = mpc.solve(np.zeros(3), np.zeros(3), preview, np.tile([0.3, 0.0], (16, 1)))
    assert sol.success
    assert sol.landing_xy[0, 1] >= 0.08 - 1e-6
