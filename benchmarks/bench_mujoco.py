"""Real-time factor of the MuJoCo humanoid loop standing with the table, per component.

Run with::

    uv run python benchmarks/bench_mujoco.py [--duration 10]

Physics runs at 1 kHz, sensing and the whole-body IK at 200 Hz. The MPC (walking pattern
generator) and the admittance controller are not wired in yet (see docs/mujoco.md): their
cost is to be added to this breakdown when they are.
"""

from __future__ import annotations

import argparse
import os
import time

from cocarry.simulation.mujoco import HumanoidHost


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time [s]")
    args = parser.parse_args(argv)
    host = HumanoidHost()
    host.run(0.1)  # warm-up (solver set-up, caches)
    host.reset()
    start = time.perf_counter()
    host.run(args.duration)
    wall = time.perf_counter() - start
    ticks = host.ticks
    steps = ticks * host.parameters.substeps
    print(f"standing with the table, {args.duration:.1f} s simulated, {ticks} control ticks")
    print(f"OMP/OPENBLAS threads: {os.environ.get('OMP_NUM_THREADS', 'default')}")
    print(f"{'component':<10} {'total [s]':>10} {'per call [us]':>14} {'share':>7}")
    per_call = {"sensing": ticks, "ik": ticks, "partner": steps, "physics": steps}
    spent = sum(host.timings_s.values())
    for name, total in host.timings_s.items():
        print(
            f"{name:<10} {total:>10.3f} {total / per_call[name] * 1e6:>14.1f} {total / spent:>6.1%}"
        )
    other = wall - spent
    print(f"{'loop/log':<10} {other:>10.3f} {other / ticks * 1e6:>14.1f} (per tick)")
    factor = args.duration / wall
    print(f"real-time factor (wall clock, whole loop): {factor:.2f}x")
    return {"real_time_factor": factor, **host.timings_s}


if __name__ == "__main__":
    main()
