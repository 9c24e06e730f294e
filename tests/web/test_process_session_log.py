"""The live runs' log written by a child process: the same files as in-process, crash-safe,
and faults (the child killed, a write failing, an unwritable folder) handled."""

from __future__ import annotations

import json
import logging
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pandas as pd
import pytest

from cocarry.analysis.log_schema import NUMERIC_NAMES, TEXT_NAMES
from cocarry.analysis.run_log import load_log
from cocarry.cli import main
from cocarry.devices import Button, JoystickState
from cocarry.errors import CocarryError
from cocarry.web.dyad_session import DyadSession
from cocarry.web.log_writer_process import LogWriterProcess
from cocarry.web.parquet_session_log import ParquetSessionLog, recover_logs
from cocarry.web.process_session_log import ProcessSessionLog
from cocarry.web.serve import check_log_root


@pytest.fixture(scope="module")
def writer() -> Iterator[LogWriterProcess]:
    process = LogWriterProcess()
    yield process
    process.stop()


def fill(log: ProcessSessionLog | ParquetSessionLog, ticks: int, session: DyadSession) -> None:
    up = JoystickState(frozenset({Button.UP}))
    for _ in range(ticks):
        session.step(up)
        log.append(session.telemetry())


def events(folder: Path) -> list[dict[str, object]]:
    return [json.loads(x) for x in (folder / "events.jsonl").read_text().splitlines()]


def wait_until(condition: Callable[[], bool], what: str) -> None:
    """Wait for something another process does (a generous bound, not a timing test)."""
    deadline = time.monotonic() + 60.0
    while not condition():
        assert time.monotonic() < deadline, f"never happened: {what}"
        time.sleep(0.05)


def test_the_same_log_as_the_in_process_writer(tmp_path, writer):
    child = ProcessSessionLog(writer, tmp_path / "child", {"scenario": "two_doors"})
    here = ParquetSessionLog(tmp_path / "here", {"scenario": "two_doors"})
    for log in (child, here):
        fill(log, 450, DyadSession())
        log.event(1.0, "input_lost", "page closed")
        log.close()
    frame, metadata = load_log(child.folder / "log.parquet")
    expected, expected_metadata = load_log(here.folder / "log.parquet")
    pd.testing.assert_frame_equal(frame, expected)
    assert metadata == expected_metadata
    assert list(frame.columns) == [*NUMERIC_NAMES, *TEXT_NAMES]
    assert not (child.folder / "parts").exists()
    assert sorted(os.listdir(child.folder)) == sorted(os.listdir(here.folder))
    assert [e["event"] for e in events(child.folder)] == ["input_lost"]


def test_parts_and_events_reach_the_disk_as_they_come(tmp_path, writer):
    log = ProcessSessionLog.create(writer, tmp_path, "two_doors", "pilot")
    fill(log, 450, DyadSession())
    log.event(2.25, "role", "follower")
    log.drain()  # the child has handled all it was sent
    assert sorted(p.name for p in (log.folder / "parts").iterdir()) == [
        "part-000000.parquet",
        "part-000001.parquet",
    ]
    assert events(log.folder)[0]["detail"] == "follower"
    assert json.loads((log.folder / "metadata.json").read_text())["mode"] == "pilot"
    log.close()
    assert len(load_log(log.folder / "log.parquet")[0]) == 450


def test_nothing_logged_leaves_no_folder(tmp_path, writer):
    log = ProcessSessionLog.create(writer, tmp_path, "two_doors", "pilot")
    assert log.folder.is_dir()
    log.close()
    assert not log.folder.exists()


_KILLED_SERVER = """
import os, signal, sys
from pathlib import Path
from cocarry.devices import Button, JoystickState
from cocarry.web.dyad_session import DyadSession
from cocarry.web.log_writer_process import LogWriterProcess
from cocarry.web.process_session_log import ProcessSessionLog

if __name__ == "__main__":
    writer = LogWriterProcess()
    log = ProcessSessionLog.create(writer, Path(sys.argv[1]), "two_doors", "pilot")
    session = DyadSession()
    for _ in range(1050):  # 5 full chunks, 50 rows buffered
        session.step(JoystickState(frozenset({Button.UP})))
        log.append(session.telemetry())
    log.event(1.0, "start")
    log.drain()
    print(writer.pid, flush=True)
    os.kill(os.getpid(), signal.SIGKILL)
"""


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    # A zombie (the child of a dead parent, not reaped yet) is gone too.
    stat = Path(f"/proc/{pid}/stat")
    return stat.exists() and stat.read_text().split(") ")[1].startswith("Z")


