"""Planners of the desired trajectory Xd (Sections III and IV): pure math, no host knowledge."""

from cocarry.planning.adaptive_follower import AdaptiveFollower
from cocarry.planning.adaptive_parameters import (
    AdaptiveFollowerParameters,
    IntentionEstimatorParameters,
)
from cocarry.planning.component_gate import ComponentGate
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.haptic_cues import Cue, CueReading, read_cues
from cocarry.planning.intention import IntendedTrajectory
from cocarry.planning.intention_regressor import IntentionRegressor, RegressorModel
from cocarry.planning.intention_velocity_estimator import (
    IntentionEstimate,
    IntentionVelocityEstimator,
)
from cocarry.planning.joystick_leader import JoystickLeader, command_from_joystick
from cocarry.planning.learned_follower import LearnedFollower
from cocarry.planning.learned_parameters import LearnedFollowerParameters
from cocarry.planning.oracle_follower import OracleFollower
from cocarry.planning.passive_follower import PassiveFollower
from cocarry.planning.planner import Planner, PlannerObservation, PlannerOutput
from cocarry.planning.planner_parameters import (
    FollowerParameters,
    LeaderParameters,
    TemplateParameters,
)
from cocarry.planning.primitive import Primitive
from cocarry.planning.primitive_fsm import PrimitiveFSM, Transition
from cocarry.planning.proactive_follower import FOLLOWER_RULES, CueRule, ProactiveFollower
from cocarry.planning.sequence_planner import TABLE_I, SequencePlanner, SequenceStep
from cocarry.planning.template_planner import TemplatePlanner
from cocarry.planning.template_trajectory import TemplateTrajectory
from cocarry.planning.transition_graph import DEFAULT_GRAPH, DEFAULT_TRANSITIONS, TransitionGraph
from cocarry.planning.velocity_filter import CriticallyDampedFilter, omega_from_rise_time

__all__ = [
    "DEFAULT_GRAPH",
    "DEFAULT_TRANSITIONS",
    "FOLLOWER_RULES",
    "TABLE_I",
    "AdaptiveFollower",
    "AdaptiveFollowerParameters",
    "ComponentGate",
    "CriticallyDampedFilter",
    "Cue",
    "CueReading",
    "CueRule",
    "DesiredTrajectory",
    "FollowerParameters",
    "IntendedTrajectory",
    "IntentionEstimate",
    "IntentionEstimatorParameters",
    "IntentionRegressor",
    "IntentionVelocityEstimator",
    "JoystickLeader",
    "LeaderParameters",
    "LearnedFollower",
    "LearnedFollowerParameters",
    "OracleFollower",
    "PassiveFollower",
    "Planner",
    "PlannerObservation",
    "PlannerOutput",
    "Primitive",
    "PrimitiveFSM",
    "ProactiveFollower",
    "RegressorModel",
    "SequencePlanner",
    "SequenceStep",
    "TemplateParameters",
    "TemplatePlanner",
    "TemplateTrajectory",
    "Transition",
    "TransitionGraph",
    "command_from_joystick",
    "omega_from_rise_time",
    "read_cues",
]
