"""Benchmark of the control scheme on the dyad simulator.

Run: ``OMP_NUM_THREADS=1 uv run python benchmarks/bench_control.py`` (``--repeat N`` for more
runs, ``--no-breakdown`` to skip the per-component table).

It reports
- the controller step time (``CarryController.step``: supervisor, planner, (4), (3)),
  median and p99, measured inside the two-door run;
- the simulated seconds per wall-second of the whole two-door run (controller, partner,
  table, sensing, walls, log), without the robot's legs (the dyad of issue 2, whose target
  is 100x) and with them (the default since the walking pattern generator; target 100x per
  core, issue 9);
- the same per second of this process's CPU time, which another busy process on the
  machine does not inflate;
- what each component costs per 5 ms tick, with legs (one more run, each component timed
  by a wrapper): the median time of one call times its calls per tick, so that another
  process taking the core in the middle of a call does not count. The walking generator's
  MPC is re-solved once every 20 ticks: its median per solve is amortised over them.

The machine has 2 cores shared with whatever else runs: take the best of several runs.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from machine_load import print_machine_load


def _simulator(walking: bool) -> DyadSimulator:
    scenario = load_scenario("two_doors")
    scenario = dataclasses.replace(
        scenario, walking=dataclasses.replace(scenario.walking, enabled=walking)
    )
    return DyadSimulator(scenario)


def _run(walking: bool) -> tuple[float, float, np.ndarray]:
    sim = _simulator(walking)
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
    # The timing wrapper costs about 0.1 us per tick; it is left in the real-time factor.
    engaged = int(sim.scenario.control.startup_s / sim.period_s)
    return sim.time_s / wall, sim.time_s / cpu, np.array(times[engaged:]) / 1e3


def _timer(samples: list[int]) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    def wrap(inner: Callable[..., Any]) -> Callable[..., Any]:
        clock = time.perf_counter_ns

        def timed(*args: Any, **kwargs: Any) -> Any:
            start = clock()
            result = inner(*args, **kwargs)
            samples.append(clock() - start)
            return result

        return timed

    return wrap


#: (label, path of the timed method from the simulator); indented labels are parts of the
#: row above them.
_COMPONENTS = (
    ("whole tick without a solve", "step"),
    ("controller (CarryController.step)", "controller.step"),
    ("  safety supervisor: measure", "controller.safety.measure"),
    ("  safety supervisor: update", "controller.safety.update"),
    ("  safety supervisor: desired", "controller.safety.desired"),
    ("  safety supervisor: law force", "controller.safety.law_force"),
    ("  safety supervisor: limit", "controller.safety.limit"),
    ("  planner (roles, follower/leader, Xd)", "controller._plan"),
    ("  admittance law (3)-(4)", "controller.law.step"),
    ("walking generator, per tick", "walker.step"),
    ("  MPC sample (amortised)", "walker._sample"),
    ("  swing foot", "walker.swing.step"),
    ("  walking state", "walker._state"),
    ("body regulator", "regulator.step"),
    ("partner model", "partner.step_values"),
    ("force sensor", "sensor.read"),
    ("hands' servo", "servo.step"),
    ("table dynamics", "table.robot_wrench"),
    ("leader device", "leader_device.read"),
    ("walls and goal", "monitor.check"),
    ("run log row", "monitor.record"),
    ("  of which the recorder", "recorder.append"),
)


def breakdown() -> list[tuple[str, float, float]]:
    """(label, cost per tick [us], calls per tick) of each component, with legs."""
    sim = _simulator(True)
    samples: dict[str, list[int]] = {}
    for label, path in _COMPONENTS:
        *owner_path, name = path.split(".")
        owner: Any = sim
        for part in owner_path:
            owner = getattr(owner, part)
        samples[label] = []
        setattr(owner, name, _timer(samples[label])(getattr(owner, name)))
    sim.run()
    ticks = sim.step_index
    rows = []
    for label, _ in _COMPONENTS:
        values = np.array(samples[label], dtype=float) / 1e3
        calls = len(values) / ticks
        median = float(np.median(values)) if len(values) else 0.0
        if label.startswith(("walking generator", "whole tick")):
            # Its median is a tick without a solve: the solves are the MPC row.
            calls = 1.0
        rows.append((label, median * calls, calls))
    solves = next(cost for label, cost, _ in rows if "MPC" in label)
    rows.insert(1, ("whole tick, the solves amortised", rows[0][1] + solves, 1.0))
    return rows


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per configuration (best kept)")
    parser.add_argument("--quick", action="store_true", help="one run per configuration")
    parser.add_argument(
        "--no-breakdown", action="store_true", help="skip the per-component cost per tick"
    )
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
        print(
            f"two_doors {label:<13} {best_rtf:7.1f} x real time (target 100x), {best_cpu:6.1f} x "
            f"per CPU second   controller step median {np.median(best_steps):5.1f} us, "
            f"p99 {np.percentile(best_steps, 99):6.1f} us"
        )
    if not args.no_breakdown:
        print("cost per 5 ms tick with legs (median per call x calls per tick; 100x = 50 us):")
        for label, cost, calls in breakdown():
            key = "tick_us_" + label.strip().split(" (")[0].replace(" ", "_").replace(":", "")
            figures[key] = cost
            print(f"  {label:<40} {cost:6.1f} us   ({calls:.2f} calls per tick)")
    print_machine_load()
    return figures


if __name__ == "__main__":
    main()