def test_a_killed_server_leaves_parts_that_are_recovered(tmp_path):
    script = tmp_path / "server.py"
    script.write_text(_KILLED_SERVER)
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    done = subprocess.run(
        [sys.executable, str(script), str(tmp_path / "runs")],
        capture_output=True,
        text=True,
        env=env,
        check=False,
    )
    assert done.returncode == -signal.SIGKILL, done.stderr
    child = int(done.stdout.split()[0])
    wait_until(lambda: _gone(child), "the log writer leaves when the server is killed")
    (folder,) = (tmp_path / "runs").glob("live-*")
    assert not (folder / "log.parquet").exists()
    assert [e["event"] for e in events(folder)] == ["start"]
    recovered = recover_logs(tmp_path / "runs")
    assert recovered == [folder / "log.parquet"]
    assert len(load_log(recovered[0])[0]) == 1000  # at most the last chunk lost


def test_a_dead_writer_is_logged_once_and_the_log_goes_on_here(tmp_path, caplog):
    caplog.set_level(logging.WARNING, logger="cocarry.web")
    own = LogWriterProcess()
    try:
        log = ProcessSessionLog.create(own, tmp_path, "two_doors", "pilot")
        session = DyadSession()
        fill(log, 450, session)  # 2 parts sent, 50 rows not yet
        log.event(1.0, "start")
        log.drain()
        assert own.pid is not None
        os.kill(own.pid, signal.SIGKILL)
        wait_until(lambda: own.lost is not None, "the child's death is noticed")
        fill(log, 450, session)  # goes on in this process
        log.event(5.0, "pause")
        log.close()
        frame, _ = load_log(log.folder / "log.parquet")
        assert len(frame) == 900
        assert frame["t"].is_monotonic_increasing
        kinds = [e["event"] for e in events(log.folder)]
        assert kinds == ["start", "log_writer_lost", "pause"]
        assert "-9" in str(events(log.folder)[1]["detail"])
        lost = [r for r in caplog.records if "log writer process" in r.getMessage()]
        assert len(lost) == 1
        assert "exit code -9" in lost[0].getMessage()
        # A new run after the death is logged in this process from the start.
        later = ProcessSessionLog.create(own, tmp_path, "two_doors", "partner")
        fill(later, 250, DyadSession())
        later.close()
        assert len(load_log(later.folder / "log.parquet")[0]) == 250
    finally:
        own.stop()


def test_a_failing_write_stops_that_log_only_with_one_clear_line(tmp_path, writer, caplog):
    caplog.set_level(logging.ERROR, logger="cocarry.web")
    log = ProcessSessionLog.create(writer, tmp_path, "two_doors", "pilot")
    session = DyadSession()
    fill(log, 200, session)
    log.drain()
    parts = log.folder / "parts"
    for part in parts.iterdir():
        part.unlink()
    parts.rmdir()
    parts.write_text("not a folder")  # the next part cannot be written, even by root
    fill(log, 400, session)  # the run goes on: no exception here
    log.drain()
    assert log.error is not None and "parts" in log.error
    failed = [r for r in caplog.records if "cannot be written" in r.getMessage()]
    assert len(failed) == 1
    assert str(log.folder) in failed[0].getMessage()
    assert [e["event"] for e in events(log.folder)] == ["log_failed"]
    log.close()  # returns (no hang); other logs are unaffected
    other = ProcessSessionLog.create(writer, tmp_path, "two_doors", "partner")
    fill(other, 200, DyadSession())
    other.close()
    assert other.error is None
    assert len(load_log(other.folder / "log.parquet")[0]) == 200


def test_an_unwritable_runs_folder_is_one_clear_error(tmp_path, capsys):
    taken = tmp_path / "runs"
    taken.write_text("a file, not a folder")
    with pytest.raises(CocarryError, match=f"cannot log the live runs to {taken}"):
        check_log_root(taken)
    assert main(["serve", "--port", "0", "--runs", str(taken)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"cocarry: error: cannot log the live runs to {taken}")
    assert "--no-log" in err and "Traceback" not in err
