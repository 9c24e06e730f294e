"""Planning the dyad's path through a room with OMPL, for the whole footprint.

The state is the pose of X in SE(2); the paths are Reeds-Shepp curves (straight stretches and
arcs of one radius, forwards or backwards), because those are exactly what the leader's
primitives do with the joystick's constant amplitudes: Walk is a straight stretch, Walk/Turn
an arc of radius walk_speed / turn_rate, and the sign of V picks forwards or backwards. The
planner is OMPL's RRT-Connect, seeded, in a bounded time; its path is shortened by OMPL's
simplifier. Validity: the footprint (table, robot, partner, grown by a margin) overlaps no
wall (shapely).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from cocarry.errors import CocarryError
from cocarry.motion_planning.dyad_footprint import DyadFootprint
from cocarry.motion_planning.dyad_path import DyadPath
from cocarry.motion_planning.room_geometry import RoomGeometry
from cocarry.parameters import Parameters, param

log = logging.getLogger(__name__)
ou.setLogLevel(ou.LogLevel.LOG_WARN)


class NoPathFound(CocarryError):
    """The planner found no collision-free path for the dyad to the goal in its time budget."""


@dataclass(frozen=True)
class MotionPlannerParameters(Parameters):
    """OMPL set-up of the autonomous leader."""

    iterations: int = param(
        30_000,
        "-",
        "RRT-Connect iterations (the budget that keeps a plan deterministic)",
        ge=1,
        le=10_000_000,
    )
    time_budget_s: float = param(
        60.0,
        "s",
        "wall-clock safety limit; hit before the iterations, the plan may depend on the machine",
        gt=0.0,
        le=600.0,
    )
    simplify: bool = param(True, "-", "shorten the path with OMPL's vertex reduction")
    simplify_rounds: int = param(
        5, "-", "rounds of OMPL's reduceVertices (each as many tries as the path has states)", ge=1
    )
    sample_spacing_m: float = param(
        0.05, "m", "spacing of the path's samples (and of OMPL's validity checks)", gt=0.0, le=0.5
    )
    goal_margin_m: float = param(
        0.1, "m", "distance the table keeps inside the goal box's edges", ge=0.0, le=2.0
    )
    goal_grid_m: float = param(0.25, "m", "spacing of the candidate goal poses", gt=0.01, le=5.0)
    goal_candidates: int = param(24, "-", "goal poses handed to the planner", ge=1, le=1000)
    seed: int = param(1, "-", "seed of OMPL's random generator", ge=1, le=2**31 - 1)


class DyadPathPlanner:
    """Plans X's path from a pose to the goal box for the whole dyad.

    Args:
        params: Time budget, sampling, seed.
        footprint: The dyad's outline and the walls.
        room: Goal box and planning bounds.
        turning_radius_m: Radius of the leader's Walk/Turn arcs [m].
    """

    def __init__(
        self,
        params: MotionPlannerParameters,
        footprint: DyadFootprint,
        room: RoomGeometry,
        turning_radius_m: float,
    ) -> None:
        if not turning_radius_m > 0.0:
            raise CocarryError(f"turning radius {turning_radius_m} m: must be > 0")
        self.params = params
        self.footprint = footprint
        self.room = room
        self.turning_radius_m = turning_radius_m
        self.planner_name = "RRTConnect"
        #: Wall-clock seconds of every plan so far (a benchmark reads them).
        self.plan_times_s: list[float] = []
        #: CPU seconds of every plan (robust to a busy machine).
        self.plan_cpu_times_s: list[float] = []
        self._goal_poses = self._candidate_goals()

    def _table_in_goal(self, x: float, y: float, yaw: float, margin_m: float | None = None) -> bool:
        length = self.footprint.params.table_length_m
        half_width = 0.5 * self.footprint.params.table_width_m
        c, s = math.cos(yaw), math.sin(yaw)
        m = self.params.goal_margin_m if margin_m is None else margin_m
        for along in (0.0, length):
            for across in (-half_width, half_width):
                px, py = x + c * along - s * across, y + s * along + c * across
                if not (
                    self.room.goal_min[0] + m <= px <= self.room.goal_max[0] - m
                    and self.room.goal_min[1] + m <= py <= self.room.goal_max[1] - m
                ):
                    return False
        return True

    def table_in_goal(self, x: float, y: float, yaw: float, margin_m: float = 0.0) -> bool:
        """Whether the whole table, with X at this pose, lies ``margin_m`` inside the goal box."""
        return self._table_in_goal(x, y, yaw, margin_m)

    def _candidate_goals(self) -> list[tuple[float, float, float]]:
        """Collision-free poses of X with the table in the goal, nearest the goal's centre."""
        lo, hi = self.room.goal_min, self.room.goal_max
        step = self.params.goal_grid_m
        centre = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]))
        half = 0.5 * self.footprint.params.table_length_m
        found = []
        for k in range(8):
            yaw = math.pi * (k - 4) / 4.0  # in [-pi, pi), OMPL's SO(2) bounds
            c, s = math.cos(yaw), math.sin(yaw)
            for gx in np.arange(lo[0], hi[0] + 1e-9, step):
                for gy in np.arange(lo[1], hi[1] + 1e-9, step):
                    # (gx, gy) is the table's centre; X is half a length behind it.
                    x, y = float(gx) - half * c, float(gy) - half * s
                    if self._table_in_goal(x, y, yaw) and not self.footprint.collides(x, y, yaw):
                        found.append((math.hypot(gx - centre[0], gy - centre[1]), k, x, y, yaw))
        found.sort()
        return [(x, y, yaw) for _, _, x, y, yaw in found]

    def plan(self, start: tuple[float, float, float]) -> DyadPath:
        """A path of X from ``start`` (x, y, yaw) to a pose with the table in the goal.

        Raises:
            NoPathFound: The start collides, no goal pose is free, or no path was found in
                the time budget.
        """
        p = self.params
        sx, sy, syaw = (float(v) for v in start)
        syaw = math.atan2(math.sin(syaw), math.cos(syaw))
        if not self._goal_poses:
            raise NoPathFound(
                f"no collision-free pose puts the table inside the goal box {self.room.goal_min}"
                f" - {self.room.goal_max} (footprint margin {self.footprint.params.margin_m} m)"
            )
        if self.footprint.collides(sx, sy, syaw):
            raise NoPathFound(
                f"the dyad's footprint at the start ({sx:.2f}, {sy:.2f}, "
                f"{math.degrees(syaw):.0f} deg) overlaps a wall"
            )
        # Same seed, same path: OMPL draws from one global generator, seeded per plan.
        # OMPL complains that reseeding after the first draw is not deterministic; it is, for
        # every generator made after the call (a plan's are), which a test checks.
        ou.setLogLevel(ou.LogLevel.LOG_NONE)
        ou.RNG.setSeed(p.seed)
        ou.setLogLevel(ou.LogLevel.LOG_WARN)
        space = ob.ReedsSheppStateSpace(self.turning_radius_m)
        bounds = ob.RealVectorBounds(2)
        bounds.setLow(0, self.room.bounds_min[0])
        bounds.setLow(1, self.room.bounds_min[1])
        bounds.setHigh(0, self.room.bounds_max[0])
        bounds.setHigh(1, self.room.bounds_max[1])
        space.setBounds(bounds)
        setup = og.SimpleSetup(space)
        footprint = self.footprint

        def valid(state: ob.State) -> bool:
            return not footprint.collides(state.getX(), state.getY(), state.getYaw())

        setup.setStateValidityChecker(valid)
        extent = space.getMaximumExtent()
        space.setLongestValidSegmentFraction(min(1.0, p.sample_spacing_m / extent))
        start_state = space.allocState()
        start_state.setX(sx)
        start_state.setY(sy)
        start_state.setYaw(syaw)
        setup.setStartState(start_state)
        info = setup.getSpaceInformation()
        goals = ob.GoalStates(info)
        for gx, gy, gyaw in self._goal_poses[: p.goal_candidates]:
            g = space.allocState()
            g.setX(gx)
            g.setY(gy)
            g.setYaw(gyaw)
            goals.addState(g)
        setup.setGoal(goals)
        setup.setPlanner(og.RRTConnect(info))
        count = [0]

        def out_of_iterations() -> bool:
            count[0] += 1
            return count[0] > p.iterations

        # An iteration budget, not a time budget, so that the same seed gives the same path on
        # any machine; the wall-clock limit only guards against a pathological problem.
        ptc = ob.plannerOrTerminationCondition(
            ob.PlannerTerminationCondition(out_of_iterations),
            ob.timedPlannerTerminationCondition(p.time_budget_s),
        )
        began = time.perf_counter()
        began_cpu = time.process_time()
        status = setup.solve(ptc)
        solved = bool(status) and setup.haveExactSolutionPath()
        if not solved and count[0] <= p.iterations:
            log.warning(
                "the planner stopped at its wall-clock limit (%.1f s) after %d iterations",
                p.time_budget_s,
                count[0],
            )
        if solved and p.simplify:
            # A bounded number of vertex reductions (deterministic), not a time budget.
            path = setup.getSolutionPath()
            simplifier = og.PathSimplifier(info)
            for _ in range(p.simplify_rounds):
                if not simplifier.reduceVertices(path, 0, 0, 0.33):
                    break
        elapsed = time.perf_counter() - began
        self.plan_cpu_times_s.append(time.process_time() - began_cpu)
        self.plan_times_s.append(elapsed)
        if not solved:
            raise NoPathFound(
                f"OMPL {self.planner_name} found no collision-free path for the dyad from "
                f"({sx:.2f}, {sy:.2f}, {math.degrees(syaw):.0f} deg) to the goal box "
                f"{self.room.goal_min} - {self.room.goal_max} in {count[0]} iterations"
            )
        path = setup.getSolutionPath()
        length = path.length()
        path.interpolate(max(2, math.ceil(length / p.sample_spacing_m) + 1))
        poses = np.array(
            [
                (path.getState(i).getX(), path.getState(i).getY(), path.getState(i).getYaw())
                for i in range(path.getStateCount())
            ]
        )
        result = DyadPath.from_poses(poses, elapsed, self.planner_name)
        log.info(
            "planned a %.2f m path with %d cusps in %.3f s (%s)",
            result.length_m,
            result.cusps,
            elapsed,
            self.planner_name,
        )
        return result
