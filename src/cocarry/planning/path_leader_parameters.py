"""Parameters of the autonomous leader: its motion planner and how it drives along the path."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.motion_planning.dyad_path_planner import MotionPlannerParameters
from cocarry.parameters import Parameters, param
from cocarry.planning.planner_parameters import LeaderParameters


@dataclass(frozen=True)
class PathLeaderParameters(Parameters):
    """The autonomous leader (``roles.device = "planner"``), beyond the paper."""

    take_lead_s: float = param(
        0.0,
        "s",
        "when the robot presses its own leadership key (a follower at start, no role arbiter)",
        ge=0.0,
        le=3600.0,
    )
    amplitudes: LeaderParameters = param(
        LeaderParameters(walk_speed=0.2, turn_rate=0.2),
        "-",
        "the constant V the robot's own d-pad gives (its arcs' radius: walk_speed / turn_rate)",
    )
    motion_planner: MotionPlannerParameters = param(
        MotionPlannerParameters(), "-", "OMPL's planner, time budget and seed"
    )
    margin_m: float = param(
        0.09,
        "m",
        "clearance of the whole dyad's footprint from the walls (covers X's lag behind Xd)",
        ge=0.0,
        le=1.0,
    )
    lookahead_m: float = param(0.6, "m", "pure-pursuit look-ahead along the path", gt=0.05, le=3.0)
    lead_s: float = param(
        0.3,
        "s",
        "how far ahead (in time at walking speed) the leader reads the path's stretch: the lag "
        "of the filter (11)",
        ge=0.0,
        le=3.0,
    )
    arc_threshold: float = param(
        0.45,
        "-",
        "curvature asked, as a fraction of the arc's, above which the leader presses a turn",
        gt=0.0,
        lt=1.0,
    )
    arc_speed_scale: float = param(
        0.95,
        "-",
        "the arcs' amplitudes (Walk/Turn's walk_speed and turn_rate, so the same radius) as a "
        "fraction of the straight Walk's: the following partner's grasp sweeps faster on an arc",
        gt=0.0,
        le=1.0,
    )
    goal_tolerance_m: float = param(
        0.08, "m", "distance to the path's end at which the leader stops", gt=0.0, le=1.0
    )
    replan_distance_m: float = param(
        0.3, "m", "X off Xd by more than this (the partner dragged it): plan again", gt=0.0, le=5.0
    )
    replan_heading_deg: float = param(
        30.0, "deg", "X's heading off Xd's by more than this: plan again", gt=0.0, le=180.0
    )
    path_tolerance_m: float = param(
        0.3, "m", "Xd off the path by more than this: plan again from Xd", gt=0.0, le=1.0
    )
    path_tolerance_deg: float = param(
        30.0, "deg", "Xd's heading off the path's by more than this: plan again", gt=0.0, le=90.0
    )
    settle_s: float = param(
        2.0,
        "s",
        "after the path's end, time to settle before checking the table is in the goal",
        ge=0.0,
        le=30.0,
    )
    replan_interval_s: float = param(2.0, "s", "least time between two plans", ge=0.0, le=60.0)
