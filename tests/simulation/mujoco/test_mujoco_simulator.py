"""The scenario run on the MuJoCo humanoid: standing with the table, log schema, determinism."""

from __future__ import annotations

import dataclasses
import os

import numpy as np
import pandas as pd
import pytest

from cocarry.analysis.log_schema import NUMERIC_NAMES, PARTNER_HOLD_NAMES, TEXT_NAMES
from cocarry.planning.primitive import Primitive
from cocarry.scenario import load_scenario
from cocarry.scene.intention_segment import IntentionSegment
from cocarry.scheme.role import Role
from cocarry.simulation.backends import make_simulator
from cocarry.simulation.human.impedance_human import ImpedanceHuman
from cocarry.simulation.human.partner_model import GraspState, PartnerModel
from cocarry.simulation.mujoco.humanoid_model import warning_counts
from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator


def short(name: str, duration_s: float, startup_s: float | None = None):
    scenario = load_scenario(name)
    scenario = dataclasses.replace(scenario, duration_s=duration_s)
    if startup_s is not None:
        control = dataclasses.replace(scenario.control, startup_s=startup_s)
        scenario = dataclasses.replace(scenario, control=control)
    return scenario


def test_backend_is_registered() -> None:
    sim = make_simulator("mujoco", short("straight_walk", 0.1))
    assert isinstance(sim, MujocoSimulator)
    for name in ("scenario", "seed", "follower", "collisions", "goal_time_s"):
        assert hasattr(sim, name)


def test_the_backends_carry_the_table_at_their_postures_height() -> None:
    # the default and its named variant: the lowered posture; the keyframe: the scene's carry
    default = make_simulator("mujoco", short("straight_walk", 0.1))
    low = make_simulator("mujoco-low-carry", short("straight_walk", 0.1))
    keyframe = make_simulator("mujoco-keyframe", short("straight_walk", 0.1))
    assert isinstance(default, MujocoSimulator) and isinstance(low, MujocoSimulator)
    assert isinstance(keyframe, MujocoSimulator)
    assert keyframe.host.carry_qpos is None
    # the keyframe backend is the humanoid as it was before: its legs also rest at once
    assert keyframe.parameters.regulator.rest_after_s == 0.0
    assert default.parameters.regulator.rest_after_s == low.parameters.regulator.rest_after_s > 0
    assert default.host.carry_qpos is not None and low.host.carry_qpos is not None
    height = low.parameters.host.carry_posture.hands_height_m
    assert default.carry_scenario.table.height_m == pytest.approx(height, abs=3e-3)
    assert low.carry_scenario.table.height_m == pytest.approx(height, abs=3e-3)
    assert keyframe.carry_scenario.table.height_m == pytest.approx(0.880, abs=1e-3)


# slow: about 10 s of wall time
def test_standing_with_the_table_5_s_is_stable() -> None:
    # the scenario path with the start-up hold over the whole run: the partner grasps at
    # 1.2 s, the robot estimates the mass and holds X still
    sim = MujocoSimulator(short("straight_walk", 5.0, startup_s=6.0))
    sim.run()
    frame = sim.frame()
    assert sim.failure is None
    assert warning_counts(sim.host.data) == {}
    assert frame["t"].iloc[-1] == pytest.approx(5.0, abs=0.01)
    pelvis = sim.host.data.xpos[sim.host.scene.body_id("base_link")][2]
    assert pelvis > 0.9
    hands = frame[["hands_x", "hands_y", "hands_z"]].to_numpy()
    assert np.ptp(hands, axis=0).max() < 0.05
    late = frame[frame["t"] > 3.0]
    table_weight = 10.0 * 9.80665
    assert (late["Ftrue_z"] + late["Fh_z"]).mean() == pytest.approx(table_weight, rel=0.05)


# slow: about 6 s of wall time
def test_the_mass_estimate_is_what_the_wrists_sense() -> None:
    # M estimated from the wrist sensing as the robot's share of (7), the table's other end on
    # its stand until the partner holds it: the wrists carry less than half of it (their
    # servos hold the hands level and press the far end onto the stand; measured 7.59 kg for
    # 10 kg), so the estimate is low but of the right size
    sim = MujocoSimulator(short("straight_walk", 3.0))
    sim.run()
    frame = sim.frame()
    estimate = frame["mass_estimate"].iloc[-1]
    assert 7.0 < estimate < 11.0
    # the stand is frictionless: while the mass is estimated (the supervisor's tare window)
    # the horizontal force at the wrists is zero in truth, so no offset is subtracted (with
    # a stand with friction the hands pulled 45 N against it and the tare took it for an
    # offset, then read a 45 N push for the whole run)
    window = frame[frame["t"] < sim.carry_scenario.control.mass_estimation_s]
    assert np.hypot(window["Ftrue_x"].mean(), window["Ftrue_y"].mean()) < 5.0
    safety = sim.controller.safety
    assert safety is not None
    assert not safety.sensor.tare[:2].any()


