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
the fixed centre) and the others of ``--followers`` (default ``centred`` and ``adaptive``),
with the simulator seeds ``--sim-seeds``; the RMS of the robot's frontal and lateral force
over the turning segments (each until 1 s after its end), per episode, then averaged over
the episodes and seeds. ``--method`` sets ``planner.rotation_centre.method`` (the centred
follower's estimator). Own pivots: ``--followers`` adds columns (``adaptive``: the adaptive
follower, which plays the intended lateral and angular velocity together).

``--population`` draws the episodes from another population file or a shipped one by name:
``pivots`` (the default population whose partners pivot about X, the table's middle or their
own grasp in the turns and curves of open-floor scripts; the true centre of each turning
segment is its ``pivot_m``). ``--pivoted`` keeps only the episodes with a turning segment
about a point other than X; ``--workers`` (at most 2) runs episodes in parallel processes
(the figures do not depend on it).
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
from multiprocessing import Pool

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


def with_centre(scenario, **centre):
    """The scenario with ``planner.rotation_centre`` fields replaced."""
    rc = dataclasses.replace(scenario.planner.rotation_centre, **centre)
    return dataclasses.replace(
        scenario, planner=dataclasses.replace(scenario.planner, rotation_centre=rc)
    )


def run(
    scenario, mode: str, seed: int = 0, follower: str | None = None, method: str | None = None
) -> dict[str, float]:
    centre = {"mode": mode} if method is None else {"mode": mode, "method": method}
    sim = DyadSimulator(with_centre(scenario, **centre), seed=seed, follower=follower)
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


def turning_forces(
    episode, follower: str, seed: int | None = None, method: str | None = None
) -> dict[str, float]:
    """Frontal and lateral RMS of the robot's force over the episode's turning segments."""
    scenario = episode.scenario if method is None else with_centre(episode.scenario, method=method)
    result = simulate(scenario, seed=seed, follower=follower)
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


def pivots(episode) -> list[float]:
    """The true centre (pivot_m ahead of X) of each of the episode's turning segments."""
    return [
        seg.pivot_m
        for seg, label in zip(episode.scenario.intention, episode.labels, strict=True)
        if label.kind in TURNING_KINDS
    ]


def _episode_rows(job) -> list[list[dict[str, float]]]:
    episode, names, seeds, method = job
    logging.disable(logging.WARNING)
    return [[turning_forces(episode, n, seed, method) for n in names] for seed in seeds]


