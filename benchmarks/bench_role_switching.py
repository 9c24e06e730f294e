"""Benchmark of automatic role switching (issue 14): latency, chatter, false switches.

Run: ``uv run python benchmarks/bench_role_switching.py`` (``--seeds N``, ``--episodes N``).

- Hand-over episodes: the two-door room; a scripted partner (HandoverPartner) leads the
  table through door 1 as in two_doors, stops, and hands the lead over at 16 s (the robot,
  roles.device = planner with the role arbiter, should take it and lead through door 2); in
  the second kind it also takes the lead back at 24 s (it holds the table) and the robot
  should yield. Reported: take-over latency after the hand-over, yield latency after the
  take-back, switches against the ground-truth role changes, success.
- Never-hand-over episodes: every shipped scenario whose partner leads to a goal, and the
  first test-split episodes of the population, with the arbiter on: switches (target: 0).
"""

from __future__ import annotations

import argparse
import dataclasses
import logging

import numpy as np

from cocarry.analysis.metrics import summarize
from cocarry.evaluation import draw_episodes, load_population
from cocarry.scenario import load_scenario, shipped_scenarios
from cocarry.scenario.builders import build_intention
from cocarry.scheme.role import Role
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.human.handover_partner import HandoverEvent, HandoverPartner


def goal_centre(scenario):
    """Where the hand-over partner nudges the table: the goal's centre."""
    lo, hi = scenario.goal.min_corner, scenario.goal.max_corner
    return (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]))


def with_arbiter(scenario):
    roles = dataclasses.replace(
        scenario.roles,
        device="planner",
        operator=(),
        arbiter=dataclasses.replace(scenario.roles.arbiter, enabled=True),
    )
    return dataclasses.replace(scenario, roles=roles)


def handover_run(events: tuple[HandoverEvent, ...], seed: int) -> dict[str, float]:
    scenario = with_arbiter(load_scenario("two_doors"))
    scenario = dataclasses.replace(scenario, duration_s=60.0)
    rng = np.random.default_rng(seed)
    partner = HandoverPartner(
        scenario.human,
        build_intention(scenario),
        events,
        scenario.table.length_m,
        scenario.table.mass_kg,
        scenario.control.period_s,
        rng,
        goal_xy=goal_centre(scenario),
    )
    sim = DyadSimulator(scenario, seed=seed, partner=partner)
    sim.run()
    arbiter = sim.controller.role_arbiter
    assert arbiter is not None
    switches = arbiter.events
    out = {"switches": float(len(switches)), "true_changes": float(partner.true_switches())}
    take = [e.time_s for e in switches if e.target == Role.LEADER]
    give = [e.time_s for e in switches if e.target == Role.FOLLOWER]
    hand = [e.time_s for e in events if e.leader == "robot"]
    back = [e.time_s for e in events if e.leader == "partner"]
    out["takeover_latency_s"] = take[0] - hand[0] if take and hand else float("nan")
    out["yield_latency_s"] = (
        min((g for g in give if g >= back[0]), default=float("nan")) - back[0]
        if back
        else float("nan")
    )
    summary = summarize(sim.frame(), scenario.control.period_s)
    out["success"] = float(summary["success"])
    out["collisions"] = float(summary["collisions"])
    return out


def never_run(scenario, seed: int) -> int:
    scenario = with_arbiter(scenario)
    sim = DyadSimulator(scenario, seed=seed)
    sim.run()
    arbiter = sim.controller.role_arbiter
    assert arbiter is not None
    return len(arbiter.events)


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3, help="seeds of the hand-over episodes")
    parser.add_argument("--episodes", type=int, default=10, help="test-split episodes")
    args = parser.parse_args(argv)
    logging.disable(logging.WARNING)
    report: dict = {"handover": [], "take_back": [], "never": {}}
    kinds = {
        "handover": (HandoverEvent(16.0, "robot"),),
        "take_back": (HandoverEvent(16.0, "robot"), HandoverEvent(24.0, "partner")),
    }
    print(" kind       seed | switches/true | take-over s | yield s | success collisions")
    for kind, events in kinds.items():
        for seed in range(args.seeds):
            r = handover_run(events, seed)
            report[kind].append(r)
            print(
                f" {kind:10s} {seed:4d} | {r['switches']:.0f}/{r['true_changes']:.0f}"
                f"           | {r['takeover_latency_s']:11.2f} | {r['yield_latency_s']:7.2f} |"
                f" {r['success']:.0f} {r['collisions']:.0f}"
            )
    for name in shipped_scenarios():
        base = load_scenario(name)
        if base.goal is None or name == "two_doors":
            continue
        report["never"][name] = never_run(base, 0)
    for episode in draw_episodes(load_population(None), "test", args.episodes, seed=0):
        if episode.scenario.goal is not None:
            report["never"][episode.scenario.name] = never_run(episode.scenario, 0)
    false = {k: v for k, v in report["never"].items() if v}
    print(
        f"never-hand-over episodes: {len(report['never'])}, with a switch: {len(false)}"
        + (f" ({false})" if false else "")
    )
    return report


if __name__ == "__main__":
    main()
