"""The one interface every input device implements."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping
from typing import Any

from mypy_extensions import mypyc_attr

from cocarry.devices.joystick_state import JoystickState


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class InputDevice(ABC):
    """A source of joystick states, polled by the host loop at control rate.

    Implementations: scripted timelines and closed-loop scripted operators (this package),
    real gamepads, keyboards, web pages. The host calls :meth:`read` every control tick with
    the simulation time and, for closed-loop sources, an observation of the scene.
    """

    @abstractmethod
    def read(self, t: float, observation: Mapping[str, Any]) -> JoystickState:
        """Return the state at time ``t`` [s].

        Args:
            t: Host time in [s].
            observation: Named signals of the scene (``x``, ``y``, ``yaw``, ...), for
                closed-loop scripted operators; real devices ignore it.
        """

    def reset(self) -> None:  # noqa: B027 - optional hook
        """Forget any internal state (called when the host resets)."""
