"""The button mapping of a gamepad read through Linux evdev."""

from __future__ import annotations

from dataclasses import dataclass

from evdev import ecodes

from cocarry.devices.button_mapping import ButtonMapping
from cocarry.devices.joystick_state import Button
from cocarry.errors import InvalidParameter
from cocarry.parameters import param

#: Suffixes turning an absolute axis into two pseudo-buttons: its negative and positive halves.
AXIS_NEGATIVE = "-"
AXIS_POSITIVE = "+"


@dataclass(frozen=True)
class GamepadMapping(ButtonMapping):
    """evdev code names -> logical buttons.

    Keys and buttons are named by their evdev code (``BTN_START``, ``BTN_TL``, ``KEY_UP``);
    an absolute axis is split into two halves by a sign suffix: ``ABS_HAT0Y-`` is the d-pad's
    up (evdev's y axis points down), ``ABS_HAT0X+`` its right. Defaults fit the Linux
    ``xpad``/``hid-generic`` layout of common gamepads (hat d-pad or ``BTN_DPAD_*``).
    """

    up: tuple[str, ...] = param(("ABS_HAT0Y-", "BTN_DPAD_UP"), "-", "d-pad up (Walk forward)")
    down: tuple[str, ...] = param(
        ("ABS_HAT0Y+", "BTN_DPAD_DOWN"), "-", "d-pad down (Walk backward)"
    )
    left: tuple[str, ...] = param(("ABS_HAT0X-", "BTN_DPAD_LEFT"), "-", "d-pad left (Turn left)")
    right: tuple[str, ...] = param(
        ("ABS_HAT0X+", "BTN_DPAD_RIGHT"), "-", "d-pad right (Turn right)"
    )
    side_left: tuple[str, ...] = param(("BTN_TL",), "-", "left shoulder: Side to the left")
    side_right: tuple[str, ...] = param(("BTN_TR",), "-", "right shoulder: Side to the right")
    leadership: tuple[str, ...] = param(("BTN_START",), "-", "start: take or give up the lead")

    def validate(self) -> None:
        super().validate()
        codes: dict[tuple[int, int, str], str] = {}
        for button in Button:
            for i, name in enumerate(getattr(self, button.value)):
                key = f"{button.value}[{i}]"
                resolved = resolve_code(name)
                if resolved is None:
                    raise InvalidParameter(
                        key,
                        name,
                        "an evdev key/button code name (BTN_*, KEY_*) or an axis "
                        "half (ABS_*- or ABS_*+)",
                    )
                if resolved in codes:
                    raise InvalidParameter(
                        key, name, f"a code not already mapped (same code as {codes[resolved]!r})"
                    )
                codes[resolved] = name

    def resolved(self) -> dict[tuple[int, int, str], Button]:
        """(event type, code, axis half or "") -> logical button."""
        out: dict[tuple[int, int, str], Button] = {}
        for button in Button:
            for name in getattr(self, button.value):
                resolved = resolve_code(name)
                if resolved is not None:
                    out[resolved] = button
        return out


def resolve_code(name: str) -> tuple[int, int, str] | None:
    """(EV_KEY, code, "") for a key name, (EV_ABS, code, "-"/"+") for an axis half, else None."""
    if name.startswith("ABS_") and name[-1:] in (AXIS_NEGATIVE, AXIS_POSITIVE):
        code = ecodes.ecodes.get(name[:-1])
        return None if code is None else (ecodes.EV_ABS, code, name[-1])
    if name.startswith(("BTN_", "KEY_")):
        code = ecodes.ecodes.get(name)
        return None if code is None else (ecodes.EV_KEY, code, "")
    return None
