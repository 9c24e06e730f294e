"""The static world of a scenario: walls, doors, goal, and collision queries."""

from cocarry.world.collision import BoxSet, rectangle_corners
from cocarry.world.door import Door
from cocarry.world.goal_region import GoalRegion
from cocarry.world.wall import Wall
from cocarry.world.world_map import WorldMap

__all__ = ["BoxSet", "Door", "GoalRegion", "Wall", "WorldMap", "rectangle_corners"]
