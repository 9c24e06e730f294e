"""The machine's load, printed beside every benchmark's figures so they can be judged."""

from __future__ import annotations

import os
import platform


def machine_load() -> str:
    """One line: cores, load averages (1, 5, 15 min), and what that means for the timings."""
    cores = os.cpu_count() or 1
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:  # not available on this platform
        return f"machine: {cores} cores, {platform.processor() or platform.machine()}; load unknown"
    busy = (
        "idle" if one < 0.5 else "busy: wall-clock figures inflated" if one >= cores else "loaded"
    )
    return (
        f"machine: {cores} cores, load average {one:.2f} {five:.2f} {fifteen:.2f} "
        f"(1, 5, 15 min; {busy}); prefer the per-CPU-second figures when it is not idle"
    )


def print_machine_load() -> None:
    """Print :func:`machine_load` (each benchmark calls it before and after measuring)."""
    print(machine_load(), flush=True)
