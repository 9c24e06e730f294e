"""Metrics of a run, computed from its log alone (so they are the same for every backend).

Every key of the summary is defined in docs/metrics.md; the definitions live here.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from cocarry.planning.primitive import Primitive

PRIMITIVE_NAMES = tuple(p.value for p in Primitive)


def _rms(x: np.ndarray) -> float | None:
    return float(np.sqrt(np.mean(np.square(x)))) if len(x) else None


def _peak(x: np.ndarray) -> float | None:
    return float(np.max(np.abs(x))) if len(x) else None


def collision_events(frame: pd.DataFrame) -> int:
    """Number of collision onsets (rising edges of any collision flag)."""
    hit = (
        frame["collision_table"] + frame["collision_robot"] + frame["collision_human"]
    ).to_numpy() > 0
    return int(np.count_nonzero(hit[1:] & ~hit[:-1]) + (1 if len(hit) and hit[0] else 0))


def interaction_force(f_robot: np.ndarray, f_partner: np.ndarray) -> np.ndarray:
    """Workless (squeeze) part of two forces on one axis: when they oppose, the smaller
    magnitude, signed as the robot's force; zero when they agree."""
    opposed = np.sign(f_robot) * np.sign(f_partner) < 0
    return np.where(opposed, np.sign(f_robot) * np.minimum(np.abs(f_robot), np.abs(f_partner)), 0.0)


def force_metrics(rows: pd.DataFrame, period_s: float) -> dict[str, Any]:
    """Forces, effort and power over a set of rows (a phase)."""
    f = rows["force_frontal"].to_numpy()
    passive = rows["passive_force_frontal"].to_numpy()
    fh = rows["human_force_frontal"].to_numpy()
    fh_xy = np.hypot(rows["Fh_x"].to_numpy(), rows["Fh_y"].to_numpy())
    human_power = (
        rows["Fh_x"] * rows["human_grasp_vx"] + rows["Fh_y"] * rows["human_grasp_vy"]
    ).to_numpy()
    robot_power = (
        rows["Ftrue_x"] * rows["dX_x"]
        + rows["Ftrue_y"] * rows["dX_y"]
        + rows["Ftrue_yaw"] * rows["dX_yaw"]
    ).to_numpy()
    moving = np.abs(robot_power) > 1e-3
    interaction = interaction_force(f, fh)
    return {
        "duration_s": float(len(rows) * period_s),
        "robot_force_frontal_rms_N": _rms(f),
        "robot_force_frontal_peak_N": _peak(f),
        "passive_force_frontal_rms_N": _rms(passive),
        "passive_force_frontal_peak_N": _peak(passive),
        "human_force_rms_N": _rms(fh_xy),
        "human_force_frontal_rms_N": _rms(fh),
        "human_work_J": float(np.sum(human_power) * period_s) if len(rows) else None,
        "human_work_abs_J": float(np.sum(np.abs(human_power)) * period_s) if len(rows) else None,
        "robot_power_mean_W": float(np.mean(robot_power)) if len(rows) else None,
        "robot_power_negative_fraction": (
            float(np.mean(robot_power[moving] < 0.0)) if np.any(moving) else None
        ),
        "interaction_force_frontal_rms_N": _rms(interaction),
        "interaction_force_frontal_mean_abs_N": float(np.mean(np.abs(interaction)))
        if len(rows)
        else None,
    }


def recognition_metrics(rows: pd.DataFrame) -> dict[str, Any]:
    """How well the robot's primitive matches the leader's ground-truth intention."""
    truth = rows["intention"].astype(str).to_numpy()
    guess = rows["primitive"].astype(str).to_numpy()
    t = rows["t"].to_numpy()
    valid = (truth != "none") & (guess != "none")
    confusion = {a: {b: 0 for b in PRIMITIVE_NAMES} for a in PRIMITIVE_NAMES}
    for a, b in zip(truth[valid], guess[valid], strict=True):
        if a in confusion and b in confusion[a]:
            confusion[a][b] += 1
    latencies: list[float] = []
    missed = 0
    changes = np.flatnonzero(truth[1:] != truth[:-1]) + 1
    bounds = [*changes.tolist(), len(truth)]
    for i, start in enumerate(changes):
        label = truth[start]
        if label == "none" or guess[start - 1] == "none":
            continue
        end = bounds[i + 1]
        hit = np.flatnonzero(guess[start:end] == label)
        if len(hit):
            latencies.append(float(t[start + hit[0]] - t[start]))
        else:
            missed += 1
    return {
        "recognition_accuracy": float(np.mean(truth[valid] == guess[valid]))
        if np.any(valid)
        else None,
        "recognition_samples": int(np.count_nonzero(valid)),
        "confusion_matrix": confusion,
        "detection_latency_mean_s": float(np.mean(latencies)) if latencies else None,
        "detection_latency_median_s": float(np.median(latencies)) if latencies else None,
        "detection_latency_max_s": float(np.max(latencies)) if latencies else None,
        "intention_changes_detected": len(latencies),
        "intention_changes_missed": missed,
    }


