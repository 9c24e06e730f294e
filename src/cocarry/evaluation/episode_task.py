"""One unit of work of an evaluation: an episode run with one follower, to one result row.

The function :func:`run_task` is what every engine executes, in this process, in a process
pool or on a Ray worker; it depends only on its task, so the row is the same wherever it runs.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Any

import pandas as pd

from cocarry.analysis.metrics import recognition_after_onsets
from cocarry.errors import CocarryError
from cocarry.scenario.scenario import Scenario

#: The summary keys copied into each row (see docs/metrics.md), and the row's own columns.
SUMMARY_COLUMNS = (
    "success",
    "collisions",
    "completion_time_s",
    "robot_force_frontal_rms_N",
    "robot_force_frontal_peak_N",
    "passive_force_frontal_rms_N",
    "human_force_rms_N",
    "human_work_abs_J",
    "interaction_force_frontal_rms_N",
    "recognition_accuracy",
    "primitive_switches",
    "truth_segments",
)
#: Columns that depend on the machine, not on the episode (left out of determinism checks).
TIMING_COLUMNS = ("cpu_s", "wall_s")


@dataclass(frozen=True)
class EpisodeTask:
    """Run episode ``index`` of ``split`` with ``follower`` on ``backend``.

    Attributes:
        index: The episode's index in its split.
        split: ``train`` or ``test``.
        follower: A follower name of :data:`cocarry.scenario.scenario.FOLLOWERS`.
        backend: A simulation backend (``dyad``, ``mujoco``).
        scenario: The episode's scenario (its ``seed`` is the run's seed).
        scenario_file: Where the scenario was written (recorded in the row).
        parameters: The episode's drawn values, copied into the row.
        log_level: Level of the ``cocarry`` loggers while it runs (per-tick warnings of
            hundreds of runs would bury the progress display).
    """

    index: int
    split: str
    follower: str
    backend: str
    scenario: Scenario
    scenario_file: str
    parameters: dict[str, float | str]
    log_level: int = logging.ERROR

    @property
    def key(self) -> tuple[int, str]:
        return (self.index, self.follower)


def run_task(task: EpisodeTask) -> dict[str, Any]:
    """Simulate the task and return its row; a run that fails with a cocarry error is a row
    with ``success = False`` and the error in ``failure``."""
    logger = logging.getLogger("cocarry")
    level = logger.level
    logger.setLevel(task.log_level)
    try:
        return _run_task(task)
    finally:
        logger.setLevel(level)  # a task run in the caller's process leaves its logging as it was


def _run_task(task: EpisodeTask) -> dict[str, Any]:
    from cocarry.runner import simulate

    wall, cpu = time.perf_counter(), time.process_time()
    row: dict[str, Any] = {
        "episode": task.index,
        "split": task.split,
        "seed": task.scenario.seed,
        "follower": task.follower,
        "backend": task.backend,
    }
    after_reaction = None
    try:
        result = simulate(task.scenario, follower=task.follower, backend=task.backend)
        summary = result.summary
        after_reaction = _recognition_after_reaction(result.frame, task.scenario)
    except CocarryError as exc:
        summary = {"success": False, "collisions": 0, "failure": f"error: {exc}"}
    for key in SUMMARY_COLUMNS:
        row[key] = summary.get(key)
    row["recognition_after_reaction"] = after_reaction
    row["detection_latency_s"] = summary.get("detection_latency_mean_s")
    row["failure"] = summary.get("failure") or ("" if summary.get("success") else _why(summary))
    row["scenario_file"] = task.scenario_file
    row["cpu_s"] = time.process_time() - cpu
    row["wall_s"] = time.perf_counter() - wall
    row.update(task.parameters)
    return row


def _recognition_after_reaction(frame: pd.DataFrame, scenario: Scenario) -> float | None:
    """Recognition over the follower phase leaving out the first reaction delay of the
    partner after every change of its intention (an extra figure beside the official
    ``recognition_accuracy``; docs/evaluation.md)."""
    rows = frame[(frame["running"] > 0) & (frame["role"].astype(str) == "follower")]
    return recognition_after_onsets(rows, scenario.human.reaction_delay_s)


def _why(summary: dict[str, Any]) -> str:
    """A short reason for a run that did not succeed."""
    if summary.get("collisions"):
        return "collision"
    return "goal not reached"
