"""A configurable mapping from physical keys (evdev codes, key names) to logical buttons."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Self

from cocarry.devices.joystick_state import Button
from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class ButtonMapping(Parameters):
    """Which physical keys press each logical :class:`Button`.

    Each field lists the physical names that press one logical button; a physical name may
    press at most one button. The names are device-specific: evdev code names for
    :class:`~cocarry.devices.GamepadMapping` (``BTN_START``, ``ABS_HAT0Y-``), key names for
    :class:`~cocarry.devices.KeyboardMapping` (``ArrowUp``, ``l``). A TOML table only needs
    the buttons it changes: :meth:`updated` and :meth:`from_toml` start from the defaults.
    """

    up: tuple[str, ...] = param((), "-", "physical names pressing d-pad up (Walk forward)")
    down: tuple[str, ...] = param((), "-", "physical names pressing d-pad down (Walk backward)")
    left: tuple[str, ...] = param((), "-", "physical names pressing d-pad left (Turn left)")
    right: tuple[str, ...] = param((), "-", "physical names pressing d-pad right (Turn right)")
    side_left: tuple[str, ...] = param((), "-", "physical names pressing Side to the left")
    side_right: tuple[str, ...] = param((), "-", "physical names pressing Side to the right")
    leadership: tuple[str, ...] = param((), "-", "physical names toggling the leadership")

    def validate(self) -> None:
        seen: dict[str, str] = {}
        for button in Button:
            for i, name in enumerate(getattr(self, button.value)):
                key = f"{button.value}[{i}]"
                if not name or name != name.strip():
                    raise InvalidParameter(key, name, "a non-empty name without spaces")
                normal = self.normalize(name)
                if normal in seen:
                    raise InvalidParameter(
                        key, name, f"a name not already mapped (it presses {seen[normal]!r})"
                    )
                seen[normal] = button.value

    @staticmethod
    def normalize(name: str) -> str:
        """Canonical spelling of a physical name; subclasses make it case-insensitive etc."""
        return name

    def buttons(self) -> dict[str, Button]:
        """Physical name (normalized) -> logical button."""
        return {
            self.normalize(name): button
            for button in Button
            for name in getattr(self, button.value)
        }

    def button_of(self, name: str) -> Button | None:
        """The logical button a physical name presses, or None if it is not mapped."""
        return self.buttons().get(self.normalize(name))

    def updated(
        self, table: dict[str, object], *, source: str | None = None, prefix: str = ""
    ) -> Self:
        """A copy with the buttons listed in ``table`` replaced (a TOML table's content).

        Raises:
            InvalidParameter: An unknown button, a name that is not a string, or a name
                mapped twice; the error names ``source`` and the dotted key.
        """
        return type(self).from_dict({**self.to_dict(), **table}, source=source, prefix=prefix)

    @classmethod
    def from_toml(cls, path: str | Path, table: str = "") -> Self:
        """Load from a TOML file, starting from the defaults.

        Args:
            path: The TOML file.
            table: Dotted name of the table holding the mapping, e.g. ``"devices.gamepad"``;
                empty for the top level. A missing table gives the defaults.
        """
        path = Path(path)
        with path.open("rb") as stream:
            try:
                data: object = tomllib.load(stream)
            except tomllib.TOMLDecodeError as exc:
                raise InvalidParameter(
                    table or "(file)", str(exc), "valid TOML", str(path)
                ) from None
        for part in table.split(".") if table else ():
            if not isinstance(data, dict):
                raise InvalidParameter(table, data, "a table", str(path))
            data = data.get(part, {})
        if not isinstance(data, dict):
            raise InvalidParameter(table, data, "a table", str(path))
        return cls().updated(data, source=str(path), prefix=table)
