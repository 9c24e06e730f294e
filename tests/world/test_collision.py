"""Wall overlap tests against a brute-force point sampling."""

import math

import numpy as np

from cocarry.world import BoxSet, Door, GoalRegion, Wall, WorldMap

WALLS = [((0.0, 0.0), (1.0, 0.05), 0.3), ((2.0, 1.0), (0.05, 1.5), 0.0)]


def _points(rng, center, half, angle, n=3000, grow=1.0):
    local = rng.uniform(-1, 1, (n, 2)) * np.asarray(half) * grow
    c, s = math.cos(angle), math.sin(angle)
    return np.asarray(center) + local @ np.array([[c, s], [-s, c]])


def _inside(points, center, half, angle, grow=1.0):
    c, s = math.cos(angle), math.sin(angle)
    d = points - np.asarray(center)
    u = d @ np.array([c, s])
    v = d @ np.array([-s, c])
    return (np.abs(u) <= half[0] * grow) & (np.abs(v) <= half[1] * grow)


def _sampled_overlap(rng, a, b, grow=1.0):
    (ca, ha, aa), (cb, hb, ab) = a, b
    return bool(
        _inside(_points(rng, ca, ha, aa, grow=grow), cb, hb, ab, grow).any()
        or _inside(_points(rng, cb, hb, ab, grow=grow), ca, ha, aa, grow).any()
    )


def test_rectangles_and_circles_agree_with_sampling():
    rng = np.random.default_rng(0)
    walls = BoxSet(
        np.array([w[0] for w in WALLS]),
        np.array([w[1] for w in WALLS]),
        np.array([w[2] for w in WALLS]),
    )
    checked = 0
    for _ in range(300):
        center = rng.uniform(-2, 4, 2)
        half = rng.uniform(0.1, 0.8, 2)
        angle = rng.uniform(-math.pi, math.pi)
        hits = walls.overlaps_rectangle(center, half, angle)
        for i, wall in enumerate(WALLS):
            shape = (center, half, angle)
            if _sampled_overlap(rng, shape, wall):
                assert hits[i]  # sampling found an overlap: the exact test must too
            if hits[i]:
                assert _sampled_overlap(rng, shape, wall, grow=1.05)
                checked += 1
        radius = rng.uniform(0.05, 0.5)
        chits = walls.overlaps_circle(center, radius)
        for i, (wc, wh, wa) in enumerate(WALLS):
            disc = _points(rng, center, (radius, radius), 0.0, n=4000)
            disc = disc[np.linalg.norm(disc - center, axis=1) <= radius]
            if _inside(disc, wc, wh, wa).any():
                assert chits[i]
            if chits[i]:
                assert _inside(disc, wc, wh, wa, grow=1.0 + 0.05 / min(wh)).any() or radius < 0.06
    assert checked > 20


def test_separated_shapes_do_not_hit_and_the_goal_needs_the_whole_table():
    world = WorldMap(
        [Wall(start=(0.0, 0.0), end=(4.0, 0.0))], [Door()], GoalRegion((1.0, 0.5), (3.0, 2.0))
    )
    half = np.array([0.6, 0.3])
    assert not world.rectangle_hits(np.array([2.0, 0.36]), half, 0.0)
    assert world.rectangle_hits(np.array([2.0, 0.34]), half, 0.0)
    assert world.rectangle_hits((2.0, 0.5), half, math.pi / 2)
    assert not world.circle_hits(np.array([2.0, 0.4]), 0.34)
    assert world.circle_hits(np.array([2.0, 0.4]), 0.36)
    assert world.rectangle_in_goal(np.array([2.0, 1.0]), half, 0.0)
    assert not world.rectangle_in_goal(np.array([2.0, 1.0]), half, math.pi / 2)
