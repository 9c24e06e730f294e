"""The autonomous leader: plans the dyad's path with OMPL and drives it with the d-pad's commands.

Beyond the paper (whose leader is a person with a joystick, Section IV). The robot presses the
same virtual d-pad a joystick operator would (up, down, left, right, held or released), into the
same FSM with the same constant amplitudes, through :class:`JoystickLeader`'s machinery. The
planned path is made of Reeds-Shepp stretches that those commands draw exactly (a straight
Walk, a Walk/Turn arc of radius walk_speed / turn_rate, forwards or backwards); the leader
follows it closed loop on X by pure pursuit with the three curvatures the d-pad offers, and
plans again when the partner drags the dyad off the path. Its arcs are pressed with amplitudes
``arc_speed_scale`` times Walk's (both walk_speed and turn_rate: the same radius, so the same
path): on an arc the following partner's grasp, a table's length ahead of X, moves at
sqrt(v^2 + (w L)^2), faster than on a straight Walk, and its drag grows with that speed.
"""

from __future__ import annotations

import dataclasses
import logging
import math

import numpy as np

from cocarry.devices.joystick_state import RELEASED, Button, JoystickState
from cocarry.motion_planning.dyad_path import DyadPath
from cocarry.motion_planning.dyad_path_planner import DyadPathPlanner, NoPathFound
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.joystick_leader import JoystickLeader
from cocarry.planning.path_leader_parameters import PathLeaderParameters
from cocarry.planning.planner import PlannerObservation
from cocarry.planning.planner_parameters import LeaderParameters, TemplateParameters
from cocarry.planning.transition_graph import DEFAULT_GRAPH, TransitionGraph

log = logging.getLogger(__name__)
_BUTTONS = {
    (1, 0): frozenset({Button.UP}),
    (-1, 0): frozenset({Button.DOWN}),
    (1, 1): frozenset({Button.UP, Button.LEFT}),
    (1, -1): frozenset({Button.UP, Button.RIGHT}),
    (-1, 1): frozenset({Button.DOWN, Button.LEFT}),
    (-1, -1): frozenset({Button.DOWN, Button.RIGHT}),
}


def _legs(path: DyadPath) -> list[tuple[int, int]]:
    """Index ranges [a, b] of the path between cusps (changes of the motion's sign)."""
    legs = []
    start = 0
    n = len(path.poses)
    for i in range(1, n - 1):
        if path.frontal[i] != 0.0 and path.frontal[i] != path.frontal[i - 1]:
            legs.append((start, i))
            start = i
    legs.append((start, n - 1))
    return legs


def arc_amplitudes(leader: LeaderParameters, scale: float) -> LeaderParameters:
    """The amplitudes of the leader's arcs: walk_speed [m/s] and turn_rate [rad/s] both times
    ``scale`` (so the radius walk_speed / turn_rate is unchanged); the rest as ``leader``."""
    return dataclasses.replace(
        leader, walk_speed=scale * leader.walk_speed, turn_rate=scale * leader.turn_rate
    )


def _settle_s(leader: PathLeader) -> float:
    """Time after the path's end before the leader checks that the table is in the goal."""
    return leader.path_params.settle_s


