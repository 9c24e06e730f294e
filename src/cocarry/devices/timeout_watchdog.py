"""Declares an input lost when no message arrived within a timeout."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import JoystickState
from cocarry.parameters import Parameters, param

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class TimeoutWatchdogParameters(Parameters):
    """Parameters of :class:`TimeoutWatchdog`."""

    timeout_s: float = param(
        0.5,
        "s",
        "silence after which the input is lost; the web page sends its state every 0.1 s",
        gt=0.0,
        le=60.0,
    )


class TimeoutWatchdog(InputDevice):
    """Wraps a device fed by messages; no message within ``timeout_s`` -> disconnected.

    The host calls :meth:`kick` whenever a message from the source arrives (any valid
    message counts, a heartbeat included). Between kicks :meth:`read` passes the wrapped
    device's state through; once ``timeout_s`` has passed since the last kick it returns a
    disconnected state, so the leader planner goes to Stop and stays compliant. The loss is
    logged once, and so is the recovery at the next kick. The watchdog times against its own
    ``clock`` (wall time by default), not the simulation time passed to :meth:`read`, since
    messages arrive in wall time.

    It suits sources that talk continuously (a web page, a network link). An evdev gamepad
    is silent while nothing changes: do not wrap it, its unplugging is detected directly.

    Args:
        device: The wrapped device.
        parameters: The timeout.
        clock: Monotonic time in [s]; tests pass a fake one.
    """

    def __init__(
        self,
        device: InputDevice,
        parameters: TimeoutWatchdogParameters | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.device = device
        self.parameters = parameters if parameters is not None else TimeoutWatchdogParameters()
        self._clock = clock
        self._last_kick = clock()
        self._timed_out = False
        self.losses = 0  # number of timeouts so far, for telemetry

    def kick(self) -> None:
        """A message from the source arrived now."""
        self._last_kick = self._clock()
        if self._timed_out:
            self._timed_out = False
            logger.info("input recovered: messages arrive again")

    @property
    def timed_out(self) -> bool:
        """Whether the source has been silent for more than the timeout (as of now)."""
        self._check()
        return self._timed_out

    @property
    def silence_s(self) -> float:
        """Time since the last message [s]."""
        return self._clock() - self._last_kick

    def read(self, t: float, observation: Mapping[str, Any] | None = None) -> JoystickState:
        state = self.device.read(t, observation or {})
        self._check()
        if self._timed_out:
            return JoystickState(connected=False)
        return state

    def reset(self) -> None:
        self.device.reset()
        self._last_kick = self._clock()
        self._timed_out = False

    def _check(self) -> None:
        if not self._timed_out and self.silence_s > self.parameters.timeout_s:
            self._timed_out = True
            self.losses += 1
            logger.warning(
                "input lost: no message for %.3f s (timeout %.3f s)",
                self.silence_s,
                self.parameters.timeout_s,
            )
