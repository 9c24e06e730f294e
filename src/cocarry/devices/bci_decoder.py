"""A BCI between a person's intents and the robot: another device's d-pad, decoded late and
sometimes wrong (Section VI)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from cocarry.devices.bci_command import BciCommand
from cocarry.devices.bci_source import BciSource
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import Button, JoystickState

_INTENT_OF = (
    (Button.UP, BciCommand.FORWARD),
    (Button.DOWN, BciCommand.BACKWARD),
    (Button.LEFT, BciCommand.ROTATE_LEFT),
    (Button.RIGHT, BciCommand.ROTATE_RIGHT),
)


class BciDecoder(InputDevice):
    """Reads the person's intent from ``intents`` (a scripted operator, a keyboard...) and
    outputs what ``bci`` decodes of it. The leadership key is a separate switch and passes
    through as it is; a lost intent device is a lost BCI."""

    def __init__(self, intents: InputDevice, bci: BciSource) -> None:
        self.intents = intents
        self.bci = bci

    def reset(self) -> None:
        self.intents.reset()
        self.bci.reset()

    def read(self, t: float, observation: Mapping[str, Any]) -> JoystickState:
        wanted = self.intents.read(t, observation)
        if not wanted.connected:
            return wanted
        intent = next((c for b, c in _INTENT_OF if b in wanted.pressed), BciCommand.STOP)
        self.bci.set_intent(intent, t)
        decoded = self.bci.read(t)
        if Button.LEADERSHIP in wanted.pressed:
            return JoystickState(decoded.pressed | {Button.LEADERSHIP})
        return decoded

    @property
    def finished(self) -> bool:
        return bool(getattr(self.intents, "finished", True))
