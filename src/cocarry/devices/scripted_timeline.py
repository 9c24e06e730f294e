"""A scripted joystick: button states switched at given times (open loop)."""

from __future__ import annotations

import bisect
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import Button, JoystickState
from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param

BUTTON_NAMES = tuple(b.value for b in Button)


@dataclass(frozen=True)
class TimelineEvent(Parameters):
    """From ``time_s`` on, exactly the buttons in ``pressed`` are held."""

    time_s: float = param(0.0, "s", "when the state starts", ge=0.0, le=1e6)
    pressed: tuple[str, ...] = param((), "-", "held buttons: " + ", ".join(BUTTON_NAMES))

    def validate(self) -> None:
        for name in self.pressed:
            if name not in BUTTON_NAMES:
                raise InvalidParameter("pressed", name, "one of " + ", ".join(BUTTON_NAMES))


class ScriptedTimeline(InputDevice):
    """Plays a list of :class:`TimelineEvent` (sorted by time); nothing held before the first."""

    def __init__(self, events: Sequence[TimelineEvent]) -> None:
        times = [e.time_s for e in events]
        if times != sorted(times):
            raise InvalidParameter("timeline", times, "events in increasing time order")
        self._times = times
        self._states = [JoystickState(frozenset(Button(n) for n in e.pressed)) for e in events]

    def read(self, t: float, observation: Mapping[str, Any]) -> JoystickState:
        i = bisect.bisect_right(self._times, t + 1e-9) - 1
        return self._states[i] if i >= 0 else JoystickState()
