"""Where a live run is logged: one row per control tick, plus events."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping


class SessionLog(ABC):
    """A run log open for appending while the run goes on.

    Implementations must keep what they were given when the process dies: rows handed to
    :meth:`append` reach the operating system within a fraction of a second (so a killed
    server loses at most the last ~0.1 s), :meth:`event` reaches it at once.
    """

    @abstractmethod
    def append(self, row: Mapping[str, float | str]) -> None:
        """One control tick's telemetry."""

    @abstractmethod
    def event(self, time_s: float, kind: str, detail: str = "") -> None:
        """A discrete event at simulation time ``time_s`` [s] (input lost, role switch, ...)."""

    @abstractmethod
    def close(self) -> None:
        """Flush and close; later calls are ignored."""

    def rotate(self, name: str) -> None:  # noqa: B027 - optional hook
        """Start a new log (a reset or another scenario): the previous one is closed."""


class NullSessionLog(SessionLog):
    """Logs nothing (tests, benchmarks); keeps the events in memory for inspection."""

    def __init__(self) -> None:
        self.rows = 0
        self.events: list[tuple[float, str, str]] = []

    def append(self, row: Mapping[str, float | str]) -> None:
        self.rows += 1

    def event(self, time_s: float, kind: str, detail: str = "") -> None:
        self.events.append((time_s, kind, detail))

    def close(self) -> None:
        pass
