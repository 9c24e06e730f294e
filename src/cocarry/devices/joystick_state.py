"""What every input device reports: the pressed buttons of a d-pad joystick, as in Section IV.

The leader planner only ever sees a :class:`JoystickState`; which device produced it (a gamepad,
the keyboard, a scripted timeline, a web page) is invisible to it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum


class Button(StrEnum):
    """Logical buttons. Devices map their physical keys onto these."""

    UP = "up"  # d-pad up: Walk forward
    DOWN = "down"  # d-pad down: Walk backward
    LEFT = "left"  # d-pad left: Turn left (with UP/DOWN: Walk/Turn)
    RIGHT = "right"  # d-pad right: Turn right
    SIDE_LEFT = "side_left"  # shoulder button: Side to the left
    SIDE_RIGHT = "side_right"  # shoulder button: Side to the right
    LEADERSHIP = "leadership"  # assume or give up the leadership (toggles on press)


@dataclass(frozen=True)
class JoystickState:
    """Snapshot of a joystick.

    Attributes:
        pressed: Buttons held down.
        connected: False once the device is lost (unplugged, page closed, timed out); the
            leader planner then goes to Stop and stays compliant.
    """

    pressed: frozenset[Button] = field(default_factory=frozenset)
    connected: bool = True

    def __contains__(self, button: Button) -> bool:
        return button in self.pressed


RELEASED = JoystickState()
DISCONNECTED = JoystickState(connected=False)
