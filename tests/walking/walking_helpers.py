"""Shared helpers of the walking tests: support polygons and runs of the generator."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cocarry.walking import WalkingParameters, WalkingPatternGenerator, WalkingState


def foot_corners(pose: np.ndarray, half_length: float, half_width: float) -> np.ndarray:
    """(4, 2) corners of a foot rectangle at pose (x, y, z, yaw)."""
    c, s = math.cos(pose[3]), math.sin(pose[3])
    local = np.array(
        [
            [half_length, half_width],
            [-half_length, half_width],
            [-half_length, -half_width],
            [half_length, -half_width],
        ]
    )
    return local @ np.array([[c, s], [-s, c]]) + pose[:2]


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise hull (monotone chain)."""
    pts = sorted({(float(x), float(y)) for x, y in points})
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b):  # type: ignore[no-untyped-def]
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def signed_distance_inside(point: np.ndarray, hull: np.ndarray) -> float:
    """Smallest distance from ``point`` to the hull's edges, negative if outside."""
    best = math.inf
    for i in range(len(hull)):
        a, b = hull[i], hull[(i + 1) % len(hull)]
        edge = b - a
        normal = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)  # inward for CCW
        best = min(best, float(normal @ (point - a)))
    return best


def support_hull(state: WalkingState, params: WalkingParameters, margin: bool = True) -> np.ndarray:
    """Hull of the feet on the ground, each shrunk by the ZMP margins if ``margin``."""
    hl = params.foot_length_m / 2 - (params.zmp_margin_x_m if margin else 0.0)
    hw = params.foot_width_m / 2 - (params.zmp_margin_y_m if margin else 0.0)
    corners = [
        foot_corners(pose, hl, hw)
        for pose in (state.left_foot_pose, state.right_foot_pose)
        if pose[2] <= 1e-12
    ]
    return convex_hull(np.vstack(corners))


@dataclass
class Run:
    """A recorded run of the generator."""

    generator: WalkingPatternGenerator
    states: list[WalkingState] = field(default_factory=list)
    references: list[tuple[float, float, float]] = field(default_factory=list)


def run(
    references: list[tuple[float, float, float]],
    params: WalkingParameters | None = None,
    generator: WalkingPatternGenerator | None = None,
) -> Run:
    """Step the generator once per reference (one per control tick)."""
    gen = generator or WalkingPatternGenerator(params or WalkingParameters())
    out = Run(gen)
    for ref in references:
        out.states.append(gen.step(ref))
        out.references.append(ref)
    return out


def random_references(
    rng: np.random.Generator, duration_s: float, dt: float = 0.005
) -> list[tuple[float, float, float]]:
    """Piecewise-constant references: random holds, values within and beyond the limits,
    stops, and short bursts (a fast start with a turn, stopped during the start-up)."""
    refs: list[tuple[float, float, float]] = []
    while len(refs) * dt < duration_s:
        hold = rng.uniform(0.3, 3.0)
        kind = rng.integers(0, 6)
        if kind == 5:
            burst = (
                float(rng.uniform(0.3, 0.6)),
                float(rng.uniform(-0.25, 0.25)),
                float(rng.uniform(-0.6, 0.6)),
            )
            refs.extend([burst] * round(rng.uniform(0.05, 0.6) / dt))
            ref = (0.0, 0.0, 0.0)
        elif kind == 0:
            ref = (0.0, 0.0, 0.0)
        elif kind == 1:
            ref = (float(rng.uniform(-0.6, 0.7)), 0.0, 0.0)
        elif kind == 2:
            ref = (0.0, float(rng.uniform(-0.3, 0.3)), 0.0)
        elif kind == 3:
            ref = (0.0, 0.0, float(rng.uniform(-0.7, 0.7)))
        else:
            ref = (
                float(rng.uniform(-0.4, 0.6)),
                float(rng.uniform(-0.25, 0.25)),
                float(rng.uniform(-0.6, 0.6)),
            )
        refs.extend([ref] * round(hold / dt))
    return refs[: round(duration_s / dt)]
