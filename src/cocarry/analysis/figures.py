"""Figures of a run, equivalent to the paper's Fig. 5, 6 and 7, plus a primitive timeline."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Circle, Polygon

from cocarry.analysis.atomic_write import replace_folder_atomically
from cocarry.analysis.landed_footsteps import landed_footsteps
from cocarry.errors import LogFormatError
from cocarry.planning.primitive import Primitive
from cocarry.world.collision import rectangle_corners
from cocarry.world.door import Door
from cocarry.world.wall import Wall

_COLORS = {
    "stop": "#7f7f7f",
    "walk": "#1f77b4",
    "side": "#2ca02c",
    "turn": "#d62728",
    "walk_turn": "#9467bd",
    "none": "#ffffff",
}


def _running(frame: pd.DataFrame) -> pd.DataFrame:
    """The rows after the start-up (all rows if the log stops before it ends)."""
    run = frame[frame["running"] > 0]
    return run if len(run) >= 2 else frame


def _switch_times(frame: pd.DataFrame) -> list[float]:
    role = frame["role"].astype(str).to_numpy()
    idx = np.flatnonzero(role[1:] != role[:-1]) + 1
    return [float(frame["t"].iloc[i]) for i in idx]


_LEADER_SHADE = "#fff3c4"


def _leader_spans(frame: pd.DataFrame) -> list[tuple[float, float]]:
    """(start, end) [s] of the stretches where the robot leads."""
    leads = (frame["role"].astype(str).to_numpy() == "leader").astype(int)
    t = frame["t"].to_numpy()
    edges = np.flatnonzero(np.diff(np.concatenate(([0], leads, [0]))))
    return [
        (float(t[a]), float(t[min(b, len(t) - 1)]))
        for a, b in zip(edges[::2], edges[1::2], strict=True)
    ]


def _mark_switches(ax: plt.Axes, frame: pd.DataFrame, label: bool = True) -> None:
    """Role switches as dotted lines; the leader phase shaded and named."""
    for start, end in _leader_spans(frame):
        ax.axvspan(start, end, color=_LEADER_SHADE, zorder=0, lw=0)
        if label:
            ax.text(
                end,
                ax.get_ylim()[1],
                "robot leads ",
                ha="right",
                va="top",
                fontsize=8,
                color="#8a6d00",
            )
    for t in _switch_times(frame):
        ax.axvline(t, color="k", ls=":", lw=1)
        if label:
            ax.text(t, ax.get_ylim()[1], " role switch", va="top", fontsize=8)


def _save(fig: plt.Figure, path: Path) -> None:
    fig.tight_layout()
    # bbox "tight": legends placed outside the axes are kept, blank margins dropped.
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)


def _finish_top_view(ax: plt.Axes, title: str) -> None:
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
    # Outside the axes, so it never covers a wall or the path.
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, borderaxespad=0.0)
    ax.autoscale_view()


def draw_world(ax: plt.Axes, walls: Sequence[Wall], doors: Sequence[Door]) -> None:
    """Walls as filled rectangles, doors labelled."""
    for w in walls:
        corners = rectangle_corners(
            np.array(w.center), np.array([0.5 * w.length, 0.5 * w.thickness]), w.angle
        )
        ax.add_patch(Polygon(corners, closed=True, color="#444444"))
    for d in doors:
        ax.annotate(d.name, d.center, textcoords="offset points", xytext=(6, 6), fontsize=8)


def trajectory_figure(
    frame: pd.DataFrame,
    walls: Sequence[Wall],
    doors: Sequence[Door],
    table_size: tuple[float, float],
    path: Path,
    footprints: tuple[float, float] = (0.3, 0.25),
) -> None:
    """Fig. 5: X against Xd in the plane, with walls, doors, the table and both bodies; below,
    the deviation X - Xd over time (the admittance's compliance, too small to see on the map).
    """
    fig, (ax, dev) = plt.subplots(
        2, 1, figsize=(8.5, 8.2), gridspec_kw={"height_ratios": [3.2, 1.0]}
    )
    draw_world(ax, walls, doors)
    run = _running(frame)
    length, width = table_size
    half = np.array([0.5 * length, 0.5 * width])
    step = max(1, len(run) // 14)
    robot_color, partner_color, table_color = "#ff9f40", "#40a0ff", "#bbbbbb"
    for _, row in run.iloc[::step].iterrows():
        yaw = row["hands_yaw"]
        u = np.array([np.cos(yaw), np.sin(yaw)])
        center = np.array([row["hands_x"], row["hands_y"]]) + half[0] * u
        ax.add_patch(
            Polygon(
                rectangle_corners(center, half, yaw),
                closed=True,
                fill=False,
                ec=table_color,
                lw=0.8,
            )
        )
        ax.add_patch(
            Circle(
                (row["robot_body_x"], row["robot_body_y"]),
                footprints[0],
                fill=False,
                ec=robot_color,
                lw=0.6,
            )
        )
        if np.isfinite(row["human_body_x"]):
            ax.add_patch(
                Circle(
                    (row["human_body_x"], row["human_body_y"]),
                    footprints[1],
                    fill=False,
                    ec=partner_color,
                    lw=0.6,
                )
            )
    # Legend entries of the bodies drawn as patches above (every body named).
    ax.plot([], [], "s", mfc="none", mec=table_color, ms=9, label="table (every few s)")
    ax.plot([], [], "o", mfc="none", mec=robot_color, ms=9, label="robot footprint")
    if np.isfinite(run["human_body_x"]).any():
        ax.plot([], [], "o", mfc="none", mec=partner_color, ms=9, label="partner footprint")
    ax.plot([], [], "s", color="#444444", ms=7, label="walls")
    ax.plot(run["X_x"], run["X_y"], "k-", lw=1.5, label="X (admittance output)")
    ax.plot(run["Xd_x"], run["Xd_y"], "--", color="#56b4e9", lw=1.2, label="Xd (planner)")
    hit = run[(run["collision_table"] + run["collision_robot"] + run["collision_human"]) > 0]
    if len(hit):
        ax.plot(hit["X_x"], hit["X_y"], "rx", ms=4, label="collision")
    ax.plot(run["X_x"].iloc[0], run["X_y"].iloc[0], "o", color="gold", label="start")
    ax.plot(run["X_x"].iloc[-1], run["X_y"].iloc[-1], "o", color="red", label="end")
    for i, switch_s in enumerate(_switch_times(run)):
        row = run[run["t"] >= switch_s].iloc[0]
        label = "role switch" if i == 0 else None
        ax.plot(row["X_x"], row["X_y"], "s", color="k", mfc="none", ms=8, label=label)
    _finish_top_view(ax, "Object trajectory: X and Xd (cf. Fig. 5)")
    t = run["t"].to_numpy()
    dx = (run["X_x"] - run["Xd_x"]).to_numpy()
    dy = (run["X_y"] - run["Xd_y"]).to_numpy()
    dev.plot(t, 100 * dx, color="#0072b2", lw=1, label="x")
    dev.plot(t, 100 * dy, color="#d55e00", lw=1, label="y")
    dev.set_ylabel("X - Xd (cm)")
    dev.set_xlabel("t (s)")
    dev.grid(alpha=0.3)
    dev.set_title("Deviation of X from Xd: the admittance yielding to the forces", fontsize=10)
    _mark_switches(dev, run, label=False)
    dev.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, borderaxespad=0.0)
    _save(fig, path)


def velocity_figure(frame: pd.DataFrame, path: Path) -> None:
    """Fig. 6: frontal velocity, dX and dXd."""
    run = _running(frame)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    a1.plot(run["t"], run["v_frontal"], "k-", lw=1)
    a1.set_ylabel("dX frontal (m/s)")
    a2.plot(run["t"], run["vd_frontal"], color="#56b4e9", lw=1.5)
    a2.set_ylabel("dXd frontal (m/s)")
    a2.set_xlabel("t (s)")
    for ax in (a1, a2):
        ax.grid(alpha=0.3)
        _mark_switches(ax, run)
    a1.set_title("Object velocity on the robot's frontal axis (cf. Fig. 6)")
    _save(fig, path)


def force_figure(frame: pd.DataFrame, path: Path) -> None:
    """Fig. 7: robot frontal force against the passive force -B dX.

    -B dX is a counterfactual: the force a purely passive follower would apply along the same
    motion. While the robot follows it is the paper's comparison; while the robot leads there
    is no follower to compare with, so it is drawn dashed there and named so.
    """
    run = _running(frame)
    fig, ax = plt.subplots(figsize=(8.5, 3.8))
    t = run["t"].to_numpy()
    passive = run["passive_force_frontal"].to_numpy()
    leads = run["role"].astype(str).to_numpy() == "leader"
    follows = np.where(leads, np.nan, passive)
    ax.plot(t, follows, color="#999999", lw=1.5, label="passive -B dX (a passive follower)")
    if leads.any():
        counterfactual = np.where(leads, passive, np.nan)
        ax.plot(
            t,
            counterfactual,
            "--",
            color="#bbbbbb",
            lw=1.2,
            label="-B dX while the robot leads (counterfactual only)",
        )
    ax.plot(t, run["force_frontal"], "k-", lw=1, label="robot force F")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("frontal force (N)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    _mark_switches(ax, run)
    ax.set_title("Force applied by the robot on the frontal axis (cf. Fig. 7)")
    _save(fig, path)


def primitive_figure(frame: pd.DataFrame, path: Path) -> None:
    """The primitive the robot plays against the reference: the partner's intended primitive
    while the partner leads, the joystick's command while the robot leads."""
    fig, ax = plt.subplots(figsize=(8.5, 2.8))
    t = frame["t"].to_numpy()
    for row, column in ((1, "primitive"), (0, "intention")):
        words = frame[column].astype(str).to_numpy()
        edges = np.flatnonzero(words[1:] != words[:-1]) + 1
        starts = np.concatenate(([0], edges))
        ends = np.concatenate((edges, [len(words) - 1]))
        for a, b in zip(starts, ends, strict=True):
            ax.barh(
                row,
                t[b] - t[a],
                left=t[a],
                color=_COLORS.get(words[a], "#eeeeee"),
                edgecolor="none",
            )
    spans = _leader_spans(frame)
    ax.set_yticks([0, 1], ["reference", "robot primitive"])
    ax.set_ylim(-0.9, 1.9)
    for start, end in spans:
        ax.text(
            0.5 * (start + end), -0.78, "joystick command (robot leads)", ha="center", fontsize=7
        )
    follower_end = spans[0][0] if spans else t[-1]
    ax.text(
        0.5 * (t[0] + follower_end), -0.78, "partner's intention (truth)", ha="center", fontsize=7
    )
    handles = [plt.Rectangle((0, 0), 1, 1, color=_COLORS[p.value]) for p in Primitive]
    ax.legend(
        handles,
        [p.value for p in Primitive],
        ncol=5,
        fontsize=7,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.3),
    )
    ax.set_xlabel("t (s)")
    _mark_switches(ax, frame, label=False)
    for ts in _switch_times(frame):
        ax.text(ts, 1.85, " role switch", va="top", fontsize=8)
    ax.set_title("Primitive timeline: what the robot plays, and what it should play")
    _save(fig, path)


