"""The dyad's motion planner: the two-door path, an impossible room, determinism, footprint."""

import dataclasses
import math

import numpy as np
import pytest

from cocarry.errors import CocarryError
from cocarry.motion_planning import (
    DyadFootprint,
    DyadPathPlanner,
    FootprintParameters,
    MotionPlannerParameters,
    NoPathFound,
    RoomGeometry,
)
from cocarry.scenario import load_scenario
from cocarry.scenario.builders import build_path_leader
from cocarry.world.wall import Wall
from cocarry.world.world_map import WorldMap

# The robot's position when the partner has brought the dyad through door 1 (t = 20 s).
THROUGH_DOOR_1 = (3.37, 0.0, 0.0)


def _planner(scenario, margin=0.09, seed=1):
    shape = FootprintParameters(margin_m=margin)
    walls = [(w.start, w.end, w.thickness) for w in scenario.walls]
    room = RoomGeometry.from_segments(
        walls, scenario.goal.min_corner, scenario.goal.max_corner, (0.0, 0.0)
    )
    footprint = DyadFootprint(shape, list(room.walls))
    return DyadPathPlanner(MotionPlannerParameters(seed=seed), footprint, room, 1.0)


def _independent_check(scenario, path):
    """Every sample, with the simulator's own collision code (not shapely): no wall touched."""
    world = WorldMap(scenario.walls, scenario.doors, scenario.goal)
    shape = FootprintParameters()
    half = (0.5 * shape.table_length_m, 0.5 * shape.table_width_m)
    for x, y, yaw in path.poses.tolist():
        c, s = math.cos(yaw), math.sin(yaw)
        assert not world.rectangle_hits((x + half[0] * c, y + half[0] * s), half, yaw)
        assert not world.circle_hits((x - 0.35 * c, y - 0.35 * s), shape.robot_radius_m)
        partner = shape.table_length_m + shape.partner_offset_m
        assert not world.circle_hits((x + partner * c, y + partner * s), shape.partner_radius_m)
    x, y, yaw = path.poses[-1].tolist()
    c, s = math.cos(yaw), math.sin(yaw)
    assert world.rectangle_in_goal((x + half[0] * c, y + half[0] * s), half, yaw)


@pytest.fixture(scope="module")
def two_doors():
    return load_scenario("two_doors")


@pytest.mark.parametrize("start", [(0.0, 0.0, 0.0), THROUGH_DOOR_1])
def test_two_door_path_is_free_and_ends_in_the_goal(two_doors, start):
    path = _planner(two_doors).plan(start)
    assert np.allclose(path.poses[0], start, atol=1e-9)
    assert path.length_m > 3.0
    # Every stretch is one the d-pad draws: forwards or backwards, straight or one arc.
    assert set(np.unique(path.frontal)) <= {-1.0, 0.0, 1.0}
    assert set(np.unique(path.angular)) <= {-1.0, 0.0, 1.0}
    _independent_check(two_doors, path)


def test_same_seed_same_path_whatever_was_planned_before(two_doors):
    planner = _planner(two_doors, seed=7)
    first = planner.plan(THROUGH_DOOR_1)
    planner.plan((0.0, 0.0, 0.0))
    again = planner.plan(THROUGH_DOOR_1)
    assert np.array_equal(first.poses, again.poses)


def test_a_door_too_narrow_for_the_dyad_is_reported(two_doors):
    # Door 2 narrowed to 0.75 m: the table (0.6 m) would pass, the robot's body (0.6 m) not.
    walls = [w for w in two_doors.walls if not (w.start[1] == 2.2 and w.end[1] == 2.2)]
    walls += [Wall((2.4, 2.2), (3.125, 2.2)), Wall((3.875, 2.2), (5.5, 2.2))]
    scenario = dataclasses.replace(two_doors, walls=tuple(walls))
    planner = _planner(scenario)
    # A sampling planner cannot prove there is no path: it reports none within its budget.
    planner.params = dataclasses.replace(planner.params, iterations=3000)
    with pytest.raises(NoPathFound, match="no collision-free path"):
        planner.plan(THROUGH_DOOR_1)


def test_a_start_in_a_wall_and_an_unreachable_goal_are_reported(two_doors):
    planner = _planner(two_doors)
    with pytest.raises(NoPathFound, match="overlaps a wall"):
        planner.plan((2.4, 0.8, 0.0))
    # A goal box inside the walls of room A's corner: no pose puts the table there.
    tight = dataclasses.replace(
        two_doors,
        goal=dataclasses.replace(two_doors.goal, min_corner=(-1.6, -1.6), max_corner=(-0.2, -0.8)),
    )
    with pytest.raises(NoPathFound, match="no collision-free pose"):
        _planner(tight).plan((0.0, 0.0, 0.0))


def test_a_leader_from_the_start_in_an_impossible_room_fails_at_build_time(two_doors):
    closed = (*two_doors.walls, Wall((2.4, -0.6), (2.4, 0.6)))  # door 1 walled up
    roles = dataclasses.replace(two_doors.roles, initial="leader", device="planner")
    lead = two_doors.planner.path_leader
    lead = dataclasses.replace(
        lead, motion_planner=dataclasses.replace(lead.motion_planner, iterations=3000)
    )
    planner = dataclasses.replace(two_doors.planner, path_leader=lead)
    scenario = dataclasses.replace(two_doors, walls=closed, roles=roles, planner=planner)
    with pytest.raises(CocarryError, match="no path"):
        build_path_leader(scenario)


def test_footprint_includes_both_bodies_and_the_margin():
    footprint = DyadFootprint(FootprintParameters(margin_m=0.1), [])
    xs, ys = footprint.outline_local.T
    assert xs.min() == pytest.approx(-0.35 - 0.3 - 0.1, abs=0.01)
    assert xs.max() == pytest.approx(1.2 + 0.35 + 0.25 + 0.1, abs=0.01)
    assert ys.max() == pytest.approx(0.3 + 0.1, abs=0.01)  # the robot's disc is widest
    wall = RoomGeometry.from_segments([((2.0, -1.0), (2.0, 1.0), 0.1)], (5, 5), (6, 6), (0, 0))
    footprint = DyadFootprint(FootprintParameters(margin_m=0.1), list(wall.walls))
    assert not footprint.collides(0.0, 0.0, 0.0)  # the partner's disc ends at 1.9 m + 0.1
    assert footprint.collides(0.1, 0.0, 0.0)
    assert not footprint.collides(0.1, 0.0, math.pi)
