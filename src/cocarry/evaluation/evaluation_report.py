"""The report of an evaluation: summary tables per follower, per-episode comparisons with the
passive and oracle followers, and figures of where each follower breaks.

Per episode (same scenario, same seed for every follower):

- reduction over passive = 1 - F / F_passive, F the robot's frontal force RMS while following;
- passive-to-oracle gap closed = (F_passive - F) / (F_passive - F_oracle).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

FORCE = "robot_force_frontal_rms_N"
#: (column, heading, which end is the worst).
METRICS = (
    (FORCE, "robot frontal force RMS [N]", "max"),
    ("human_force_rms_N", "partner force RMS [N]", "max"),
    ("recognition_accuracy", "recognition accuracy", "min"),
    ("detection_latency_s", "detection latency mean [s]", "max"),
    (
        "recognition_after_reaction",
        "recognition leaving out the partner's reaction delay after each change (extra figure)",
        "min",
    ),
    ("completion_time_s", "completion time [s]", "max"),
)


def per_episode_comparisons(frame: pd.DataFrame) -> pd.DataFrame:
    """One row per episode and follower with ``reduction`` and ``gap_closed`` (NaN where the
    reference follower is missing or the gap is below 1e-9 N)."""
    forces = frame.pivot(index="episode", columns="follower", values=FORCE).astype(float)
    out = []
    for follower in forces.columns:
        f = forces[follower]
        reduction = 1.0 - f / forces["passive"] if "passive" in forces else np.nan * f
        if "passive" in forces and "oracle" in forces:
            gap = forces["passive"] - forces["oracle"]
            closed = (forces["passive"] - f) / gap.where(gap.abs() > 1e-9)
        else:
            closed = np.nan * f
        out.append(
            pd.DataFrame(
                {
                    "episode": forces.index,
                    "follower": follower,
                    "reduction": reduction.to_numpy(),
                    "gap_closed": closed.to_numpy(),
                }
            )
        )
    return pd.concat(out, ignore_index=True)


def _stats(values: pd.Series, worst: str) -> dict[str, float]:
    v = values.dropna().astype(float).to_numpy()
    if not len(v):
        return {"n": 0}
    return {
        "n": len(v),
        "mean": float(np.mean(v)),
        "median": float(np.median(v)),
        "p5": float(np.percentile(v, 5)),
        "p95": float(np.percentile(v, 95)),
        "worst": float(np.max(v) if worst == "max" else np.min(v)),
    }


def _fmt(value: Any, digits: int = 2) -> str:
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def summary_table(frame: pd.DataFrame, followers: Sequence[str]) -> str:
    """Success, collisions and the force, per follower, as Markdown."""
    lines = [
        "| follower | episodes | success | with collisions | force RMS mean [N] | median | p5 "
        "| p95 | worst | partner force mean [N] | p95 | recognition mean | p5 | worst |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name in followers:
        rows = frame[frame["follower"] == name]
        if not len(rows):
            continue
        force = _stats(rows[FORCE], "max")
        human = _stats(rows["human_force_rms_N"], "max")
        recog = _stats(rows["recognition_accuracy"], "min")
        lines.append(
            f"| {name} | {len(rows)} | {rows['success'].astype(bool).mean():.3f} "
            f"| {int((rows['collisions'].fillna(0) > 0).sum())} "
            f"| {_fmt(force.get('mean'))} | {_fmt(force.get('median'))} | {_fmt(force.get('p5'))} "
            f"| {_fmt(force.get('p95'))} | {_fmt(force.get('worst'))} "
            f"| {_fmt(human.get('mean'))} | {_fmt(human.get('p95'))} "
            f"| {_fmt(recog.get('mean'), 3)} | {_fmt(recog.get('p5'), 3)} "
            f"| {_fmt(recog.get('worst'), 3)} |"
        )
    return "\n".join(lines)


def comparison_table(comparisons: pd.DataFrame, followers: Sequence[str]) -> str:
    """Per-episode reduction over passive and gap closed, summarised per follower."""
    lines = [
        "| follower | reduction over passive: mean | median | p5 | p95 | worst | worse than "
        "passive | gap closed: mean | median | p5 | p95 | worst |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name in followers:
        if name == "passive":
            continue
        rows = comparisons[comparisons["follower"] == name]
        r = _stats(rows["reduction"], "min")
        g = _stats(rows["gap_closed"], "min") if name != "oracle" else {}
        worse = int((rows["reduction"] < 0).sum())
        lines.append(
            f"| {name} | {_fmt(r.get('mean'))} | {_fmt(r.get('median'))} | {_fmt(r.get('p5'))} "
            f"| {_fmt(r.get('p95'))} | {_fmt(r.get('worst'))} | {worse} "
            f"| {_fmt(g.get('mean'))} | {_fmt(g.get('median'))} | {_fmt(g.get('p5'))} "
            f"| {_fmt(g.get('p95'))} | {_fmt(g.get('worst'))} |"
        )
    return "\n".join(lines)


def metric_tables(frame: pd.DataFrame, followers: Sequence[str]) -> str:
    """Mean, median, 5th/95th percentile and worst of every metric, per follower."""
    parts = []
    for column, heading, worst in METRICS:
        if column not in frame.columns:  # rows written by an earlier cocarry
            continue
        lines = [
            f"**{heading}** (worst = {'largest' if worst == 'max' else 'smallest'})",
            "",
            "| follower | n | mean | median | p5 | p95 | worst |",
            "| --- | --- | --- | --- | --- | --- | --- |",
        ]
        for name in followers:
            s = _stats(frame.loc[frame["follower"] == name, column], worst)
            lines.append(
                f"| {name} | {s['n']} | {_fmt(s.get('mean'), 3)} | {_fmt(s.get('median'), 3)} "
                f"| {_fmt(s.get('p5'), 3)} | {_fmt(s.get('p95'), 3)} | {_fmt(s.get('worst'), 3)} |"
            )
        parts.append("\n".join(lines))
    return "\n\n".join(parts)


#: The chatter target of issue 10: median switches within this factor of the truth's segments.
CHATTER_FACTOR = 1.5
CHATTER_COLUMNS = ("primitive_switches", "truth_segments")


def chatter_table(frame: pd.DataFrame, followers: Sequence[str]) -> str:
    """Per follower, the median over episodes of the reported primitive's switches, of the
    ground truth's segments, and of their ratio (a folder whose rows were written before
    these columns existed says so instead)."""
    missing = [c for c in CHATTER_COLUMNS if c not in frame.columns]
    if missing:
        return (
            f"Not in these rows (no column {', '.join(f'`{c}`' for c in missing)}: they were "
            "written by an earlier cocarry; re-run into a new folder to get them)."
        )
    lines = [
        "| follower | episodes | switches: median | truth segments: median "
        f"| switches / segments: median | within {CHATTER_FACTOR}x |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for name in followers:
        rows = frame[frame["follower"] == name]
        switches = pd.to_numeric(rows["primitive_switches"], errors="coerce")
        segments = pd.to_numeric(rows["truth_segments"], errors="coerce")
        both = switches.notna() & segments.notna() & (segments > 0)
        if not both.any():
            lines.append(f"| {name} | 0 | - | - | - | - |")
            continue
        ratio = float((switches[both] / segments[both]).median())
        lines.append(
            f"| {name} | {int(both.sum())} | {_fmt(float(switches[both].median()), 1)} "
            f"| {_fmt(float(segments[both].median()), 1)} | {_fmt(ratio)} "
            f"| {'yes' if ratio <= CHATTER_FACTOR else 'no'} |"
        )
    return "\n".join(lines)


def room_table(frame: pd.DataFrame, followers: Sequence[str]) -> str:
    """Success rate and mean force per room kind."""
    kinds = sorted(frame["room.kind"].dropna().unique()) if "room.kind" in frame else []
    lines = [
        "| room | episodes | " + " | ".join(f"{n} success / force [N]" for n in followers) + " |",
        "| --- | --- | " + " | ".join("---" for _ in followers) + " |",
    ]
    for kind in kinds:
        rows = frame[frame["room.kind"] == kind]
        cells = []
        for name in followers:
            r = rows[rows["follower"] == name]
            cells.append(
                f"{r['success'].astype(bool).mean():.2f} / {r[FORCE].mean():.1f}" if len(r) else "-"
            )
        lines.append(f"| {kind} | {rows['episode'].nunique()} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def move_table(frame: pd.DataFrame, comparisons: pd.DataFrame, followers: Sequence[str]) -> str:
    """Per kind of move: the episodes that contain it, each follower's success rate there and
    its median reduction over passive."""
    from cocarry.evaluation.intention_drawer import MOVE_KINDS

    lines = [
        "| move | episodes | "
        + " | ".join(f"{n} success / median reduction" for n in followers)
        + " |",
        "| --- | --- | " + " | ".join("---" for _ in followers) + " |",
    ]
    per_episode = frame.drop_duplicates("episode").set_index("episode")
    for kind in MOVE_KINDS:
        column = f"intention.{kind}_s"
        if column not in per_episode:
            continue
        with_move = per_episode.index[pd.to_numeric(per_episode[column]) > 0]
        if not len(with_move):
            continue
        cells = []
        for name in followers:
            rows = frame[(frame["follower"] == name) & frame["episode"].isin(with_move)]
            c = comparisons[
                (comparisons["follower"] == name) & comparisons["episode"].isin(with_move)
            ]
            reduction = c["reduction"].median() if name != "passive" else float("nan")
            cells.append(f"{rows['success'].astype(bool).mean():.2f} / {_fmt(reduction)}")
        lines.append(f"| {kind} | {len(with_move)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def sessions_text(sessions: Sequence[dict[str, Any]]) -> str:
    """One line per session of the evaluation (a resumed one has several)."""
    lines = []
    for i, s in enumerate(sessions):
        lines.append(
            f"- session {i + 1}: engine {s['engine']}, {s['workers']} workers, {s['runs']} runs "
            f"in {s['wall_s']:.1f} s wall time, {s['cpu_s']:.1f} CPU-seconds of simulation"
            f"{'' if s['finished'] else ' (interrupted)'}"
        )
    return "\n".join(lines)


def failures_list(frame: pd.DataFrame, followers: Sequence[str], limit: int = 10) -> str:
    """The runs that did not succeed, with the command that re-runs each alone."""
    failed = frame[~frame["success"].astype(bool)]
    if not len(failed):
        return "Every run succeeded."
    lines = [
        f"{len(failed)} runs did not succeed; per follower: "
        + ", ".join(f"{n} {int((failed['follower'] == n).sum())}" for n in followers)
        + ".",
        "",
    ]
    for _, row in failed.head(limit).iterrows():
        lines.append(
            f"- episode {row['episode']} ({row.get('room.kind', '?')}), {row['follower']}: "
            f"{row['failure'] or 'not successful'}; `cocarry run {row['scenario_file']} "
            f"--follower {row['follower']}`"
        )
    if len(failed) > limit:
        lines.append(f"- ... and {len(failed) - limit} more (episodes.parquet, column `failure`)")
    return "\n".join(lines)


def drawn_parameter_columns(frame: pd.DataFrame) -> list[str]:
    """The numeric drawn parameters that vary across episodes."""
    prefixes = ("partner.", "object.", "room.", "intention.")
    columns = []
    for column in frame.columns:
        if column.startswith(prefixes) and column != "room.attempts":
            values = pd.to_numeric(frame[column], errors="coerce")
            if values.notna().any() and values.nunique() > 1:
                columns.append(column)
    return columns


def write_figures(
    frame: pd.DataFrame, comparisons: pd.DataFrame, followers: Sequence[str], folder: Path
) -> list[Path]:
    """``distributions.png`` (per follower) and ``reduction_vs_parameters.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    fig, axes = plt.subplots(1, 4, figsize=(16, 4))
    for ax, (column, heading) in zip(
        axes,
        (
            (FORCE, "robot frontal force RMS [N]"),
            ("human_force_rms_N", "partner force RMS [N]"),
            ("recognition_accuracy", "recognition accuracy"),
            ("completion_time_s", "completion time [s]"),
        ),
        strict=True,
    ):
        data = [frame.loc[frame["follower"] == n, column].dropna().astype(float) for n in followers]
        ax.boxplot(data, whis=(5, 95), showmeans=True)
        ax.set_xticks(range(1, len(followers) + 1), list(followers))
        ax.set_title(heading)
        ax.grid(alpha=0.3)
    fig.suptitle(
        "Distribution per follower "
        "(boxes: quartiles; whiskers: 5th-95th percentile; triangle: mean)"
    )
    fig.tight_layout()
    paths.append(folder / "distributions.png")
    fig.savefig(paths[-1], dpi=110)
    plt.close(fig)

    parameters = drawn_parameter_columns(frame)
    others = [n for n in followers if n != "passive"]
    if parameters and others and "passive" in followers:
        per_episode = frame.drop_duplicates("episode").set_index("episode")
        cols = 5
        rows = -(-len(parameters) // cols)
        fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3.2 * rows), squeeze=False)
        for ax, column in zip(axes.flat, parameters, strict=False):
            for name in others:
                c = comparisons[comparisons["follower"] == name].set_index("episode")
                x = pd.to_numeric(per_episode.loc[c.index, column], errors="coerce")
                ax.scatter(x, c["reduction"], s=8, alpha=0.6, label=name)
            ax.axhline(0.0, color="k", lw=0.8)
            ax.set_xlabel(column)
            ax.set_ylabel("reduction over passive")
            ax.grid(alpha=0.3)
        for ax in list(axes.flat)[len(parameters) :]:
            ax.axis("off")
        axes.flat[0].legend()
        fig.suptitle(
            "Per-episode force reduction over passive against each drawn parameter "
            "(below 0: worse than passive)"
        )
        fig.tight_layout()
        paths.append(folder / "reduction_vs_parameters.png")
        fig.savefig(paths[-1], dpi=90)
        plt.close(fig)
    return paths


