"""Timing statistics of the real-time loop: how much of each period the work takes."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class LoopStatistics:
    """Per-tick work durations and lateness, over a sliding window.

    Attributes:
        period_s: Control period [s].
        window: Number of ticks kept.
    """

    period_s: float
    window: int = 2000
    ticks: int = 0
    overruns: int = 0  # ticks whose work alone exceeded the period
    late_ticks: int = 0  # ticks that started more than one period after their deadline
    frames: int = 0
    _work: list[float] = field(default_factory=list)
    _lateness: list[float] = field(default_factory=list)

    def record(self, work_s: float, lateness_s: float) -> None:
        """One tick: its work duration [s] and how late it started [s]."""
        self.ticks += 1
        if work_s > self.period_s:
            self.overruns += 1
        if lateness_s > self.period_s:
            self.late_ticks += 1
        self._work.append(work_s)
        self._lateness.append(lateness_s)
        if len(self._work) > self.window:
            del self._work[: len(self._work) - self.window]
            del self._lateness[: len(self._lateness) - self.window]

    def summary(self) -> dict[str, float]:
        """Budget used (work / period) mean, p99 and max; lateness p99 [s]; counters."""
        if not self._work:
            return {"ticks": 0.0}
        work = np.asarray(self._work)
        lateness = np.asarray(self._lateness)
        return {
            "ticks": float(self.ticks),
            "budget_mean": float(work.mean() / self.period_s),
            "budget_p99": float(np.percentile(work, 99) / self.period_s),
            "budget_max": float(work.max() / self.period_s),
            "lateness_p99_s": float(np.percentile(lateness, 99)),
            "overruns": float(self.overruns),
            "late_ticks": float(self.late_ticks),
            "frames": float(self.frames),
        }
