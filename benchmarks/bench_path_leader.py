"""Benchmark of the autonomous leader (issue 14): success, time to goal, partner force, plan time.

Run: ``uv run python benchmarks/bench_path_leader.py`` (``--seeds N``, ``--plans N``).

It reports
- on two_doors, for each seed, the scripted joystick operator against the planner leader
  taking the lead at the same time (t = 20 s): success, collisions, time from the take-over
  to the goal, and the partner's force (RMS of |Fh| over the phase where the robot leads);
- the planner leader leading from the end of start-up (t = 2 s) on every shipped scenario
  with a goal, two_doors included (both doors, then);
- the planner leader leading from t = 2 s on the population's first test episodes (rooms:
  open floor, corridor, two doors); in both, the partner's force RMS while the robot leads;
- OMPL's time per plan (RRT-Connect, Reeds-Shepp SE(2), the whole dyad's footprint) from
  random collision-free poses of the two-door rooms: median and p99, wall-clock and CPU.

The machine may be shared: wall-clock figures are inflated by other processes; the CPU
seconds (time.process_time) are not.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
import time

import numpy as np

from cocarry.analysis.metrics import summarize
from cocarry.evaluation import draw_episodes, load_population
from cocarry.motion_planning import NoPathFound
from cocarry.scenario import load_scenario, shipped_scenarios
from cocarry.scenario.builders import build_path_leader, with_leader
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def _planner_scenario(name: str, take_lead_s: float | None):
    return _planner_scenario_from(load_scenario(name), take_lead_s)


def _planner_scenario_from(base, take_lead_s: float | None):
    scenario = with_leader(base, "planner")
    if take_lead_s is not None:
        lead = dataclasses.replace(scenario.planner.path_leader, take_lead_s=take_lead_s)
        # The robot leads slower than the scripted partners walk: more time to get there.
        scenario = dataclasses.replace(
            scenario,
            planner=dataclasses.replace(scenario.planner, path_leader=lead),
            duration_s=scenario.duration_s + 40.0,
        )
    return scenario


def _run(scenario, seed: int) -> dict:
    sim = DyadSimulator(scenario, seed=seed)
    start = time.process_time()
    sim.run()
    cpu = time.process_time() - start
    frame = sim.frame()
    summary = summarize(frame, scenario.control.period_s)
    roles = frame["role"].astype(str).to_numpy()
    leads = frame["t"].to_numpy()[roles == "leader"]
    take_over = float(leads[0]) if len(leads) else float("nan")
    leader = summary.get("phases", {}).get("leader", {})
    goal = summary["completion_time_s"] if summary["success"] else float("nan")
    return {
        "success": bool(summary["success"]),
        "collisions": int(summary["collisions"]),
        "take_over_s": take_over,
        "to_goal_s": goal - take_over,
        "partner_force_rms_N": leader.get("human_force_rms_N") or float("nan"),
        "cpu_s": cpu,
    }


def _plan_times(count: int) -> dict[str, float]:
    scenario = _planner_scenario("two_doors", None)
    leader = build_path_leader(scenario)
    planner = leader.motion_planner
    footprint = planner.footprint
    rng = np.random.default_rng(0)
    starts = []
    while len(starts) < count:
        x, y = rng.uniform((-1.4, -1.4), (5.4, 2.1))
        yaw = rng.uniform(-np.pi, np.pi)
        if not footprint.collides(x, y, yaw):
            starts.append((float(x), float(y), float(yaw)))
    found = 0
    for start in starts:
        try:
            planner.plan(start)
            found += 1
        except NoPathFound:
            pass  # a start with no path within the budget: counted in the plan times
    wall = np.array(planner.plan_times_s)
    cpu = np.array(planner.plan_cpu_times_s)
    return {
        "plans": float(len(starts)),
        "found": float(found),
        "wall_median_s": float(np.median(wall)),
        "wall_p99_s": float(np.percentile(wall, 99)),
        "cpu_median_s": float(np.median(cpu)),
        "cpu_p99_s": float(np.percentile(cpu, 99)),
    }


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5, help="seeds of the two-door comparison")
    parser.add_argument("--plans", type=int, default=40, help="random starts for plan times")
    parser.add_argument("--episodes", type=int, default=10, help="population test episodes")
    args = parser.parse_args(argv)
    logging.disable(logging.WARNING)
    report: dict = {"two_doors": [], "shipped": {}, "plan_times": {}}
    print("two_doors, take-over at 20 s: operator vs planner")
    print(
        " seed | operator: ok coll to_goal_s F_partner_N | planner: ok coll to_goal_s F_partner_N"
    )
    for seed in range(args.seeds):
        op = _run(load_scenario("two_doors"), seed)
        pl = _run(_planner_scenario("two_doors", None), seed)
        report["two_doors"].append({"seed": seed, "operator": op, "planner": pl})
        print(
            f" {seed:4d} | {op['success']!s:>5} {op['collisions']:4d} {op['to_goal_s']:9.2f}"
            f" {op['partner_force_rms_N']:11.2f} | {pl['success']!s:>5} {pl['collisions']:4d}"
            f" {pl['to_goal_s']:9.2f} {pl['partner_force_rms_N']:11.2f}"
        )
    rows = report["two_doors"]
    if rows:
        ratio = np.array([r["planner"]["to_goal_s"] / r["operator"]["to_goal_s"] for r in rows])
        force = np.array(
            [
                r["planner"]["partner_force_rms_N"] / r["operator"]["partner_force_rms_N"]
                for r in rows
            ]
        )
        print(f" time-to-goal ratio planner/operator: max {np.nanmax(ratio):.2f}")
        print(f" partner force ratio planner/operator: max {np.nanmax(force):.2f}")
    print("planner leading from t = 2 s, every shipped scenario with a goal (seed 0)")
    for name in shipped_scenarios():
        if load_scenario(name).goal is None:
            continue
        r = _run(_planner_scenario(name, 2.0), 0)
        report["shipped"][name] = r
        print(
            f" {name:14s} ok {r['success']!s:>5} collisions {r['collisions']}"
            f" to_goal_s {r['to_goal_s']:.2f} F_partner_N {r['partner_force_rms_N']:.2f}"
        )
    print(f"planner leading from t = 2 s, population test split (first {args.episodes})")
    report["population"] = {}
    for episode in draw_episodes(load_population(None), "test", args.episodes, seed=0):
        sc = episode.scenario
        if sc.goal is None:
            continue
        scenario = _planner_scenario_from(sc, 2.0)
        try:
            r = _run(scenario, 0)
        except NoPathFound as exc:
            r = {
                "success": False,
                "collisions": 0,
                "to_goal_s": float("nan"),
                "partner_force_rms_N": float("nan"),
                "no_path": str(exc),
            }
        report["population"][sc.name] = r
        print(
            f" {sc.name:20s} walls {len(sc.walls)} ok {r['success']!s:>5} collisions"
            f" {r['collisions']} to_goal_s {r['to_goal_s']:.2f}"
            f" F_partner_N {r['partner_force_rms_N']:.2f}" + (" no path" if "no_path" in r else "")
        )
    if args.plans <= 0:
        return report
    times = _plan_times(args.plans)
    report["plan_times"] = times
    print(
        f"plan time over {int(times['plans'])} random starts ({int(times['found'])} found): "
        f"wall median {times['wall_median_s'] * 1e3:.0f} ms, "
        f"p99 {times['wall_p99_s'] * 1e3:.0f} ms; "
        f"CPU median {times['cpu_median_s'] * 1e3:.0f} ms, p99 {times['cpu_p99_s'] * 1e3:.0f} ms"
    )
    return report


if __name__ == "__main__":
    main()