def walking_figure(
    frame: pd.DataFrame,
    walls: Sequence[Wall],
    doors: Sequence[Door],
    path: Path,
    foot_size: tuple[float, float] = (0.22, 0.14),
) -> bool:
    """Top view of the walking: footsteps, CoM and ZMP over the walls. False if no legs."""
    if "com_x" not in frame or not np.isfinite(frame["com_x"]).any():
        return False
    fig, ax = plt.subplots(figsize=(7, 6))
    draw_world(ax, walls, doors)
    half = np.array(foot_size) / 2
    for side, color in (("left", "#1f77b4"), ("right", "#d62728")):
        for _, x, y, yaw in landed_footsteps(frame, side):
            corners = rectangle_corners(np.array([x, y]), half, yaw)
            ax.add_patch(Polygon(corners, closed=True, fill=False, ec=color, lw=0.8))
        ax.plot([], [], color=color, lw=0.8, label=f"{side} footsteps")
    ax.plot(frame["zmp_x"], frame["zmp_y"], color="#2ca02c", lw=0.6, label="ZMP")
    ax.plot(frame["com_x"], frame["com_y"], "k-", lw=1.2, label="CoM")
    ax.plot(frame["hands_x"], frame["hands_y"], ":", color="#ff7f0e", lw=1.2, label="hands X")
    ax.plot([], [], "s", color="#444444", ms=7, label="walls")
    _finish_top_view(ax, "Walking: footsteps, CoM and ZMP")
    _save(fig, path)
    return True