def write_report(
    frame: pd.DataFrame, followers: Sequence[str], folder: Path, meta: dict[str, Any]
) -> Path:
    """``folder/report.md`` and ``folder/figures/``."""
    comparisons = per_episode_comparisons(frame)
    figures = write_figures(frame, comparisons, followers, folder / "figures")
    episodes = frame["episode"].nunique()
    lines = [
        f"# Evaluation: {episodes} episodes of the {meta['split']} split",
        "",
        f"Population `{meta['population']}` ({meta['population_file']}), seed {meta['seed']}, "
        f"backend {meta['backend']}, followers {', '.join(followers)}; all runs together "
        f"{meta['total_cpu_s']:.1f} CPU-seconds of simulation.",
        "",
        sessions_text(meta.get("sessions", [])),
        "",
        "Forces are over the phase where the robot follows. Per episode, every follower runs "
        "the same scenario with the same seed.",
        "",
        "## Summary per follower",
        "",
        summary_table(frame, followers),
        "",
        "## Per episode, against passive and oracle",
        "",
        "Reduction over passive = 1 - F / F_passive; gap closed = (F_passive - F) / "
        "(F_passive - F_oracle); F the robot's frontal force RMS. Worst = smallest.",
        "",
        comparison_table(comparisons, followers),
        "",
        "## Primitive chatter",
        "",
        "Per episode: `primitive_switches`, the changes of the primitive the robot reports "
        "(follower phase), and `truth_segments`, the runs of one ground-truth label; medians "
        f"over episodes. No chatter: switches / segments within {CHATTER_FACTOR}x.",
        "",
        chatter_table(frame, followers),
        "",
        "## By room",
        "",
        room_table(frame, followers),
        "",
        "## By move",
        "",
        "Episodes whose script contains the move (any amount of it).",
        "",
        move_table(frame, comparisons, followers),
        "",
        "## Every metric",
        "",
        metric_tables(frame, followers),
        "",
        "## Runs that did not succeed",
        "",
        failures_list(frame, followers),
        "",
        "## Figures",
        "",
        *[f"![{p.stem}](figures/{p.name})" for p in figures],
        "",
    ]
    path = folder / "report.md"
    path.write_text("\n".join(lines), encoding="utf-8")
    return path
