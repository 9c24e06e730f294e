"""Steps a live run at the control rate on the asyncio event loop, and emits frames."""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import Awaitable, Callable
from typing import Any

from cocarry.web.live_run import LiveRun
from cocarry.web.loop_statistics import LoopStatistics

logger = logging.getLogger(__name__)

#: Behind by more than this, the loop stops catching up and restarts its schedule.
_MAX_BACKLOG_S = 0.1


class RealtimeLoop:
    """Calls :meth:`LiveRun.tick` every ``period_s`` of wall time, and a frame callback.

    Deadlines are absolute (``start + k * period``), so sleep jitter does not accumulate and
    simulation time tracks wall time. A tick that starts late is run at once (catching up);
    when the loop is more than 0.1 s behind (a stalled machine) it drops the backlog,
    warns once per stall, and restarts the schedule: simulation time then lags wall time,
    it never runs faster than real time.

    Args:
        run: The live run.
        frame_rate_hz: Frames per second handed to ``on_frame``.
        on_frame: Called with the run's frame (its time counted in the tick's work).
        clock: Monotonic wall time in [s].
    """

    def __init__(
        self,
        run: LiveRun,
        frame_rate_hz: float,
        on_frame: Callable[[dict[str, Any]], Awaitable[None] | None],
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.run = run
        self.period_s = run.session.period_s
        self.frame_period_s = max(1.0 / frame_rate_hz, self.period_s)
        self.on_frame = on_frame
        self.clock = clock
        self.statistics = LoopStatistics(self.period_s)
        self._stop = asyncio.Event()
        self._stalled = False

    def stop(self) -> None:
        """Ask the loop to end after the current tick."""
        self._stop.set()

    async def run_forever(self) -> None:
        """Run until :meth:`stop`."""
        start = self.clock()
        k = 0
        next_frame = start
        while not self._stop.is_set():
            deadline = start + k * self.period_s
            now = self.clock()
            if now < deadline:
                await asyncio.sleep(deadline - now)
                now = self.clock()
            else:
                await asyncio.sleep(0)  # let the server read messages between ticks
            lateness = now - deadline
            if lateness > _MAX_BACKLOG_S:
                if not self._stalled:
                    logger.warning("real-time loop %.3f s behind: dropping the backlog", lateness)
                    self._stalled = True
                start, k, deadline = now, 0, now
                lateness = 0.0
            elif self._stalled and lateness < self.period_s:
                logger.info("real-time loop back on schedule")
                self._stalled = False
            work_start = self.clock()
            self.run.tick()
            if work_start >= next_frame:
                next_frame = max(next_frame + self.frame_period_s, work_start)
                result = self.on_frame(self.run.frame())
                if result is not None:
                    await result
                self.statistics.frames += 1
            self.statistics.record(self.clock() - work_start, lateness)
            k += 1
