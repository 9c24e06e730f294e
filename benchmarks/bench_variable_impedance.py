"""Benchmark of the variable impedance (issue 14): partner force and the energy bound.

Run: ``uv run python benchmarks/bench_variable_impedance.py`` (``--episodes N``).

On the population's test split (cocarry.evaluation, seed 0), the proactive follower runs each
episode twice, with the paper's constant gains and with the confidence schedule and its
energy tank. It reports the mean |Fh| the partner applies (while the controller runs), the
robot's frontal force RMS, success, and for the scheduled runs the tank's lowest level and
the largest excess of W + S + T over the bound S(0) + T(0) (W the energy the scheduled
feedback gave the object, on the force measured and the motion commanded after the safety
supervisor, S the admittance's storage, T the tank, counted at its floor if below it): the
bound holds if it is <= 0. It also reports the energy the supervisor's changes of the command
put into the account, and U, what of it nothing could pay (the energy absorbed and not kept,
the tank, the storage): the excess is at most U (docs/control.md).

``--follower`` picks the follower (``adaptive``: the best one); ``--set NAME=VALUE`` (repeated)
replaces fields of ``[variable_impedance]`` for the scheduled runs (e.g. ``--set
agreement=vector --set directional=true``); ``--start`` the first episode; ``--workers`` (at
most 2) runs episodes in parallel processes (the figures do not depend on it).
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
from multiprocessing import Pool

import numpy as np

from cocarry.analysis.metrics import summarize
from cocarry.evaluation import draw_episodes, load_population
from cocarry.scenario import load_scenario, shipped_scenarios
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def _value(text: str):
    """A --set value: true/false, a number, else the text."""
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    try:
        return float(text)
    except ValueError:
        return text


def run_episode(
    scenario, scheduled: bool, follower: str = "proactive", overrides: dict | None = None
) -> dict[str, float]:
    if scheduled:
        vi = dataclasses.replace(scenario.variable_impedance, enabled=True, **(overrides or {}))
        scenario = dataclasses.replace(scenario, variable_impedance=vi)
    sim = DyadSimulator(scenario, follower=follower)
    sim.run()
    frame = sim.frame()
    summary = summarize(frame, scenario.control.period_s)
    running = frame["running"].to_numpy() > 0
    fh = np.hypot(frame["Fh_x"].to_numpy(), frame["Fh_y"].to_numpy())[running]
    out = {
        "success": float(summary["success"]),
        "partner_force_mean_N": float(np.mean(fh)),
        "robot_force_frontal_rms_N": float(summary["robot_force_frontal_rms_N"] or 0.0),
    }
    schedule = sim.controller.gain_schedule
    if schedule is not None:
        trace = list(schedule.trace)
        tank = np.array([s.tank_j for s in trace])
        floor = schedule.params.tank.floor_j
        # A tank below its floor counts as an excess (the bound holds only with T >= floor).
        total = np.array([s.port_work_j + s.storage_j + max(s.tank_j, floor) for s in trace])
        out["tank_min_J"] = float(tank.min())
        out["bound_excess_J"] = float(np.max(total) - schedule.bound_j)
        out["supervisor_drawn_J"] = float(schedule.tank.supervisor_drawn_j)
        out["supervisor_unpaid_J"] = float(schedule.tank.supervisor_unpaid_j)
    return out


def _pair(job):
    scenario, follower, overrides = job
    logging.disable(logging.WARNING)
    return (
        run_episode(scenario, False, follower),
        run_episode(scenario, True, follower, overrides),
    )


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=20, help="test-split episodes")
    parser.add_argument(
        "--follower", default="proactive", help="the follower (proactive, adaptive, centred...)"
    )
    parser.add_argument(
        "--split", default="test", choices=("train", "test"), help="population split"
    )
    parser.add_argument(
        "--shipped", action="store_true", help="the shipped scenarios instead of the test split"
    )
    parser.add_argument("--start", type=int, default=0, help="first episode of the split")
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a [variable_impedance] field for the scheduled runs (repeatable)",
    )
    parser.add_argument("--workers", type=int, default=1, choices=(1, 2), help="processes")
    args = parser.parse_args(argv)
    logging.disable(logging.WARNING)
    overrides = {}
    for item in args.set:
        name, _, value = item.partition("=")
        overrides[name] = _value(value)
    if args.shipped:
        scenarios = [load_scenario(n) for n in shipped_scenarios()]
    else:
        episodes = draw_episodes(
            load_population(None), args.split, args.episodes, seed=0, start=args.start
        )
        scenarios = [e.scenario for e in episodes]
    jobs = [(scenario, args.follower, overrides) for scenario in scenarios]
    if args.workers > 1:
        with Pool(args.workers) as pool:
            pairs = pool.map(_pair, jobs, chunksize=1)
    else:
        pairs = [_pair(job) for job in jobs]
    rows = []
    print(
        " episode              | constant: ok F_partner | scheduled: ok F_partner tank_min excess"
        " supervisor_J unpaid_J"
    )
    for scenario, (a, b) in zip(scenarios, pairs, strict=True):
        rows.append((a, b))
        print(
            f" {scenario.name:20s} | {a['success']:4.0f} {a['partner_force_mean_N']:9.2f} |"
            f" {b['success']:4.0f} {b['partner_force_mean_N']:9.2f} {b['tank_min_J']:8.3f}"
            f" {b['bound_excess_J']:+.2e} {b['supervisor_drawn_J']:8.3f}"
            f" {b['supervisor_unpaid_J']:8.3f}"
        )
    fa = np.array([a["partner_force_mean_N"] for a, _ in rows])
    fb = np.array([b["partner_force_mean_N"] for _, b in rows])
    report = {
        "episodes": len(rows),
        "partner_force_constant_N": float(fa.mean()),
        "partner_force_scheduled_N": float(fb.mean()),
        "lower_in": int(np.sum(fb < fa)),
        "success_constant": float(np.mean([a["success"] for a, _ in rows])),
        "success_scheduled": float(np.mean([b["success"] for _, b in rows])),
        "tank_min_J": float(min(b["tank_min_J"] for _, b in rows)),
        "bound_excess_max_J": float(max(b["bound_excess_J"] for _, b in rows)),
        "supervisor_drawn_J": float(sum(b["supervisor_drawn_J"] for _, b in rows)),
        "supervisor_unpaid_J": float(sum(b["supervisor_unpaid_J"] for _, b in rows)),
        "episodes_unpaid": int(sum(b["supervisor_unpaid_J"] > 0.0 for _, b in rows)),
    }
    print(
        f"mean partner force: constant {report['partner_force_constant_N']:.2f} N, scheduled "
        f"{report['partner_force_scheduled_N']:.2f} N (lower in {report['lower_in']}/"
        f"{len(rows)}); success {report['success_constant']:.2f} vs "
        f"{report['success_scheduled']:.2f}; tank min {report['tank_min_J']:.3f} J; "
        f"largest excess over the bound {report['bound_excess_max_J']:+.2e} J; supervisor's "
        f"energy {report['supervisor_drawn_J']:.3f} J, unpaid {report['supervisor_unpaid_J']:.3f}"
        f" J (in {report['episodes_unpaid']} episodes)"
    )
    return report


if __name__ == "__main__":
    main()
