"""An evaluation end to end: draw the episodes, write their scenarios, run every episode with
every follower on an engine (resumable), gather the rows, write the report.

Output folder::

    evaluation.json      what was evaluated (population, split, seed, backend, safety) and each
                         session
    scenarios/NAME.toml  every episode, re-runnable alone with ``cocarry run FILE``
    rows/*.json          one finished (episode, follower) row each, written as it finishes
    episodes.parquet     all rows, one per episode and follower
    report.md, figures/  the summary
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from cocarry import __version__
from cocarry.errors import CocarryError
from cocarry.evaluation.engine import make_engine
from cocarry.evaluation.episode import SPLITS
from cocarry.evaluation.episode_drawer import draw_episodes
from cocarry.evaluation.episode_task import EpisodeTask
from cocarry.evaluation.evaluation_report import write_report
from cocarry.evaluation.population_loader import default_population_path, load_population
from cocarry.evaluation.progress_display import ProgressDisplay
from cocarry.evaluation.result_store import ResultStore
from cocarry.evaluation.scenario_writer import label_comments, write_scenario

DEFAULT_FOLLOWERS = ("passive", "proactive", "oracle")
#: What a manifest written before a key existed stands for (evaluations ran supervised).
_BEFORE_THE_KEY: dict[str, Any] = {"safety": True}


@dataclasses.dataclass(frozen=True)
class EvaluationConfig:
    """What to evaluate and how (the flags of ``cocarry evaluate``)."""

    out: Path
    episodes: int = 20
    split: str = "test"
    seed: int = 0
    followers: tuple[str, ...] = DEFAULT_FOLLOWERS
    backend: str = "dyad"
    engine: str = "local"
    workers: int | None = None
    address: str | None = None
    population_file: Path | None = None
    resume: bool = False
    quiet: bool = False
    log_level: int = logging.ERROR
    #: False: every episode runs without the safety supervisor (``--safety off``), to measure
    #: what the supervisor changes; the written scenarios say ``[safety] enabled = false``.
    safety: bool = True


@dataclasses.dataclass
class EvaluationResult:
    frame: pd.DataFrame
    report: Path
    parquet: Path
    wall_s: float
    cpu_s: float
    session_runs: int


def check_followers(followers: Sequence[str]) -> tuple[str, ...]:
    """The followers, checked against the planners the scenarios know (read at call time, so
    a follower added to :data:`cocarry.scenario.scenario.FOLLOWERS` is accepted)."""
    from cocarry.scenario import scenario

    names = tuple(f.strip() for f in followers if f.strip())
    unknown = [f for f in names if f not in scenario.FOLLOWERS]
    if not names or unknown or len(set(names)) != len(names):
        raise CocarryError(
            f"--followers {','.join(followers)!r} is invalid: allowed distinct names among "
            f"{', '.join(scenario.FOLLOWERS)}"
        )
    return names


def _manifest_key(config: EvaluationConfig, population: dict[str, Any]) -> dict[str, Any]:
    return {
        "population": population,
        "split": config.split,
        "seed": config.seed,
        "backend": config.backend,
        "safety": config.safety,
    }


def evaluate(config: EvaluationConfig) -> EvaluationResult:
    """Run the evaluation of ``config`` and write its folder (see the module docstring).

    Raises:
        CocarryError: Bad flags, ``out`` a file or a folder holding other files, a folder
            holding another evaluation, or (``resume``) a folder whose population, split,
            seed or backend differ from ``config``'s.
    """
    if config.split not in SPLITS:
        raise CocarryError(f"--split {config.split!r}: one of {', '.join(SPLITS)}")
    if config.episodes < 1:
        raise CocarryError(f"--episodes must be >= 1, got {config.episodes}")
    followers = check_followers(config.followers)
    population = load_population(config.population_file)
    if config.out.exists() and not config.out.is_dir():
        raise CocarryError(f"--out {config.out} is an existing file, not a folder: give a folder")
    store = ResultStore(config.out)
    key = _manifest_key(config, population.to_dict())
    manifest = store.read_manifest()
    if manifest is None and not store.rows() and config.out.is_dir() and any(config.out.iterdir()):
        raise CocarryError(
            f"--out {config.out} holds other files, not an evaluation: choose an empty or new "
            "folder (an evaluation's folder holds only its own files)"
        )
    if manifest is not None or store.rows():
        if not config.resume:
            raise CocarryError(
                f"{config.out} already holds an evaluation: pass --resume to continue it, "
                "or choose another --out"
            )
        if manifest is not None:
            for name, value in key.items():
                if manifest.get(name, _BEFORE_THE_KEY.get(name)) != value:
                    raise CocarryError(
                        f"--resume: {config.out} was evaluated with another {name} "
                        f"({manifest.get(name)!r}); use the same flags or another --out"
                    )
    sessions = list(manifest.get("sessions", [])) if manifest else []
    population_file = str(config.population_file or default_population_path())
    store.write_manifest({**key, "population_file": population_file, "sessions": sessions})

    episodes = draw_episodes(population, config.split, config.episodes, config.seed)
    scenarios = config.out / "scenarios"
    tasks = []
    done = store.done()
    if not config.safety:
        episodes = [
            dataclasses.replace(
                e,
                scenario=dataclasses.replace(
                    e.scenario, safety=dataclasses.replace(e.scenario.safety, enabled=False)
                ),
            )
            for e in episodes
        ]
    for episode in episodes:
        path = scenarios / f"{episode.name}.toml"
        header = [
            f"Episode {episode.index} of the {episode.split} split of population "
            f"{population.name!r} (seed {config.seed}), drawn by cocarry {__version__}.",
            f"Re-run alone: cocarry run {path} --follower FOLLOWER",
            *label_comments(episode.labels),
        ]
        write_scenario(episode.scenario, path, header)
        for follower in followers:
            if (episode.index, follower) in done:
                continue
            tasks.append(
                EpisodeTask(
                    episode.index,
                    episode.split,
                    follower,
                    config.backend,
                    episode.scenario,
                    str(path),
                    dict(episode.parameters),
                    config.log_level,
                )
            )
    total = len(episodes) * len(followers)
    already: dict[int, int] = {}
    for index, follower in done:
        if index < config.episodes and follower in followers:
            already[index] = already.get(index, 0) + 1
    progress = ProgressDisplay(total, len(followers), already, quiet=config.quiet)
    cpu = [0.0]

    def on_row(row: dict[str, Any]) -> None:
        store.write(row)
        cpu[0] += float(row.get("cpu_s") or 0.0)
        progress.advance(int(row["episode"]))

    start = time.perf_counter()
    engine = make_engine(config.engine, config.workers, config.address) if tasks else None
    workers = engine.workers if engine is not None else (config.workers or 1)
    try:
        if engine is not None:
            engine.run(tasks, on_row)
    finally:
        wall = time.perf_counter() - start
        if engine is not None:
            engine.close()
        sessions.append(
            {
                "engine": config.engine,
                "workers": workers,
                "episodes": config.episodes,
                "followers": list(followers),
                "runs": progress.done - progress.already,
                "wall_s": wall,
                "cpu_s": cpu[0],
                "finished": progress.done >= total,
            }
        )
        store.write_manifest({**key, "population_file": population_file, "sessions": sessions})

    parquet = config.out / "episodes.parquet"
    drawn = {e.index: e.parameters for e in episodes}
    frame = store.consolidate(range(config.episodes), followers, parquet, drawn)
    meta = {
        "split": config.split,
        "population": population.name,
        "population_file": population_file,
        "seed": config.seed,
        "backend": config.backend,
        "engine": config.engine,
        "workers": workers,
        "session_runs": len(tasks),
        "wall_s": wall,
        "cpu_s": cpu[0],
        "total_cpu_s": float(frame["cpu_s"].sum()) if "cpu_s" in frame else 0.0,
        "sessions": sessions,
    }
    report = write_report(frame, followers, config.out, meta)
    return EvaluationResult(frame, report, parquet, wall, cpu[0], len(tasks))


__all__ = [
    "DEFAULT_FOLLOWERS",
    "EvaluationConfig",
    "EvaluationResult",
    "check_followers",
    "evaluate",
]
