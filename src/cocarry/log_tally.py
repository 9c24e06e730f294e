"""The command line's logging: one line per episode at the chosen level, a tally at the end."""

from __future__ import annotations

import logging
import sys
from collections import Counter

_FORMAT = "%(levelname)s %(name)s: %(message)s"


class LogTally(logging.Handler):
    """Counts every record it sees, by logger and level, printing none.

    The console shows the records at or above the level the user chose (``-q``: errors,
    default: warnings, ``-v``: events, ``-vv``: details); the tally says at the end how many
    records of each kind there were, so the hidden ones are not lost without a word.
    """

    def __init__(self) -> None:
        super().__init__(level=logging.DEBUG)
        self.counts: Counter[tuple[str, int]] = Counter()

    def emit(self, record: logging.LogRecord) -> None:
        self.counts[(record.name, record.levelno)] += 1

    def summary(self, shown_level: int) -> str | None:
        """One line: how many records were shown, how many hidden and from where."""
        shown = sum(n for (_, level), n in self.counts.items() if level >= shown_level)
        hidden = Counter(
            {name: n for (name, level), n in self.counts.items() if level < shown_level}
        )
        if not hidden:
            return None
        names = ", ".join(
            f"{name.removeprefix('cocarry.')} {n}" for name, n in hidden.most_common(3)
        )
        more = ", ..." if len(hidden) > 3 else ""
        above = f"{shown} shown above, " if shown else ""
        return f"log: {above}{sum(hidden.values())} not shown ({names}{more}; -v shows them)"


def configure_logging(verbosity: int) -> tuple[LogTally, int]:
    """Set up the ``cocarry`` loggers for a command; returns the tally and the shown level.

    Args:
        verbosity: -1 (``-q``), 0 (default), 1 (``-v``), 2 or more (``-vv``).
    """
    shown = {-1: logging.ERROR, 0: logging.WARNING, 1: logging.INFO}.get(
        max(-1, verbosity), logging.DEBUG
    )
    root = logging.getLogger("cocarry")
    for handler in list(root.handlers):
        if isinstance(handler, LogTally) or getattr(handler, "_cocarry_console", False):
            root.removeHandler(handler)
    console = logging.StreamHandler(sys.stderr)
    console.setLevel(shown)
    console.setFormatter(logging.Formatter(_FORMAT))
    console._cocarry_console = True  # type: ignore[attr-defined]
    tally = LogTally()
    root.addHandler(console)
    root.addHandler(tally)
    root.setLevel(min(shown, logging.INFO))
    return tally, shown


def reset_logging() -> None:
    """Remove what :func:`configure_logging` added (a command run in-process, e.g. a test)."""
    root = logging.getLogger("cocarry")
    for handler in list(root.handlers):
        if isinstance(handler, LogTally) or getattr(handler, "_cocarry_console", False):
            root.removeHandler(handler)
    root.setLevel(logging.NOTSET)
