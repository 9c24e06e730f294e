"""The humanoid's cross-check of the wrist force with the soles' estimate (issue 12): a drift.

Two measurements, on the MuJoCo humanoid:

``residuals``: the shipped scenarios x seeds without a fault, the cross-check watching only
(its thresholds raised out of reach, so nothing it does changes the run). For each run, the
low-passed residual between the wrist force and the soles' estimate (``drift_residual``,
after the law engages): its largest value and percentiles. The thresholds of
``SafetyParameters.drift_*`` are chosen above the largest of them (docs/safety.md). With
``--save DIR`` each run's residual columns are written there (``NAME-seedN.parquet``).

``drift``: one scenario with a slow drift of the wrist sensor (``force_drift``), with the
cross-check on (the default) and off, and the same run without the fault: the detection
delay, the drift subtracted at the end, the hands' speeds after the drift's start, the
robot's and the partner's largest true forces (1 s means) and the robot's mean force on x
once the drift is complete, the share of the run at the force limit, the outcome.

Run with::

    MUJOCO_GL=egl OMP_NUM_THREADS=1 nice -n 10 uv run python benchmarks/bench_drift_crosscheck.py \
        residuals [--scenarios straight_walk,...] [--seeds 0-2] [--jobs 2] [--save DIR]
    MUJOCO_GL=egl OMP_NUM_THREADS=1 nice -n 10 uv run python benchmarks/bench_drift_crosscheck.py \
        drift [--scenario sensor_drift] [--seeds 0-2] [--value 30] [--start 6] [--duration 20]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from cocarry.runner import simulate
from cocarry.scenario import load_scenario
from cocarry.scenario.fault import Fault
from index_ranges import parse_indices

SCENARIOS = ("straight_walk", "two_doors", "side_step", "stop_and_go", "turn_in_place", "walk_turn")
RESIDUAL_COLUMNS = ["t", "running", "safety_mode", "F_x", "F_y", "second_force_x", "second_force_y"]


def residual_run(name: str, seed: int, save: str | None) -> dict[str, object]:
    scenario = load_scenario(name)
    # Watching only: out of reach, the check never acts, the run is the one with the defaults
    # as long as their threshold is not crossed.
    watching = dataclasses.replace(
        scenario.safety, drift_threshold_n=499.0, drift_release_n=1.0, drift_max_n=1000.0
    )
    result = simulate(dataclasses.replace(scenario, safety=watching), seed=seed, backend="mujoco")
    f = result.frame
    engaged = f[f.running > 0]
    residual = engaged.drift_residual.to_numpy()
    if save is not None:
        Path(save).mkdir(parents=True, exist_ok=True)
        columns = [*RESIDUAL_COLUMNS, "drift_residual"]
        f[columns].to_parquet(Path(save) / f"{name}-seed{seed}.parquet")
    return {
        "scenario": name,
        "seed": seed,
        "failure": result.summary.get("failure"),
        "engaged_s": float(engaged.t.iloc[-1] - engaged.t.iloc[0]) if len(engaged) else 0.0,
        "residual_max_n": float(np.nanmax(residual)),
        "residual_p99_n": float(np.nanpercentile(residual, 99)),
        "residual_p50_n": float(np.nanpercentile(residual, 50)),
    }


def _smooth(values: np.ndarray, ticks: int) -> np.ndarray:
    """A moving mean over ``ticks`` (the footfalls' per-tick transients averaged out)."""
    return np.convolve(values, np.ones(ticks) / ticks, mode="valid")


def drift_run(name: str, seed: int, fault: Fault | None, check: bool) -> dict[str, object]:
    """One run: ``fault`` (None: the same run without a fault) with the check on or off."""
    scenario = load_scenario(name)
    safety = dataclasses.replace(scenario.safety, drift_check=check)
    faults = (fault,) if fault is not None else ()
    scenario = dataclasses.replace(scenario, faults=faults, safety=safety)
    result = simulate(scenario, seed=seed, backend="mujoco")
    f = result.frame
    dt = scenario.control.period_s
    start_s = fault.start_s if fault is not None else 6.0
    end_s = fault.end_s if fault is not None else 26.0
    detected = f[(f.sensor_drift > 0) & (f.t >= start_s)]
    delay = float(detected.t.iloc[0] - start_s) if len(detected) else float("nan")
    bias_at = fault.drift_n(float(detected.t.iloc[0])) if len(detected) and fault else float("nan")
    t = f.t.to_numpy()
    hands = np.hypot(np.diff(f.hands_x), np.diff(f.hands_y)) / dt
    after = t >= start_s
    plateau = t >= end_s
    second = round(1.0 / dt)
    robot = _smooth(np.hypot(f.Ftrue_x, f.Ftrue_y).to_numpy()[after], second)
    partner = _smooth(np.hypot(f.Fh_x, f.Fh_y).to_numpy()[after], second)
    return {
        "scenario": name,
        "seed": seed,
        "fault": fault is not None,
        "check": check,
        "failure": result.summary.get("failure"),
        "success": result.summary.get("success"),
        "collisions": result.summary.get("collisions"),
        "end_s": float(t[-1]),
        "detection_delay_s": delay,
        "drift_at_detection_n": bias_at,
        "drift_subtracted_end_n": float(np.nan_to_num(f.sensor_drift.iloc[-1])),
        "hands_speed_after_max_m_s": float(hands[after[1:]].max()),
        "hands_speed_after_p95_m_s": float(np.percentile(hands[after[1:]], 95)),
        # the robot's true force, 1 s means: its largest after the drift's start, and its
        # mean on x once the drift is complete (the drift pushes it off by up to 30 N)
        "robot_force_after_max_n": float(robot.max()),
        "robot_force_x_plateau_mean_n": float(f.Ftrue_x.to_numpy()[plateau].mean()),
        "partner_force_after_max_n": float(partner.max()),
        "force_limit_share": float((f.safety_force_limit.to_numpy()[after] > 0).mean()),
        "hold_share": float((f.safety_mode.to_numpy()[after] == 2).mean()),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", choices=["residuals", "drift"])
    parser.add_argument("--scenarios", default=",".join(SCENARIOS))
    parser.add_argument("--scenario", default="sensor_drift")
    parser.add_argument("--seeds", default="0-2")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--save", default=None)
    parser.add_argument("--value", type=float, default=30.0, help="drift reached [N]")
    parser.add_argument("--start", type=float, default=6.0, help="drift start [s]")
    parser.add_argument("--duration", type=float, default=20.0, help="drift duration [s]")
    parser.add_argument("--axis", default="x")
    args = parser.parse_args(argv)
    seeds = parse_indices(args.seeds)
    jobs = max(1, min(args.jobs, 2))
    if args.what == "residuals":
        tasks = [(n, s, args.save) for n in args.scenarios.split(",") for s in seeds]
        with ProcessPoolExecutor(jobs) as pool:
            rows = list(pool.map(residual_run, *zip(*tasks, strict=True)))
        for row in rows:
            print(json.dumps(row), flush=True)
        largest = max(float(r["residual_max_n"]) for r in rows)  # type: ignore[arg-type]
        print(json.dumps({"runs": len(rows), "residual_max_n": largest}))
        return
    fault = Fault("force_drift", args.start, args.duration, args.value, args.axis)
    cases: list[tuple[Fault | None, bool]] = [(fault, True), (fault, False), (None, True)]
    tasks2 = [(args.scenario, s, f, c) for s in seeds for f, c in cases]
    with ProcessPoolExecutor(jobs) as pool:
        for row in pool.map(drift_run, *zip(*tasks2, strict=True)):
            print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
