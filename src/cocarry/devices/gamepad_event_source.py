"""Where a gamepad's evdev events come from: the seam between the gamepad logic and Linux."""

from __future__ import annotations

import contextlib
import os
from abc import ABC, abstractmethod
from collections.abc import Sequence

import evdev
from evdev import ecodes

#: evdev's gamepad button block (BTN_SOUTH ... BTN_THUMBR), which tells a gamepad apart.
_GAMEPAD_BUTTONS = range(ecodes.BTN_GAMEPAD, ecodes.BTN_THUMBR + 1)


class GamepadEventSource(ABC):
    """A non-blocking stream of evdev events from one device, which may disappear.

    :class:`~cocarry.devices.EvdevGamepad` only talks to this interface; tests implement it
    with synthetic :class:`evdev.InputEvent` s, :class:`EvdevEventSource` with the kernel.
    """

    @abstractmethod
    def open(self) -> bool:
        """Try to (re)open the device; True on success. Must not block."""

    @abstractmethod
    def read_events(self) -> Sequence[evdev.InputEvent]:
        """Events queued since the previous call, possibly none; never blocks.

        Raises:
            OSError: The device is gone (unplugged).
        """

    @abstractmethod
    def snapshot(self) -> tuple[set[int], dict[int, int]]:
        """Current state: (codes of the keys held, value of every absolute axis by code).

        Used on connection and after the kernel dropped events (``SYN_DROPPED``).

        Raises:
            OSError: The device is gone.
        """

    def axis_range(self, code: int) -> tuple[int, int] | None:
        """(minimum, maximum) of an absolute axis, or None if unknown (taken as -1..1)."""
        return None

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release the device."""

    @property
    def name(self) -> str:
        """Human-readable device name, for logs."""
        return type(self).__name__


class EvdevEventSource(GamepadEventSource):
    """A gamepad under ``/dev/input/event*``, opened by path or found by scanning.

    Args:
        path: Device node, e.g. ``/dev/input/event5``; None to take the first gamepad found
            (a device with buttons of evdev's gamepad block) whose name contains
            ``name_contains``.
        name_contains: Case-insensitive filter on the device name when scanning.
    """

    def __init__(self, path: str | None = None, name_contains: str = "") -> None:
        self._path = path
        self._name_contains = name_contains.lower()
        self._device: evdev.InputDevice | None = None

    def open(self) -> bool:
        self.close()
        candidates = [self._path] if self._path else evdev.list_devices()
        for candidate in candidates:
            try:
                device = evdev.InputDevice(candidate)
            except OSError:
                continue
            keys = device.capabilities(absinfo=False).get(ecodes.EV_KEY, [])
            is_pad = self._path is not None or any(code in _GAMEPAD_BUTTONS for code in keys)
            if is_pad and self._name_contains in device.name.lower():
                self._device = device
                return True
            device.close()
        return False

    def read_events(self) -> Sequence[evdev.InputEvent]:
        if self._device is None:
            raise OSError("gamepad not open")
        try:
            return list(self._device.read())
        except BlockingIOError:
            return []

    def snapshot(self) -> tuple[set[int], dict[int, int]]:
        if self._device is None:
            raise OSError("gamepad not open")
        keys = set(self._device.active_keys())
        axes = {
            code: self._device.absinfo(code).value
            for code in self._device.capabilities(absinfo=False).get(ecodes.EV_ABS, [])
        }
        return keys, axes

    def axis_range(self, code: int) -> tuple[int, int] | None:
        if self._device is None:
            return None
        try:
            info = self._device.absinfo(code)
        except OSError:
            return None
        return info.min, info.max

    def close(self) -> None:
        if self._device is not None:
            with contextlib.suppress(OSError):
                self._device.close()
            self._device = None

    @property
    def name(self) -> str:
        if self._device is not None:
            return f"{self._device.name} ({os.fsdecode(self._device.path)})"
        return self._path or "gamepad"
