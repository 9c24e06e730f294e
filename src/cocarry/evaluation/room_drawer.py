"""Drawing the room around a drawn motion: open floor, a corridor, or two doors at an angle.

Every room is built around the partner's intended motion (the poses of X it implies), and
checked: along that motion, the table, the robot's and the partner's footprints stay at least
``room.clearance_m`` from every wall. The goal is the intended final table's extent grown by
``room.goal_margin_m``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.evaluation.intention_drawer import DECIMALS, ScriptBuilder, uniform
from cocarry.evaluation.population import IntentionRanges, RoomRanges
from cocarry.simulation.human.intention_script import IntentionScript
from cocarry.simulation.human.intention_segment import IntentionSegment
from cocarry.simulation.world.door import Door
from cocarry.simulation.world.goal_region import GoalRegion
from cocarry.simulation.world.wall import Wall
from cocarry.simulation.world.world_map import WorldMap

Array = NDArray[np.float64]
ROOM_KINDS = ("open", "corridor", "two_doors")
WALL_THICKNESS_M = 0.1
#: Poses of the intended motion are checked this often [s].
CHECK_PERIOD_S = 0.05


def _r(value: float) -> float:
    return round(float(value), DECIMALS)


def _point(p: Array) -> tuple[float, float]:
    return (_r(p[0]), _r(p[1]))


@dataclass(frozen=True)
class Footprint:
    """Sizes of what moves with X: the table ahead of it, the robot behind, the partner beyond.

    All in [m]."""

    table_length: float
    table_width: float
    robot_radius: float
    robot_offset: float
    partner_radius: float
    partner_offset: float

    @property
    def partner_reach(self) -> float:
        """From X to the far side of the partner's body, along the table."""
        return self.table_length + self.partner_offset + self.partner_radius

    @property
    def robot_reach(self) -> float:
        """From X back to the far side of the robot's body."""
        return self.robot_offset + self.robot_radius


@dataclass(frozen=True)
class Room:
    """Walls, doors and goal of a drawn room, and the numbers drawn for it."""

    kind: str
    walls: tuple[Wall, ...]
    doors: tuple[Door, ...]
    goal: GoalRegion
    parameters: dict[str, float]


def intended_poses(segments: tuple[IntentionSegment, ...], period_s: float) -> tuple[Array, Array]:
    """Times [s] and poses (x, y, yaw) of X along the script from the origin, every
    ``CHECK_PERIOD_S`` and at the end."""
    script = IntentionScript(segments, np.zeros(4), period_s)
    step = max(1, round(CHECK_PERIOD_S / period_s))
    times = np.append(script.times[::step], script.times[-1])
    poses = np.vstack([script.poses[::step], script.poses[-1]])
    return times, poses[:, [0, 1, 3]]


def _bodies(pose: Array, f: Footprint) -> tuple[Array, Array, Array, Array]:
    """Table centre, its half extents, robot body centre, partner body centre."""
    u = np.array([math.cos(pose[2]), math.sin(pose[2])])
    x = pose[:2]
    half = np.array([0.5 * f.table_length, 0.5 * f.table_width])
    return (
        x + half[0] * u,
        half,
        x - f.robot_offset * u,
        x + (f.table_length + f.partner_offset) * u,
    )


def clear_of_walls(poses: Array, f: Footprint, walls: tuple[Wall, ...], clearance: float) -> bool:
    """Whether table and bodies stay ``clearance`` [m] from every wall along ``poses``."""
    if not walls:
        return True
    world = WorldMap(walls, (), GoalRegion())
    grow = np.array([clearance, clearance])
    for pose in poses:
        table, half, robot, partner = _bodies(pose, f)
        if (
            world.rectangle_hits(table, half + grow, float(pose[2]))
            or world.circle_hits(robot, f.robot_radius + clearance)
            or world.circle_hits(partner, f.partner_radius + clearance)
        ):
            return False
    return True


def goal_around(pose: Array, f: Footprint, margin: float) -> GoalRegion:
    """The final table's axis-aligned extent, grown by ``margin`` [m]."""
    table, half, _, _ = _bodies(pose, f)
    c, s = abs(math.cos(pose[2])), abs(math.sin(pose[2]))
    extent = np.array([c * half[0] + s * half[1], s * half[0] + c * half[1]]) + margin
    lo, hi = table - extent, table + extent
    return GoalRegion(min_corner=_point(lo), max_corner=_point(hi))


def open_room(poses: Array, f: Footprint, ranges: RoomRanges) -> Room:
    return Room("open", (), (), goal_around(poses[-1], f, ranges.goal_margin_m), {})


def corridor_room(poses: Array, f: Footprint, ranges: RoomRanges, rng: np.random.Generator) -> Room:
    """A straight corridor along x holding the whole intended motion, free space each side."""
    points = []
    corners = np.array([(1, 1), (1, -1), (-1, 1), (-1, -1)], dtype=float)
    axes = np.array([(0.0, 1.0), (0.0, -1.0), (1.0, 0.0), (-1.0, 0.0)])
    for pose in poses:
        table, half, robot, partner = _bodies(pose, f)
        c, s = math.cos(pose[2]), math.sin(pose[2])
        local = corners * half
        points.extend(table + local @ np.array([[c, s], [-s, c]]))
        points.extend(robot + f.robot_radius * axes)
        points.extend(partner + f.partner_radius * axes)
    cloud = np.array(points)
    left, right = (
        uniform(rng, ranges.corridor_clearance_m),
        uniform(rng, ranges.corridor_clearance_m),
    )
    y_hi = _r(cloud[:, 1].max() + left + 0.5 * WALL_THICKNESS_M)
    y_lo = _r(cloud[:, 1].min() - right - 0.5 * WALL_THICKNESS_M)
    x_lo, x_hi = _r(cloud[:, 0].min() - 1.0), _r(cloud[:, 0].max() + 1.0)
    walls = (
        Wall(start=(x_lo, y_hi), end=(x_hi, y_hi), thickness=WALL_THICKNESS_M),
        Wall(start=(x_lo, y_lo), end=(x_hi, y_lo), thickness=WALL_THICKNESS_M),
    )
    return Room(
        "corridor",
        walls,
        (),
        goal_around(poses[-1], f, ranges.goal_margin_m),
        {"room.corridor_width_m": y_hi - y_lo - WALL_THICKNESS_M},
    )


