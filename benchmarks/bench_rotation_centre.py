"""Benchmark of the dynamic centre of rotation (issue 14): forces on turning episodes.

Run: ``uv run python benchmarks/bench_rotation_centre.py`` (own pivots), or
``... --split train --episodes 40`` (the population's turning episodes).

Turning episodes built from turn_in_place: the partner turns the table about a point d ahead
of the robot's hands on the table's axis (d = 0: the paper's case, about the hands; 0.6 m:
about the table's middle; 1.2 m: about the partner's own grasp), on the spot and along
curves (walking while turning). The proactive follower runs each with the paper's fixed
centre and with the estimated one. It reports the RMS of the robot's measured force on the
frontal and lateral axes (its own frame) and of the partner's |Fh|, while the controller
runs, and the centre estimated at the end of the first turn.

With ``--split``: the population's episodes of that split (seed 0, the first ``--episodes``)
that hold a turn on the spot or a curve, each run with the paper's follower (``proactive``,
the fixed centre) and the centred one (``centred``); the RMS of the robot's frontal and
lateral force over the turning segments (each until 1 s after its end), per episode, then
averaged over the episodes.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging

import numpy as np

from cocarry.evaluation import draw_episodes, load_population
from cocarry.runner import simulate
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


TURNING_KINDS = ("turn", "curve")


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def turning_forces(episode, follower: str) -> dict[str, float]:
    """Frontal and lateral RMS of the robot's force over the episode's turning segments."""
    result = simulate(episode.scenario, follower=follower)
    f = result.frame
    t = f["t"].to_numpy()
    on = np.zeros(len(t), dtype=bool)
    for label in episode.labels:
        if label.kind in TURNING_KINDS:
            on |= (t >= label.start_s) & (t < label.start_s + label.duration_s + 1.0)
    yaw = f["X_yaw"].to_numpy()[on]
    fx, fy = f["F_x"].to_numpy()[on], f["F_y"].to_numpy()[on]
    return {
        "frontal_rms_N": _rms(np.cos(yaw) * fx + np.sin(yaw) * fy),
        "lateral_rms_N": _rms(-np.sin(yaw) * fx + np.cos(yaw) * fy),
        "success": float(bool(result.summary["success"])),
    }


def population_main(split: str, count: int) -> dict:
    episodes = [
        e
        for e in draw_episodes(load_population(None), split, count, seed=0)
        if any(label.kind in TURNING_KINDS for label in e.labels)
    ]
    print(f"{split} split, first {count} episodes: {len(episodes)} with a turn or a curve")
    print(" episode              | fixed: frontal lateral ok | centred: frontal lateral ok")
    rows = []
    for episode in episodes:
        a, b = turning_forces(episode, "proactive"), turning_forces(episode, "centred")
        rows.append((a, b))
        print(
            f" {episode.name:20s} | {a['frontal_rms_N']:7.2f} {a['lateral_rms_N']:7.2f}"
            f" {a['success']:2.0f} | {b['frontal_rms_N']:7.2f} {b['lateral_rms_N']:7.2f}"
            f" {b['success']:2.0f}"
        )
    mean = {
        side: {k: float(np.mean([r[i][k] for r in rows])) for k in rows[0][i]}
        for i, side in enumerate(("fixed", "centred"))
    }
    red_f = 1.0 - mean["centred"]["frontal_rms_N"] / mean["fixed"]["frontal_rms_N"]
    red_l = 1.0 - mean["centred"]["lateral_rms_N"] / mean["fixed"]["lateral_rms_N"]
    print(
        f"mean over {len(rows)}: fixed frontal {mean['fixed']['frontal_rms_N']:.2f} N, lateral"
        f" {mean['fixed']['lateral_rms_N']:.2f} N, success {mean['fixed']['success']:.2f} |"
        f" centred frontal {mean['centred']['frontal_rms_N']:.2f} N, lateral"
        f" {mean['centred']['lateral_rms_N']:.2f} N, success {mean['centred']['success']:.2f}"
        f" | reduction frontal {red_f:+.0%}, lateral {red_l:+.0%}"
    )
    return {"mean": mean, "reduction_frontal": red_f, "reduction_lateral": red_l}


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=2, help="seeds per episode")
    parser.add_argument(
        "--split", choices=("train", "test"), default=None, help="the population's episodes"
    )
    parser.add_argument("--episodes", type=int, default=40, help="episodes of --split drawn")
    args = parser.parse_args(argv)
    logging.disable(logging.WARNING)
    if args.split is not None:
        return population_main(args.split, args.episodes)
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
