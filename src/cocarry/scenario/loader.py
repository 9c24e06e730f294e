"""Loading scenario files: TOML, validated, with errors naming the file, key and what is allowed."""

from __future__ import annotations

import math
import tomllib
from importlib import resources
from pathlib import Path

import numpy as np

from cocarry.errors import InvalidParameter, ScenarioError
from cocarry.scenario.scenario import Scenario
from cocarry.simulation.world.goal_region import GoalRegion
from cocarry.simulation.world.world_map import WorldMap

DEFAULT_SCENARIO = "two_doors"


def shipped_scenarios() -> list[str]:
    """Names of the scenarios shipped with the package."""
    folder = resources.files("cocarry.scenario") / "data"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def scenario_path(name_or_path: str | Path) -> Path:
    """Resolve a shipped scenario name or a file path."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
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
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read: {exc}") from None
    scenario = Scenario.from_dict(data, source=str(path))
    check_consistency(scenario, str(path))
    return scenario


def _fail(source: str, key: str, value: object, allowed: str) -> None:
    raise InvalidParameter(key, value, allowed, source)


def check_consistency(s: Scenario, source: str = "<scenario>") -> None:
    """Cross-component checks that single parameters cannot express."""
    c, h, r = s.control, s.human, s.roles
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
