"""What the web app drives: a simulation stepped in real time, seen through named signals."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

from cocarry.devices.joystick_state import JoystickState


class LiveSession(ABC):
    """A simulation behind the web app, one control tick per :meth:`step`.

    The web layer never reaches into the simulator: it loads a scenario in a mode, feeds the
    person's :class:`JoystickState` every tick, and reads JSON-serialisable dictionaries
    (:meth:`scene` once, :meth:`frame` at the page's frame rate, :meth:`telemetry` every tick
    for the run log). Modes: ``"pilot"``, the person leads the robot with the d-pad (the
    robot's leader planner consumes the state); ``"partner"``, the person is the human
    partner, the state sets the human's intended motion and the robot follows proactively.
    """

    #: Control period in [s] (200 Hz in the paper's setting).
    period_s: float = 0.005

    #: True when the session toggles the roles on the leadership key itself (the dyad
    #: simulator's role manager does); else the live run toggles them on the key's press.
    handles_leadership_key: bool = False

    @abstractmethod
    def scenarios(self) -> tuple[str, ...]:
        """Names of the scenarios that :meth:`load` accepts; the first is the default."""

    @abstractmethod
    def load(self, scenario: str, mode: str) -> None:
        """(Re)build the simulation at t = 0.

        Raises:
            CocarryError: An unknown scenario or mode.
        """

    @abstractmethod
    def step(self, joystick: JoystickState) -> None:
        """Advance one control period with the person's input (disconnected: Stop, compliant)."""

    @property
    @abstractmethod
    def time_s(self) -> float:
        """Simulation time in [s]."""

    @property
    @abstractmethod
    def robot_leads(self) -> bool:
        """Whether the robot is the leader (its leader planner active)."""

    @abstractmethod
    def set_robot_leads(self, robot_leads: bool) -> None:
        """Switch roles: the robot's planner switches, the control law does not."""

    @abstractmethod
    def scene(self) -> dict[str, Any]:
        """Static geometry for the page: walls, doors, table size (world frame, [m])."""

    @abstractmethod
    def frame(self) -> dict[str, Any]:
        """The current state for the page (poses, forces, velocities, primitive, role)."""

    @abstractmethod
    def telemetry(self) -> dict[str, float | str]:
        """One row of the run log, under the log schema's stable names."""

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release resources (files, simulators)."""
