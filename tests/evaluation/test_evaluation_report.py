"""The report's per-episode comparisons and tables, on a table of known numbers."""

from __future__ import annotations

import math

import pandas as pd

from cocarry.evaluation.evaluation_report import (
    comparison_table,
    per_episode_comparisons,
    summary_table,
)


def _frame() -> pd.DataFrame:
    forces = {0: (20.0, 8.0, 2.0), 1: (10.0, 12.0, 1.0)}
    rows = []
    for episode, values in forces.items():
        for follower, force in zip(("passive", "proactive", "oracle"), values, strict=True):
            rows.append(
                {
                    "episode": episode,
                    "follower": follower,
                    "robot_force_frontal_rms_N": force,
                    "human_force_rms_N": force + 1.0,
                    "recognition_accuracy": None if follower == "passive" else 0.9,
                    "success": follower != "proactive" or episode == 0,
                    "collisions": 0 if follower != "proactive" or episode == 0 else 1,
                }
            )
    return pd.DataFrame(rows)


def test_reduction_and_gap_closed_per_episode() -> None:
    c = per_episode_comparisons(_frame()).set_index(["episode", "follower"])
    assert math.isclose(c.loc[(0, "proactive"), "reduction"], 1.0 - 8.0 / 20.0)
    assert math.isclose(c.loc[(0, "proactive"), "gap_closed"], (20.0 - 8.0) / (20.0 - 2.0))
    assert math.isclose(c.loc[(1, "proactive"), "reduction"], 1.0 - 12.0 / 10.0)
    assert math.isclose(c.loc[(1, "proactive"), "gap_closed"], (10.0 - 12.0) / (10.0 - 1.0))
    assert math.isclose(c.loc[(1, "oracle"), "gap_closed"], 1.0)
    assert c.loc[(0, "passive"), "reduction"] == 0.0


def test_tables_show_the_worst_episode_and_the_episodes_worse_than_passive() -> None:
    frame = _frame()
    followers = ("passive", "proactive", "oracle")
    table = comparison_table(per_episode_comparisons(frame), followers)
    proactive = next(line for line in table.splitlines() if line.startswith("| proactive"))
    cells = [c.strip() for c in proactive.strip("|").split("|")]
    # mean of 0.6 and -0.2, worst -0.2, one episode worse than passive
    assert cells[1] == "0.20" and cells[5] == "-0.20" and cells[6] == "1"
    summary = summary_table(frame, followers)
    line = next(line for line in summary.splitlines() if line.startswith("| proactive"))
    cells = [c.strip() for c in line.strip("|").split("|")]
    assert cells[2] == "0.500" and cells[3] == "1" and cells[8] == "12.00"


def test_chatter_table_gives_the_medians_and_says_when_the_columns_are_missing() -> None:
    from cocarry.evaluation.evaluation_report import chatter_table

    frame = _frame()
    followers = ("passive", "proactive", "oracle")
    old = chatter_table(frame, followers)
    assert "primitive_switches" in old and "earlier cocarry" in old
    frame["primitive_switches"] = [None, 9, 4, None, 3, 6]
    frame["truth_segments"] = [5, 5, 5, 3, 3, 3]
    table = chatter_table(frame, followers)
    lines = {line.split("|")[1].strip(): line for line in table.splitlines()[2:]}
    passive = [c.strip() for c in lines["passive"].strip("|").split("|")]
    proactive = [c.strip() for c in lines["proactive"].strip("|").split("|")]
    oracle = [c.strip() for c in lines["oracle"].strip("|").split("|")]
    assert passive[1] == "0"
    # switches 9 and 3 (median 6), segments 5 and 3 (median 4), ratios 1.8 and 1.0: 1.4
    assert proactive[1:] == ["2", "6.0", "4.0", "1.40", "yes"]
    # ratios 0.8 and 2.0: 1.4
    assert oracle[4] == "1.40"
    frame.loc[frame["follower"] == "proactive", "primitive_switches"] = [20, 6]
    line = chatter_table(frame, followers).splitlines()[3]
    assert line.startswith("| proactive") and line.rstrip("| ").endswith("no")
