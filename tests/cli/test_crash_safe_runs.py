"""A run stopped by SIGTERM, SIGINT or SIGKILL leaves a readable log; an earlier run survives."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cocarry.analysis.log_parts import resolve_log
from cocarry.analysis.run_log import load_log
from cocarry.cli import main

LONG = Path(__file__).parents[1] / "data" / "long_stand.toml"  # 600 s: never ends in a test


def _start(out: Path, *extra: str) -> subprocess.Popen[bytes]:
    command = [sys.executable, "-m", "cocarry.cli", "run", str(LONG), "--out", str(out)]
    return subprocess.Popen(
        [*command, "--no-figures", "-q", *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )


def _wait_for_parts(folder: Path, process: subprocess.Popen[bytes], parts: int = 1) -> None:
    """Until ``parts`` parts of the streamed log are on disk (the run is under way)."""
    deadline = time.monotonic() + 120.0  # the import alone can take long on a busy machine
    while len(list((folder / "parts").glob("part-*.parquet"))) < parts:
        if process.poll() is not None:
            pytest.fail(f"the run ended early: {process.communicate()[1].decode()}")
        if time.monotonic() > deadline:
            process.kill()
            pytest.fail("no streamed log part appeared")
        time.sleep(0.05)


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_mid_run_leaves_the_log_up_to_then(tmp_path: Path, sig: signal.Signals) -> None:
    out = tmp_path / "run"
    process = _start(out)
    _wait_for_parts(out, process)
    process.send_signal(sig)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 130, err.decode()
    assert "Traceback" not in err.decode()
    assert "the log up to then is in" in err.decode()
    frame, metadata = load_log(out / "log.parquet")
    assert metadata["complete"] is False
    # At least the part seen on disk (1 s of wall time), one row per 5 ms tick, in order.
    assert len(frame) >= 20
    assert frame["t"].diff().iloc[1:].round(9).eq(0.005).all()
    assert metadata["interrupted_at_s"] == pytest.approx(frame["t"].iloc[-1] + 0.005)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False
    assert not (out / "parts").exists()


def test_a_kill_leaves_parts_that_plot_joins_into_a_log(tmp_path: Path) -> None:
    out = tmp_path / "run"
    process = _start(out)
    _wait_for_parts(out, process, parts=2)
    process.kill()
    process.wait(timeout=60)
    assert not (out / "log.parquet").exists()
    frame, metadata = load_log(resolve_log(out))  # what `cocarry plot RUN` does first
    assert len(frame) >= 2 * 20 and metadata["complete"] is False
    assert frame["t"].is_monotonic_increasing
    assert (out / "log.parquet").exists() and not (out / "parts").exists()


def test_an_interrupted_forced_rerun_keeps_the_earlier_run(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "run"
    assert main(["run", "turn_in_place", "--out", str(out), "--no-figures", "-q"]) == 0
    before, _ = load_log(out / "log.parquet")
    summary_before = (out / "summary.json").read_text()
    process = _start(out, "--force")
    staging = tmp_path / ".run.new"
    _wait_for_parts(staging, process)
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 130
    assert "is kept as it was" in err.decode()
    after, metadata = load_log(out / "log.parquet")
    assert metadata["complete"] is True and metadata["scenario"] == "turn_in_place"
    assert after.equals(before)
    assert (out / "summary.json").read_text() == summary_before
    # The interrupted run's log is beside it, in the staging folder the message names.
    assert str(staging) in err.decode()
