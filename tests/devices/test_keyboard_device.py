import logging

from cocarry.devices import Button, JoystickState, KeyboardDevice, KeyboardParameters


def test_key_down_up():
    kb = KeyboardDevice()
    assert kb.key_down("ArrowUp")
    assert not kb.key_down("x")
    assert kb.read(0.0).pressed == {Button.UP}
    kb.key_down("ArrowLeft")
    assert kb.read(0.005).pressed == {Button.UP, Button.LEFT}
    kb.key_up("ArrowUp")
    kb.key_up("ArrowLeft")
    assert kb.read(0.010) == JoystickState()


def test_two_keys_for_one_button_hold_it_until_both_released():
    kb = KeyboardDevice()
    kb.key_down("w")
    kb.key_down("ArrowUp")
    kb.key_up("w")
    assert kb.read(0.0).pressed == {Button.UP}
    kb.key_up("ArrowUp")
    assert kb.read(0.005).pressed == frozenset()


def test_set_keys_full_state_and_latched_tap():
    kb = KeyboardDevice()
    kb.set_keys(["ArrowDown", "pad:4"])
    assert kb.read(0.0).pressed == {Button.DOWN, Button.SIDE_LEFT}
    kb.set_keys(["L"])  # leadership tapped...
    kb.set_keys([])  # ...and released before the next tick
    assert kb.read(0.005).pressed == {Button.LEADERSHIP}
    assert kb.read(0.010).pressed == frozenset()


def test_terminal_tap_holds_then_releases():
    kb = KeyboardDevice(KeyboardParameters(tap_hold_s=0.5))
    kb.tap("w", 1.0)
    assert kb.read(1.2).pressed == {Button.UP}
    kb.tap("w", 1.3)  # auto-repeat
    assert kb.read(1.7).pressed == {Button.UP}
    assert kb.read(1.81).pressed == frozenset()


def test_disconnection_releases_and_logs_once(caplog):
    caplog.set_level(logging.INFO, logger="cocarry.devices.keyboard_device")
    kb = KeyboardDevice()
    kb.key_down("ArrowUp")
    kb.set_connected(False)
    kb.set_connected(False)
    assert kb.read(0.0) == JoystickState(connected=False)
    kb.set_connected(True)
    assert kb.read(0.005) == JoystickState()
    messages = [r.getMessage() for r in caplog.records]
    assert messages == ["keyboard input lost", "keyboard input recovered"]
