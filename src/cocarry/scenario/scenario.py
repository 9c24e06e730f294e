"""A scenario: everything a run needs, as one validated, frozen parameter tree."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.control.confidence_impedance import VariableImpedanceParameters
from cocarry.devices.bci_source import BciParameters
from cocarry.devices.scripted_operator import OperatorStep
from cocarry.devices.scripted_timeline import TimelineEvent
from cocarry.parameters import Parameters, param
from cocarry.planning.adaptive_parameters import AdaptiveFollowerParameters
from cocarry.planning.learned_parameters import LearnedFollowerParameters
from cocarry.planning.path_leader_parameters import PathLeaderParameters
from cocarry.planning.planner_parameters import (
    FollowerParameters,
    LeaderParameters,
    TemplateParameters,
)
from cocarry.planning.rotation_centre_estimator import RotationCentreParameters
from cocarry.planning.sequence_planner import SequenceStep
from cocarry.safety.safety_parameters import SafetyParameters
from cocarry.scenario.fault import Fault
from cocarry.scene.human_parameters import HumanParameters
from cocarry.scene.intention_segment import IntentionSegment
from cocarry.scene.robot_parameters import RobotParameters
from cocarry.scene.table_parameters import TableParameters
from cocarry.scheme.control_parameters import ControlParameters
from cocarry.scheme.role_arbiter import RoleArbiterParameters
from cocarry.sensing.gait_force_parameters import GaitForceParameters
from cocarry.walking.body_regulator_parameters import BodyFollowsHandsParameters
from cocarry.walking.walking_parameters import WalkingParameters
from cocarry.world.door import Door
from cocarry.world.goal_region import GoalRegion
from cocarry.world.wall import Wall

FOLLOWERS = ("proactive", "passive", "oracle", "adaptive", "learned", "centred")


@dataclass(frozen=True)
class WalkingSetup(Parameters):
    """The robot's legs: the walking pattern generator and the body-follows-hands regulator."""

    enabled: bool = param(
        True, "-", "the robot walks (V.B); false: its body is carried rigidly behind the hands"
    )
    pattern_generator: WalkingParameters = param(WalkingParameters(), "-", "Herdt 2010 MPC")
    regulator: BodyFollowsHandsParameters = param(
        BodyFollowsHandsParameters(), "-", "body-follows-hands regulator"
    )


@dataclass(frozen=True)
class PlannerSetup(Parameters):
    """Which follower runs, and the parameters of every template planner."""

    follower: str = param("proactive", "-", "follower planner", choices=FOLLOWERS)
    template: TemplateParameters = param(TemplateParameters(), "-", "filter (11) and default V")
    proactive: FollowerParameters = param(FollowerParameters(), "-", "thresholds of III.C")
    leader: LeaderParameters = param(LeaderParameters(), "-", "joystick leader amplitudes")
    rotation_centre: RotationCentreParameters = param(
        RotationCentreParameters(),
        "-",
        "the proactive follower's centre of rotation (hands: the paper's; estimated: beyond it)",
    )
    path_leader: PathLeaderParameters = param(
        PathLeaderParameters(), "-", "the autonomous leader (roles.device = planner)"
    )
    adaptive: AdaptiveFollowerParameters = param(
        AdaptiveFollowerParameters(), "-", "the adaptive follower (beyond the paper)"
    )
    learned: LearnedFollowerParameters = param(
        LearnedFollowerParameters(), "-", "the learned follower (regressed intention)"
    )
    gait_force: GaitForceParameters = param(
        GaitForceParameters(), "-", "notches at the step frequencies on the F planners read"
    )


@dataclass(frozen=True)
class RoleSetup(Parameters):
    """The robot's initial role and the leader's input device."""

    initial: str = param(
        "follower", "-", "the robot's role at start", choices=["follower", "leader", "standalone"]
    )
    device: str = param(
        "none",
        "-",
        "leader input: none, a timeline, a closed-loop operator, or planner: the robot leads "
        "on its own along an OMPL path to the goal",
        choices=["none", "timeline", "operator", "planner"],
    )
    timeline: tuple[TimelineEvent, ...] = param(
        (), "-", "button states over time (device = timeline)"
    )
    operator: tuple[OperatorStep, ...] = param((), "-", "operator steps (device = operator)")
    sequence: tuple[SequenceStep, ...] = param((), "-", "primitive sequence (initial = standalone)")
    leader_planner: str = param(
        "joystick",
        "-",
        "joystick: the FSM driven by the d-pad (IV); bci: the device's commands, decoded by a "
        "BCI, set V directly (VI)",
        choices=["joystick", "bci"],
    )
    bci: BciParameters = param(BciParameters(), "-", "the BCI's lag and false positives (VI)")
    arbiter: RoleArbiterParameters = param(
        RoleArbiterParameters(),
        "-",
        "beyond the paper: automatic role switching from haptic cues (device = planner)",
    )


@dataclass(frozen=True)
class Scenario(Parameters):
    """A complete run description; see docs/scenarios.md for every key."""

    name: str = param("unnamed", "-", "scenario name, used for the output folder")
    description: str = param("", "-", "what the scenario exercises")
    duration_s: float = param(30.0, "s", "longest simulated time", gt=0.0, le=3600.0)
    seed: int = param(0, "-", "default seed of the run", ge=0, le=2**63 - 1)
    settle_after_goal_s: float = param(
        2.0,
        "s",
        "the run ends once the table has stayed this long in the goal and the scripts are done",
        ge=0.0,
        le=60.0,
    )
    control: ControlParameters = param(ControlParameters(), "-", "the robot's control scheme")
    variable_impedance: VariableImpedanceParameters = param(
        VariableImpedanceParameters(),
        "-",
        "beyond the paper: K and B scheduled by the follower's confidence, with an energy tank",
    )
    planner: PlannerSetup = param(PlannerSetup(), "-", "planners")
    roles: RoleSetup = param(RoleSetup(), "-", "roles and leader input")
    table: TableParameters = param(TableParameters(), "-", "the carried table")
    robot: RobotParameters = param(RobotParameters(), "-", "the simulated robot")
    walking: WalkingSetup = param(WalkingSetup(), "-", "the robot's legs")
    human: HumanParameters = param(HumanParameters(), "-", "the simulated partner")
    intention: tuple[IntentionSegment, ...] = param((), "-", "the partner's scripted intention")
    walls: tuple[Wall, ...] = param((), "-", "walls")
    doors: tuple[Door, ...] = param((), "-", "doors (labels and checks)")
    goal: GoalRegion | None = param(None, "-", "region the whole table must reach; none: no goal")
    safety: SafetyParameters = param(SafetyParameters(), "-", "the safety supervisor (issue 12)")
    faults: tuple[Fault, ...] = param((), "-", "injected faults (issue 12)")

    @property
    def has_partner(self) -> bool:
        return self.roles.initial != "standalone"
