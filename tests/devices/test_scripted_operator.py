"""The closed-loop scripted operator: each step holds its buttons until its condition holds."""

import pytest

from cocarry.devices.joystick_state import RELEASED, Button
from cocarry.devices.scripted_operator import OperatorStep, ScriptedOperator, parse_condition
from cocarry.errors import CocarryError, InvalidParameter

STEPS = (
    OperatorStep(pressed=("up",), until="x >= 1.0"),
    OperatorStep(pressed=("left",), until="elapsed >= 0.5 and yaw_deg > 80"),
    OperatorStep(pressed=(), until="t >= 3"),
)


def _scene(x=0.0, yaw_deg=0.0):
    return {"x": x, "y": 0.0, "yaw_deg": yaw_deg, "speed": 0.0, "yaw_rate_deg": 0.0}


def test_steps_follow_their_conditions_on_the_scene():
    op = ScriptedOperator(STEPS)
    assert op.read(0.0, _scene()).pressed == {Button.UP}
    assert op.read(0.5, _scene(x=0.99)).pressed == {Button.UP}
    # x reached: the next step starts at once, its elapsed time counted from now
    assert op.read(1.0, _scene(x=1.0)).pressed == {Button.LEFT}
    assert op.read(1.2, _scene(x=1.0, yaw_deg=90)).pressed == {Button.LEFT}  # elapsed 0.2
    assert op.read(1.5, _scene(x=1.0, yaw_deg=90)).pressed == frozenset()
    assert not op.finished
    assert op.read(3.0, _scene()) == RELEASED
    assert op.finished


def test_a_signal_the_host_does_not_give_is_a_clear_error():
    op = ScriptedOperator((OperatorStep(pressed=(), until="speed > 0.1"),))
    with pytest.raises(CocarryError, match="no signal 'speed'"):
        op.read(0.0, {"x": 0.0})


@pytest.mark.parametrize("text", ["height > 1", "x => 1", "x > one", "x > 1 or y < 2"])
def test_malformed_conditions_are_refused(text):
    with pytest.raises(InvalidParameter, match="SIGNAL OP NUMBER"):
        parse_condition(text)
