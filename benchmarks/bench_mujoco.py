"""Real-time factor of the MuJoCo humanoid loop, per component.

Run with::

    uv run python benchmarks/bench_mujoco.py [--duration 10] [--scenario straight_walk]

Two loops: the host alone standing with the table (physics 1 kHz, sensing and whole-body IK at
200 Hz), and the full scenario loop of the ``mujoco`` backend (controller with its planner,
walking MPC and regulator, partner model, IK, physics, sensing, collisions and log). The
scenario run stops early if the robot falls; the figures are per simulated second either way.
Both real-time factors are printed: by the wall clock and per CPU second of the process (the
one to compare on a shared machine). The full audit over seeds (falls, gaps, joint speeds,
CPU per simulated second) is ``benchmarks/audit_mujoco.py``.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import time

from cocarry.scenario import load_scenario
from cocarry.simulation.mujoco import HumanoidHost, MujocoSimulator
from machine_load import print_machine_load


def bench_host(duration_s: float) -> dict[str, float]:
    host = HumanoidHost()
    host.run(0.1)  # warm-up (solver set-up, caches)
    host.reset()
    start, cpu_start = time.perf_counter(), time.process_time()
    host.run(duration_s)
    wall = time.perf_counter() - start
    cpu = time.process_time() - cpu_start
    ticks = host.ticks
    steps = ticks * host.parameters.substeps
    print(f"host standing with the table, {duration_s:.1f} s simulated, {ticks} control ticks")
    print(f"{'component':<14} {'total [s]':>10} {'per call [us]':>14} {'share':>7}")
    per_call = {"sensing": ticks, "ik": ticks, "partner": steps, "physics": steps}
    spent = sum(host.timings_s.values())
    for name, total in host.timings_s.items():
        print(
            f"{name:<14} {total:>10.3f} {total / per_call[name] * 1e6:>14.1f} {total / spent:>6.1%}"
        )
    factor = duration_s / wall
    print(
        f"real-time factor (wall clock): {factor:.2f}x; per CPU second: {duration_s / cpu:.2f}x\n"
    )
    return {"host_real_time_factor": factor, "host_real_time_factor_cpu": duration_s / cpu}


def bench_scenario(name: str, duration_s: float) -> dict[str, float]:
    scenario = dataclasses.replace(load_scenario(name), duration_s=duration_s)
    sim = MujocoSimulator(scenario)
    start, cpu_start = time.perf_counter(), time.process_time()
    sim.run()
    wall = time.perf_counter() - start
    cpu = time.process_time() - cpu_start
    ticks = sim.step_index
    print(f"full loop, scenario {name}: {sim.time_s:.2f} s simulated, {ticks} ticks")
    if sim.failure:
        print(f"  (stopped early: {sim.failure})")
    print(f"{'component':<14} {'total [s]':>10} {'per tick [us]':>14} {'share':>7}")
    spent = sum(sim.timings_s.values())
    for component, total in sim.timings_s.items():
        print(f"{component:<14} {total:>10.3f} {total / ticks * 1e6:>14.1f} {total / spent:>6.1%}")
    factor = sim.time_s / wall
    per_cpu = sim.time_s / cpu
    # on a shared machine the wall clock counts the other processes' time: the CPU figure
    # is the one to compare
    print(f"real-time factor (whole loop): wall clock {factor:.2f}x, per CPU second {per_cpu:.2f}x")
    return {"loop_real_time_factor": factor, "loop_real_time_factor_cpu": per_cpu, **sim.timings_s}


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time [s]")
    parser.add_argument("--scenario", default="straight_walk", help="scenario of the full loop")
    parser.add_argument("--quick", action="store_true", help="2 simulated seconds")
    args = parser.parse_args(argv)
    if args.quick:
        args.duration = 2.0
    print_machine_load()
    print(f"OMP/OPENBLAS threads: {os.environ.get('OMP_NUM_THREADS', 'default')}\n")
    figures = bench_host(args.duration) | bench_scenario(args.scenario, args.duration)
    print_machine_load()
    return figures


if __name__ == "__main__":
    main()
