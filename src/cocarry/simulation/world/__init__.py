"""The static world of a scenario: walls, doors, goal, and collision queries."""

from cocarry.simulation.world.collision import BoxSet, rectangle_corners
from cocarry.simulation.world.door import Door
from cocarry.simulation.world.goal_region import GoalRegion
from cocarry.simulation.world.wall import Wall
from cocarry.simulation.world.world_map import WorldMap

__all__ = ["BoxSet", "Door", "GoalRegion", "Wall", "WorldMap", "rectangle_corners"]
