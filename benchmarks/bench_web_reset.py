"""Does the live loop hold real time through a Reset after a long run? (issue 12)

Fills a live run's crash-safe Parquet log with ``--minutes`` of rows (the dyad simulator,
two_doors in pilot mode, stepped as fast as it goes before the clock starts), then runs the
200 Hz real-time loop and, after one second, sends Reset on the event loop (as the page's
command does): the old log is closed (its parts joined into log.parquet) and a new run
starts (built in a worker thread). Prints the largest tick lateness and the ticks started
more than one period late in the second after the Reset, and the same in the second before
it (the machine's own noise).

``--writer process`` (the default, what ``cocarry serve`` does) writes the logs in a child
process (``LogWriterProcess``, started before the fill); ``--writer thread`` writes them in a
thread of this process (``ParquetSessionLog``, joined in a child at close: the behaviour
before session 5 of issue 12). ``--steady S`` runs the loop S seconds before the Reset and
also prints the lateness over that window (the steady state, the log being written: one part
a second). ``--inline-close`` closes the old log and builds the new run on the event loop (the
behaviour before issue 12), to compare.

``--priority nice0|fifo20`` (root) sets every thread of this process, after the fill, to
niceness 0 or to SCHED_FIFO priority 20 (as ``chrt -a -f 20`` would: threads made later
inherit it; the log writer process drops it), so that the fill itself can run under
``nice -n 10`` on a shared machine while the measured seconds run as a server would.

Usage: uv run python benchmarks/bench_web_reset.py [--minutes 5] [--writer process|thread]
       [--steady 1] [--inline-close]
"""

from __future__ import annotations

import argparse
import asyncio
import os
import sys
import tempfile
import time
from pathlib import Path

from cocarry.web import DyadSession, LiveRun, WebParameters
from cocarry.web.client_message import CommandMessage
from cocarry.web.log_writer_process import LogWriterProcess
from cocarry.web.parquet_session_log import ParquetSessionLog
from cocarry.web.process_session_log import ProcessSessionLog
from cocarry.web.realtime_loop import RealtimeLoop


async def _bench(
    minutes: float,
    inline: bool,
    root: Path,
    writer: LogWriterProcess | None,
    steady_s: float,
    priority: str,
) -> dict[str, float]:
    logs: list[ParquetSessionLog | ProcessSessionLog] = []

    def factory(scenario: str, mode: str) -> ParquetSessionLog | ProcessSessionLog:
        if writer is not None:
            logs.append(ProcessSessionLog.create(writer, root, scenario, mode))
        else:
            logs.append(
                ParquetSessionLog.create(root, scenario, mode, join_in_subprocess=not inline)
            )
        return logs[-1]

    if not inline:
        sys.setswitchinterval(0.001)  # as `cocarry serve` does
    run = LiveRun(DyadSession(), WebParameters(port=0), factory)
    if inline:
        # Before issue 12: the old log closed, and the new run built, on the event loop.
        run._close_in_background = lambda log: log.close()  # type: ignore[method-assign]
    run.on_command(CommandMessage("start", None))
    ticks = round(minutes * 60.0 / run.session.period_s)
    fill_start = time.process_time()
    for _ in range(ticks):
        run.tick()
    fill_cpu = time.process_time() - fill_start
    # A real 5-minute run wrote its parts as they came (one a second); the fill above queued
    # them all at once, so they are written before the clock starts.
    logs[-1].drain()
    _set_priority(priority)
    lateness: list[tuple[float, float]] = []
    loop = RealtimeLoop(run, 30.0, lambda frame: None)
    record = loop.statistics.record

    def keep(work_s: float, late_s: float) -> None:
        lateness.append((time.perf_counter(), late_s))
        record(work_s, late_s)

    loop.statistics.record = keep  # type: ignore[method-assign]
    task = asyncio.create_task(loop.run_forever())
    started = time.perf_counter()
    await asyncio.sleep(steady_s)
    reset_at = time.perf_counter()
    old = logs[-1]
    reset = CommandMessage("reset", None)
    if inline:
        run.on_command(reset)
    else:
        await run.on_command_async(reset)  # what the server does with the page's Reset
    returned = time.perf_counter() - reset_at
    await asyncio.sleep(1.0)
    loop.stop()
    await task
    close_start = time.perf_counter()
    run.close()
    done_at = reset_at + returned
    around = [late for at, late in lateness if reset_at <= at <= done_at + 1.0]
    before = [late for at, late in lateness if -0.9 <= at - reset_at < 0.0]
    steady = [late for at, late in lateness if started + 0.1 <= at < reset_at]
    period = run.session.period_s
    return {
        "steady_s": reset_at - started - 0.1,
        "steady_lateness_max_s": max(steady, default=0.0),
        "steady_late_ticks": float(sum(late > period for late in steady)),
        "steady_ticks": float(len(steady)),
        "rows": float(ticks),
        "fill_cpu_s": fill_cpu,
        "reset_returned_s": returned,
        "lateness_max_s": max(around, default=0.0),
        "late_ticks": float(sum(late > period for late in around)),
        "ticks": float(len(around)),
        "before_lateness_max_s": max(before, default=0.0),
        "before_late_ticks": float(sum(late > period for late in before)),
        "before_ticks": float(len(before)),
        "final_close_s": time.perf_counter() - close_start,
        "old_log_joined": float((old.folder / "log.parquet").exists()),
    }


