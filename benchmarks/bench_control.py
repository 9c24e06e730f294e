"""Benchmark of the control scheme on the dyad simulator.

Run: ``OMP_NUM_THREADS=1 uv run python benchmarks/bench_control.py`` (``--repeat N`` for more
runs, ``--no-breakdown`` to skip the per-component table, ``--compare`` for the compiled
modules of ``make fast`` against the pure-Python ones, alternated in child processes).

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

It prints whether the hot modules run compiled (mypyc, ``make fast``) or as Python. Compiled
classes cannot be wrapped by a timer, so with them the controller step times and the breakdown
are left out (``COCARRY_PURE=1`` runs the pure modules).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from cocarry._compiled import STATUS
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

    with contextlib.suppress(AttributeError, TypeError):  # a compiled class: no step timing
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


def compare(rounds: int) -> dict[str, float]:
    """Best per CPU second of the compiled and the pure modules, ``rounds`` alternated runs each."""
    if STATUS != "compiled":
        print(f"--compare needs the compiled modules (`make fast`); now: {STATUS}")
        return {}
    best: dict[str, float] = {}
    for _ in range(rounds):
        for kind, pure in (("pure", "1"), ("compiled", "0")):
            child = subprocess.run(
                [sys.executable, __file__, "--repeat", "1", "--no-breakdown", "--json"],
                env={**os.environ, "COCARRY_PURE": pure, "OMP_NUM_THREADS": "1"},
                capture_output=True,
                text=True,
                check=True,
            )
            figures = json.loads(child.stdout.splitlines()[-1])
            for key in ("rigid", "legs"):
                name = f"{kind}_cpu_realtime_factor_{key}"
                best[name] = max(
                    best.get(name, 0.0), figures[f"two_doors_cpu_realtime_factor_{key}"]
                )
    for key, label in (("rigid", "without legs"), ("legs", "with legs")):
        pure, compiled = (
            best[f"pure_cpu_realtime_factor_{key}"],
            best[f"compiled_cpu_realtime_factor_{key}"],
        )
        print(
            f"two_doors {label:<13} per CPU second: pure {pure:6.1f} x, compiled {compiled:6.1f} x "
            f"({compiled / pure:.2f} times; best of {rounds} alternated runs; target 100x)"
        )
    return best


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per configuration (best kept)")
    parser.add_argument("--quick", action="store_true", help="one run per configuration")
    parser.add_argument(
        "--no-breakdown", action="store_true", help="skip the per-component cost per tick"
    )
    parser.add_argument(
        "--compare",
        action="store_true",
        help="compiled (make fast) against pure modules, --repeat alternated runs each",
    )
    parser.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.quick:
        args.repeat = 1
    if args.json:  # a child of --compare: the figures as one line of JSON
        with open(os.devnull, "w") as quiet:
            stdout, sys.stdout = sys.stdout, quiet
            try:
                figures = main([a for a in (argv or sys.argv[1:]) if a != "--json"])
            finally:
                sys.stdout = stdout
        print(json.dumps(figures))
        return figures
    print_machine_load()
    print(f"hot modules: {STATUS} (compiled: {'yes' if STATUS == 'compiled' else 'no'})")
    if args.compare:
        figures = compare(args.repeat)
        print_machine_load()
        return figures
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
        step = "controller step not timed (compiled)"
        if len(best_steps):
            median, p99 = float(np.median(best_steps)), float(np.percentile(best_steps, 99))
            figures[f"controller_step_median_us_{key}"] = median
            figures[f"controller_step_p99_us_{key}"] = p99
            step = f"controller step median {median:5.1f} us, p99 {p99:6.1f} us"
        print(
            f"two_doors {label:<13} {best_rtf:7.1f} x real time (target 100x), {best_cpu:6.1f} x "
            f"per CPU second   {step}"
        )
    if STATUS == "compiled" and not args.no_breakdown:
        print("no per-component breakdown with compiled modules (COCARRY_PURE=1 for it)")
    elif not args.no_breakdown:
        print("cost per 5 ms tick with legs (median per call x calls per tick; 100x = 50 us):")
        for label, cost, calls in breakdown():
            key = "tick_us_" + label.strip().split(" (")[0].replace(" ", "_").replace(":", "")
            figures[key] = cost
            print(f"  {label:<40} {cost:6.1f} us   ({calls:.2f} calls per tick)")
    print_machine_load()
    return figures


if __name__ == "__main__":
    main()
