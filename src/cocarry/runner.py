"""Running a scenario end to end: simulate, log, summarise, draw, into one output folder."""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from cocarry import __version__
from cocarry.analysis.figures import write_figures
from cocarry.analysis.metrics import summarize
from cocarry.analysis.run_log import save_log
from cocarry.scenario.builders import with_leader
from cocarry.scenario.loader import load_scenario, scenario_path
from cocarry.scenario.scenario import Scenario
from cocarry.simulation.backends import make_simulator


@dataclass
class RunResult:
    scenario: Scenario
    summary: dict[str, Any]
    frame: pd.DataFrame
    folder: Path | None


def simulate(
    scenario: Scenario,
    seed: int | None = None,
    follower: str | None = None,
    backend: str = "dyad",
    progress: Callable[[float], Any] | None = None,
) -> RunResult:
    """Run without writing anything."""
    sim = make_simulator(backend, scenario, seed, follower)
    sim.run(progress)
    frame = sim.frame()
    summary = summarize(frame, scenario.control.period_s)
    # A host may stop a run on a failure the log cannot show (a fall, a dropped table).
    failure = getattr(sim, "failure", None)
    if failure:
        summary["success"] = False
    summary["failure"] = failure
    summary = {
        "scenario": scenario.name,
        "seed": sim.seed,
        "follower": sim.follower,
        "backend": backend,
        "cocarry_version": __version__,
        **summary,
    }
    return RunResult(scenario, summary, frame, None)


def run_scenario(
    name_or_path: str | Path,
    seed: int | None = None,
    follower: str | None = None,
    backend: str = "dyad",
    out: Path | None = None,
    figures: bool = True,
    progress: Callable[[float], Any] | None = None,
    leader: str = "scenario",
) -> RunResult:
    """Run a scenario and write ``log.parquet``, ``summary.json``, ``scenario.toml`` and
    ``figures/`` into ``out`` (default ``runs/<scenario>``); ``leader = "planner"`` replaces the
    scenario's leader input by the autonomous leader."""
    source = scenario_path(name_or_path)
    scenario = with_leader(load_scenario(source), leader)
    result = simulate(scenario, seed, follower, backend, progress)
    folder = out if out is not None else Path("runs") / scenario.name
    folder.mkdir(parents=True, exist_ok=True)
    metadata = {
        "scenario": scenario.name,
        "seed": result.summary["seed"],
        "follower": result.summary["follower"],
        "backend": backend,
        "period_s": scenario.control.period_s,
        "scenario_parameters": scenario.to_dict(),
    }
    save_log(result.frame, folder / "log.parquet", metadata)
    (folder / "summary.json").write_text(json.dumps(result.summary, indent=2) + "\n")
    shutil.copyfile(source, folder / "scenario.toml")
    if figures:
        write_figures(
            result.frame,
            folder / "figures",
            scenario.walls,
            scenario.doors,
            (scenario.table.length_m, scenario.table.width_m),
        )
    result.folder = folder
    return result