def _set_priority(priority: str) -> None:
    """Every thread of this process to niceness 0 or SCHED_FIFO 20 ("inherit": unchanged)."""
    if priority == "inherit":
        return
    for task in os.listdir("/proc/self/task"):
        tid = int(task)
        if priority == "fifo20":
            os.sched_setscheduler(tid, os.SCHED_FIFO, os.sched_param(20))
        else:
            os.setpriority(os.PRIO_PROCESS, tid, 0)


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=5.0)
    parser.add_argument("--inline-close", action="store_true")
    parser.add_argument("--writer", choices=("process", "thread"), default="process")
    parser.add_argument("--priority", choices=("inherit", "nice0", "fifo20"), default="inherit")
    parser.add_argument("--steady", type=float, default=1.0, help="seconds before the Reset")
    args = parser.parse_args(argv)
    use_process = args.writer == "process" and not args.inline_close
    writer = LogWriterProcess() if use_process else None
    try:
        if writer is not None:
            writer.sync()  # started (its imports done), as at `cocarry serve`'s start
        with tempfile.TemporaryDirectory() as folder:
            result = asyncio.run(
                _bench(
                    args.minutes,
                    args.inline_close,
                    Path(folder),
                    writer,
                    args.steady,
                    args.priority,
                )
            )
    finally:
        if writer is not None:
            writer.stop()
    how = (
        "on the event loop (before)"
        if args.inline_close
        else "in a background thread, the new run built in a worker thread"
    )
    where = "a child process" if use_process else "a thread of the server's process"
    print(
        f"bench_web_reset: Reset after {args.minutes:g} min ({result['rows']:.0f} rows), "
        f"old log closed {how}; logs written by {where}"
    )
    print(
        f"  priority of the measured time: {args.priority}; fill CPU {result['fill_cpu_s']:.1f} s"
    )
    print(f"  the Reset command returned after {1e3 * result['reset_returned_s']:.1f} ms")
    print(
        "  from the Reset to 1 s after it returned: largest tick lateness "
        f"{1e3 * result['lateness_max_s']:.1f} ms (one period: 5 ms), "
        f"{result['late_ticks']:.0f} of {result['ticks']:.0f} ticks started more than a "
        "period late"
    )
    print(
        f"  the 0.9 s before it (no Reset): largest lateness "
        f"{1e3 * result['before_lateness_max_s']:.1f} ms, {result['before_late_ticks']:.0f} of "
        f"{result['before_ticks']:.0f} ticks late (the machine's own noise)"
    )
    print(
        f"  the {result['steady_s']:.1f} s before it (steady state): largest lateness "
        f"{1e3 * result['steady_lateness_max_s']:.1f} ms, {result['steady_late_ticks']:.0f} of "
        f"{result['steady_ticks']:.0f} ticks late"
    )
    print(f"  old log joined into log.parquet: {bool(result['old_log_joined'])}")
    return result


if __name__ == "__main__":
    main()
