import logging

import pytest

from cocarry.devices import (
    Button,
    JoystickState,
    KeyboardDevice,
    TimeoutWatchdog,
    TimeoutWatchdogParameters,
)
from cocarry.errors import InvalidParameter


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_times_out_after_silence_and_recovers(caplog):
    caplog.set_level(logging.INFO, logger="cocarry.devices.timeout_watchdog")
    clock = FakeClock()
    kb = KeyboardDevice()
    dog = TimeoutWatchdog(kb, TimeoutWatchdogParameters(timeout_s=0.3), clock)
    kb.key_down("ArrowUp")
    for _ in range(30):  # 0.30 s of silence: still fine (strictly more is a loss)
        assert dog.read(0.0).pressed == {Button.UP}
        clock.now += 0.01
    clock.now += 0.005
    for _ in range(100):
        assert dog.read(0.0) == JoystickState(connected=False)
        clock.now += 0.01
    assert dog.losses == 1
    dog.kick()
    assert dog.read(0.0).pressed == {Button.UP}
    messages = [r.getMessage() for r in caplog.records]
    assert len(messages) == 2
    assert messages[0].startswith("input lost")
    assert messages[1].startswith("input recovered")


def test_kicks_keep_it_alive():
    clock = FakeClock()
    dog = TimeoutWatchdog(KeyboardDevice(), TimeoutWatchdogParameters(timeout_s=0.1), clock)
    for _ in range(1000):
        clock.now += 0.09
        dog.kick()
        assert dog.read(0.0).connected
    assert dog.losses == 0


def test_wrapped_disconnection_passes_through():
    clock = FakeClock()
    kb = KeyboardDevice()
    dog = TimeoutWatchdog(kb, clock=clock)
    kb.set_connected(False)
    assert not dog.read(0.0).connected
    assert not dog.timed_out


def test_reset_rearms():
    clock = FakeClock()
    dog = TimeoutWatchdog(KeyboardDevice(), TimeoutWatchdogParameters(timeout_s=0.1), clock)
    clock.now += 1.0
    assert dog.timed_out
    dog.reset()
    assert not dog.timed_out


@pytest.mark.parametrize("value", [0.0, -1.0, 61.0, "1"])
def test_invalid_timeout(value):
    with pytest.raises(InvalidParameter, match="timeout_s"):
        TimeoutWatchdogParameters.from_dict({"timeout_s": value}, source="s.toml")
