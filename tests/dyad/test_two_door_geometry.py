"""The two-door geometry: the dyad cannot pass with a single bend (Fig. 1)."""

import math

import numpy as np

from cocarry.scenario import load_scenario
from cocarry.world import GoalRegion, WorldMap


def _sweep_collides(world, scenario, poses):
    half = np.array([0.5 * scenario.table.length_m, 0.5 * scenario.table.width_m])
    for x, y, yaw in poses:
        u = np.array([math.cos(yaw), math.sin(yaw)])
        origin = np.array([x, y])
        if world.rectangle_hits(origin + half[0] * u, half, yaw):
            return True
        if world.circle_hits(
            origin - scenario.robot.footprint_offset_m * u, scenario.robot.footprint_radius_m
        ):
            return True
        partner = origin + (scenario.table.length_m + scenario.human.footprint_offset_m) * u
        if world.circle_hits(partner, scenario.human.footprint_radius_m):
            return True
    return False


def test_no_single_bend_from_the_start_reaches_door_2():
    s = load_scenario("two_doors")
    world = WorldMap(s.walls, s.doors, s.goal or GoalRegion())
    x0, y0, yaw0 = s.robot.initial_pose
    # A single bend: one left arc of radius R from the start, up to the heading of door 2.
    for radius in np.linspace(0.3, 12.0, 60):
        angles = np.linspace(0.0, math.pi / 2, 400)
        poses = [
            (x0 + radius * math.sin(a), y0 + radius * (1 - math.cos(a)), yaw0 + a) for a in angles
        ]
        # then straight on through door 2's wall line
        xe, ye, _ = poses[-1]
        poses += [(xe, ye + d, math.pi / 2) for d in np.linspace(0.0, 3.0, 200)]
        assert _sweep_collides(world, s, poses), f"a single bend of radius {radius:.2f} m passes"


def test_the_straight_line_does_not_reach_the_goal_either():
    s = load_scenario("two_doors")
    world = WorldMap(s.walls, s.doors, s.goal or GoalRegion())
    poses = [(d, 0.0, 0.0) for d in np.linspace(0.0, 6.0, 600)]
    assert _sweep_collides(world, s, poses)
