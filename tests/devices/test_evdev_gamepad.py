import logging

import pytest
from evdev import InputEvent, ecodes

from cocarry.devices import (
    Button,
    EvdevGamepad,
    EvdevGamepadParameters,
    GamepadMapping,
    JoystickState,
)


def key(code: int, value: int) -> InputEvent:
    return InputEvent(0, 0, ecodes.EV_KEY, code, value)


def hat(code: int, value: int) -> InputEvent:
    return InputEvent(0, 0, ecodes.EV_ABS, code, value)


def syn(code: int = ecodes.SYN_REPORT) -> InputEvent:
    return InputEvent(0, 0, ecodes.EV_SYN, code, 0)


@pytest.fixture
def pad(source) -> EvdevGamepad:
    return EvdevGamepad(source=source)


def test_hat_dpad_maps_to_directions(pad, source):
    source.push(hat(ecodes.ABS_HAT0Y, -1), syn())
    assert pad.read(0.0, {}) == JoystickState(frozenset({Button.UP}))
    source.push(hat(ecodes.ABS_HAT0Y, 1), syn())
    assert pad.read(0.005, {}).pressed == {Button.DOWN}
    source.push(hat(ecodes.ABS_HAT0Y, 0), hat(ecodes.ABS_HAT0X, -1), syn())
    assert pad.read(0.010, {}).pressed == {Button.LEFT}
    source.push(hat(ecodes.ABS_HAT0X, 1), hat(ecodes.ABS_HAT0Y, -1), syn())
    assert pad.read(0.015, {}).pressed == {Button.RIGHT, Button.UP}  # Walk/Turn
    source.push(hat(ecodes.ABS_HAT0X, 0), hat(ecodes.ABS_HAT0Y, 0), syn())
    assert pad.read(0.020, {}) == JoystickState()


def test_buttons_and_leadership_key(pad, source):
    source.push(key(ecodes.BTN_TL, 1), syn())
    assert pad.read(0.0, {}).pressed == {Button.SIDE_LEFT}
    source.push(key(ecodes.BTN_TL, 2), syn())  # auto-repeat keeps it held
    assert pad.read(0.005, {}).pressed == {Button.SIDE_LEFT}
    source.push(key(ecodes.BTN_TL, 0), key(ecodes.BTN_TR, 1), syn())
    assert pad.read(0.010, {}).pressed == {Button.SIDE_RIGHT}
    source.push(key(ecodes.BTN_TR, 0), key(ecodes.BTN_START, 1), syn())
    assert pad.read(0.015, {}).pressed == {Button.LEADERSHIP}
    source.push(key(ecodes.BTN_START, 0), syn())
    assert pad.read(0.020, {}).pressed == frozenset()


def test_dpad_buttons_variant(pad, source):
    source.push(key(ecodes.BTN_DPAD_UP, 1), syn())
    assert pad.read(0.0, {}).pressed == {Button.UP}


def test_tap_within_one_tick_is_reported_once(pad, source):
    source.push(key(ecodes.BTN_START, 1), syn(), key(ecodes.BTN_START, 0), syn())
    assert pad.read(0.0, {}).pressed == {Button.LEADERSHIP}
    assert pad.read(0.005, {}).pressed == frozenset()


def test_unmapped_codes_are_ignored(pad, source):
    source.push(key(ecodes.BTN_SOUTH, 1), hat(ecodes.ABS_X, 0), syn())
    assert pad.read(0.0, {}) == JoystickState()


def test_stick_axis_with_range_and_threshold(source):
    mapping = GamepadMapping().updated({"up": ["ABS_Y-"], "down": ["ABS_Y+"]})
    pad = EvdevGamepad(EvdevGamepadParameters(axis_threshold=0.5, mapping=mapping), source)
    source.ranges[ecodes.ABS_Y] = (0, 255)
    source.push(hat(ecodes.ABS_Y, 128), syn())
    assert pad.read(0.0, {}).pressed == frozenset()
    source.push(hat(ecodes.ABS_Y, 10), syn())
    assert pad.read(0.005, {}).pressed == {Button.UP}
    source.push(hat(ecodes.ABS_Y, 200), syn())
    assert pad.read(0.010, {}).pressed == {Button.DOWN}


def test_syn_dropped_discards_until_report_then_resyncs(pad, source):
    pad.read(0.0, {})
    source.keys = {ecodes.BTN_TR}
    source.push(syn(ecodes.SYN_DROPPED), key(ecodes.BTN_TL, 1), syn())
    assert pad.read(0.005, {}).pressed == {Button.SIDE_RIGHT}


def test_initial_state_read_on_connection(source):
    source.keys = {ecodes.BTN_TL}
    source.axes[ecodes.ABS_HAT0Y] = -1
    pad = EvdevGamepad(source=source)
    assert pad.read(0.0, {}).pressed == {Button.SIDE_LEFT, Button.UP}


def test_hot_plug_unplug_and_replug(pad, source, caplog):
    caplog.set_level(logging.INFO, logger="cocarry.devices.evdev_gamepad")
    source.push(hat(ecodes.ABS_HAT0Y, -1), syn())
    assert pad.read(0.0, {}).pressed == {Button.UP}
    assert pad.connected
    source.plugged = False
    for i in range(200):  # 1 s at 200 Hz
        state = pad.read(0.005 * (i + 1), {})
        assert state == JoystickState(connected=False)
    assert not pad.connected
    losses = [r for r in caplog.records if "lost" in r.getMessage()]
    assert len(losses) == 1
    opens_before = source.opens
    assert opens_before <= 1 + 3  # retried every reconnect_period_s, not every tick
    source.plugged = True
    source.axes[ecodes.ABS_HAT0Y] = 0
    state = pad.read(1.6, {})
    assert state.connected
    assert state.pressed == frozenset()  # the held UP was forgotten
    assert len([r for r in caplog.records if "reconnected" in r.getMessage()]) == 1
    source.push(key(ecodes.BTN_START, 1), syn())
    assert pad.read(1.605, {}).pressed == {Button.LEADERSHIP}


def test_absent_at_start_logged_once_and_found_later(make_source, caplog):
    caplog.set_level(logging.INFO, logger="cocarry.devices.evdev_gamepad")
    source = make_source(plugged=False)
    pad = EvdevGamepad(EvdevGamepadParameters(reconnect_period_s=0.1), source)
    for i in range(100):
        assert not pad.read(0.005 * i, {}).connected
    assert len([r for r in caplog.records if "not found" in r.getMessage()]) == 1
    assert 4 <= source.opens <= 6
    source.plugged = True
    t = 0.5
    while not pad.read(t, {}).connected:
        t += 0.005
    assert t <= 0.5 + 0.1 + 1e-9
    assert len([r for r in caplog.records if "gamepad connected" in r.getMessage()]) == 1


def test_read_error_mid_stream_is_a_loss(pad, source):
    pad.read(0.0, {})

    def broken():
        raise OSError(5, "Input/output error")

    source.read_events = broken  # type: ignore[method-assign]
    assert pad.read(0.005, {}) == JoystickState(connected=False)
    assert not source.is_open