def _door_walls(
    centre: Array, wall_angle: float, width: float, sides: tuple[float, float]
) -> tuple[Wall, Wall]:
    """The two pieces of wall either side of a door's opening."""
    n = np.array([math.cos(wall_angle), math.sin(wall_angle)])
    a0, a1 = centre + 0.5 * width * n, centre + (0.5 * width + sides[0]) * n
    b0, b1 = centre - 0.5 * width * n, centre - (0.5 * width + sides[1]) * n
    return (
        Wall(start=_point(a0), end=_point(a1), thickness=WALL_THICKNESS_M),
        Wall(start=_point(b0), end=_point(b1), thickness=WALL_THICKNESS_M),
    )


def two_door_script(
    intention: IntentionRanges,
    ranges: RoomRanges,
    f: Footprint,
    rng: np.random.Generator,
) -> tuple[ScriptBuilder, dict[str, float]]:
    """The partner leads straight through door 1, curves by the doors' angle once the robot is
    through, and walks straight through door 2 (no leader phase: the robot follows throughout).
    """
    b = ScriptBuilder(intention, rng)
    b.stop(intention.start_stop_s)
    ramp = uniform(rng, intention.ramp_s)
    gap1, gap2 = uniform(rng, ranges.door_gap_m), uniform(rng, ranges.door_gap_m)
    clear1, clear2 = uniform(rng, ranges.door_clear_m), uniform(rng, ranges.door_clear_m)
    v1, v2 = uniform(rng, ranges.door_walk_speed_m_s), uniform(rng, ranges.door_walk_speed_m_s)
    door1 = f.partner_reach + gap1 + 0.5 * WALL_THICKNESS_M
    distance1 = door1 + 0.5 * WALL_THICKNESS_M + clear1 + f.robot_reach
    b.add("walk", (v1, 0.0, 0.0), distance1 / v1 + 0.5 * ramp, ramp)
    radius = uniform(rng, ranges.door_curve_radius_m)
    angle = math.radians(uniform(rng, ranges.door_angle_deg))
    speed = uniform(rng, ranges.door_walk_speed_m_s)
    rate = min(speed / radius, intention.turn_rate_rad_s[1])
    sign = 1.0 if rng.random() < 0.5 else -1.0
    b.add("curve", (rate * radius, 0.0, sign * rate), angle / rate, ramp)
    t_line = b.time_s + ramp
    distance2 = f.partner_reach + gap2 + WALL_THICKNESS_M + clear2 + f.robot_reach
    b.add("walk", (v2, 0.0, 0.0), ramp + distance2 / v2, ramp)
    b.add("stop", (0.0, 0.0, 0.0), intention.final_stop_s, ramp)
    return b, {
        "t_line": t_line,
        "door1_x": door1,
        "door2_distance": f.partner_reach + gap2 + 0.5 * WALL_THICKNESS_M,
        "room.curve_radius_m": radius,
        "room.door_gap_m": gap1,
    }


def two_door_room(
    poses: Array,
    times: Array,
    f: Footprint,
    ranges: RoomRanges,
    layout: dict[str, float],
    rng: np.random.Generator,
) -> Room:
    """Door 1 across the start heading, door 2 across the heading after the curve."""
    w1 = f.table_width + uniform(rng, ranges.door_extra_width_m)
    w2 = f.table_width + uniform(rng, ranges.door_extra_width_m)
    sides = [uniform(rng, ranges.wall_side_m) for _ in range(4)]
    c1 = np.array([_r(layout["door1_x"]), 0.0])
    k = int(np.searchsorted(times, layout["t_line"]))
    line = poses[min(k, len(poses) - 1)]
    u = np.array([math.cos(line[2]), math.sin(line[2])])
    c2 = np.array(_point(line[:2] + layout["door2_distance"] * u))
    wall2 = _r(float(line[2]) + 0.5 * math.pi)
    walls = (
        *_door_walls(c1, 0.5 * math.pi, w1, (sides[0], sides[1])),
        *_door_walls(c2, wall2, w2, (sides[2], sides[3])),
    )
    doors = (
        Door(name="door 1", center=_point(c1), width=_r(w1), wall_angle_deg=90.0),
        Door(
            name="door 2", center=_point(c2), width=_r(w2), wall_angle_deg=_r(math.degrees(wall2))
        ),
    )
    return Room(
        "two_doors",
        walls,
        doors,
        goal_around(poses[-1], f, ranges.goal_margin_m),
        {
            "room.door1_width_m": w1,
            "room.door2_width_m": w2,
            "room.door_angle_deg": abs(math.degrees(float(line[2]))),
            "room.curve_radius_m": layout["room.curve_radius_m"],
            "room.door_gap_m": layout["room.door_gap_m"],
            "room.door_offset_m": 0.5 * (sides[0] - sides[1]),
        },
    )
