"""The button mapping of a keyboard (browser key names, terminal keys, browser gamepads)."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.devices.button_mapping import ButtonMapping
from cocarry.parameters import param


@dataclass(frozen=True)
class KeyboardMapping(ButtonMapping):
    """Key names -> logical buttons.

    Key names follow the browser's ``KeyboardEvent.key`` (``ArrowUp``, ``w``, ``Shift``);
    single characters match case-insensitively, so Shift or Caps Lock do not change the
    mapping. The web page reports the buttons of a browser gamepad (W3C "standard" layout) as
    ``pad:N``, N the button index: 12-15 the d-pad, 4/5 the shoulders, 9 start.
    """

    up: tuple[str, ...] = param(("ArrowUp", "w", "pad:12"), "-", "d-pad up (Walk forward)")
    down: tuple[str, ...] = param(("ArrowDown", "s", "pad:13"), "-", "d-pad down (Walk backward)")
    left: tuple[str, ...] = param(("ArrowLeft", "a", "pad:14"), "-", "d-pad left (Turn left)")
    right: tuple[str, ...] = param(("ArrowRight", "d", "pad:15"), "-", "d-pad right (Turn right)")
    side_left: tuple[str, ...] = param(("q", "pad:4"), "-", "Side to the left")
    side_right: tuple[str, ...] = param(("e", "pad:5"), "-", "Side to the right")
    leadership: tuple[str, ...] = param(("l", "pad:9"), "-", "take or give up the leadership")

    @staticmethod
    def normalize(name: str) -> str:
        return name.lower() if len(name) == 1 else name