class PathLeader(JoystickLeader):
    """Leads the dyad along an OMPL path from its pose to the goal.

    Args:
        template: Filter (11) and saturations.
        leader: The joystick amplitudes (its arcs set the planner's turning radius).
        params: Planner, tracking and re-planning settings.
        planner: The dyad's path planner (footprint, room, goal).
        period_s: Control period [s].
    """

    name = "path"

    def __init__(
        self,
        template: TemplateParameters,
        leader: LeaderParameters,
        params: PathLeaderParameters,
        planner: DyadPathPlanner,
        period_s: float,
        graph: TransitionGraph = DEFAULT_GRAPH,
    ) -> None:
        super().__init__(template, leader, period_s, graph)
        self.path_params = params
        self.motion_planner = planner
        self.path: DyadPath | None = None
        #: Every path planned so far (the last one is being driven).
        self.paths: list[DyadPath] = []
        self.no_path = False
        self.reached = False
        self.replans = 0
        self.events: list[tuple[float, str]] = []
        self._legs: list[tuple[int, int]] = []
        self._leg = 0
        self._index = 0
        self._last_plan_s = -math.inf
        self._arc = 0
        self._pressed: frozenset[Button] = frozenset()
        self._radius = leader.walk_speed / leader.turn_rate
        self._planned_from: tuple[float, float, float] | None = None
        self._reached_s = math.inf
        #: The d-pad's amplitudes for a straight Walk and for an arc (Walk/Turn): both walk_speed
        #: and turn_rate scaled by arc_speed_scale, so the arc's radius is the planner's.
        self._walk_amplitudes = leader
        self._arc_amplitudes = arc_amplitudes(leader, params.arc_speed_scale)

    def _event(self, time_s: float, text: str, error: bool = False) -> None:
        self.events.append((time_s, text))
        (log.error if error else log.info)("t=%.3f s: path leader: %s", time_s, text)

    def plan_from(self, time_s: float, pose: tuple[float, float, float]) -> bool:
        """Plan from ``pose`` (x, y, yaw); False (logged) if there is no path."""
        self._last_plan_s = time_s
        self._planned_from = pose
        try:
            path = self.motion_planner.plan(pose)
        except NoPathFound as exc:
            self.path = None
            self.no_path = True
            self._event(time_s, f"no path: {exc}; staying in Stop", error=True)
            return False
        self.path = path
        self.paths.append(path)
        self.no_path = False
        self.reached = False
        self._legs = _legs(path)
        self._leg = 0
        self._index = 0
        self._arc = 0
        self._event(
            time_s,
            f"planned {path.length_m:.2f} m, {path.cusps} cusps, in "
            f"{path.planning_time_s * 1e3:.0f} ms ({path.planner})",
        )
        return True

    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        super().start(time_s, sample)
        x, y, _, yaw = sample.position.tolist()
        if self.path is not None and self._planned_from == (x, y, yaw):
            return  # planned from this very pose at start-up
        self.plan_from(time_s, (x, y, yaw))

    def _command(self, time_s: float, x: float, y: float, yaw: float) -> frozenset[Button]:
        """The d-pad buttons that drive the pose along the current leg."""
        path, p = self.path, self.path_params
        if path is None or self.reached:
            return frozenset()
        a, b = self._legs[self._leg]
        window = max(1, round(1.0 / self.motion_planner.params.sample_spacing_m))
        i = path.nearest(x, y, yaw, max(a, self._index), min(window, b - max(a, self._index)))
        self._index = i
        ex, ey, eyaw = path.poses[b].tolist()
        sign = path.frontal[max(a, b - 1)] or 1.0
        # Past the leg's end along its direction of motion (less the filter's lag, at a cusp).
        ahead = sign * ((x - ex) * math.cos(eyaw) + (y - ey) * math.sin(eyaw))
        lag = (
            p.lead_s * self._walk_amplitudes.walk_speed if self._leg + 1 < len(self._legs) else 0.0
        )
        near = math.hypot(ex - x, ey - y)
        # "Past the end" only means something near it (a curved leg may end facing back).
        passed = near < p.lookahead_m + lag and ahead > -lag
        if near < p.goal_tolerance_m or i >= b or passed:
            if self._leg + 1 < len(self._legs):
                self._leg += 1
                self._index = self._legs[self._leg][0]
                return self._command(time_s, x, y, yaw)
            self.reached = True
            self._reached_s = time_s
            self._event(time_s, "end of the path reached")
            return frozenset()
        lateral, heading = path.error(i, x, y, yaw)
        if abs(lateral) > p.path_tolerance_m or abs(heading) > math.radians(p.path_tolerance_deg):
            # Xd itself left the path (the filter's lag on a short stretch): plan again.
            return self._replan(time_s, (x, y, yaw), f"Xd off the path by {lateral:+.2f} m")
        frontal = int(path.frontal[i]) or int(path.frontal[max(a, i - 1)]) or 1
        spacing = self.motion_planner.params.sample_spacing_m
        # Feed-forward: the stretch the filter (11) will be in once V has risen, a little ahead.
        j = min(b, i + max(1, round(p.lead_s * self._walk_amplitudes.walk_speed / spacing)))
        planned = int(path.angular[j])
        # Feedback: the pure-pursuit arc through the look-ahead point, in the frame of Xd,
        # as a multiple of the d-pad arc's curvature 1/r.
        k = min(b, i + max(1, round(p.lookahead_m / spacing)))
        dx, dy = path.poses[k, 0] - x, path.poses[k, 1] - y
        c, s = math.cos(yaw), math.sin(yaw)
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        d2 = lx * lx + ly * ly
        asked = frontal * 2.0 * ly / d2 * self._radius if d2 > 1e-9 else 0.0
        # The planned stretch biases the choice: on an arc, keep turning unless the pursuit
        # asks for less than half of it; on a straight stretch, turn only past the threshold;
        # a correction lasts until the ask falls below half the threshold (hysteresis).
        on, off = p.arc_threshold, 0.5 * p.arc_threshold
        if planned != 0:
            arc = planned if asked * planned > 0.5 else 0
        elif self._arc != 0 and asked * self._arc > off:
            arc = self._arc
        else:
            arc = int(np.sign(asked)) if abs(asked) > on else 0
        self._arc = arc
        return _BUTTONS[(frontal, arc)]

    def _replan(
        self, time_s: float, pose: tuple[float, float, float], why: str
    ) -> frozenset[Button]:
        if time_s - self._last_plan_s < self.path_params.replan_interval_s:
            return frozenset()  # stop while waiting to plan again
        self.replans += 1
        self._event(time_s, why)
        if not self.plan_from(time_s, pose):
            return frozenset()
        x, y, yaw = pose
        return self._command(time_s, x, y, yaw)

    def _dragged(self, observation: PlannerObservation) -> str | None:
        """Why X is too far from Xd to keep the path (the partner dragged it), or None."""
        p = self.path_params
        xd = self.trajectory.sample.position
        x, y, _, yaw = observation.position.tolist()
        off = math.hypot(x - float(xd[0]), y - float(xd[1]))
        turn = abs(math.atan2(math.sin(yaw - float(xd[3])), math.cos(yaw - float(xd[3]))))
        if off > p.replan_distance_m or turn > math.radians(p.replan_heading_deg):
            return f"dragged off: X is {off:.2f} m, {math.degrees(turn):.0f} deg from Xd"
        return None

    def decide(self, observation: PlannerObservation) -> None:
        t = observation.time_s
        why = None if self.path is None or self.reached else self._dragged(observation)
        if self.path is not None and self.reached and t - self._reached_s >= _settle_s(self):
            # Closed loop on the pose to the end: X itself must have the table in the goal.
            x, y, _, yaw = observation.position.tolist()
            if not self.motion_planner.table_in_goal(x, y, yaw):
                why = "the table is not in the goal at the path's end"
        if why is not None and t - self._last_plan_s >= self.path_params.replan_interval_s:
            # Give in: Xd restarts where the partner has taken X, and the path from there.
            x, y, _z, yaw = observation.position.tolist()
            self.trajectory.reset(
                DesiredTrajectory(
                    observation.position.copy(), observation.velocity.copy(), np.zeros(4)
                )
            )
            pressed = self._replan(t, (x, y, yaw), why)
        else:
            # The path is driven by Xd, the leader's own pose, which X follows through (5).
            x, y, _, yaw = self.trajectory.sample.position.tolist()
            pressed = self._command(t, x, y, yaw)
        if pressed != self._pressed:
            self._pressed = pressed
        state = JoystickState(pressed) if pressed else RELEASED
        # An arc is pressed with its own (slower, same-radius) amplitudes: JoystickLeader reads
        # them when the buttons change, and an arc's buttons differ from a Walk's.
        arc = Button.LEFT in pressed or Button.RIGHT in pressed
        self.params = self._arc_amplitudes if arc else self._walk_amplitudes
        # The same machinery as a person's d-pad (IV): FSM, constant amplitudes, transits.
        super().decide(
            PlannerObservation(
                t, observation.position, observation.velocity, observation.force, state
            )
        )

    def telemetry(self) -> dict[str, float | str]:
        out = super().telemetry()
        out["path_index"] = float(self._index)
        out["path_replans"] = float(self.replans)
        out["path_reached"] = float(self.reached)
        out["path_none"] = float(self.no_path)
        return out
