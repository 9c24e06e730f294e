"""Benchmark of the control scheme on the dyad simulator.

Run: ``uv run python benchmarks/bench_control.py`` (``--repeat N`` for more runs).

It reports
- the controller step time (``CarryController.step``: planner, (4), (3)), median and p99,
  measured inside the two-door run;
- the simulated seconds per wall-second of the whole two-door run (controller, partner,
  table, sensing, walls, log), without the robot's legs (the dyad of issue 2, whose target
  is 100x) and with them (the default since the walking pattern generator);
- the same per second of this process's CPU time, which another busy process on the
  machine does not inflate.

The machine has 2 cores shared with whatever else runs: take the best of several runs.
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import numpy as np

from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from machine_load import print_machine_load


def _run(walking: bool) -> tuple[float, float, np.ndarray]:
    scenario = load_scenario("two_doors")
    scenario = dataclasses.replace(
        scenario, walking=dataclasses.replace(scenario.walking, enabled=walking)
    )
    sim = DyadSimulator(scenario)
    controller = sim.controller
    inner = controller.step
    times: list[int] = []

    def timed(*args, **kwargs):  # type: ignore[no-untyped-def]
        start = time.perf_counter_ns()
        result = inner(*args, **kwargs)
        times.append(time.perf_counter_ns() - start)
        return result

    controller.step = timed  # type: ignore[method-assign]
    start, start_cpu = time.perf_counter(), time.process_time()
    sim.run()
    wall = time.perf_counter() - start
    cpu = time.process_time() - start_cpu
    # The timing wrapper costs about 0.3 us per tick; it is left in the real-time factor.
    engaged = int(scenario.control.startup_s / sim.period_s)
    return sim.time_s / wall, sim.time_s / cpu, np.array(times[engaged:]) / 1e3


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per configuration (best kept)")
    parser.add_argument("--quick", action="store_true", help="one run per configuration")
    args = parser.parse_args(argv)
    if args.quick:
        args.repeat = 1
    print_machine_load()
    figures: dict[str, float] = {}
    for walking in (False, True):
        best_rtf = best_cpu = 0.0
        best_steps: np.ndarray | None = None
        for _ in range(args.repeat):
            rtf, cpu_rtf, steps = _run(walking)
            best_cpu = max(best_cpu, cpu_rtf)
            if rtf > best_rtf:
                best_rtf, best_steps = rtf, steps
        assert best_steps is not None
        label = "with legs" if walking else "without legs"
        key = "legs" if walking else "rigid"
        figures[f"two_doors_realtime_factor_{key}"] = best_rtf
        figures[f"two_doors_cpu_realtime_factor_{key}"] = best_cpu
        figures[f"controller_step_median_us_{key}"] = float(np.median(best_steps))
        figures[f"controller_step_p99_us_{key}"] = float(np.percentile(best_steps, 99))
        target = "" if walking else " (target 100x)"
        print(
            f"two_doors {label:<13} {best_rtf:7.1f} x real time{target}, {best_cpu:6.1f} x per "
            f"CPU second   controller step median {np.median(best_steps):5.1f} us, "
            f"p99 {np.percentile(best_steps, 99):6.1f} us"
        )
    print_machine_load()
    return figures


if __name__ == "__main__":
    main()
