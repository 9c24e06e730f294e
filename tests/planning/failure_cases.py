"""The paper follower's measured failure cases (issue 10), each as a small scenario.

Each scenario's goal is the table's intended final placement with 0.4 m of slack on every
side, computed from the partner's script, as in the shipped scenarios.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from cocarry.scenario.builders import build_intention
from cocarry.scenario.scenario import Scenario
from cocarry.world.goal_region import GoalRegion


def _segments(*rows: tuple) -> list[dict]:
    out = []
    for row in rows:
        label, duration, velocity = row[:3]
        seg = {"label": label, "duration_s": duration, "velocity": velocity}
        if len(row) > 3:
            seg["ramp_s"] = row[3]
        out.append(seg)
    return out


def _scenario(name: str, description: str, segments: list[dict], **human: float) -> Scenario:
    duration = sum(s["duration_s"] for s in segments) + 6.0
    scenario = Scenario.from_dict(
        {
            "name": name,
            "description": description,
            "duration_s": duration,
            "seed": 3,
            "intention": segments,
            "human": human,
        }
    )
    intention = build_intention(scenario)
    x, y, _, yaw = intention.poses[-1]
    half_l, half_w = 0.5 * scenario.table.length_m, 0.5 * scenario.table.width_m
    cx, cy = x + half_l * math.cos(yaw), y + half_l * math.sin(yaw)
    ex = half_l * abs(math.cos(yaw)) + half_w * abs(math.sin(yaw)) + 0.4
    ey = half_l * abs(math.sin(yaw)) + half_w * abs(math.cos(yaw)) + 0.4
    goal = GoalRegion(min_corner=(cx - ex, cy - ey), max_corner=(cx + ex, cy + ey))
    return dataclasses.replace(scenario, goal=goal)


def short_stop_and_go() -> Scenario:
    walks = [("walk", 1.2, (0.3, 0.0, 0.0), 0.5), ("stop", 1.0, (0.0, 0.0, 0.0), 0.5)] * 5
    return _scenario(
        "short_stop_and_go",
        "1.2 s walks at 0.3 m/s cut by 1 s stops",
        _segments(("stop", 3.0, (0.0, 0.0, 0.0)), *walks, ("stop", 3.0, (0.0, 0.0, 0.0))),
    )


def slow_hesitant() -> Scenario:
    return _scenario(
        "slow_hesitant",
        "a slow, hesitant partner: 0.1 m/s with a slower moment",
        _segments(
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("walk", 4.0, (0.1, 0.0, 0.0)),
            ("walk", 1.5, (0.06, 0.0, 0.0)),
            ("walk", 4.0, (0.1, 0.0, 0.0)),
            ("stop", 4.0, (0.0, 0.0, 0.0)),
        ),
    )


def slow_side_step() -> Scenario:
    return _scenario(
        "slow_side_step",
        "a 0.1 m/s side step",
        _segments(
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("side", 6.0, (0.0, 0.1, 0.0)),
            ("stop", 4.0, (0.0, 0.0, 0.0)),
        ),
    )


def wide_curve() -> Scenario:
    return _scenario(
        "wide_curve",
        "a wide curve: 0.3 m/s turning at 0.1 rad/s",
        _segments(
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("walk", 2.0, (0.3, 0.0, 0.0)),
            ("walk_turn", 8.0, (0.3, 0.0, 0.1)),
            ("walk", 2.0, (0.3, 0.0, 0.0)),
            ("stop", 4.0, (0.0, 0.0, 0.0)),
        ),
    )


def curve_then_straight() -> Scenario:
    return _scenario(
        "curve_then_straight",
        "a 45 degree curve, then a long straight walk (the heading must be caught up)",
        _segments(
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("walk", 2.0, (0.3, 0.0, 0.0)),
            ("walk_turn", 4.0, (0.3, 0.0, 0.2)),
            ("walk", 8.0, (0.3, 0.0, 0.0)),
            ("stop", 3.0, (0.0, 0.0, 0.0)),
        ),
    )


def long_side_and_turn() -> Scenario:
    return _scenario(
        "long_side_and_turn",
        "a long side step, a stop, a long turn, then a stop",
        _segments(
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("side", 7.0, (0.0, 0.2, 0.0)),
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("turn", 6.0, (0.0, 0.0, 0.3)),
            ("stop", 5.0, (0.0, 0.0, 0.0)),
        ),
    )


def diagonal() -> Scenario:
    return _scenario(
        "diagonal",
        "walking and side-stepping at once (no primitive of the paper)",
        _segments(
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("walk", 6.0, (0.25, 0.15, 0.0)),
            ("stop", 4.0, (0.0, 0.0, 0.0)),
        ),
    )


def slow_noisy_stop() -> Scenario:
    return _scenario(
        "slow_noisy_stop",
        "a slow, noisy partner who then stops",
        _segments(
            ("stop", 3.0, (0.0, 0.0, 0.0)),
            ("walk", 6.0, (0.15, 0.0, 0.0)),
            ("stop", 8.0, (0.0, 0.0, 0.0)),
        ),
        force_noise_std_n=4.0,
    )


FAILURE_CASES = {
    f.__name__: f
    for f in (
        short_stop_and_go,
        slow_hesitant,
        slow_side_step,
        wide_curve,
        curve_then_straight,
        long_side_and_turn,
        diagonal,
        slow_noisy_stop,
    )
}


def final_intended_pose(scenario: Scenario) -> np.ndarray:
    return np.array(build_intention(scenario).poses[-1])
