"""Benchmark of the dynamic centre of rotation (issue 14): forces on turning episodes.

Run: ``uv run python benchmarks/bench_rotation_centre.py``.

Turning episodes built from turn_in_place: the partner turns the table about a point d ahead
of the robot's hands on the table's axis (d = 0: the paper's case, about the hands; 0.6 m:
about the table's middle; 1.2 m: about the partner's own grasp), on the spot and along
curves (walking while turning). The proactive follower runs each with the paper's fixed
centre and with the estimated one. It reports the RMS of the robot's measured force on the
frontal and lateral axes (its own frame) and of the partner's |Fh|, while the controller
runs, and the centre estimated at the end of the first turn.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging

import numpy as np

from cocarry.scenario import load_scenario
from cocarry.scene.intention_segment import IntentionSegment
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def turning_scenario(offset_m: float, frontal: float, rate: float = 0.3):
    """turn_in_place with the partner turning about the point ``offset_m`` ahead of X."""
    base = load_scenario("turn_in_place")
    kind = "walk_turn" if frontal else "turn"
    moving = (frontal, -rate * offset_m, rate)
    segments = (
        IntentionSegment("stop", 3.0),
        IntentionSegment(kind, 5.0, moving),
        IntentionSegment("stop", 3.0),
        IntentionSegment(kind, 4.0, (frontal, rate * offset_m, -rate)),
        IntentionSegment("stop", 4.0),
    )
    name = f"turn_about_{offset_m:.1f}m" + ("_curve" if frontal else "")
    return dataclasses.replace(
        base,
        name=name,
        intention=segments,
        goal=None,
        duration_s=sum(s.duration_s for s in segments),
    )


def run(scenario, mode: str, seed: int = 0) -> dict[str, float]:
    rc = dataclasses.replace(scenario.planner.rotation_centre, mode=mode)
    scenario = dataclasses.replace(
        scenario, planner=dataclasses.replace(scenario.planner, rotation_centre=rc)
    )
    sim = DyadSimulator(scenario, seed=seed)
    sim.run()
    f = sim.frame()
    on = f["running"].to_numpy() > 0
    yaw = f["X_yaw"].to_numpy()[on]
    fx, fy = f["F_x"].to_numpy()[on], f["F_y"].to_numpy()[on]
    frontal = np.cos(yaw) * fx + np.sin(yaw) * fy
    lateral = -np.sin(yaw) * fx + np.cos(yaw) * fy
    fh = np.hypot(f["Fh_x"].to_numpy(), f["Fh_y"].to_numpy())[on]
    follower = sim.controller.roles.planners[next(iter(sim.controller.roles.planners))]
    centre = getattr(getattr(follower, "centre", None), "offset_m", 0.0)
    rms = lambda x: float(np.sqrt(np.mean(np.square(x))))  # noqa: E731
    return {
        "frontal_rms_N": rms(frontal),
        "lateral_rms_N": rms(lateral),
        "partner_rms_N": rms(fh),
        "centre_m": float(centre),
        "collisions": float(sim.collisions),
    }


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=2, help="seeds per episode")
    args = parser.parse_args(argv)
    logging.disable(logging.WARNING)
    report = {}
    print(
        " episode              | fixed: frontal lateral partner | estimated: frontal lateral"
        " partner centre_m | reduction frontal lateral"
    )
    for offset in (0.0, 0.6, 1.2):
        for frontal in (0.0, 0.15):
            sc = turning_scenario(offset, frontal)
            rows = [(run(sc, "hands", s), run(sc, "estimated", s)) for s in range(args.seeds)]
            a = {k: float(np.mean([r[0][k] for r in rows])) for k in rows[0][0]}
            b = {k: float(np.mean([r[1][k] for r in rows])) for k in rows[0][1]}
            red_f = 1.0 - b["frontal_rms_N"] / a["frontal_rms_N"]
            red_l = 1.0 - b["lateral_rms_N"] / a["lateral_rms_N"]
            report[sc.name] = {
                "fixed": a,
                "estimated": b,
                "reduction_frontal": red_f,
                "reduction_lateral": red_l,
            }
            print(
                f" {sc.name:20s} | {a['frontal_rms_N']:7.2f} {a['lateral_rms_N']:7.2f}"
                f" {a['partner_rms_N']:7.2f} | {b['frontal_rms_N']:7.2f} {b['lateral_rms_N']:7.2f}"
                f" {b['partner_rms_N']:7.2f} {b['centre_m']:8.2f} | {red_f:+6.0%} {red_l:+6.0%}"
            )
    return report


if __name__ == "__main__":
    main()
