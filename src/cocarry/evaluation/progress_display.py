"""Progress of an evaluation on the terminal: runs and episodes done, rate, time left."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressDisplay:
    """Redrawn in place on a terminal; on a pipe or a file, a line every tenth of the work.

    Args:
        total_runs: Runs (episode x follower) of the whole evaluation.
        runs_per_episode: Followers per episode.
        already: Runs finished before, per episode index (a resumed evaluation); not counted
            in the rate.
        stream: Where to write (standard error by default).
        quiet: Write nothing.
    """

    def __init__(
        self,
        total_runs: int,
        runs_per_episode: int,
        already: dict[int, int] | None = None,
        stream: TextIO | None = None,
        quiet: bool = False,
    ) -> None:
        self.total = total_runs
        self.per_episode = max(1, runs_per_episode)
        self._per_episode_done: dict[int, int] = dict(already or {})
        self.already = sum(self._per_episode_done.values())
        self.done = self.already
        self.stream = stream if stream is not None else sys.stderr
        self.quiet = quiet
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._start = time.perf_counter()
        self._last_tenth = -1

    def text(self) -> str:
        elapsed = time.perf_counter() - self._start
        new = self.done - self.already
        rate = new / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else float("nan")
        remaining = "?" if left != left else _duration(left)
        episodes = sum(1 for n in self._per_episode_done.values() if n >= self.per_episode)
        return (
            f"episodes {episodes}/{self.total // self.per_episode} "
            f"(runs {self.done}/{self.total}), {rate * 60.0 / self.per_episode:.1f} episodes/min, "
            f"{remaining} left"
        )

    def advance(self, episode: int) -> None:
        """One run of ``episode`` finished."""
        self._per_episode_done[episode] = self._per_episode_done.get(episode, 0) + 1
        self.done += 1
        if self.quiet:
            return
        if self.tty:
            self.stream.write("\r" + self.text().ljust(78))
            if self.done >= self.total:
                self.stream.write("\n")
        else:
            tenth = int(10 * self.done / max(1, self.total))
            if tenth == self._last_tenth:
                return
            self._last_tenth = tenth
            self.stream.write(self.text() + "\n")
        self.stream.flush()


def _duration(seconds: float) -> str:
    seconds = max(0.0, seconds)
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.1f} h"
