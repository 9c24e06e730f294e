"""The run loop every simulation host shares; a host implements one control tick."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from typing import Any

import pandas as pd
from mypy_extensions import mypyc_attr

from cocarry._compiled import handle_signals
from cocarry.analysis.run_log import RunRecorder
from cocarry.scenario.scenario import Scenario
from cocarry.simulation.run_monitor import RunMonitor


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class SimulationHost(ABC):
    """Steps a scenario until it ends, recording one log row per control tick.

    Subclasses set ``scenario``, ``recorder``, ``monitor``, ``period_s``, ``step_index`` and
    ``done``, and implement :meth:`step`.
    """

    scenario: Scenario
    recorder: RunRecorder
    monitor: RunMonitor
    period_s: float
    step_index: int
    done: bool

    @property
    def time_s(self) -> float:
        return self.step_index * self.period_s

    @property
    def collisions(self) -> int:
        """Collision onsets so far."""
        return self.monitor.collisions

    @property
    def goal_time_s(self) -> float | None:
        """Time of the table's last entry into the goal region, if it is in it."""
        return self.monitor.goal_time_s

    @abstractmethod
    def step(self) -> None:
        """Advance one control tick and record it."""

    def frame(self) -> pd.DataFrame:
        """The run's log so far, in the log schema."""
        return self.recorder.frame()

    def run(self, progress: Callable[[float], Any] | None = None) -> None:
        """Step until the run ends; ``progress`` gets the fraction done now and then."""
        total = self.scenario.duration_s
        next_report = 0.0
        while not self.done:
            self.step()
            # Compiled (make fast), this loop would not stop for Ctrl-C or SIGTERM by itself.
            handle_signals()
            if progress is not None and self.time_s >= next_report:
                progress(min(self.time_s / total, 1.0))
                next_report += total / 50.0
        if progress is not None:
            progress(1.0)
