"""Metric definitions on hand-made logs, and the log format round trip."""

import numpy as np
import pandas as pd
import pytest

from cocarry.analysis import RunRecorder, gap_closed, load_log, save_log, summarize
from cocarry.analysis.log_schema import BASE_NUMERIC_NAMES, NUMERIC_NAMES, TEXT_NAMES
from cocarry.analysis.metrics import (
    chatter_metrics,
    collision_events,
    interaction_force,
    recognition_after_onsets,
    recognition_metrics,
)
from cocarry.errors import InvalidParameter, LogFormatError


def test_interaction_force_is_the_opposed_part():
    f_robot = np.array([-5.0, 3.0, 4.0, 0.0])
    f_partner = np.array([8.0, -1.0, 2.0, 5.0])
    np.testing.assert_allclose(interaction_force(f_robot, f_partner), [-5.0, 1.0, 0.0, 0.0])


def test_recognition_accuracy_confusion_and_latency():
    t = np.arange(10) * 0.5
    truth = ["stop", "stop", "walk", "walk", "walk", "walk", "stop", "stop", "stop", "stop"]
    guess = ["stop", "stop", "stop", "walk", "walk", "walk", "walk", "walk", "stop", "stop"]
    rows = pd.DataFrame({"t": t, "intention": truth, "primitive": guess})
    m = recognition_metrics(rows)
    assert m["recognition_accuracy"] == pytest.approx(0.7)
    assert m["confusion_matrix"]["walk"]["stop"] == 1 and m["confusion_matrix"]["stop"]["walk"] == 2
    assert m["detection_latency_mean_s"] == pytest.approx(0.75)  # 0.5 s and 1.0 s
    assert m["intention_changes_detected"] == 2 and m["intention_changes_missed"] == 0


def test_chatter_counts_switches_and_truth_segments():
    truth = ["none", "stop", "stop", "walk", "walk", "walk", "walk", "stop", "stop", "stop"]
    guess = ["none", "stop", "walk", "stop", "walk", "walk", "turn", "walk", "stop", "stop"]
    rows = pd.DataFrame({"t": np.arange(10) * 0.5, "intention": truth, "primitive": guess})
    m = chatter_metrics(rows)
    assert m == {"primitive_switches": 6, "truth_segments": 3}
    rows["primitive"] = "none"  # a planner without primitives
    assert chatter_metrics(rows) == {"primitive_switches": None, "truth_segments": 3}
    steady = pd.DataFrame({"t": [0.0, 0.5], "intention": ["walk"] * 2, "primitive": ["walk"] * 2})
    assert chatter_metrics(steady) == {"primitive_switches": 0, "truth_segments": 1}


def test_recognition_after_onsets_leaves_out_the_start_of_each_change():
    t = np.arange(10) * 0.5
    truth = ["stop", "stop", "walk", "walk", "walk", "walk", "stop", "stop", "stop", "stop"]
    guess = ["stop", "stop", "stop", "walk", "walk", "walk", "walk", "walk", "stop", "stop"]
    rows = pd.DataFrame({"t": t, "intention": truth, "primitive": guess})
    assert recognition_after_onsets(rows, 0.0) == pytest.approx(0.7)
    # 0.6 s: rows 2, 3 and 6, 7 left out; 6 rows left, all right
    assert recognition_after_onsets(rows, 0.6) == pytest.approx(1.0)
    # 0.4 s: rows 2 and 6 left out; row 7 still wrong: 7 of 8
    assert recognition_after_onsets(rows, 0.4) == pytest.approx(7.0 / 8.0)


def test_collision_events_count_onsets():
    frame = pd.DataFrame(
        {
            "collision_table": [0, 1, 1, 0, 0, 0],
            "collision_robot": [0, 0, 1, 0, 1, 0],
            "collision_human": [0, 0, 0, 0, 0, 0],
        }
    )
    assert collision_events(frame) == 2


def test_gap_closed():
    s = {
        "passive": {"robot_force_frontal_rms_N": 20.0},
        "proactive": {"robot_force_frontal_rms_N": 8.0},
        "oracle": {"robot_force_frontal_rms_N": 2.0},
    }
    assert gap_closed(s) == pytest.approx(12.0 / 18.0)


def _recorder(rows=20):
    rec = RunRecorder()
    for k in range(rows):
        values = np.zeros(len(BASE_NUMERIC_NAMES))  # a host without legs
        values[0] = k * 0.005
        values[NUMERIC_NAMES.index("running")] = 1.0
        values[NUMERIC_NAMES.index("mass_estimate")] = 10.0
        rec.append(values, ("walk" if k > 5 else "stop", "proactive", "follower", "walk", "leader"))
    return rec


def test_log_round_trip_and_schema(tmp_path):
    rec = _recorder()
    assert rec.rows == 20  # grew past its capacity
    values, texts = rec.row(-1)
    assert texts == ("walk", "proactive", "follower", "walk", "leader", "none", "none")
    assert np.isnan(values[len(BASE_NUMERIC_NAMES) :]).all()  # walking columns left empty
    frame = rec.frame()
    assert list(frame.columns) == [*NUMERIC_NAMES, *TEXT_NAMES]
    save_log(frame, tmp_path / "log.parquet", {"scenario": "x", "seed": 1})
    loaded, meta = load_log(tmp_path / "log.parquet")
    pd.testing.assert_frame_equal(loaded, frame)
    assert meta["scenario"] == "x" and meta["cocarry_schema"] == "1"
    summary = summarize(loaded, 0.005)
    assert summary["success"] is False and summary["completion_time_s"] is None
    assert summary["mass_estimate_kg"] == 10.0


def test_not_a_log(tmp_path):
    (tmp_path / "x.parquet").write_text("hello")
    with pytest.raises(LogFormatError, match="not a readable"):
        load_log(tmp_path / "x.parquet")
    pd.DataFrame({"a": [1]}).to_parquet(tmp_path / "y.parquet")
    with pytest.raises(LogFormatError, match="not a cocarry log"):
        load_log(tmp_path / "y.parquet")


def test_the_log_format_doc_lists_every_column():
    from pathlib import Path

    from cocarry.analysis.log_schema import ALL_COLUMNS

    doc = (Path(__file__).parents[2] / "docs" / "log_format.md").read_text()
    missing = [c.name for c in ALL_COLUMNS if f"`{c.name}`" not in doc]
    assert not missing, f"docs/log_format.md is stale (run `cocarry schema`): {missing}"


def test_a_row_longer_than_the_log_is_refused():
    rec = RunRecorder(numeric=("a", "b"), text=("c",))
    rec.append([1.0], ("x",))  # a short row: the rest is NaN
    with pytest.raises(InvalidParameter, match="log row"):
        rec.append([1.0, 2.0, 3.0], ("x",))
    numbers, texts = rec.row(0)
    assert numbers[0] == 1.0 and np.isnan(numbers[1]) and texts == ("x",)


def test_a_row_cut_by_a_signal_is_not_in_the_frame():
    rec = RunRecorder(numeric=("a", "b"), text=("c",))
    rec.append([1.0, 2.0], ("x",))
    # A KeyboardInterrupt between the numbers and the texts of an append leaves a half row.
    rec._values.extend([3.0])
    frame = rec.frame()
    assert len(frame) == 1 and frame.a.tolist() == [1.0] and frame.c.tolist() == ["x"]
