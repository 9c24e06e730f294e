"""Building the host-independent parts of a run from a scenario.

Every host (dyad simulator, physics humanoid, live app) builds the controller, the leader's
input device and the partner's intention here, so they are identical across hosts.
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from cocarry.control.confidence_impedance import ConfidenceImpedance
from cocarry.devices.bci_decoder import BciDecoder
from cocarry.devices.bci_source import BciSource
from cocarry.devices.input_device import InputDevice
from cocarry.devices.scripted_operator import ScriptedOperator
from cocarry.devices.scripted_timeline import ScriptedTimeline, TimelineEvent
from cocarry.errors import InvalidParameter
from cocarry.motion_planning.dyad_footprint import DyadFootprint, FootprintParameters
from cocarry.motion_planning.dyad_path_planner import DyadPathPlanner, NoPathFound
from cocarry.motion_planning.room_geometry import RoomGeometry
from cocarry.planning.adaptive_follower import AdaptiveFollower
from cocarry.planning.bci_leader import BciLeader
from cocarry.planning.centred_proactive_follower import CentredProactiveFollower
from cocarry.planning.intention import IntendedTrajectory
from cocarry.planning.joystick_leader import JoystickLeader
from cocarry.planning.learned_follower import LearnedFollower
from cocarry.planning.oracle_follower import OracleFollower
from cocarry.planning.passive_follower import PassiveFollower
from cocarry.planning.path_leader import PathLeader
from cocarry.planning.planner import Planner
from cocarry.planning.proactive_follower import ProactiveFollower
from cocarry.planning.sequence_planner import SequencePlanner
from cocarry.safety.safety_supervisor import SafetySupervisor
from cocarry.scenario.scenario import FOLLOWERS, Scenario
from cocarry.scene.intention_script import IntentionScript
from cocarry.scene.intention_segment import IntentionSegment
from cocarry.scheme.carry_controller import CarryController
from cocarry.scheme.role import Role
from cocarry.scheme.role_arbiter import RoleArbiter
from cocarry.scheme.role_manager import RoleManager
from cocarry.sensing.gait_force_filter import GaitForceFilter

LEADERS = ("scenario", "planner")


def with_leader(scenario: Scenario, leader: str) -> Scenario:
    """The scenario with its leader input replaced: ``planner`` makes the robot lead on its own
    (roles.device = planner, taking the lead at planner.path_leader.take_lead_s when it starts
    as a follower); ``scenario`` keeps the scenario's own.

    Raises:
        InvalidParameter: Unknown leader.
    """
    if leader not in LEADERS:
        raise InvalidParameter("--leader", leader, "one of " + ", ".join(LEADERS))
    if leader == "scenario":
        return scenario
    if scenario.goal is None:
        raise InvalidParameter("goal", None, "a goal region: the planner leader leads there")
    return dataclasses.replace(
        scenario, roles=dataclasses.replace(scenario.roles, device="planner")
    )


def initial_pose(scenario: Scenario) -> np.ndarray:
    """X at start-up: (x, y, table height, yaw)."""
    x, y, yaw = scenario.robot.initial_pose
    return np.array([x, y, scenario.table.height_m, yaw])


def build_intention(scenario: Scenario) -> IntentionScript:
    """The partner's scripted intention, sampled at control rate.

    The script is immutable (read-only arrays), so the last few are kept and shared: a live
    Reset, which rebuilds the same scenario while the 200 Hz loop runs, then costs nothing.
    """
    x, y, z, yaw = (float(v) for v in initial_pose(scenario))
    return _intention_script(scenario.intention, (x, y, z, yaw), scenario.control.period_s)


@functools.lru_cache(maxsize=4)
def _intention_script(
    segments: tuple[IntentionSegment, ...], pose: tuple[float, float, float, float], period_s: float
) -> IntentionScript:
    return IntentionScript(segments, np.array(pose), period_s)


def build_follower(scenario: Scenario, kind: str, intention: IntendedTrajectory | None) -> Planner:
    """The follower planner ``kind`` (one of FOLLOWERS)."""
    p = scenario.planner
    period = scenario.control.period_s
    if kind == "centred" or (kind == "proactive" and p.rotation_centre.mode == "estimated"):
        # The proactive follower turning about the estimated centre: `centred` whatever the
        # mode says; `proactive` (so named) when the scenario asks for an estimated centre.
        return CentredProactiveFollower(
            p.template,
            p.proactive,
            dataclasses.replace(p.rotation_centre, mode="estimated"),
            period,
            name=kind,
            lever_m=scenario.table.length_m,
            intention=p.adaptive.estimator,
        )
    if kind == "proactive":
        return ProactiveFollower(p.template, p.proactive, period)
    if kind == "passive":
        return PassiveFollower()
    if kind in ("adaptive", "learned"):
        decision = p.adaptive if kind == "adaptive" else p.learned.decision
        legs = scenario.walking
        limits = (
            legs.pattern_generator.velocity_limits()
            if legs.enabled and decision.leg_limits
            else None
        )
        if kind == "adaptive":
            return AdaptiveFollower(
                p.template, p.adaptive, period, scenario.table.length_m, velocity_limits=limits
            )
        return LearnedFollower(
            p.template, p.learned, period, scenario.table.length_m, velocity_limits=limits
        )
    if kind == "oracle":
        if intention is None:
            raise ValueError("the oracle follower needs the partner's intention")
        return OracleFollower(intention)
    raise ValueError(f"unknown follower {kind!r}: one of {', '.join(FOLLOWERS)}")


def build_path_leader(scenario: Scenario) -> PathLeader:
    """The autonomous leader: OMPL's planner for the whole dyad's footprint in the room.

    Raises:
        InvalidParameter: The scenario has no goal.
        NoPathFound: The robot leads from the start and there is no path from its pose.
    """
    if scenario.goal is None:
        raise InvalidParameter("goal", None, "a goal region: roles.device = planner leads there")
    p = scenario.planner
    lead = p.path_leader
    # The robot's body is where the walking regulator keeps it, or the rigid offset.
    back = (
        scenario.walking.regulator.hands_offset_m
        if scenario.walking.enabled
        else scenario.robot.footprint_offset_m
    )
    shape = FootprintParameters(
        table_length_m=scenario.table.length_m,
        table_width_m=scenario.table.width_m,
        robot_offset_m=back,
        robot_radius_m=scenario.robot.footprint_radius_m,
        partner_offset_m=scenario.human.footprint_offset_m,
        partner_radius_m=scenario.human.footprint_radius_m,
        margin_m=lead.margin_m,
    )
    x, y, yaw = scenario.robot.initial_pose
    room = RoomGeometry.from_segments(
        [(w.start, w.end, w.thickness) for w in scenario.walls],
        scenario.goal.min_corner,
        scenario.goal.max_corner,
        (x, y),
    )
    footprint = DyadFootprint(shape, list(room.walls))
    amplitudes = lead.amplitudes
    radius = amplitudes.walk_speed / amplitudes.turn_rate
    planner = DyadPathPlanner(lead.motion_planner, footprint, room, radius)
    leader = PathLeader(p.template, amplitudes, lead, planner, scenario.control.period_s)
    if scenario.roles.initial == "leader" and not leader.plan_from(0.0, (x, y, yaw)):
        raise NoPathFound(f"scenario {scenario.name!r}: {leader.events[-1][1]}")
    return leader


def build_controller(
    scenario: Scenario,
    intention: IntendedTrajectory | None,
    follower: str | None = None,
) -> CarryController:
    """The robot's controller with its planners per role."""
    p = scenario.planner
    period = scenario.control.period_s
    planners: dict[Role, Planner] = {}
    if scenario.roles.initial == "standalone":
        planners[Role.STANDALONE] = SequencePlanner(scenario.roles.sequence, p.template, period)
    else:
        planners[Role.FOLLOWER] = build_follower(scenario, follower or p.follower, intention)
    if scenario.roles.device == "planner":
        planners[Role.LEADER] = build_path_leader(scenario)
    elif scenario.roles.device != "none":
        if scenario.roles.leader_planner == "bci":
            planners[Role.LEADER] = BciLeader(p.template, p.leader, period)
        else:
            planners[Role.LEADER] = JoystickLeader(p.template, p.leader, period)
    roles = RoleManager(planners, Role(scenario.roles.initial))
    schedule = None
    if scenario.variable_impedance.enabled:
        c = scenario.control
        schedule = ConfidenceImpedance(scenario.variable_impedance, c.gains, c.period_s)
    arbiter = None
    if scenario.roles.arbiter.enabled:
        leader = planners.get(Role.LEADER)
        if not isinstance(leader, PathLeader) or Role.FOLLOWER not in planners:
            raise InvalidParameter(
                "roles.arbiter.enabled",
                True,
                "only with roles.device = 'planner' and a follower (the robot leads to the goal)",
            )
        goal = leader.motion_planner

        def in_goal(pose: np.ndarray) -> bool:
            return goal.table_in_goal(float(pose[0]), float(pose[1]), float(pose[3]))

        region = scenario.goal
        if region is None:  # a PathLeader is only built with a goal
            raise InvalidParameter("goal", None, "a goal region: the role arbiter leads there")
        lo, hi = region.min_corner, region.max_corner
        centre = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]))
        arbiter = RoleArbiter(scenario.roles.arbiter, in_goal, centre)
    safety = None
    if scenario.safety.enabled:
        walking = scenario.walking.pattern_generator if scenario.walking.enabled else None
        safety = SafetySupervisor(
            scenario.safety, period, walking, sensor_cutoff_hz=scenario.robot.force_cutoff_hz
        )
    controller = CarryController(
        scenario.control,
        roles,
        initial_pose(scenario),
        gain_schedule=schedule,
        role_arbiter=arbiter,
        safety=safety,
    )
    if p.gait_force.enabled:
        controller.cue_filter = GaitForceFilter(p.gait_force, period)
    return controller


def build_leader_device(
    scenario: Scenario, rng: np.random.Generator | None = None
) -> InputDevice | None:
    """The scripted leader input of the scenario, if any, through the BCI if it has one."""
    r = scenario.roles
    device: InputDevice
    if r.device == "timeline":
        device = ScriptedTimeline(r.timeline)
    elif r.device == "operator":
        device = ScriptedOperator(r.operator)
    elif r.device == "planner":
        if r.initial != "follower" or r.arbiter.enabled:
            return None  # the robot leads from the start, or decides itself when
        # The robot presses its own leadership key when it is to take the lead.
        # Not before the start-up hold ends: the controller reads no key until then.
        t = max(scenario.planner.path_leader.take_lead_s, scenario.control.startup_s)
        return ScriptedTimeline((TimelineEvent(t, ("leadership",)), TimelineEvent(t + 0.2, ())))
    else:
        return None
    if r.leader_planner == "bci":
        if rng is None:
            raise ValueError("a BCI leader needs the run's random generator")
        device = BciDecoder(device, BciSource(r.bci, rng))
    return device
