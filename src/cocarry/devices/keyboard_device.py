"""A keyboard as a joystick: fed with key down/up events by the web page or a terminal."""

from __future__ import annotations

import logging
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from cocarry.devices.button_latch import ButtonLatch
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import JoystickState
from cocarry.devices.keyboard_mapping import KeyboardMapping
from cocarry.parameters import Parameters, param

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class KeyboardParameters(Parameters):
    """Parameters of :class:`KeyboardDevice`."""

    tap_hold_s: float = param(
        0.6,
        "s",
        "how long a tap (a terminal key press, which has no release) holds its button; a "
        "terminal's auto-repeat (every ~0.03-0.5 s) then keeps it held",
        gt=0.0,
        le=5.0,
    )
    mapping: KeyboardMapping = param(KeyboardMapping(), "-", "key names -> logical buttons")


class KeyboardDevice(InputDevice):
    """Logical buttons from key events.

    Two ways to feed it: :meth:`key_down`/:meth:`key_up` (the browser, which reports
    releases) or :meth:`set_keys` with the full set of held keys (the web page's periodic
    state messages); and :meth:`tap` for a terminal, whose keys have no release event: a tap
    holds its button for ``tap_hold_s``. Unmapped keys are ignored. :meth:`set_connected`
    reports the loss of the source (page closed, browser gamepad unplugged): :meth:`read`
    then returns a disconnected state with nothing pressed.
    """

    def __init__(
        self, parameters: KeyboardParameters | None = None, connected: bool = True
    ) -> None:
        self.parameters = parameters if parameters is not None else KeyboardParameters()
        self._buttons = self.parameters.mapping.buttons()
        self._latch = ButtonLatch()
        self._taps: dict[str, float] = {}  # key -> hold deadline [s]
        # Whether a source is present at start (False: none yet, which is not a loss).
        self._connected = connected

    def key_down(self, key: str) -> bool:
        """A key went down. Returns whether it is mapped."""
        name = self.parameters.mapping.normalize(key)
        button = self._buttons.get(name)
        if button is None:
            return False
        self._latch.press(name, button)
        return True

    def key_up(self, key: str) -> None:
        """A key went up."""
        self._latch.release(self.parameters.mapping.normalize(key))

    def set_keys(self, keys: Iterable[str]) -> None:
        """Replace the set of held keys (presses and releases are derived from the change)."""
        wanted = {self.parameters.mapping.normalize(k) for k in keys}
        for name in set(self._latch.held_keys) - wanted:
            self._latch.release(name)
        for name in wanted:
            self.key_down(name)

    def tap(self, key: str, t: float) -> bool:
        """A key without release event (terminal) at host time ``t`` [s]; returns if mapped."""
        if not self.key_down(key):
            return False
        self._taps[self.parameters.mapping.normalize(key)] = t + self.parameters.tap_hold_s
        return True

    def release_all(self) -> None:
        """Release every key (the page lost focus)."""
        self._latch.clear()
        self._taps.clear()

    def set_connected(self, connected: bool) -> None:
        """Report the source lost (False) or back (True); a loss releases every key."""
        if connected != self._connected:
            if connected:
                logger.info("keyboard input recovered")
            else:
                logger.warning("keyboard input lost")
                self.release_all()
        self._connected = connected

    @property
    def connected(self) -> bool:
        """Whether the source is present."""
        return self._connected

    def read(self, t: float, observation: Mapping[str, Any] | None = None) -> JoystickState:
        """The state at host time ``t`` [s]; ``observation`` is ignored."""
        for name, deadline in list(self._taps.items()):
            if t >= deadline:
                self._latch.release(name)
                del self._taps[name]
        if not self._connected:
            return JoystickState(connected=False)
        return JoystickState(pressed=self._latch.take())

    def reset(self) -> None:
        self.release_all()
