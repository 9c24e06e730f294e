"""A recorder that keeps only its last rows (the live app's): the rows it holds are exact."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.analysis import RunRecorder
from cocarry.analysis.log_schema import NUMERIC_NAMES
from cocarry.errors import InvalidParameter

TEXTS = ("walk", "proactive", "follower", "walk", "leader")


def _filled(rows: int, window_rows: int | None) -> RunRecorder:
    rec = RunRecorder(window_rows=window_rows)
    for k in range(rows):
        values = np.full(len(NUMERIC_NAMES), float(k))
        rec.append(values, TEXTS if k % 2 else ("stop", *TEXTS[1:]))
    return rec


def test_a_windowed_recorder_holds_between_one_and_two_windows_and_counts_every_row() -> None:
    rec = _filled(1000, window_rows=40)
    assert rec.rows == 1000
    held = rec.rows - rec.first_row
    assert 40 <= held < 80
    # Its memory is the window's, not the run's.
    assert len(rec._values) == held * len(NUMERIC_NAMES)
    for index in (-1, -40, 999, rec.first_row):
        values, texts = rec.row(index)
        k = index if index >= 0 else 1000 + index
        assert (values == k).all()
        assert texts[0] == ("walk" if k % 2 else "stop")
    frame = rec.frame()
    assert len(frame) == held
    assert frame["t"].iloc[0] == rec.first_row and frame["t"].iloc[-1] == 999
    assert list(rec.frame(990, 995)["t"]) == [990.0, 991.0, 992.0, 993.0, 994.0]


def test_rows_already_dropped_are_a_clear_error() -> None:
    rec = _filled(1000, window_rows=40)
    with pytest.raises(IndexError, match="keeps the last 40 rows"):
        rec.row(0)
    with pytest.raises(IndexError, match="keeps the last 40 rows"):
        rec.frame(10, 20)
    # from the first row, explicitly: an error, not the held rows passed off as the whole run
    with pytest.raises(IndexError, match="keeps the last 40 rows"):
        rec.frame(0)
    with pytest.raises(InvalidParameter, match="window_rows"):
        RunRecorder(window_rows=0)


def test_without_a_window_every_row_stays() -> None:
    whole = _filled(300, window_rows=None)
    windowed = _filled(300, window_rows=1000)  # never reached: the same frame
    assert whole.first_row == windowed.first_row == 0
    assert whole.frame().equals(windowed.frame())
    assert len(whole.frame(-5)) == 5  # a slice from the end, as before
