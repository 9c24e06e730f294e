"""A kinematic stand-in for the dyad simulation: the web app runs without the simulator."""

from __future__ import annotations

import math
from typing import Any

from cocarry.devices.joystick_state import Button, JoystickState
from cocarry.errors import CocarryError
from cocarry.web.live_session import LiveSession

#: Walls of the one scenario: a corridor closed by a wall with a 1.4 m door at x = 2 m.
_WALLS = (
    (-1.0, -1.5, 5.0, -1.5),
    (-1.0, 1.5, 5.0, 1.5),
    (2.0, -1.5, 2.0, -0.7),
    (2.0, 0.7, 2.0, 1.5),
)


class KinematicSession(LiveSession):
    """The table moves exactly as the d-pad asks, with the constant amplitudes of Section IV.

    No forces, no walking, no human model: it only shows the web app working (demos, tests
    of the page and the server, ``cocarry serve --kinematic``). Implements
    :class:`~cocarry.web.LiveSession`. Walk 0.3 m/s, Side 0.2 m/s, Turn 0.3 rad/s; the table
    (1.2 m x 0.6 m) has the robot at its front end and the human at its back end.
    """

    period_s = 0.005
    walk_speed = 0.3
    side_speed = 0.2
    turn_rate = 0.3
    table_length = 1.2

    def __init__(self) -> None:
        self._robot_leads = True
        self.mode = "pilot"
        self.load("door", "pilot")

    def scenarios(self) -> tuple[str, ...]:
        return ("door",)

    def load(self, scenario: str, mode: str) -> None:
        if scenario not in self.scenarios():
            raise CocarryError(f"unknown scenario {scenario!r}: allowed {self.scenarios()}")
        if mode not in ("pilot", "partner"):
            raise CocarryError(f"unknown mode {mode!r}")
        self.mode = mode
        self.x = self.y = self.yaw = 0.0
        self.t = 0.0
        self.v = (0.0, 0.0, 0.0)
        self.primitive = "stop"

    def step(self, joystick: JoystickState) -> None:
        pressed = joystick.pressed if joystick.connected else frozenset()
        frontal = (Button.UP in pressed) - (Button.DOWN in pressed)
        angular = (Button.LEFT in pressed) - (Button.RIGHT in pressed)
        lateral = (Button.SIDE_LEFT in pressed) - (Button.SIDE_RIGHT in pressed)
        if lateral and not frontal and not angular:
            self.v, self.primitive = (0.0, lateral * self.side_speed, 0.0), "side"
        elif frontal or angular:
            self.v = (frontal * self.walk_speed, 0.0, angular * self.turn_rate)
            self.primitive = "walk_turn" if frontal and angular else "walk" if frontal else "turn"
        else:
            self.v, self.primitive = (0.0, 0.0, 0.0), "stop"
        vf, vl, w = self.v
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        self.x += (c * vf - s * vl) * self.period_s
        self.y += (s * vf + c * vl) * self.period_s
        self.yaw += w * self.period_s
        self.t += self.period_s

    @property
    def time_s(self) -> float:
        return self.t

    @property
    def robot_leads(self) -> bool:
        return self._robot_leads

    def set_robot_leads(self, robot_leads: bool) -> None:
        self._robot_leads = robot_leads

    def scene(self) -> dict[str, Any]:
        return {
            "bounds": [-1.5, -2.0, 5.0, 2.0],
            "walls": [list(w) for w in _WALLS],
            "doors": [{"x": 2.0, "y": 0.0, "width": 1.4}],
            "table": {"length": self.table_length, "width": 0.6},
        }

    def _end(self, sign: float) -> dict[str, float]:
        half = 0.5 * self.table_length + 0.25
        return {
            "x": self.x + sign * half * math.cos(self.yaw),
            "y": self.y + sign * half * math.sin(self.yaw),
            "yaw": self.yaw if sign > 0 else self.yaw + math.pi,
        }

    def frame(self) -> dict[str, Any]:
        robot_leads = self._robot_leads
        return {
            "t": self.t,
            "primitive": self.primitive,
            "role": "leader" if robot_leads else "follower",
            "leader": "robot" if robot_leads else "human",
            "table": {"x": self.x, "y": self.y, "yaw": self.yaw},
            "robot": self._end(1.0),
            "human": self._end(-1.0),
            "footsteps": [],
            "force_robot_frontal": 0.0,
            "force_passive_frontal": 0.0,
            "force_human_frontal": 0.0,
            "velocity_frontal": self.v[0],
            "velocity_desired_frontal": self.v[0],
            "intention": self.primitive,
            "human_intent": self.primitive if self.mode == "partner" else "follow",
        }

    def telemetry(self) -> dict[str, float | str]:
        return {"t": self.t, "X_x": self.x, "X_y": self.y, "X_yaw": self.yaw}

    def close(self) -> None:
        pass
