"""Motion planning for the whole dyad: footprint geometry (shapely) and OMPL's planners."""

from cocarry.motion_planning.dyad_footprint import DyadFootprint, FootprintParameters
from cocarry.motion_planning.dyad_path import DyadPath
from cocarry.motion_planning.dyad_path_planner import (
    DyadPathPlanner,
    MotionPlannerParameters,
    NoPathFound,
)
from cocarry.motion_planning.room_geometry import RoomGeometry, WallSegment

__all__ = [
    "DyadFootprint",
    "DyadPath",
    "DyadPathPlanner",
    "FootprintParameters",
    "MotionPlannerParameters",
    "NoPathFound",
    "RoomGeometry",
    "WallSegment",
]
