"""The followers (passive, proactive, adaptive, learned, oracle) on one scenario and seed."""

from __future__ import annotations

from typing import Any

FOLLOWER_ORDER = ("passive", "proactive", "adaptive", "learned", "oracle")

ROWS = (
    ("success", "success", "{}"),
    ("collisions", "collisions", "{}"),
    ("robot frontal force RMS [N]", "robot_force_frontal_rms_N", "{:.2f}"),
    ("robot frontal force peak [N]", "robot_force_frontal_peak_N", "{:.2f}"),
    ("passive -B dX RMS [N]", "passive_force_frontal_rms_N", "{:.2f}"),
    ("human force RMS [N]", "human_force_rms_N", "{:.2f}"),
    ("human work [J]", "human_work_J", "{:.2f}"),
    ("interaction force RMS [N]", "interaction_force_frontal_rms_N", "{:.2f}"),
    ("robot power < 0 (fraction)", "robot_power_negative_fraction", "{:.2f}"),
    ("recognition accuracy", "recognition_accuracy", "{:.3f}"),
    ("detection latency mean [s]", "detection_latency_mean_s", "{:.2f}"),
    ("completion time [s]", "completion_time_s", "{:.2f}"),
)


def gap_closed(summaries: dict[str, dict[str, Any]], follower: str = "proactive") -> float | None:
    """Fraction of the passive-to-oracle gap in follower RMS frontal force that ``follower``
    closes: (F_passive - F_follower) / (F_passive - F_oracle)."""
    key = "robot_force_frontal_rms_N"
    try:
        passive = summaries["passive"][key]
        proactive = summaries[follower][key]
        oracle = summaries["oracle"][key]
    except KeyError:
        return None
    if passive is None or proactive is None or oracle is None or abs(passive - oracle) < 1e-9:
        return None
    return float((passive - proactive) / (passive - oracle))


def comparison_table(summaries: dict[str, dict[str, Any]]) -> str:
    """A plain-text table, one column per follower, and the gap closed."""
    names = [n for n in FOLLOWER_ORDER if n in summaries]
    width = max(len(r[0]) for r in ROWS) + 2
    lines = ["".ljust(width) + "".join(n.rjust(12) for n in names)]
    for label, key, fmt in ROWS:
        cells = []
        for n in names:
            value = summaries[n].get(key)
            cells.append(("-" if value is None else fmt.format(value)).rjust(12))
        lines.append(label.ljust(width) + "".join(cells))
    lines.append("")
    for follower in ("proactive", "adaptive", "learned"):
        if follower not in summaries:
            continue
        gap = gap_closed(summaries, follower)
        lines.append(
            f"passive-to-oracle force gap closed by {follower}: "
            + ("-" if gap is None else f"{100.0 * gap:.1f} %")
        )
    return "\n".join(lines)
