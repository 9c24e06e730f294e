"""Parameters of the autonomous leader: its motion planner and how it drives along the path."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.motion_planning.dyad_path_planner import MotionPlannerParameters
from cocarry.parameters import Parameters, param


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
    lookahead_m: float = param(0.45, "m", "pure-pursuit look-ahead along the path", gt=0.05, le=3.0)
    lead_m: float = param(
        0.09,
        "m",
        "how far ahead the leader reads the path's stretch (the filter (11)'s lag times speed)",
        ge=0.0,
        le=1.0,
    )
    arc_threshold: float = param(
        0.45,
        "-",
        "curvature asked, as a fraction of the arc's, above which the leader presses a turn",
        gt=0.0,
        lt=1.0,
    )
    goal_tolerance_m: float = param(
        0.08, "m", "distance to the path's end at which the leader stops", gt=0.0, le=1.0
    )
    replan_distance_m: float = param(
        0.3,
        "m",
        "X off Xd (dragged), or Xd off the path, by more than this: plan again",
        gt=0.0,
        le=5.0,
    )
    replan_heading_deg: float = param(
        30.0, "deg", "heading off the path's by more than this: plan again", gt=0.0, le=180.0
    )
    replan_interval_s: float = param(2.0, "s", "least time between two plans", ge=0.0, le=60.0)