def write_figures(
    frame: pd.DataFrame,
    folder: Path,
    walls: Sequence[Wall],
    doors: Sequence[Door],
    table_size: tuple[float, float],
) -> list[Path]:
    """All figures of a run into ``folder``; returns their paths.

    The figures are drawn into a new folder that then takes ``folder``'s place, so figures of
    an earlier run never stay beside the new ones, and an interrupted drawing leaves the
    earlier figures whole.

    Raises:
        LogFormatError: The log has fewer than 2 rows.
        OutputError: The folder cannot be written.
    """
    if len(frame) < 2:
        raise LogFormatError(f"the log has {len(frame)} row(s): figures need at least 2")
    names: list[str] = []

    def draw(tmp: Path) -> None:
        trajectory_figure(frame, walls, doors, table_size, tmp / "trajectory.png")
        velocity_figure(frame, tmp / "velocity_frontal.png")
        force_figure(frame, tmp / "force_frontal.png")
        primitive_figure(frame, tmp / "primitives.png")
        names.extend(["trajectory.png", "velocity_frontal.png", "force_frontal.png"])
        names.append("primitives.png")
        if walking_figure(frame, walls, doors, tmp / "walking.png"):
            names.append("walking.png")

    folder = Path(folder)
    replace_folder_atomically(folder, draw)
    return [folder / name for name in names]
