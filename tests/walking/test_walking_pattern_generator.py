"""Invariants of the pattern generator over long random reference sequences, and its basics."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from cocarry.walking import (
    SupportPhase,
    WalkingParameters,
    WalkingPatternGenerator,
)
from walking.gait_figures import GROUND_Z, soles_overlap
from walking.walking_helpers import (
    random_references,
    run,
    signed_distance_inside,
    support_hull,
)

PARAMS = WalkingParameters()
TICKS = 20  # control ticks per MPC sample at 200 Hz
SOLVER_TOLERANCE = 1e-5  # [m], the QP's primal feasibility tolerance and rounding


@pytest.fixture(scope="module", params=[0, 1, 2])
def random_run(request):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(request.param)
    return run(random_references(rng, 60.0), PARAMS)


def test_no_qp_fails_over_random_velocity_steps_starts_and_stops(random_run) -> None:  # type: ignore[no-untyped-def]
    assert random_run.generator.failures == 0
    assert random_run.generator.balance_softenings == 0  # every sample feasible hard
    assert random_run.generator.orientation_qp.hip_range_relaxations == 0
    assert not any(s.safe_stop for s in random_run.states)
    phases = {s.timing_phase for s in random_run.states}
    assert {"standing", "starting", "swing", "transfer"} <= phases


def test_zmp_inside_support_polygon_with_margin_at_every_sample(random_run) -> None:  # type: ignore[no-untyped-def]
    for i, state in enumerate(random_run.states):
        if (i + 1) % TICKS == 0:  # an MPC sample instant
            hull = support_hull(state, PARAMS, margin=True)
            assert signed_distance_inside(state.zmp, hull) > -SOLVER_TOLERANCE, state.time_s


def test_zmp_inside_feet_at_control_rate(random_run) -> None:  # type: ignore[no-untyped-def]
    # Between samples the cubic ZMP may use part of the margin, never more.
    for state in random_run.states:
        hull = support_hull(state, PARAMS, margin=False)
        assert signed_distance_inside(state.zmp, hull) > 0.0, state.time_s


def _landings(states):  # type: ignore[no-untyped-def]
    """(landed foot pose, support foot pose, lift-off pose) at each touchdown."""
    out = []
    for prev, cur in itertools.pairwise(states):
        for name, other in (("left", "right"), ("right", "left")):
            before = getattr(prev, f"{name}_foot_pose")
            after = getattr(cur, f"{name}_foot_pose")
            if before[2] > 0 and after[2] == 0:
                out.append((name, after, getattr(cur, f"{other}_foot_pose")))
    return out


def test_every_footstep_respects_kinematic_polygon_and_yaw_bounds(random_run) -> None:  # type: ignore[no-untyped-def]
    p = PARAMS
    landings = _landings(random_run.states)
    assert len(landings) > 20
    tol = 1e-6
    for name, foot, support in landings:
        c, s = math.cos(support[3]), math.sin(support[3])
        dx, dy = foot[0] - support[0], foot[1] - support[1]
        local_x, local_y = c * dx + s * dy, -s * dx + c * dy
        lateral = local_y if name == "left" else -local_y
        assert -p.step_backward_max_m - tol <= local_x <= p.step_forward_max_m + tol
        assert p.step_lateral_min_m - tol <= lateral <= p.step_lateral_max_m + tol
        # the hexagon's cut corners
        reach = p.step_lateral_max_m - p.step_corner_cut_m
        assert local_x + lateral <= p.step_forward_max_m + reach + tol
        assert -local_x + lateral <= p.step_backward_max_m + reach + tol
        # the soles apart along the support's y axis, for the landing's relative yaw
        assert lateral >= p.min_separation_m(foot[3] - support[3]) - tol
        assert abs(foot[3] - support[3]) <= p.max_relative_yaw_rad + tol


def test_swing_foot_yaw_rate_bounded(random_run) -> None:  # type: ignore[no-untyped-def]
    p = PARAMS
    swing_time = p.single_support_samples * p.sampling_period_s
    for name in ("left", "right"):
        poses = [getattr(s, f"{name}_foot_pose") for s in random_run.states]
        liftoff = None
        for prev, cur in itertools.pairwise(poses):
            if prev[2] == 0 and cur[2] > 0:
                liftoff = prev
            if prev[2] > 0 and cur[2] == 0 and liftoff is not None:
                assert abs(cur[3] - liftoff[3]) <= p.max_foot_yaw_rate_rad_s * swing_time + 1e-6


@pytest.mark.parametrize(
    "reference",
    [(0.3, 0.0, 0.0), (0.5, 0.0, 0.0), (-0.2, 0.0, 0.0), (-0.3, 0.0, 0.0), (0.1, 0.0, 0.0)],
)
def test_mean_com_velocity_per_stride_converges_to_reference(reference) -> None:  # type: ignore[no-untyped-def]
    stride_ticks = round(2 * PARAMS.step_duration_s / 0.005)
    r = run([reference] * round(14.0 / 0.005), PARAMS)
    assert r.generator.failures == 0
    # Align the strides on the touchdowns once walking is established (after 6 s).
    velocities = np.array([s.com_velocity[:2] for s in r.states])
    start = next(
        i
        for i, s in enumerate(r.states)
        if s.time_s > 6.0
        and s.timing_phase == "transfer"
        and r.states[i - 1].timing_phase == "swing"
    )
    for k in range(start, len(velocities) - stride_ticks, stride_ticks):
        mean = velocities[k : k + stride_ticks].mean(axis=0)
        # Stated tolerance: 1 cm/s per axis on the stride mean.
        np.testing.assert_allclose(mean, reference[:2], atol=0.01)


@pytest.mark.parametrize("vy", [0.05, 0.1, -0.2])
def test_sideways_walking_tracks_the_reference(vy) -> None:  # type: ignore[no-untyped-def]
    # Stated tolerance (docs/walking.md): 2.5 cm/s on the stride mean for |vy| <= 0.2 m/s
    # (measured lag: 1.1 cm/s at 0.05, 1.5 cm/s at 0.1, 2.2 cm/s at 0.2 m/s).
    stride_ticks = round(2 * PARAMS.step_duration_s / 0.005)
    r = run([(0.0, vy, 0.0)] * round(14.0 / 0.005), PARAMS)
    assert r.generator.failures == 0
    velocities = np.array([s.com_velocity[:2] for s in r.states])
    start = next(
        i
        for i, s in enumerate(r.states)
        if s.time_s > 6.0
        and s.timing_phase == "transfer"
        and r.states[i - 1].timing_phase == "swing"
    )
    means = [
        velocities[k : k + stride_ticks].mean(axis=0)
        for k in range(start, len(velocities) - stride_ticks, stride_ticks)
    ]
    assert len(means) >= 3
    for mean in means:
        assert abs(mean[1] - vy) <= 0.025
        assert abs(mean[0]) <= 0.01


def test_standing_still_is_stable() -> None:
    gen = WalkingPatternGenerator(PARAMS, initial_pose=(1.0, -2.0, 0.7))
    r = run([(0.0, 0.0, 0.0)] * 2000, generator=gen)
    final = r.states[-1]
    assert all(s.support_phase is SupportPhase.DOUBLE for s in r.states)
    assert all(s.timing_phase == "standing" for s in r.states)
    np.testing.assert_allclose(final.com_position[:2], (1.0, -2.0), atol=1e-9)
    np.testing.assert_allclose(final.com_velocity, 0.0, atol=1e-9)
    np.testing.assert_allclose(final.left_foot_pose, r.states[0].left_foot_pose)


def test_standing_recovers_from_an_offset_com() -> None:
    gen = WalkingPatternGenerator(PARAMS)
    gen.com[0, 0] = 0.06  # CoM pushed 6 cm forward, at rest
    r = run([(0.0, 0.0, 0.0)] * 2000, generator=gen)
    assert gen.failures == 0
    final = r.states[-1]
    assert abs(final.com_velocity[0]) < 2e-3
    assert abs(final.com_position[0]) <= PARAMS.stop_capture_half_extent_m + 2e-3


def test_turning_on_the_spot() -> None:
    wz = 0.4
    r = run([(0.0, 0.0, wz)] * round(8.0 / 0.005) + [(0.0, 0.0, 0.0)] * 800, PARAMS)
    assert r.generator.failures == 0
    final = r.states[-1]
    assert final.timing_phase == "standing"
    assert abs(final.body_yaw - wz * 8.0) < 1e-9
    # The feet follow the body and end parallel.
    assert abs(final.feet_yaw - final.body_yaw) < 0.1
    assert abs(final.left_foot_pose[3] - final.right_foot_pose[3]) < 1e-9
    # The CoM stays near where it was.
    assert max(np.linalg.norm(s.com_position[:2]) for s in r.states) < 0.1


def test_walking_starts_with_a_reference_and_stops_with_closing_step() -> None:
    refs = [(0.0, 0.0, 0.0)] * 100 + [(0.3, 0.0, 0.0)] * 1000 + [(0.0, 0.0, 0.0)] * 1000
    r = run(refs, PARAMS)
    phases = [s.timing_phase for s in r.states]
    assert phases[99] == "standing"
    assert phases[100] == "starting"
    assert "closing_swing" in phases[1100:]
    final = r.states[-1]
    assert final.timing_phase == "standing"
    # Feet side by side, parallel, at the nominal spacing.
    delta = final.left_foot_pose[:2] - final.right_foot_pose[:2]
    assert abs(np.linalg.norm(delta) - PARAMS.feet_spacing_m) < 1e-9
    assert np.linalg.norm(final.com_velocity) < 1e-2


def test_swing_foot_lands_with_zero_velocity_and_lifts() -> None:
    r = run([(0.3, 0.0, 0.0)] * 800, PARAMS)
    z = np.array([s.left_foot_pose[2] for s in r.states])
    assert z.max() == pytest.approx(PARAMS.swing_height_m, rel=0.05)
    # Heights and horizontal steps just before touchdown are tiny (zero velocity).
    x = np.array([s.left_foot_pose[0] for s in r.states])
    for i in np.flatnonzero((z[:-1] > 0) & (z[1:] == 0)):
        assert z[i] < 1e-3
        assert abs(x[i + 1] - x[i]) < 1e-4


def test_same_references_give_the_same_trajectory() -> None:
    rng_a, rng_b = np.random.default_rng(7), np.random.default_rng(7)
    a = run(random_references(rng_a, 10.0), PARAMS)
    b = run(random_references(rng_b, 10.0), PARAMS)
    for sa, sb in zip(a.states, b.states, strict=True):
        np.testing.assert_array_equal(sa.com_position, sb.com_position)
        np.testing.assert_array_equal(sa.left_foot_pose, sb.left_foot_pose)


def test_telemetry_has_stable_flat_names() -> None:
    state = WalkingPatternGenerator(PARAMS).step((0.2, 0.0, 0.0))
    tel = state.telemetry()
    for key in (
        "com_x",
        "com_vy",
        "zmp_x",
        "left_foot_yaw",
        "right_foot_z",
        "support_phase",
        "mpc_solve_time_s",
        "ref_vx",
        "safe_stop",
    ):
        assert key in tel
    assert all(isinstance(v, float | str) for v in tel.values())
    assert tel["support_phase"] == "double"


# Stops requested during the start-up of a step, and fast starts with turns: each of these made
# the QP infeasible before the stop could be deferred by a step.
STOP_AND_START_CASES = [
    ((0.3, 0.0, 0.0), 0.25),
    ((0.5, 0.0, 0.0), 0.15),
    ((0.5, 0.0, 0.0), 0.35),
    ((0.5, 0.0, 0.0), 0.5),
    ((0.5, 0.0, 0.0), 1.0),
    ((0.5, 0.0, 0.5), 0.3),
    ((-0.3, 0.0, 0.0), 0.3),
    ((0.4, 0.2, -0.5), 0.25),
    ((0.0, -0.2, 0.0), 0.45),
    ((0.49, 0.0, 0.5), 4.0),
]


@pytest.mark.parametrize(("reference", "walk_s"), STOP_AND_START_CASES)
def test_no_infeasible_qp_for_stops_during_start_up_and_fast_turning_starts(
    reference, walk_s
) -> None:  # type: ignore[no-untyped-def]
    n = round(walk_s / 0.005)
    r = run([reference] * n + [(0.0, 0.0, 0.0)] * 1200, PARAMS)
    assert r.generator.failures == 0
    final = r.states[-1]
    assert final.timing_phase == "standing"
    centre = 0.5 * (final.left_foot_pose[:2] + final.right_foot_pose[:2])
    assert np.linalg.norm(final.com_position[:2] - centre) < 0.06
    for state in r.states:
        hull = support_hull(state, PARAMS, margin=False)
        assert signed_distance_inside(state.zmp, hull) > 0.0, state.time_s


def test_soles_never_overlap_on_the_ground(random_run) -> None:  # type: ignore[no-untyped-def]
    # The no-overlap rows of the QP (docs/walking.md): the soles never overlap while both
    # feet are down. In the air the swing foot's outline may cross the support foot's in
    # fast turns (measured 64 to 138 ticks of 12000 over the three runs; see the docs).
    p = PARAMS
    for state in random_run.states:
        left, right = state.left_foot_pose, state.right_foot_pose
        if left[2] < GROUND_Z and right[2] < GROUND_Z:
            assert not soles_overlap(left, right, p.foot_length_m, p.foot_width_m), state.time_s
    assert random_run.generator.clearance_relaxations <= 10
