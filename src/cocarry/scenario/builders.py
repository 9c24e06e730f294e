"""Building the host-independent parts of a run from a scenario.

Every host (dyad simulator, physics humanoid, live app) builds the controller, the leader's
input device and the partner's intention here, so they are identical across hosts.
"""

from __future__ import annotations

import numpy as np

from cocarry.devices.bci_decoder import BciDecoder
from cocarry.devices.bci_source import BciSource
from cocarry.devices.input_device import InputDevice
from cocarry.devices.scripted_operator import ScriptedOperator
from cocarry.devices.scripted_timeline import ScriptedTimeline
from cocarry.planning.adaptive_follower import AdaptiveFollower
from cocarry.planning.bci_leader import BciLeader
from cocarry.planning.intention import IntendedTrajectory
from cocarry.planning.joystick_leader import JoystickLeader
from cocarry.planning.learned_follower import LearnedFollower
from cocarry.planning.oracle_follower import OracleFollower
from cocarry.planning.passive_follower import PassiveFollower
from cocarry.planning.planner import Planner
from cocarry.planning.proactive_follower import ProactiveFollower
from cocarry.planning.sequence_planner import SequencePlanner
from cocarry.scenario.scenario import FOLLOWERS, Scenario
from cocarry.scheme.carry_controller import CarryController
from cocarry.scheme.role import Role
from cocarry.scheme.role_manager import RoleManager
from cocarry.sensing.gait_force_filter import GaitForceFilter
from cocarry.simulation.human.intention_script import IntentionScript


def initial_pose(scenario: Scenario) -> np.ndarray:
    """X at start-up: (x, y, table height, yaw)."""
    x, y, yaw = scenario.robot.initial_pose
    return np.array([x, y, scenario.table.height_m, yaw])


def build_intention(scenario: Scenario) -> IntentionScript:
    return IntentionScript(scenario.intention, initial_pose(scenario), scenario.control.period_s)


def build_follower(scenario: Scenario, kind: str, intention: IntendedTrajectory | None) -> Planner:
    """The follower planner ``kind`` (one of FOLLOWERS)."""
    p = scenario.planner
    period = scenario.control.period_s
    if kind == "proactive":
        return ProactiveFollower(p.template, p.proactive, period)
    if kind == "passive":
        return PassiveFollower()
    if kind == "adaptive":
        return AdaptiveFollower(p.template, p.adaptive, period, scenario.table.length_m)
    if kind == "learned":
        return LearnedFollower(p.template, p.learned, period, scenario.table.length_m)
    if kind == "oracle":
        if intention is None:
            raise ValueError("the oracle follower needs the partner's intention")
        return OracleFollower(intention)
    raise ValueError(f"unknown follower {kind!r}: one of {', '.join(FOLLOWERS)}")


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
    if scenario.roles.device != "none":
        if scenario.roles.leader_planner == "bci":
            planners[Role.LEADER] = BciLeader(p.template, p.leader, period)
        else:
            planners[Role.LEADER] = JoystickLeader(p.template, p.leader, period)
    roles = RoleManager(planners, Role(scenario.roles.initial))
    controller = CarryController(scenario.control, roles, initial_pose(scenario))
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
    else:
        return None
    if r.leader_planner == "bci":
        if rng is None:
            raise ValueError("a BCI leader needs the run's random generator")
        device = BciDecoder(device, BciSource(r.bci, rng))
    return device