def test_the_humanoid_is_supervised_with_its_own_limits() -> None:
    from cocarry.simulation.mujoco.mujoco_parameters import HumanoidSafetyParameters
    from cocarry.simulation.mujoco.mujoco_simulator import humanoid_safety

    scenario = load_scenario("straight_walk")
    limits = HumanoidSafetyParameters()
    supervised = humanoid_safety(scenario.safety, True, limits)
    assert supervised.enabled
    assert supervised.step_threshold_n == limits.step_threshold_n
    assert supervised.max_acceleration_m_s2 == limits.max_acceleration_m_s2
    assert supervised.force_limit_n == limits.force_limit_n
    assert supervised.torque_limit_nm == limits.torque_limit_nm
    # the hands' speed and the reach are the scenario's
    assert supervised.max_speed_m_s == scenario.safety.max_speed_m_s
    assert supervised.reach_max_m == scenario.safety.reach_max_m
    assert not humanoid_safety(scenario.safety, False, limits).enabled
    sim = MujocoSimulator(short("straight_walk", 0.1))
    assert sim.controller.safety is not None
    assert sim.carry_scenario.safety.force_limit_n == limits.force_limit_n


def test_humanoid_safety_parameters_reject_a_release_above_the_limit() -> None:
    from cocarry.errors import InvalidParameter
    from cocarry.simulation.mujoco.mujoco_parameters import HumanoidSafetyParameters

    with pytest.raises(InvalidParameter, match="force_release_n"):
        HumanoidSafetyParameters.from_dict({"force_limit_n": 50.0, "force_release_n": 60.0})


def test_the_humanoid_reach_can_replace_the_scenarios() -> None:
    from cocarry.errors import InvalidParameter
    from cocarry.simulation.mujoco.mujoco_parameters import HumanoidSafetyParameters
    from cocarry.simulation.mujoco.mujoco_simulator import humanoid_safety

    scenario = load_scenario("straight_walk")
    limits = HumanoidSafetyParameters(reach_free_m=0.45, reach_max_m=0.52)
    supervised = humanoid_safety(scenario.safety, True, limits)
    assert (supervised.reach_free_m, supervised.reach_max_m) == (0.45, 0.52)
    kept = humanoid_safety(scenario.safety, True, HumanoidSafetyParameters(reach_free_m=None))
    assert kept.reach_free_m == scenario.safety.reach_free_m
    with pytest.raises(InvalidParameter, match="reach_max_m"):
        HumanoidSafetyParameters.from_dict({"reach_free_m": 0.6, "reach_max_m": 0.5})


def test_the_legs_limits_fed_back_are_the_humanoids_own() -> None:
    # the supervisor bounds Xd by what the legs can follow and the adaptive follower plans
    # within them: on the humanoid these are TALOS's generator's limits, not the scenario's
    from cocarry.simulation.mujoco.mujoco_parameters import MujocoSimulatorParameters

    base = MujocoSimulatorParameters()
    walking = dataclasses.replace(
        base.walking, max_forward_velocity_m_s=0.42, max_backward_velocity_m_s=0.21
    )
    sim = MujocoSimulator(
        short("straight_walk", 0.1), parameters=dataclasses.replace(base, walking=walking)
    )
    legs = sim.carry_scenario.walking.pattern_generator
    assert legs.velocity_limits() == sim.walking.params.velocity_limits()
    assert sim.walking.params.max_forward_velocity_m_s == 0.42
    safety = sim.controller.safety
    assert safety is not None
    limiter = safety.desired_limiter
    margin = sim.carry_scenario.safety.walking_margin
    assert limiter.forward == pytest.approx(margin * 0.42)
    assert limiter.backward == pytest.approx(margin * 0.21)


def test_the_walking_generator_gets_the_models_hip_yaw_range() -> None:
    from cocarry.simulation.mujoco.mujoco_parameters import MujocoSimulatorParameters
    from cocarry.simulation.mujoco.mujoco_simulator import hip_yaw_range

    sim = MujocoSimulator(short("straight_walk", 0.1))
    inward, outward = hip_yaw_range(sim.host.robot)
    # TALOS's URDF: leg_left_1_joint from -0.349 (toe in) to 1.571 rad (toe out)
    assert inward == pytest.approx(0.349, abs=1e-3)
    assert outward == pytest.approx(1.571, abs=1e-3)
    params = sim.walking.params
    assert params.hip_yaw_inward_max_rad == pytest.approx(inward)
    assert params.hip_yaw_outward_max_rad == pytest.approx(outward)
    defaults = MujocoSimulatorParameters(hip_yaw_from_model=False)
    kept = MujocoSimulator(short("straight_walk", 0.1), parameters=defaults)
    assert kept.walking.params.hip_yaw_inward_max_rad == defaults.walking.hip_yaw_inward_max_rad