def population_main(
    split: str,
    count: int,
    followers: list[str],
    seeds: list[int | None],
    method: str | None = None,
    population: str | None = None,
    pivoted: bool = False,
    workers: int = 1,
) -> dict:
    episodes = [
        e
        for e in draw_episodes(load_population(population), split, count, seed=0)
        if any(label.kind in TURNING_KINDS for label in e.labels)
        and (not pivoted or any(d != 0.0 for d in pivots(e)))
    ]
    names = ["proactive", *[f for f in followers if f != "proactive"]]
    what = "a turn or a curve about a point other than X" if pivoted else "a turn or a curve"
    print(
        f"population {population or 'default'}, {split} split, first {count} episodes: "
        f"{len(episodes)} with {what}"
    )
    print(
        " episode              seed pivots_m | "
        + " | ".join(f"{n}: frontal lateral ok" for n in names)
    )
    jobs = [(episode, names, seeds, method) for episode in episodes]
    if workers > 1:
        with Pool(workers) as pool:
            per_episode = pool.map(_episode_rows, jobs, chunksize=1)
    else:
        per_episode = [_episode_rows(job) for job in jobs]
    rows = []
    for episode, episode_rows in zip(episodes, per_episode, strict=True):
        centres = ",".join(f"{d:.2f}" for d in pivots(episode))
        for seed, row in zip(seeds, episode_rows, strict=True):
            rows.append(row)
            print(
                f" {episode.scenario.name:20s} {seed!s:4s} {centres:8s} | "
                + " | ".join(
                    f"{r['frontal_rms_N']:7.2f} {r['lateral_rms_N']:7.2f} {r['success']:2.0f}"
                    for r in row
                )
            )
    mean = {
        name: {k: float(np.mean([r[i][k] for r in rows])) for k in rows[0][i]}
        for i, name in enumerate(names)
    }
    fixed = mean["proactive"]
    report: dict = {"mean": mean, "runs": len(rows)}
    for name in names[1:]:
        red_f = 1.0 - mean[name]["frontal_rms_N"] / fixed["frontal_rms_N"]
        red_l = 1.0 - mean[name]["lateral_rms_N"] / fixed["lateral_rms_N"]
        report[name] = {"reduction_frontal": red_f, "reduction_lateral": red_l}
    print(
        f"mean over {len(rows)} runs: "
        + " | ".join(
            f"{n} frontal {mean[n]['frontal_rms_N']:.2f} N, lateral {mean[n]['lateral_rms_N']:.2f}"
            f" N, success {mean[n]['success']:.2f}"
            + (
                f" (reduction frontal {report[n]['reduction_frontal']:+.0%}, lateral"
                f" {report[n]['reduction_lateral']:+.0%})"
                if n in report
                else ""
            )
            for n in names
        )
    )
    return report


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=2, help="seeds per episode")
    parser.add_argument(
        "--split", choices=("train", "test"), default=None, help="the population's episodes"
    )
    parser.add_argument("--episodes", type=int, default=40, help="episodes of --split drawn")
    parser.add_argument(
        "--followers",
        default="centred,adaptive",
        help="followers compared with proactive (the fixed centre), comma-separated",
    )
    parser.add_argument(
        "--sim-seeds",
        default="none",
        help="--split: simulator seeds, comma-separated ('none': the scenario's own)",
    )
    parser.add_argument(
        "--method",
        choices=("intention", "lateral_force"),
        default=None,
        help="the centre estimator (planner.rotation_centre.method; default: the parameter's)",
    )
    parser.add_argument(
        "--population",
        default=None,
        help="--split: a population file, or a shipped one by name (pivots); default: default",
    )
    parser.add_argument(
        "--pivoted",
        action="store_true",
        help="--split: only episodes with a turning segment about a point other than X",
    )
    parser.add_argument("--workers", type=int, default=1, choices=(1, 2), help="processes")
    args = parser.parse_args(argv)
    logging.disable(logging.WARNING)
    followers = [f for f in args.followers.split(",") if f]
    if args.split is not None:
        seeds = [None if s == "none" else int(s) for s in args.sim_seeds.split(",")]
        return population_main(
            args.split,
            args.episodes,
            followers,
            seeds,
            args.method,
            args.population,
            args.pivoted,
            args.workers,
        )
    extra = [f for f in followers if f not in ("proactive", "centred")]
    report = {}
    print(
        " episode              | fixed: frontal lateral partner | estimated: frontal lateral"
        " partner centre_m | reduction frontal lateral"
    )
    for offset in (0.0, 0.6, 1.2):
        for frontal in (0.0, 0.15):
            sc = turning_scenario(offset, frontal)
            rows = [
                (run(sc, "hands", s), run(sc, "estimated", s, method=args.method))
                for s in range(args.seeds)
            ]
            others = {
                f: [run(sc, "hands", s, follower=f) for s in range(args.seeds)] for f in extra
            }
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
            tail = ""
            for f, runs in others.items():
                o = {k: float(np.mean([r[k] for r in runs])) for k in runs[0]}
                report[sc.name][f] = o
                tail += f" | {f}: {o['frontal_rms_N']:7.2f} {o['lateral_rms_N']:7.2f}"
            print(
                f" {sc.name:20s} | {a['frontal_rms_N']:7.2f} {a['lateral_rms_N']:7.2f}"
                f" {a['partner_rms_N']:7.2f} | {b['frontal_rms_N']:7.2f} {b['lateral_rms_N']:7.2f}"
                f" {b['partner_rms_N']:7.2f} {b['centre_m']:8.2f} | {red_f:+6.0%} {red_l:+6.0%}"
                + tail
            )
    return report


if __name__ == "__main__":
    main()
