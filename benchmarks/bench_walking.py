"""Benchmark of the walking MPC: build and solve time per 0.1 s sample, and a solver comparison.

Run: ``OMP_NUM_THREADS=1 uv run python benchmarks/bench_walking.py`` (``--quick`` for a short
run).

The generator walks through seeded random reference sequences (velocity steps, turns, starts
and stops, values beyond the limits) at 200 Hz. Only the public API is used: every
``step()`` is timed; on the ticks that start an MPC sample the walking state reports the
MPC's build and solve times (``mpc_build_time_s``, ``mpc_solve_time_s``), the rest of that
tick is the timing, the support preview and the orientation QP; the other ticks are the
interpolation (CoM integration, swing foot, the walking state). The QP of each sample
(``WalkingMPC.last_qp``, with its warm start and solution) is then solved again by each
backend, warm-started like in the generator where the backend allows it, and compared with
the generator's solution.
"""

from __future__ import annotations

import argparse
import logging
import time
from dataclasses import dataclass

import numpy as np

from cocarry.walking import WalkingParameters, WalkingPatternGenerator, make_qp_solver
from cocarry.walking.walking_mpc import WalkingQP
from machine_load import print_machine_load

CONTROL_PERIOD_S = 0.005


def _references(rng: np.random.Generator, duration_s: float) -> list[tuple[float, float, float]]:
    refs: list[tuple[float, float, float]] = []
    while len(refs) * CONTROL_PERIOD_S < duration_s:
        hold = rng.uniform(0.5, 3.0)
        ref = (
            float(rng.choice([0.0, rng.uniform(-0.4, 0.6)])),
            float(rng.choice([0.0, rng.uniform(-0.2, 0.2)])),
            float(rng.choice([0.0, rng.uniform(-0.6, 0.6)])),
        )
        refs.extend([ref] * round(hold / CONTROL_PERIOD_S))
    return refs


@dataclass
class Recorded:
    """One MPC sample: its QP, the warm start used, the generator's jerks and the timings."""

    qp: WalkingQP
    warm: np.ndarray | None
    x: np.ndarray
    sample_s: float
    build_s: float
    solve_s: float


def _record(seeds: list[int], duration_s: float) -> tuple[list[Recorded], list[float], int]:
    """The samples, the step() time of the other (interpolation) ticks, the failed solves."""
    records: list[Recorded] = []
    ticks: list[float] = []
    failures = 0
    clock = time.perf_counter
    for seed in seeds:
        gen = WalkingPatternGenerator(WalkingParameters(), CONTROL_PERIOD_S)
        mpc, per_sample = gen.mpc, gen.ticks_per_sample
        last = None
        for i, ref in enumerate(_references(np.random.default_rng(seed), duration_s)):
            t0 = clock()
            state = gen.step(ref)
            elapsed = clock() - t0
            if i % per_sample:
                ticks.append(elapsed)
                continue
            solution = mpc.last_solution
            if solution is None or solution is last or mpc.last_qp is None:
                continue  # no MPC solve in this sample (a failed orientation QP)
            last = solution
            x = np.concatenate([solution.jerk[:, 0], solution.jerk[:, 1]])
            records.append(
                Recorded(
                    mpc.last_qp,
                    mpc.last_warm_start,
                    x,
                    elapsed,
                    state.mpc_build_time_s,
                    state.mpc_solve_time_s,
                )
            )
        failures += gen.failures
    return records, ticks, failures


def _stats(values_s: list[float]) -> str:
    us = np.asarray(values_s) * 1e6
    return (
        f"median {np.median(us):7.1f} us   p99 {np.percentile(us, 99):7.1f} us   "
        f"max {us.max():7.1f} us"
    )


def _compare(records: list[Recorded]) -> list[tuple[str, list[float], int, float]]:
    out = []
    for name, warm in (("daqp", True), ("daqp", False), ("proxsuite", True), ("quadprog", False)):
        try:
            solver = make_qp_solver(name, 1000)
        except ImportError:
            continue
        times, fails, worst = [], 0, 0.0
        for rec in records:
            qp = rec.qp
            t0 = time.perf_counter()
            result = solver.solve(qp.H, qp.g, qp.A, qp.lower, qp.upper, rec.warm if warm else None)
            times.append(time.perf_counter() - t0)
            if not result.success:
                fails += 1
                continue
            worst = max(worst, float(np.abs(result.x[: 2 * 16] - rec.x[: 2 * 16]).max()))
        label = f"{name} ({'warm' if warm else 'cold'} start)"
        out.append((label, times, fails, worst))
    return out


def main(argv: list[str] | None = None) -> dict[str, float]:
    """Run the benchmark, print the figures, and return them (in seconds)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one short sequence")
    args = parser.parse_args(argv)
    print_machine_load()
    seeds, duration = ([0], 20.0) if args.quick else ([0, 1, 2, 3, 4], 60.0)
    logging.getLogger("cocarry.walking").setLevel(logging.ERROR)  # saturation warnings
    records, ticks, failures = _record(seeds, duration)
    # Timings of the first samples include warm-up (imports, caches): drop the first ten.
    body = records[10:]
    total = [r.sample_s for r in body]
    mpc_build = [r.build_s for r in body]
    mpc_solve = [r.solve_s for r in body]
    mpc_total = [b + s for b, s in zip(mpc_build, mpc_solve, strict=True)]
    rest = [t - m for t, m in zip(total, mpc_total, strict=True)]
    print(f"walking MPC benchmark: {len(body)} samples, {failures} failed solves")
    print("  per 0.1 s sample, from Python (QP: 2N + 2m variables, N = 16):")
    print(f"  MPC build + solve        {_stats(mpc_total)}")
    print(f"    MPC build (matrices)   {_stats(mpc_build)}")
    print(f"    MPC solve (DAQP)       {_stats(mpc_solve)}")
    print(f"  timing, preview, yaw QP  {_stats(rest)}")
    print(f"  whole sample tick        {_stats(total)}")
    print(f"  per 5 ms tick otherwise  {_stats(ticks)}   ({len(ticks)} ticks, interpolation)")
    print("  solver comparison on the recorded QPs (solve only):")
    figures = {
        "mpc_total_median_s": float(np.median(mpc_total)),
        "mpc_total_p99_s": float(np.percentile(mpc_total, 99)),
        "mpc_total_max_s": float(np.max(mpc_total)),
        "sample_median_s": float(np.median(total)),
        "tick_median_s": float(np.median(ticks)),
        "tick_p99_s": float(np.percentile(ticks, 99)),
    }
    for label, times, fails, worst in _compare(body):
        print(f"    {label:26s} {_stats(times)}   failed {fails}   max |jerk - gen| {worst:.1e}")
        figures[f"{label.split()[0]}_{'warm' if 'warm' in label else 'cold'}_median_s"] = float(
            np.median(times)
        )
    print_machine_load()
    return figures


if __name__ == "__main__":
    main()
