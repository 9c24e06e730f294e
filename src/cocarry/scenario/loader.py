"""Loading scenario files: TOML, validated, with errors naming the file, key and what is allowed."""

from __future__ import annotations

import math
import tomllib
from importlib import resources
from pathlib import Path

import numpy as np

from cocarry.devices.scripted_operator import parse_condition
from cocarry.errors import InvalidParameter, ScenarioError
from cocarry.scenario.physical_limits import (
    PERSON_FRONTAL_M_S,
    PERSON_LATERAL_M_S,
    PERSON_YAW_RATE_RAD_S,
    ROBOT_FRONTAL_M_S,
    ROBOT_LATERAL_M_S,
    ROBOT_YAW_RATE_RAD_S,
)
from cocarry.scenario.reachability import goal_reachable
from cocarry.scenario.scenario import Scenario
from cocarry.world.goal_region import GoalRegion
from cocarry.world.world_map import WorldMap

DEFAULT_SCENARIO = "two_doors"


def shipped_scenarios() -> list[str]:
    """Names of the scenarios shipped with the package."""
    folder = resources.files("cocarry.scenario") / "data"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def scenario_path(name_or_path: str | Path) -> Path:
    """Resolve a shipped scenario name or a file path."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
        if path.is_dir():
            raise ScenarioError(f"{path}: a folder, not a scenario file (a TOML file or a name)")
        if not path.is_file():
            raise ScenarioError(f"{path}: no such scenario file")
        return path
    folder = resources.files("cocarry.scenario") / "data"
    candidate = Path(str(folder / f"{name_or_path}.toml"))
    if not candidate.is_file():
        raise ScenarioError(
            f"unknown scenario {name_or_path!r}: shipped ones are {', '.join(shipped_scenarios())}"
        )
    return candidate


def load_scenario(name_or_path: str | Path = DEFAULT_SCENARIO) -> Scenario:
    """Read and validate a scenario.

    Raises:
        ScenarioError: The file is missing, not TOML, or inconsistent.
        InvalidParameter: A key is unknown, of the wrong type or out of range.
    """
    path = scenario_path(name_or_path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(
            f"{path}: not a text file (byte {exc.start} is not UTF-8): a scenario is TOML text"
        ) from None
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    _check_required(data, str(path))
    scenario = Scenario.from_dict(data, source=str(path))
    check_consistency(scenario, str(path))
    return scenario


def _fail(source: str, key: str, value: object, allowed: str) -> None:
    raise InvalidParameter(key, value, allowed, source)


def _check_required(data: object, source: str) -> None:
    """Keys that have no sensible default and must be written out."""
    roles = data.get("roles") if isinstance(data, dict) else None
    steps = roles.get("operator") if isinstance(roles, dict) else None
    if isinstance(steps, list):
        for i, step in enumerate(steps):
            if isinstance(step, dict) and "until" not in step:
                _fail(
                    source,
                    f"roles.operator[{i}].until",
                    None,
                    "a condition that ends the step, e.g. 'elapsed >= 1.0' (there is no default)",
                )


def _check_speeds(s: Scenario, source: str) -> None:
    """Speeds no person (intention) or robot (sequence, leader) can have are rejected."""
    limits = (PERSON_FRONTAL_M_S, PERSON_LATERAL_M_S, PERSON_YAW_RATE_RAD_S)
    names = ("frontal [m/s]", "lateral [m/s]", "angular [rad/s]")
    for i, segment in enumerate(s.intention):
        for value, limit, name in zip(segment.velocity, limits, names, strict=True):
            if abs(value) > limit:
                _fail(
                    source,
                    f"intention[{i}].velocity",
                    list(segment.velocity),
                    f"a person's speeds: |{name}| <= {limit} (a fast walk, not a run)",
                )
    if s.walking.enabled:
        w = s.walking.pattern_generator
        robot = (
            max(w.max_forward_velocity_m_s, w.max_backward_velocity_m_s),
            w.max_lateral_velocity_m_s,
            w.max_angular_velocity_rad_s,
        )
        what = "the walking generator's limits (walking.pattern_generator)"
    else:
        robot = (ROBOT_FRONTAL_M_S, ROBOT_LATERAL_M_S, ROBOT_YAW_RATE_RAD_S)
        what = "a carried robot's limits"
    for i, step in enumerate(s.roles.sequence):
        for value, limit, name in zip(step.template, robot, names, strict=True):
            if abs(value) > limit + 1e-9:
                _fail(
                    source,
                    f"roles.sequence[{i}].template",
                    list(step.template),
                    f"|{name}| <= {limit:g}, {what}",
                )


def _check_conditions(s: Scenario, source: str) -> None:
    """An operator step whose condition can never hold would never end."""
    for i, step in enumerate(s.roles.operator):
        for name, compare, value in parse_condition(step.until):
            never = name in ("t", "elapsed") and (
                (compare(value + 1.0, value) and value >= s.duration_s)
                or (compare(value - 1.0, value) and value < 0.0)
            )
            if never:
                _fail(
                    source,
                    f"roles.operator[{i}].until",
                    step.until,
                    f"a condition that can hold within duration_s = {s.duration_s} s",
                )


def check_consistency(s: Scenario, source: str = "<scenario>") -> None:
    """Cross-component checks that single parameters cannot express."""
    c, h, r = s.control, s.human, s.roles
    if s.duration_s <= c.startup_s:
        _fail(
            source,
            "duration_s",
            s.duration_s,
            f"> control.startup_s = {c.startup_s} (the run must outlast the start-up)",
        )
    _check_speeds(s, source)
    _check_conditions(s, source)
    for i, fault in enumerate(s.faults):
        if fault.start_s >= s.duration_s:
            _fail(source, f"faults[{i}].start_s", fault.start_s, f"< duration_s = {s.duration_s}")
    if s.has_partner:
        if h.grasp_time_s < c.mass_estimation_s:
            _fail(
                source,
                "human.grasp_time_s",
                h.grasp_time_s,
                f">= control.mass_estimation_s = {c.mass_estimation_s}"
                " (the robot weighs the table alone)",
            )
        if h.grasp_time_s + h.grasp_ramp_s > c.startup_s + 1e-9:
            _fail(
                source,
                "human.grasp_time_s",
                h.grasp_time_s,
                f"with grasp_ramp_s, at most control.startup_s = {c.startup_s}",
            )
        if not s.intention:
            _fail(source, "intention", [], "at least one segment when there is a partner")
        first = s.intention[0]
        if first.label != "stop" or any(first.velocity) or first.duration_s < c.startup_s:
            _fail(
                source,
                "intention[0]",
                first.to_dict(),
                f"a stop segment at rest lasting >= control.startup_s = {c.startup_s}",
            )
    if r.initial == "standalone" and not r.sequence:
        _fail(source, "roles.sequence", [], "at least one step when roles.initial = 'standalone'")
    if r.device == "timeline" and not r.timeline:
        _fail(source, "roles.timeline", [], "at least one event when roles.device = 'timeline'")
    if r.device == "operator" and not r.operator:
        _fail(source, "roles.operator", [], "at least one step when roles.device = 'operator'")
    if r.device == "planner" and s.goal is None:
        _fail(source, "goal", None, "a goal region when roles.device = 'planner' (it leads there)")
    if r.initial == "leader" and r.device == "none":
        _fail(source, "roles.device", "none", "a leader device when roles.initial = 'leader'")
    for i, door in enumerate(s.doors):
        if door.width <= s.table.width_m:
            _fail(
                source,
                f"doors[{i}].width",
                door.width,
                f"> table.width_m = {s.table.width_m}: the table could never pass",
            )
    if s.walls or s.goal is not None:
        world = WorldMap(s.walls, s.doors, s.goal or GoalRegion())
        x, y, yaw = s.robot.initial_pose
        u = np.array([math.cos(yaw), math.sin(yaw)])
        origin = np.array([x, y])
        half = np.array([0.5 * s.table.length_m, 0.5 * s.table.width_m])
        if world.rectangle_hits(origin + half[0] * u, half, yaw):
            _fail(
                source,
                "robot.initial_pose",
                list(s.robot.initial_pose),
                "a start where the table does not overlap a wall",
            )
        body = origin - s.robot.footprint_offset_m * u
        if world.circle_hits(body, s.robot.footprint_radius_m):
            _fail(
                source,
                "robot.initial_pose",
                list(s.robot.initial_pose),
                "a start where the robot does not overlap a wall",
            )
        if s.has_partner:
            partner = origin + (s.table.length_m + h.footprint_offset_m) * u
            if world.circle_hits(partner, h.footprint_radius_m):
                _fail(
                    source,
                    "robot.initial_pose",
                    list(s.robot.initial_pose),
                    "a start where the partner does not overlap a wall",
                )
        if s.goal is not None:
            lo, hi = np.array(s.goal.min_corner), np.array(s.goal.max_corner)
            if np.any(hi - lo < 2 * half.min()):
                _fail(source, "goal", s.goal.to_dict(), "a region large enough to hold the table")
            centre, extent = (lo + hi) / 2, (hi - lo) / 2
            if world.rectangle_hits((float(centre[0]), float(centre[1])), tuple(extent), 0.0):
                _fail(source, "goal", s.goal.to_dict(), "a region that no wall crosses")
            table_start = (float(origin[0] + half[0] * u[0]), float(origin[1] + half[0] * u[1]))
            if s.walls and not goal_reachable(
                world, table_start, s.goal.min_corner, s.goal.max_corner, float(half[1])
            ):
                _fail(
                    source,
                    "goal",
                    s.goal.to_dict(),
                    "a region the table can reach from its start (not walled off, not past a "
                    "door narrower than the table)",
                )
