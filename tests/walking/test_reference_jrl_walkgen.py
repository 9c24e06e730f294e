"""Our generator driven by jrl-walkgen's Herdt 2010 test sequence, against its reference output.

The fixture ``data/jrl_walkgen_herdt2010.json`` holds the run's constants, its velocity
sequence and the reference's gait figures (``walking.gait_figures``), derived from
jrl-walkgen's ``TestHerdt2010OnLineTestFGPI.datref`` by ``data/derive_jrl_walkgen_fixture.py``.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from cocarry.walking import WalkingParameters, WalkingPatternGenerator
from walking.gait_figures import Trajectory, straight_figures, turn_figures

FIXTURE = json.loads((Path(__file__).parent / "data" / "jrl_walkgen_herdt2010.json").read_text())
RUN = FIXTURE["run"]
#: The reference run's robot and timing; its kinematic polygon (x within +-0.28 m, y in
#: [0.2, 0.4] m, a pentagon) as our hexagon. The turning limits are ours (the defaults).
PARAMS = WalkingParameters(
    com_height_m=RUN["com_height_m"],
    foot_length_m=RUN["foot_length_m"],
    foot_width_m=RUN["foot_width_m"],
    feet_spacing_m=RUN["feet_spacing_m"],
    zmp_margin_x_m=RUN["zmp_margin_m"],
    zmp_margin_y_m=RUN["zmp_margin_m"],
    double_support_duration_s=RUN["double_support_s"],
    step_lateral_min_m=0.2,
    step_lateral_max_m=0.4,
    step_forward_max_m=0.28,
    step_backward_max_m=0.28,
    step_corner_cut_m=0.18,
)
PERIOD_S = 0.005


def run_reference_sequence(params: WalkingParameters) -> tuple[Trajectory, WalkingPatternGenerator]:
    """Drive a generator with the reference's velocity sequence, one tick at a time."""
    gen = WalkingPatternGenerator(params, PERIOD_S)
    rows = []
    references = RUN["references"]
    for i in range(round(RUN["end_s"] / PERIOD_S)):
        t = i * PERIOD_S
        ref = [r for r in references if r[0] <= t + 1e-9][-1]
        s = gen.step((ref[1], ref[2], ref[3]))
        rows.append(
            [
                s.time_s,
                *s.com_position[:2],
                *s.zmp,
                *s.left_foot_pose,
                *s.right_foot_pose,
                s.body_yaw,
            ]
        )
    a = np.array(rows)
    traj = Trajectory(
        a[:, 0],
        a[:, 1:3],
        a[:, 3:5],
        a[:, 5:9],
        a[:, 9:13],
        params.foot_length_m,
        params.foot_width_m,
        a[:, 13],
    )
    return traj, gen


@pytest.fixture(scope="module")
def ours() -> tuple[Trajectory, WalkingPatternGenerator]:
    return run_reference_sequence(PARAMS)


def test_straight_walk_within_the_reference(ours) -> None:  # type: ignore[no-untyped-def]
    traj, gen = ours
    assert gen.failures == 0
    assert gen.orientation_qp.hip_range_relaxations == 0
    mine = straight_figures(traj, *FIXTURE["windows_s"]["straight"])
    ref = FIXTURE["straight"]
    # Step length within 1 cm, width within 1 cm, ZMP margin no smaller (1 mm of rounding),
    # lateral sway within 1 cm (measured: 0.160 vs 0.157 m, 0.200 vs 0.200 m, 0.040 vs
    # 0.040 m, 0.074 vs 0.075 m).
    assert abs(mine["step_length_m"] - ref["step_length_m"]) < 0.01
    assert abs(mine["step_width_m"] - ref["step_width_m"]) < 0.01
    assert mine["zmp_margin_m"] > ref["zmp_margin_m"] - 1e-3
    assert abs(mine["lateral_sway_m"] - ref["lateral_sway_m"]) < 0.01


def test_turns_within_our_limits_and_at_the_commanded_rate(ours) -> None:  # type: ignore[no-untyped-def]
    traj, _ = ours
    p = PARAMS
    tol = 1e-6
    turns = turn_figures(traj, *FIXTURE["windows_s"]["turns"])
    swing_s = p.single_support_samples * p.sampling_period_s
    assert turns["yaw_per_swing_max_rad"] <= p.max_foot_yaw_rate_rad_s * swing_s + tol
    assert turns["relative_yaw_max_rad"] <= p.max_relative_yaw_rad + tol
    assert turns["overlap_ticks"] == 0  # feet on the ground never overlap (in the air: docs)
    # The hip-yaw joints (foot yaw minus body yaw) within their range while the foot is down.
    window = (traj.time_s >= 5.0) & (traj.time_s <= 25.0)
    for foot, sign in ((traj.left, 1.0), (traj.right, -1.0)):
        down = window & (foot[:, 2] == 0.0)
        hip = sign * (foot[down, 3] - traj.body_yaw[down])
        assert hip.max() <= p.hip_yaw_outward_max_rad + tol
        assert hip.min() >= -p.hip_yaw_inward_max_rad - tol
    # On the spot the command (10 rad/s) is beyond our limit: the body turns at the limit,
    # reached within the yaw-acceleration limit, and the feet keep up (measured 0.48 rad/s
    # over the 10 s, the reference 0.03 rad/s with its 5 degree crossing limit).
    spot = turn_figures(traj, *FIXTURE["windows_s"]["on_the_spot"])
    limit = p.max_angular_velocity_rad_s
    assert spot["body_yaw_rate_peak_rad_s"] == pytest.approx(limit, abs=1e-9)
    ramp = limit / p.max_angular_acceleration_rad_s2
    assert spot["body_yaw_rate_mean_rad_s"] > limit * (1 - ramp / 10.0) - 0.01
    assert spot["feet_yaw_rate_mean_rad_s"] > 0.9 * limit


def test_with_the_reference_crossing_limit_the_feet_follow_it() -> None:
    # With jrl-walkgen's own limits (5 degrees between the feet, trunk yaw acceleration
    # 0.1 rad/s^2) the relative yaw stays within 5 degrees and the body and the feet turn at
    # what that allows, 5 degrees per step (0.109 rad/s; measured 0.085 rad/s for the feet
    # over the 10 s on the spot, the reference 0.03 rad/s).
    params = dataclasses.replace(
        PARAMS, max_relative_yaw_rad=math.radians(5.0), max_angular_acceleration_rad_s2=0.1
    )
    traj, gen = run_reference_sequence(params)
    assert gen.failures == 0
    spot = turn_figures(traj, *FIXTURE["windows_s"]["on_the_spot"])
    assert spot["relative_yaw_max_rad"] <= math.radians(5.0) + 1e-6
    assert spot["overlap_ticks"] == 0
    allowed = math.radians(5.0) / params.step_duration_s
    assert spot["body_yaw_rate_peak_rad_s"] <= allowed + 1e-9
    assert 0.7 * allowed < spot["feet_yaw_rate_mean_rad_s"] <= allowed + 1e-3
