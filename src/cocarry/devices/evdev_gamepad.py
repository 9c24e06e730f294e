"""A real gamepad read through Linux evdev: d-pad, buttons, leadership key, hot-plug."""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from evdev import InputEvent, ecodes

from cocarry.devices.button_latch import ButtonLatch
from cocarry.devices.gamepad_event_source import EvdevEventSource, GamepadEventSource
from cocarry.devices.gamepad_mapping import AXIS_NEGATIVE, AXIS_POSITIVE, GamepadMapping
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import Button, JoystickState
from cocarry.parameters import Parameters, param

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class EvdevGamepadParameters(Parameters):
    """Parameters of :class:`EvdevGamepad`."""

    device_path: str | None = param(
        None, "-", "device node (/dev/input/eventN); unset: the first gamepad found"
    )
    name_contains: str = param("", "-", "when scanning, only devices whose name contains this")
    reconnect_period_s: float = param(
        0.5, "s", "how often a lost or absent gamepad is looked for again", gt=0.0, le=60.0
    )
    axis_threshold: float = param(
        0.5,
        "-",
        "fraction of an axis' half-range past which an axis half is pressed",
        gt=0.0,
        le=1.0,
    )
    mapping: GamepadMapping = param(GamepadMapping(), "-", "evdev codes -> logical buttons")


class EvdevGamepad(InputDevice):
    """Logical buttons from a gamepad's evdev events, read without blocking at control rate.

    Each :meth:`read` drains the queued events: ``EV_KEY`` presses and releases of mapped
    codes, ``EV_ABS`` values of mapped axes (the d-pad hat ``ABS_HAT0X``/``ABS_HAT0Y`` reports
    -1, 0, 1; sticks work too, split at ``axis_threshold``). After ``SYN_DROPPED`` the events
    up to the next ``SYN_REPORT`` are discarded and the state is re-read from the device, as
    the evdev protocol asks.

    Hot-plug: when the device disappears (the read raises ``OSError``) the gamepad reports
    ``connected=False`` with nothing pressed, logs the loss once, and looks for the device
    again every ``reconnect_period_s``; when it is back it logs the recovery once and starts
    from the device's current state. Buttons held at the moment of the loss are forgotten.

    Args:
        parameters: Mapping and hot-plug settings.
        source: Where the events come from; default the Linux device of ``parameters``.
    """

    def __init__(
        self,
        parameters: EvdevGamepadParameters | None = None,
        source: GamepadEventSource | None = None,
    ) -> None:
        self.parameters = parameters if parameters is not None else EvdevGamepadParameters()
        self._source = (
            source
            if source is not None
            else EvdevEventSource(self.parameters.device_path, self.parameters.name_contains)
        )
        self._codes = self.parameters.mapping.resolved()
        self._axes = {code for (kind, code, _) in self._codes if kind == ecodes.EV_ABS}
        self._latch = ButtonLatch()
        self._connected = False
        self._ever_connected = False
        self._absent_logged = False
        self._next_attempt = -math.inf
        self._dropping = False

    @property
    def connected(self) -> bool:
        """Whether the device is open."""
        return self._connected

    def read(self, t: float, observation: Mapping[str, Any] | None = None) -> JoystickState:
        """The state at host time ``t`` [s]; ``observation`` is ignored."""
        if not self._connected and t >= self._next_attempt:
            self._try_connect(t)
        if not self._connected:
            return JoystickState(connected=False)
        try:
            events = self._source.read_events()
            for event in events:
                self._handle(event)
        except OSError as exc:
            self._lose(t, exc)
            return JoystickState(connected=False)
        return JoystickState(pressed=self._latch.take())

    def reset(self) -> None:
        self._latch.clear()

    def _try_connect(self, t: float) -> None:
        self._next_attempt = t + self.parameters.reconnect_period_s
        try:
            if not self._source.open():
                if not self._absent_logged:
                    logger.warning(
                        "gamepad not found; looking again every %.2f s",
                        self.parameters.reconnect_period_s,
                    )
                    self._absent_logged = True
                return
            self._connected = True
            self._resync()
        except OSError as exc:
            self._connected = False
            if not self._absent_logged:
                logger.warning("gamepad cannot be opened (%s); retrying", exc)
                self._absent_logged = True
            return
        self._absent_logged = False
        verb = "reconnected" if self._ever_connected else "connected"
        self._ever_connected = True
        logger.info("gamepad %s: %s", verb, self._source.name)

    def _lose(self, t: float, exc: OSError) -> None:
        logger.warning("gamepad lost (%s): leader input disconnected", exc)
        self._connected = False
        self._absent_logged = True  # the loss is the one message until the recovery
        self._latch.clear()
        self._source.close()
        self._next_attempt = t + self.parameters.reconnect_period_s

    def _resync(self) -> None:
        keys, axes = self._source.snapshot()
        self._latch.clear()
        for code in keys:
            button = self._codes.get((ecodes.EV_KEY, code, ""))
            if button is not None:
                self._latch.press(f"key:{code}", button)
        for code, value in axes.items():
            if code in self._axes:
                self._set_axis(code, value)
        self._latch.take()  # a resync reports what is held, not phantom taps

    def _handle(self, event: InputEvent) -> None:
        if event.type == ecodes.EV_SYN:
            if event.code == ecodes.SYN_DROPPED:
                self._dropping = True
            elif event.code == ecodes.SYN_REPORT and self._dropping:
                self._dropping = False
                self._resync()
            return
        if self._dropping:
            return
        if event.type == ecodes.EV_KEY:
            button = self._codes.get((ecodes.EV_KEY, event.code, ""))
            if button is None:
                return
            if event.value:  # 1 press, 2 auto-repeat
                self._latch.press(f"key:{event.code}", button)
            else:
                self._latch.release(f"key:{event.code}")
        elif event.type == ecodes.EV_ABS and event.code in self._axes:
            self._set_axis(event.code, event.value)

    def _set_axis(self, code: int, value: int) -> None:
        low, high = self._source.axis_range(code) or (-1, 1)
        centre = 0.5 * (low + high)
        threshold = self.parameters.axis_threshold * 0.5 * (high - low)
        for half, pressed in (
            (AXIS_NEGATIVE, value <= centre - threshold),
            (AXIS_POSITIVE, value >= centre + threshold),
        ):
            button: Button | None = self._codes.get((ecodes.EV_ABS, code, half))
            if button is None:
                continue
            if pressed:
                self._latch.press(f"abs:{code}{half}", button)
            else:
                self._latch.release(f"abs:{code}{half}")