class PullingPartner(PartnerModel):
    """The scenario's partner, plus a gentle pull along +x ramped in from ``start_s``."""

    def __init__(self, inner: PartnerModel, pull_n: float, start_s: float) -> None:
        self.inner = inner
        self.pull_n = pull_n
        self.start_s = start_s

    def step(self, time_s: float, grasp: GraspState, robot_role: Role) -> np.ndarray:
        wrench = self.inner.step(time_s, grasp, robot_role).copy()
        wrench[0] += self.pull_n * min(max(time_s - self.start_s, 0.0), 1.0)
        return wrench

    def intention_label(self, time_s: float) -> Primitive | None:
        return self.inner.intention_label(time_s)

    @property
    def leading(self) -> bool:
        return self.inner.leading


# slow: about 3 s of wall time
def test_standing_with_the_admittance_engaged_10_s_is_stable() -> None:
    # the law engages at 2 s; the partner stands still, then pulls gently (3 N from 6 s:
    # X moves inside the dead-zone of the body regulator, so the robot does not step)
    scenario = dataclasses.replace(
        short("straight_walk", 10.0), intention=(IntentionSegment("stop", 11.0),)
    )
    probe = MujocoSimulator(scenario)
    assert isinstance(probe.partner, ImpedanceHuman)
    sim = MujocoSimulator(scenario, partner=PullingPartner(probe.partner, 3.0, 6.0))
    sim.run()
    frame = sim.frame()
    assert sim.failure is None
    assert warning_counts(sim.host.data) == {}
    assert frame["t"].iloc[-1] == pytest.approx(10.0, abs=0.01)
    assert frame["running"].iloc[-1] == 1.0
    assert (frame["primitive"].iloc[-100:] == "stop").all()
    # X's compliant motion inside the dead-zones does not make the robot step
    moving = ["walk", "side", "turn", "walk_turn"]
    assert not frame.loc[frame["t"] > 2.0, "primitive"].isin(moving).any()
    assert sim.walking.touchdowns == 0
    pelvis = sim.host.data.xpos[sim.host.scene.body_id("base_link")][2]
    assert pelvis > 0.9
    engaged = frame[frame["t"] > 2.0]
    # no oscillation: X and the hands stay within a few centimetres, the force is small
    for column in ("X_x", "X_y", "hands_x", "hands_y"):
        assert np.ptp(engaged[column]) < 0.05, column
    assert engaged["Ftrue_x"].abs().max() < 15.0
    still = frame[(frame["t"] > 3.0) & (frame["t"] < 6.0)]
    pulled = frame[frame["t"] > 8.0]
    # the pull moves the compliant robot a little towards the partner
    assert pulled["X_x"].mean() - still["X_x"].mean() > 0.005
    # the hands hold the table (static force balance: the robot resists the pull)
    assert pulled["Ftrue_x"].mean() == pytest.approx(-pulled["Fh_x"].mean(), abs=1.0)


def test_log_has_the_dyad_schema_and_same_seed_same_log() -> None:
    scenario = short("straight_walk", 0.5)
    a = MujocoSimulator(scenario, seed=3)
    a.run()
    b = MujocoSimulator(scenario, seed=3)
    b.run()
    fa, fb = a.frame(), b.frame()
    # the dyad's schema, and the partner hold's optional columns
    assert list(fa.columns) == [*NUMERIC_NAMES, *PARTNER_HOLD_NAMES, *TEXT_NAMES]
    pd.testing.assert_frame_equal(fa, fb)


# slow: about 2 s of wall time
def test_short_walk_with_the_table_succeeds() -> None:
    sim = MujocoSimulator(short("straight_walk", 8.0))
    sim.run()
    frame = sim.frame()
    assert sim.failure is None
    assert frame["hands_x"].iloc[-1] > 0.8
    # the planner's cues were held over the robot's own footfalls, and only then
    hold = sim.cue_hold
    assert hold is not None and sim.controller.cue_filter is hold
    assert sim.walking.touchdowns >= 4
    assert hold.held_ticks >= 2 * hold.hold_ticks
    assert hold.held_ticks < 0.6 * sim.step_index


