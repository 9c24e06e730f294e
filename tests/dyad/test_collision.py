"""Wall overlap tests against a brute-force point sampling."""

import math

import numpy as np

from cocarry.simulation.world import BoxSet, Door, GoalRegion, Wall, WorldMap, rectangle_corners


def _inside(points, center, half, angle):
    c, s = math.cos(angle), math.sin(angle)
    d = points - center
    u = d @ np.array([c, s])
    v = d @ np.array([-s, c])
    return (np.abs(u) <= half[0]) & (np.abs(v) <= half[1])


def test_rectangles_and_circles_agree_with_sampling():
    rng = np.random.default_rng(0)
    walls = BoxSet(
        np.array([[0.0, 0.0], [2.0, 1.0]]),
        np.array([[1.0, 0.05], [0.05, 1.5]]),
        np.array([0.3, 0.0]),
    )
    for _ in range(300):
        center = rng.uniform(-2, 4, 2)
        half = rng.uniform(0.1, 0.8, 2)
        angle = rng.uniform(-math.pi, math.pi)
        hits = walls.overlaps_rectangle(center, half, angle)
        samples = rng.uniform(-1, 1, (4000, 2)) * half
        c, s = math.cos(angle), math.sin(angle)
        points = center + samples @ np.array([[c, s], [-s, c]])
        for i in range(2):
            sampled = _inside(
                points,
                walls.centers[i],
                walls.half[i],
                math.atan2(walls.axes_u[i, 1], walls.axes_u[i, 0]),
            ).any()
            if sampled:
                assert hits[i]  # sampling found an overlap: the exact test must too
        radius = rng.uniform(0.05, 0.5)
        chits = walls.overlaps_circle(center, radius)
        for i in range(2):
            corners = rectangle_corners(
                walls.centers[i], walls.half[i], math.atan2(walls.axes_u[i, 1], walls.axes_u[i, 0])
            )
            dense = corners[0] + np.linspace(0, 1, 200)[:, None] * (corners[1] - corners[0])
            near_edge = np.min(np.linalg.norm(dense - center, axis=1)) < radius - 1e-3
            if near_edge:
                assert chits[i]


def test_separated_shapes_do_not_hit_and_the_goal_needs_the_whole_table():
    world = WorldMap(
        [Wall(start=(0.0, 0.0), end=(4.0, 0.0))], [Door()], GoalRegion((1.0, 0.5), (3.0, 2.0))
    )
    half = np.array([0.6, 0.3])
    assert not world.rectangle_hits(np.array([2.0, 0.36]), half, 0.0)
    assert world.rectangle_hits(np.array([2.0, 0.34]), half, 0.0)
    assert not world.circle_hits(np.array([2.0, 0.4]), 0.34)
    assert world.circle_hits(np.array([2.0, 0.4]), 0.36)
    assert world.rectangle_in_goal(np.array([2.0, 1.0]), half, 0.0)
    assert not world.rectangle_in_goal(np.array([2.0, 1.0]), half, math.pi / 2)
