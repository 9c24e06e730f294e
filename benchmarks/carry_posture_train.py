"""The lowered carrying posture against the carry keyframe on the population's train episodes.

Run with::

    MUJOCO_GL=egl OMP_NUM_THREADS=1 uv run python benchmarks/carry_posture_train.py \
        --episodes 0-20,30-58 --variants off,m20 --out runs/carry_posture.jsonl
    uv run python benchmarks/carry_posture_train.py --summary runs/carry_posture.jsonl

Each (episode, variant) is one run of a follower (``--follower``, default adaptive; one file
per follower for ``--summary``) on the MuJoCo humanoid, the same
``run_task`` as ``cocarry evaluate`` (its row's success and failure), appended to the JSON-lines
file as it ends (an interrupted run resumes where it stopped). Variants: ``off`` (the carry
keyframe, the ``mujoco-keyframe`` backend), ``m20`` (``CarryPostureParameters()``, the
posture as shipped: the ``mujoco`` backend's defaults), ``m0`` (the posture without its
joint margin, the wrists and the torso's pitch at their limits). ``--summary`` prints
successes, falls, drops and collisions by the robot's share of the table,
``(1 - load_share) M``, with the paired episodes each variant alone succeeds on and a
two-sided sign test (docs/mujoco.md, "The lowered carrying posture").
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import json
from math import comb
from pathlib import Path

from index_ranges import parse_indices

VARIANTS = ("off", "m0", "m20")
BANDS = (
    ("< 8.5 kg", 0.0, 8.5),
    ("8.5-12.5 kg", 8.5, 12.5),
    (">= 12.5 kg", 12.5, 1e9),
    ("all", 0.0, 1e9),
)


def _backends() -> None:
    from cocarry.simulation.backends import register_backend
    from cocarry.simulation.mujoco.mujoco_parameters import (
        CarryPostureParameters,
        MujocoSimulatorParameters,
    )
    from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator

    defaults = MujocoSimulatorParameters()
    no_margin = dataclasses.replace(
        defaults,
        host=dataclasses.replace(
            defaults.host,
            carry_posture=CarryPostureParameters(enabled=True, joint_margin_rad=0.0),
        ),
    )
    register_backend(
        "m0",
        lambda scenario, seed=None, follower=None: MujocoSimulator(
            scenario, seed=seed, follower=follower, parameters=no_margin
        ),
    )


def run(episodes: list[int], variants: list[str], out: Path, follower: str = "adaptive") -> None:
    from cocarry.evaluation.episode_drawer import draw_episode
    from cocarry.evaluation.episode_task import EpisodeTask, run_task
    from cocarry.evaluation.population_loader import load_population

    _backends()
    backend = {"off": "mujoco-keyframe", "m0": "m0", "m20": "mujoco-low-carry"}
    rows = _rows(out) if out.exists() else []
    done = {(r["episode"], r["variant"]) for r in rows if r.get("follower", "adaptive") == follower}
    population = load_population()
    with out.open("a") as sink:
        for index in episodes:
            episode = draw_episode(population, "train", index, 0)
            scenario = episode.scenario
            share = (1.0 - scenario.human.load_share) * scenario.table.mass_kg
            for variant in variants:
                if (index, variant) in done:
                    continue
                task = EpisodeTask(
                    index, "train", follower, backend[variant], scenario, "", episode.parameters
                )
                row = run_task(task)
                keep = {k: row.get(k) for k in ("episode", "success", "failure", "wall_s")}
                keep |= {"variant": variant, "share_kg": share, "follower": follower}
                sink.write(json.dumps(keep, default=float) + "\n")
                sink.flush()
                print(index, variant, f"{share:.1f} kg", row["success"], row["failure"])


def _rows(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def _kind(row: dict) -> str:
    failure = row.get("failure") or ""
    if row["success"]:
        return "success"
    for word, kind in (("fell", "fall"), ("dropped", "drop"), ("collision", "collision")):
        if word in failure:
            return kind
    return "other"


def summary(path: Path, baseline: str = "off") -> None:
    seen = {(r["episode"], r["variant"]): r for r in _rows(path)}
    for variant in VARIANTS:
        if variant == baseline:
            continue
        for name, low, high in BANDS:
            episodes = sorted(
                e
                for (e, v), r in seen.items()
                if v == baseline and (e, variant) in seen and low <= r["share_kg"] < high
            )
            if not episodes:
                continue
            cells = []
            for v in (baseline, variant):
                c = collections.Counter(_kind(seen[(e, v)]) for e in episodes)
                cells.append(
                    f"{v}: {c['success']} ok, {c['fall']} falls, {c['drop']} drops, "
                    f"{c['collision']} collisions"
                )
            only_a = sum(
                seen[(e, baseline)]["success"] and not seen[(e, variant)]["success"]
                for e in episodes
            )
            only_b = sum(
                seen[(e, variant)]["success"] and not seen[(e, baseline)]["success"]
                for e in episodes
            )
            n = only_a + only_b
            tail = sum(comb(n, k) for k in range(min(only_a, only_b) + 1))
            p = min(1.0, 2 * tail / 2**n) if n else 1.0
            print(
                f"{name:12s} {len(episodes):3d} episodes | {' | '.join(cells)} | only "
                f"{baseline} {only_a}, only {variant} {only_b}, sign test p = {p:.2f}"
            )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", default="0-20", help="train indices, e.g. 0-20,30-58")
    parser.add_argument("--variants", default="off,m20", help=f"of {', '.join(VARIANTS)}")
    parser.add_argument("--follower", default="adaptive", help="the follower planner")
    parser.add_argument("--out", type=Path, default=Path("runs/carry_posture.jsonl"))
    parser.add_argument("--summary", type=Path, default=None, help="summarise this file")
    args = parser.parse_args()
    if args.summary is not None:
        summary(args.summary)
        return
    args.out.parent.mkdir(parents=True, exist_ok=True)
    run(parse_indices(args.episodes), args.variants.split(","), args.out, args.follower)


if __name__ == "__main__":
    main()