def test_the_touchdown_cue_hold_can_be_switched_off() -> None:
    from cocarry.simulation.mujoco.mujoco_parameters import MujocoSimulatorParameters

    off = MujocoSimulatorParameters.from_dict({"touchdown_cue_hold_s": None})
    sim = MujocoSimulator(short("straight_walk", 0.1), parameters=off)
    assert sim.cue_hold is None
    assert sim.controller.cue_filter is None


@pytest.mark.skipif(
    os.environ.get("MUJOCO_GL") not in ("egl", "osmesa"),
    reason="offscreen rendering: run with MUJOCO_GL=egl (e.g. `MUJOCO_GL=egl make test`; "
    "Debian/Ubuntu: apt-get install libegl1) or MUJOCO_GL=osmesa (libosmesa6)",
)
def test_render_a_few_frames(tmp_path) -> None:
    from cocarry.simulation.mujoco.run_renderer import render_run

    sim = MujocoSimulator(short("two_doors", 1.0))
    rendered = render_run(sim, tmp_path, fps=10, width=320, height=180, max_frames=3)
    assert rendered.frames == 3
    assert rendered.poster_path.stat().st_size > 1000
    assert rendered.video_path is not None
    assert rendered.video_path.stat().st_size > 0


# slow: about 7 s each (two_doors 12 s) of wall time, two seeds each; the 8-seed sweep is
# benchmarks/audit_mujoco.py
SCENARIOS = ("straight_walk", "two_doors", "side_step", "stop_and_go", "turn_in_place", "walk_turn")
# Known failures of the supervised humanoid (issue 11; docs/mujoco.md): strict, so that a fix
# shows. The audit over seeds 0-7 (benchmarks/audit_mujoco.py) has the rest. In the carry
# keyframe stop_and_go at its own seed fell (26.3 s, later 23.5 s); in the lowered posture
# side_step at its own seed missed its goal until the legs rested only after 0.4 s of nothing
# to follow.
KNOWN_FAILURES: dict[tuple[str, int], str] = {}


@pytest.mark.parametrize(
    ("name", "seed_offset"),
    [
        pytest.param(
            name,
            offset,
            marks=[pytest.mark.xfail(strict=True, reason=KNOWN_FAILURES[(name, offset)])]
            if (name, offset) in KNOWN_FAILURES
            else [],
        )
        for name in SCENARIOS
        for offset in (0, 1)
    ],
)
def test_scenario_succeeds_on_the_humanoid(name: str, seed_offset: int) -> None:
    # the whole scenario, to the end of the partner's script (the final stop included): the
    # table ends in the goal, no fall, no drop, no collision, no failed MPC solve; with the
    # scenario's seed and the next one (the partner's and the sensors' noise)
    scenario = load_scenario(name)
    sim = MujocoSimulator(scenario, seed=scenario.seed + seed_offset)
    sim.run()
    frame = sim.frame()
    assert sim.failure is None
    assert sim.collisions == 0
    assert sim.goal_time_s is not None
    # the run went on after the goal, to the end of the script (the final stop)
    assert sim.done
    assert frame["t"].iloc[-1] > sim.goal_time_s
    assert sim.walking.failures == 0
    assert warning_counts(sim.host.data) == {}
    # the hands follow X: the body keeps up with the partner
    gap = np.hypot(frame["X_x"] - frame["hands_x"], frame["X_y"] - frame["hands_y"])
    assert gap.max() < 0.1
    if name == "straight_walk" and seed_offset == 0:
        # at rest (the partner stopped, the body with the hands) the regulator's integral no
        # longer keeps the robot stepping in place
        assert sim.walking_state.timing_phase == "standing"
        assert sim.regulator.rest_ticks > 100


def test_invalid_regulator_feedforward_source_raises() -> None:
    from cocarry.errors import InvalidParameter
    from cocarry.simulation.mujoco.mujoco_parameters import MujocoSimulatorParameters

    with pytest.raises(InvalidParameter, match="regulator_feedforward"):
        MujocoSimulatorParameters.from_dict({"regulator_feedforward": "measured"})


def test_the_soles_have_torsional_friction() -> None:
    from cocarry.simulation.mujoco.mujoco_parameters import HumanoidHostParameters

    sim = MujocoSimulator(short("straight_walk", 0.1))
    torsional = HumanoidHostParameters().sole_torsional_friction_m
    for name in ("left_foot", "right_foot"):
        geom = sim.host.model.geom(name)
        assert int(geom.condim[0]) == 4
        assert float(geom.friction[1]) == pytest.approx(torsional)
