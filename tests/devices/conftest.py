"""Fixtures of the device tests: a GamepadEventSource fed with synthetic evdev events."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import pytest
from evdev import InputEvent, ecodes

from cocarry.devices import GamepadEventSource


class FakeEventSource(GamepadEventSource):
    """A plugged-in or unplugged fake gamepad with a queue of events."""

    def __init__(self, plugged: bool = True) -> None:
        self.plugged = plugged
        self.queue: list[InputEvent] = []
        self.keys: set[int] = set()  # state the kernel would report on resync
        self.axes: dict[int, int] = {ecodes.ABS_HAT0X: 0, ecodes.ABS_HAT0Y: 0}
        self.ranges: dict[int, tuple[int, int]] = {}
        self.opens = 0
        self.is_open = False

    def push(self, *events: InputEvent) -> None:
        self.queue.extend(events)

    def open(self) -> bool:
        self.opens += 1
        self.is_open = self.plugged
        return self.plugged

    def read_events(self) -> Sequence[InputEvent]:
        if not self.plugged:
            raise OSError(19, "No such device")
        out, self.queue = self.queue, []
        return out

    def snapshot(self) -> tuple[set[int], dict[int, int]]:
        if not self.plugged:
            raise OSError(19, "No such device")
        return set(self.keys), dict(self.axes)

    def axis_range(self, code: int) -> tuple[int, int] | None:
        return self.ranges.get(code)

    def close(self) -> None:
        self.is_open = False


@pytest.fixture
def make_source() -> Callable[..., FakeEventSource]:
    return FakeEventSource


@pytest.fixture
def source() -> FakeEventSource:
    return FakeEventSource()
