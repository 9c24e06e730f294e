"""One kind of safety intervention: a per-tick flag, and an event logged when it starts and ends."""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass

log = logging.getLogger("cocarry.safety")


@dataclass(frozen=True, slots=True)
class SafetyEvent:
    """An intervention episode that started (``started`` True) or ended, at ``time_s`` [s]."""

    time_s: float
    name: str
    started: bool
    detail: str


class Intervention:
    """Tracks one intervention (a log column) and logs its episodes, not every tick.

    An episode starts on the first active tick and ends once the flag has stayed inactive for
    ``release_ticks`` ticks, so a limit riding on its bound logs two lines, not hundreds.

    Args:
        name: Stable name; the log column is this name.
        meaning: What the intervention does, for the event text.
        release_ticks: Inactive ticks that end an episode.
        events: The supervisor's event list, appended to.
    """

    def __init__(
        self, name: str, meaning: str, release_ticks: int, events: list[SafetyEvent]
    ) -> None:
        self.name = name
        self.meaning = meaning
        self.release_ticks = max(1, release_ticks)
        self.active = False
        self.episode = False
        self.episodes = 0
        self._inactive = 0
        self._events = events

    def update(
        self,
        time_s: float,
        active: bool,
        detail: Callable[[], str] | str | None = None,
        value: float = math.nan,
    ) -> None:
        """Set this tick's flag; log an episode's start and end.

        ``detail`` gives the event's text: a function, or a format string applied to
        ``value``. It is used only when an event is logged (at control rate, formatting it,
        or even making a closure for it, every tick would cost more than the check itself).
        """
        if not active and not self.episode:  # the usual tick: nothing to do
            self.active = False
            return
        self.active = active
        if active:
            self._inactive = 0
            if not self.episode:
                self.episode = True
                self.episodes += 1
                text = _text(detail, value)
                self._events.append(SafetyEvent(time_s, self.name, True, text))
                log.warning("t=%.3f s: safety: %s (%s) %s", time_s, self.name, self.meaning, text)
        elif self.episode:
            self._inactive += 1
            if self._inactive >= self.release_ticks:
                self.episode = False
                text = _text(detail, value)
                self._events.append(SafetyEvent(time_s, self.name, False, text))
                log.warning("t=%.3f s: safety: %s ended %s", time_s, self.name, text)


def _text(detail: Callable[[], str] | str | None, value: float) -> str:
    if detail is None:
        return ""
    if isinstance(detail, str):
        return detail.format(value)
    return detail()
