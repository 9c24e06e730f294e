import json

import pandas as pd

from cocarry.analysis.log_schema import NUMERIC_NAMES, TEXT_NAMES
from cocarry.analysis.run_log import load_log
from cocarry.devices import Button, JoystickState
from cocarry.web.dyad_session import DyadSession
from cocarry.web.parquet_session_log import ParquetSessionLog, recover_logs


def fill(log: ParquetSessionLog, ticks: int) -> DyadSession:
    session = DyadSession()
    up = JoystickState(frozenset({Button.UP}))
    for _ in range(ticks):
        session.step(up)
        log.append(session.telemetry())
    return session


def test_closed_log_is_a_run_log(tmp_path):
    log = ParquetSessionLog.create(tmp_path, "two_doors", "pilot")
    fill(log, 450)
    log.event(1.0, "input_lost", "page closed")
    log.close()
    frame, metadata = load_log(log.folder / "log.parquet")
    assert len(frame) == 450
    assert list(frame.columns) == [*NUMERIC_NAMES, *TEXT_NAMES]
    assert isinstance(frame["planner"].dtype, pd.CategoricalDtype)
    assert metadata["backend"] == "live"
    assert metadata["mode"] == "pilot"
    assert frame["t"].is_monotonic_increasing
    assert not (log.folder / "parts").exists()
    events = [json.loads(x) for x in (log.folder / "events.jsonl").read_text().splitlines()]
    assert events[0]["event"] == "input_lost"


def test_abrupt_stop_loses_at_most_the_last_chunk(tmp_path):
    log = ParquetSessionLog.create(tmp_path, "two_doors", "pilot")
    fill(log, 1050)  # 5 full chunks of 200 rows, 50 rows buffered
    log._queue.put(None)  # the writer finishes what it was given; then "kill -9"
    log._writer.join()
    assert not (log.folder / "log.parquet").exists()
    recovered = recover_logs(tmp_path)
    assert recovered == [log.folder / "log.parquet"]
    frame, _ = load_log(recovered[0])
    assert len(frame) == 1000
    assert recover_logs(tmp_path) == []
