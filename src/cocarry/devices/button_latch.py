"""Held logical buttons, with taps shorter than a control tick kept until they are read."""

from __future__ import annotations

from cocarry.devices.joystick_state import Button


class ButtonLatch:
    """Tracks which logical buttons are held, from press and release events.

    A button pressed and released between two reads (a tap shorter than a control tick, or two
    web messages arriving in one tick) is still reported by the next :meth:`take`, once, so a
    leadership tap is never lost. Several physical keys may press the same button: it is held
    while any of them is.
    """

    def __init__(self) -> None:
        self._held: dict[str, Button] = {}
        self._tapped: set[Button] = set()

    def press(self, physical: str, button: Button) -> None:
        """A physical key mapped to ``button`` went down (repeats are harmless)."""
        self._held[physical] = button
        self._tapped.add(button)

    def release(self, physical: str) -> None:
        """A physical key went up (unknown keys are ignored)."""
        self._held.pop(physical, None)

    def clear(self) -> None:
        """Forget every held and tapped button (device lost, state resynchronised)."""
        self._held.clear()
        self._tapped.clear()

    @property
    def held(self) -> frozenset[Button]:
        """Buttons held right now."""
        return frozenset(self._held.values())

    @property
    def held_keys(self) -> frozenset[str]:
        """Physical keys held right now."""
        return frozenset(self._held)

    def take(self) -> frozenset[Button]:
        """Buttons held now or pressed since the previous call."""
        out = self.held | self._tapped
        self._tapped.clear()
        return out
