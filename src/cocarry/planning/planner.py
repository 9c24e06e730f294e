"""The interface every planner implements, and what it observes.

A planner produces the desired trajectory Xd; the admittance law never knows which planner
is active (Section II.C: role switching is switching planners).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np
from mypy_extensions import mypyc_attr
from numpy.typing import NDArray

from cocarry.devices.joystick_state import RELEASED, JoystickState
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.primitive import Primitive

Vector = NDArray[np.float64]


@dataclass(slots=True)
class PlannerObservation:
    """What a planner may look at, every control tick.

    Attributes:
        time_s: Controller time in [s].
        position: X, the admittance output (x, y, z, yaw), world frame.
        velocity: dX, world frame.
        force: F measured at X (fx, fy, fz, tau_z), world frame: the force the robot applies.
        joystick: The leader's input device state (released when there is none).
    """

    time_s: float
    position: Vector
    velocity: Vector
    force: Vector
    joystick: JoystickState = field(default=RELEASED)


@dataclass(slots=True)
class PlannerOutput:
    """One planner sample: Xd and, for template planners, the primitive and V."""

    trajectory: DesiredTrajectory
    primitive: Primitive | None
    template: Vector = field(default_factory=lambda: np.zeros(3))


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class Planner(ABC):
    """A source of desired trajectories."""

    #: Stable name used in logs (``planner`` column).
    name: str = "planner"

    @abstractmethod
    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        """Take over at ``time_s`` from ``sample`` (the previous planner's last Xd)."""

    @abstractmethod
    def step(self, observation: PlannerObservation) -> PlannerOutput:
        """One control tick."""

    def telemetry(self) -> dict[str, float | str]:
        """Named signals for the log (stable names)."""
        return {}
