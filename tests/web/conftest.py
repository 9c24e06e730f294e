"""Fixtures of the web tests: a kinematic stand-in for the dyad simulation."""

from __future__ import annotations

import math
from typing import Any

import pytest

from cocarry.devices import Button, JoystickState
from cocarry.errors import CocarryError
from cocarry.web import LiveSession


class FakeSession(LiveSession):
    """A point that walks and turns with the d-pad; records what it was given."""

    period_s = 0.005

    def __init__(self) -> None:
        self.loads: list[tuple[str, str]] = []
        self.states: list[JoystickState] = []
        self._robot_leads = True
        self.load("corridor", "pilot")

    def scenarios(self) -> tuple[str, ...]:
        return ("corridor", "two_doors")

    def load(self, scenario: str, mode: str) -> None:
        if scenario not in self.scenarios():
            raise CocarryError(f"unknown scenario {scenario!r}")
        self.loads.append((scenario, mode))
        self.x = self.y = self.yaw = 0.0
        self.t = 0.0
        self.steps = 0

    def step(self, joystick: JoystickState) -> None:
        self.states.append(joystick)
        v = 0.5 * ((Button.UP in joystick) - (Button.DOWN in joystick))
        w = 0.5 * ((Button.LEFT in joystick) - (Button.RIGHT in joystick))
        self.x += v * math.cos(self.yaw) * self.period_s
        self.y += v * math.sin(self.yaw) * self.period_s
        self.yaw += w * self.period_s
        self.t += self.period_s
        self.steps += 1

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
            "bounds": [-1.0, -2.0, 4.0, 2.0],
            "walls": [[1.0, -2.0, 1.0, -0.5], [1.0, 0.5, 1.0, 2.0]],
            "doors": [{"x": 1.0, "y": 0.0, "width": 1.0}],
            "table": {"length": 1.2, "width": 0.6},
        }

    def frame(self) -> dict[str, Any]:
        pose = {"x": self.x, "y": self.y, "yaw": self.yaw}
        return {
            "t": self.t,
            "primitive": "walk" if self.states and Button.UP in self.states[-1] else "stop",
            "role": "leader" if self._robot_leads else "follower",
            "leader": "robot" if self._robot_leads else "human",
            "table": pose,
            "robot": pose,
            "human": pose,
            "footsteps": [],
            "force_robot_frontal": 0.0,
            "force_passive_frontal": 0.0,
            "force_human_frontal": 0.0,
            "velocity_frontal": 0.0,
            "velocity_desired_frontal": 0.0,
            "intention": "stop",
            "human_intent": "stop",
        }

    def telemetry(self) -> dict[str, float | str]:
        return {"t": self.t, "x": self.x}


@pytest.fixture
def session() -> FakeSession:
    return FakeSession()
