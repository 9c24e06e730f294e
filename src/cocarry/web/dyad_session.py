"""The dyad simulator behind the web app: pilot the robot, or be the human partner."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from cocarry.analysis.log_schema import NUMERIC_NAMES, TEXT_NAMES
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import DISCONNECTED, JoystickState
from cocarry.errors import CocarryError
from cocarry.scenario.builders import initial_pose
from cocarry.scenario.loader import load_scenario, shipped_scenarios
from cocarry.scenario.scenario import Scenario
from cocarry.scheme.role import Role
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.human.impedance_human import ImpedanceHuman
from cocarry.web.footstep_trail import FootstepTrail
from cocarry.web.live_intention import LiveIntention
from cocarry.web.live_session import LiveSession

#: The live simulator's nominal duration (a live run goes on until it is reset).
_LIVE_DURATION_S = 120.0
#: Rows of the simulator's own log kept in memory: the page reads only the latest, and the
#: live run's log is written by the session log (the whole run in memory grew by 10 MB a
#: minute, and freeing 5 minutes of it at a Reset held the interpreter for 5 ms).
_LIVE_LOG_WINDOW_ROWS = 400
_NUMERIC_INDEX = {name: i for i, name in enumerate(NUMERIC_NAMES)}


class _LatestState(InputDevice):
    """The leader device the simulator polls: the state the web loop handed over this tick."""

    def __init__(self) -> None:
        self.state = DISCONNECTED

    def read(self, t: float, observation: Any = None) -> JoystickState:
        return self.state


class DyadSession(LiveSession):
    """A :class:`~cocarry.simulation.dyad.DyadSimulator` stepped live by a person.

    Pilot mode: the scenario is run with the robot as leader from the start, its leader
    planner (:class:`~cocarry.planning.JoystickLeader`) fed by the person's d-pad; the
    simulated partner follows. The leadership key (or the page's buttons) hands the lead to
    the simulated partner, who then leads along the scenario's scripted intention.

    Partner mode: the person plays the human partner. Their d-pad sets the partner's intended
    motion (:class:`LiveIntention`), the simulated partner's impedance pulls the table
    towards it, and the robot follows proactively with the scenario's follower planner. The
    robot has no leader planner in this mode: taking the lead is refused.

    The person's input reaches the robot only through the simulator's own seams (the leader
    device and the partner model), so the controller is the one every host runs.
    """

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed
        self._names = tuple(shipped_scenarios())
        default = "two_doors" if "two_doors" in self._names else self._names[0]
        self._scenarios = (default, *(n for n in self._names if n != default))
        self.trail = FootstepTrail()
        self._loaded: dict[str, Scenario] = {}
        self.load(default, "pilot")

    def scenarios(self) -> tuple[str, ...]:
        return self._scenarios

    def load(self, scenario: str, mode: str) -> None:
        if scenario not in self._scenarios:
            raise CocarryError(f"unknown scenario {scenario!r}: one of {self._scenarios}")
        if mode not in ("pilot", "partner"):
            raise CocarryError(f"unknown mode {mode!r}: pilot or partner")
        base = self._loaded.get(scenario)
        if base is None:  # read and checked once: a Reset must not stall the live loop
            base = self._loaded[scenario] = load_scenario(scenario)
        # Everything is built first and swapped in at the end: a reload may run in a worker
        # thread while the live loop reads this session (LiveRun.on_command_async).
        device = _LatestState()
        intention: LiveIntention | None = None
        if mode == "pilot":
            roles = dataclasses.replace(
                base.roles, initial="leader", device="timeline", timeline=(), operator=()
            )
            live = dataclasses.replace(base, roles=roles, duration_s=_LIVE_DURATION_S)
            sim = DyadSimulator(
                live, seed=self.seed, leader_device=device, log_window_rows=_LIVE_LOG_WINDOW_ROWS
            )
        else:
            roles = dataclasses.replace(
                base.roles, initial="follower", device="none", timeline=(), operator=()
            )
            live = dataclasses.replace(base, roles=roles, duration_s=_LIVE_DURATION_S)
            intention = LiveIntention(
                live.planner.template,
                live.planner.leader,
                live.control.period_s,
                initial_pose(live),
            )
            human_rng = np.random.default_rng(self.seed).spawn(2)[1]
            partner = ImpedanceHuman(
                live.human,
                intention,
                live.table.length_m,
                live.table.mass_kg,
                live.control.period_s,
                human_rng,
            )
            sim = DyadSimulator(
                live, seed=self.seed, partner=partner, log_window_rows=_LIVE_LOG_WINDOW_ROWS
            )
        self.mode = mode
        self.scenario_name = scenario
        self.device = device
        self.intention: LiveIntention | None = intention
        self.sim = sim
        self.scenario: Scenario = live
        self.period_s = live.control.period_s
        self.trail.reset()
        self._row: np.ndarray | None = None
        self._texts: tuple[str, ...] = ("none",) * len(TEXT_NAMES)

    def step(self, joystick: JoystickState) -> None:
        if self.intention is not None:
            self.intention.update(joystick)
            self.device.state = DISCONNECTED  # no robot leader in partner mode
        else:
            self.device.state = joystick
        self.sim.step()
        self._row, self._texts = self._last_row()
        for side in ("left", "right"):
            self.trail.update(
                side,
                [self._value(f"{side}_foot_{axis}") for axis in ("x", "y", "z", "yaw")],
            )

    @property
    def time_s(self) -> float:
        return self.sim.time_s

    @property
    def robot_leads(self) -> bool:
        return self.sim.controller.role == Role.LEADER

    def set_robot_leads(self, robot_leads: bool) -> None:
        if self.mode == "partner" and robot_leads:
            raise CocarryError("in partner mode the robot follows: switch to pilot mode to lead")
        controller = self.sim.controller
        role = Role.LEADER if robot_leads else Role.FOLLOWER
        controller.roles.set_role(role, self.time_s, controller.desired)

    #: The simulator's controller toggles the role on the leadership key itself.
    handles_leadership_key = True

    def scene(self) -> dict[str, Any]:
        s = self.scenario
        walls = [[*w.start, *w.end] for w in s.walls]
        points = [p for w in s.walls for p in (w.start, w.end)] or [(-1.0, -1.0), (4.0, 3.0)]
        if s.goal is not None and s.walls:  # the page shows the whole goal region
            points += [s.goal.min_corner, s.goal.max_corner]
        xs, ys = [p[0] for p in points], [p[1] for p in points]
        margin = 1.0
        return {
            "bounds": [min(xs) - margin, min(ys) - margin, max(xs) + margin, max(ys) + margin],
            "walls": walls,
            "doors": [
                {"x": d.center[0], "y": d.center[1], "width": d.width, "name": d.name}
                for d in s.doors
            ],
            "table": {"length": s.table.length_m, "width": s.table.width_m},
            "goal": None if s.goal is None else [*s.goal.min_corner, *s.goal.max_corner],
        }

    def frame(self) -> dict[str, Any]:
        v = self._value
        yaw = v("X_yaw") if self._row is not None else float(initial_pose(self.scenario)[3])
        x0, y0 = (v("X_x"), v("X_y")) if self._row is not None else initial_pose(self.scenario)[:2]
        half = 0.5 * self.scenario.table.length_m
        c, s = math.cos(yaw), math.sin(yaw)
        primitive, planner, role, intention, human_role = self._texts[:5]
        template = [v("V_frontal"), v("V_lateral"), v("V_angular")]
        belief = primitive
        if role == "follower" and self._row is not None:
            vf, vl, w = template
            belief = f"{primitive}, V = ({vf:.2f} m/s, {vl:.2f} m/s, {w:.2f} rad/s)"
        robot_body = (v("robot_body_x"), v("robot_body_y")) if self._row is not None else (x0, y0)
        human_body = (
            (v("human_body_x"), v("human_body_y"))
            if self._row is not None and math.isfinite(v("human_body_x"))
            else (x0 + 2 * half * c, y0 + 2 * half * s)
        )
        return {
            "t": self.time_s,
            "primitive": primitive,
            "planner": planner,
            "role": "leader" if self.robot_leads else "follower",
            "leader": "robot" if self.robot_leads else "human",
            "table": {"x": x0 + half * c, "y": y0 + half * s, "yaw": yaw},
            "robot": {"x": robot_body[0], "y": robot_body[1], "yaw": yaw},
            "human": {"x": human_body[0], "y": human_body[1], "yaw": yaw + math.pi},
            "footsteps": [list(step) for step in self.trail.steps],
            "force_robot_frontal": _finite(v("force_frontal")),
            "force_passive_frontal": _finite(v("passive_force_frontal")),
            "force_human_frontal": _finite(v("human_force_frontal")),
            "velocity_frontal": _finite(v("v_frontal")),
            "velocity_desired_frontal": _finite(v("vd_frontal")),
            "intention": belief,
            "human_intent": intention if human_role == "leader" else f"follow ({human_role})",
            "collision": bool(v("collision_table") or v("collision_robot") or v("collision_human")),
            "collisions": self.sim.collisions,
            "in_goal": bool(v("in_goal")),
            # The start-up wait: the robot weighs the table, then the admittance engages.
            "engaged": self._row is not None and bool(v("running")),
            "startup_left_s": max(0.0, self.scenario.control.startup_s - self.time_s),
            "safety_mode": _finite(v("safety_mode")) if self._row is not None else -1.0,
        }

    def telemetry(self) -> dict[str, float | str]:
        if self._row is None:
            return {}
        out: dict[str, float | str] = dict(zip(NUMERIC_NAMES, self._row.tolist(), strict=True))
        out.update(zip(TEXT_NAMES, self._texts, strict=True))
        return out

    def _value(self, name: str) -> float:
        if self._row is None:
            return 0.0
        return float(self._row[_NUMERIC_INDEX[name]])

    def _last_row(self) -> tuple[np.ndarray, tuple[str, ...]]:
        return self.sim.recorder.row(-1)


def _finite(value: float) -> float:
    return value if math.isfinite(value) else 0.0
