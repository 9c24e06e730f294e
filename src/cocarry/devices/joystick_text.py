"""A joystick state as one word of the log (``up+left``, ``released``...), and back."""

from __future__ import annotations

from cocarry.devices.joystick_state import DISCONNECTED, RELEASED, Button, JoystickState
from cocarry.errors import InvalidParameter

_TEXTS: dict[JoystickState, str] = {}


def joystick_text(joystick: JoystickState) -> str:
    """Pressed buttons joined by '+' (in the order of :class:`Button`), 'released' or
    'disconnected'."""
    text = _TEXTS.get(joystick)
    if text is None:
        if not joystick.connected:
            text = "disconnected"
        elif not joystick.pressed:
            text = "released"
        else:
            text = "+".join(b.value for b in Button if b in joystick.pressed)
        _TEXTS[joystick] = text
    return text


def parse_joystick_text(text: str) -> JoystickState:
    """The state :func:`joystick_text` wrote; 'none' (not recorded) is a released joystick.

    Raises:
        InvalidParameter: A word that is not a button.
    """
    if text in ("released", "none", ""):
        return RELEASED
    if text == "disconnected":
        return DISCONNECTED
    names = {b.value: b for b in Button}
    pressed = []
    for word in text.split("+"):
        if word not in names:
            raise InvalidParameter("joystick", text, "buttons " + ", ".join(names) + " joined by +")
        pressed.append(names[word])
    return JoystickState(frozenset(pressed))
