"""Benchmark of the evaluation engines: episodes per second with 1 and 2 workers, local and
Ray, and the scaling from 1 to 2 workers.

Run: ``OMP_NUM_THREADS=1 uv run python benchmarks/bench_evaluate.py`` (``--episodes N``,
``--followers a,b``; ``--quick``: 2 episodes, passive only).

The same drawn episodes (test split, seed 0, default population, dyad backend with legs) run
on each engine; an episode is one run per follower. Engine start-up (the process pool's
spawn, ``ray.init``) is timed apart: each engine runs one warm-up task per worker first, then
the timed batch. The rows are checked identical across engines. Besides the wall-clock rate
the benchmark prints the simulation's CPU time per episode, which a busy machine inflates
less than wall time, and the cores the runs actually got (simulation CPU time / wall time):
on a machine shared with other jobs, the scaling from 1 to 2 workers is bounded by it.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from typing import Any

from cocarry.evaluation import draw_episodes, load_population
from cocarry.evaluation.engine import make_engine
from cocarry.evaluation.episode_task import TIMING_COLUMNS, EpisodeTask


def _tasks(episodes: int, followers: Sequence[str], start: int = 0) -> list[EpisodeTask]:
    drawn = draw_episodes(load_population(), "test", episodes, seed=0, start=start)
    return [
        EpisodeTask(e.index, e.split, f, "dyad", e.scenario, "-", dict(e.parameters))
        for e in drawn
        for f in followers
    ]


def _measure(engine_name: str, workers: int, tasks: list[EpisodeTask]) -> dict[str, Any]:
    started = time.perf_counter()
    engine = make_engine(engine_name, workers)
    warm = _tasks(workers, ["passive"], start=10_000)
    engine.run(warm, lambda row: None)
    startup = time.perf_counter() - started
    rows: list[dict[str, Any]] = []
    begin = time.perf_counter()
    engine.run(tasks, rows.append)
    wall = time.perf_counter() - begin
    engine.close()
    rows.sort(key=lambda r: (r["episode"], r["follower"]))
    return {
        "startup_s": startup,
        "wall_s": wall,
        "rows": rows,
        "cpu_s": sum(r["cpu_s"] for r in rows),
    }


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=6)
    parser.add_argument("--followers", default="passive,proactive,oracle")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args(argv)
    episodes, followers = args.episodes, args.followers.split(",")
    if args.quick:
        episodes, followers = 2, ["passive"]
    tasks = _tasks(episodes, followers)
    print(f"{episodes} episodes x {len(followers)} followers ({len(tasks)} runs), dyad with legs")
    print(f"{'engine':<7} {'workers':>7} {'start-up [s]':>12} {'wall [s]':>9} "
          f"{'episodes/s':>10} {'CPU s/episode':>13} {'cores used':>10}")  # fmt: skip
    results: dict[tuple[str, int], dict[str, Any]] = {}
    for engine_name in ("local", "ray"):
        for workers in (1, 2):
            r = _measure(engine_name, workers, tasks)
            results[(engine_name, workers)] = r
            rate = episodes / r["wall_s"]
            print(
                f"{engine_name:<7} {workers:>7} {r['startup_s']:>12.1f} {r['wall_s']:>9.1f} "
                f"{rate:>10.3f} {r['cpu_s'] / episodes:>13.2f} {r['cpu_s'] / r['wall_s']:>10.2f}",
                flush=True,
            )
    for engine_name in ("local", "ray"):
        one, two = results[(engine_name, 1)], results[(engine_name, 2)]
        print(f"{engine_name}: scaling 1 -> 2 workers {one['wall_s'] / two['wall_s']:.2f}x")

    def strip(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
        return [{k: v for k, v in row.items() if k not in TIMING_COLUMNS} for row in rows]

    reference = strip(results[("local", 1)]["rows"])
    same = all(strip(r["rows"]) == reference for r in results.values())
    print(f"rows identical across engines and workers: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