def chatter_metrics(rows: pd.DataFrame) -> dict[str, int | None]:
    """How often the robot's reported primitive changes, against how often the truth does.

    ``primitive_switches``: changes of the reported primitive from one row to the next (rows
    where it is ``none`` are left out; None when it is ``none`` throughout, a planner without
    primitives). ``truth_segments``: runs of one ground-truth label (``none`` rows left out;
    consecutive segments of the script with the same label are one run, as a recognizer sees
    them; None without ground truth). No chatter: switches close to ``truth_segments - 1``.
    """
    guess = rows["primitive"].astype(str).to_numpy()
    truth = rows["intention"].astype(str).to_numpy()
    guess = guess[guess != "none"]
    truth = truth[truth != "none"]
    return {
        "primitive_switches": int(np.count_nonzero(guess[1:] != guess[:-1]))
        if len(guess)
        else None,
        "truth_segments": 1 + int(np.count_nonzero(truth[1:] != truth[:-1]))
        if len(truth)
        else None,
    }


def recognition_after_onsets(rows: pd.DataFrame, onset_s: float) -> float | None:
    """Recognition accuracy leaving out the first ``onset_s`` of every ground-truth segment
    after the first (an extra figure, never the official one: e.g. with ``onset_s`` the
    partner's reaction delay, the part of each change a causal observer of the partner's
    body cannot have seen yet). None when no sample is left.
    """
    truth = rows["intention"].astype(str).to_numpy()
    guess = rows["primitive"].astype(str).to_numpy()
    t = rows["t"].to_numpy()
    keep = (truth != "none") & (guess != "none")
    changes = np.flatnonzero(truth[1:] != truth[:-1]) + 1
    for start in changes:
        keep[start:][t[start:] < t[start] + onset_s - 1e-9] = False
    return float(np.mean(truth[keep] == guess[keep])) if np.any(keep) else None


def summarize(frame: pd.DataFrame, period_s: float) -> dict[str, Any]:
    """The summary of a run (see docs/metrics.md for every key)."""
    run = frame[frame["running"] > 0]
    role = run["role"].astype(str)
    collisions = collision_events(frame)
    # The goal counts if the table is in it at the end; completion is its last entry.
    in_goal = frame["in_goal"].to_numpy() > 0
    completion = None
    if len(in_goal) and in_goal[-1]:
        outside = np.flatnonzero(~in_goal)
        first = outside[-1] + 1 if len(outside) else 0
        completion = float(frame["t"].iloc[first])
    follower_rows = run[role == "follower"]
    headline_rows = follower_rows if len(follower_rows) else run
    phases = {
        name: force_metrics(run[role == name], period_s)
        for name in ("follower", "leader", "standalone")
        if np.any(role == name)
    }
    for name, rows in (("follower", run[role == "follower"]), ("leader", run[role == "leader"])):
        if name in phases:
            phases[name].update(recognition_metrics(rows))
            phases[name].update(chatter_metrics(rows))
    headline = force_metrics(headline_rows, period_s)
    recognition = recognition_metrics(follower_rows)
    summary: dict[str, Any] = {
        "success": bool(completion is not None and collisions == 0),
        "collisions": collisions,
        "completion_time_s": completion,
        "duration_s": float(frame["t"].iloc[-1]) if len(frame) else 0.0,
        "mass_estimate_kg": float(run["mass_estimate"].iloc[0]) if len(run) else None,
        "sensor_fault_s": float(frame["sensor_fault"].sum() * period_s),
        **{k: headline[k] for k in headline if k != "duration_s"},
        "recognition_accuracy": recognition["recognition_accuracy"],
        "detection_latency_mean_s": recognition["detection_latency_mean_s"],
        "detection_latency_median_s": recognition["detection_latency_median_s"],
        **chatter_metrics(follower_rows),
        "phases": phases,
    }
    return _finite(summary)


def _finite(value: Any) -> Any:
    """NaN/inf to None, recursively, so the summary is strict JSON."""
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
