"""Run folders: checked before a run, one run each, and a save stopped anywhere loses nothing."""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from cocarry.analysis.atomic_write import replace_folder_atomically, write_text_atomically
from cocarry.analysis.log_parts import rows_to_frame
from cocarry.analysis.run_folder import RunFolder, default_run_folder, latest_run
from cocarry.analysis.run_log import load_log, save_log
from cocarry.cli import main
from cocarry.errors import LogFormatError, OutputError


class Stop(BaseException):
    """The process dies here (nothing after this point runs)."""


def _save_run(folder: RunFolder, label: str, rows: int = 5) -> None:
    frame = rows_to_frame([{"t": 0.005 * i, "X_x": float(i)} for i in range(rows)])
    save_log(frame, folder.path("log.parquet"), {"scenario": label})
    write_text_atomically(folder.path("summary.json"), json.dumps({"scenario": label}))
    (folder.path("figures")).mkdir()
    (folder.path("figures") / f"{label}.png").write_bytes(b"png")


def _run_in(target: Path) -> str:
    """The run a folder holds, checked whole: log, summary and figures of the same run."""
    _, metadata = load_log(target / "log.parquet")
    label = metadata["scenario"]
    assert json.loads((target / "summary.json").read_text())["scenario"] == label
    assert [p.name for p in (target / "figures").iterdir()] == [f"{label}.png"]
    return str(label)


@pytest.mark.parametrize("stop_at", ["retire", "swap", "clean", None])
def test_a_forced_save_stopped_at_any_step_leaves_one_whole_run(tmp_path, stop_at) -> None:  # type: ignore[no-untyped-def]
    target = tmp_path / "run"
    first = RunFolder(target)
    _save_run(first, "old")
    first.commit()

    def before(step: str) -> None:
        if step == stop_at:
            raise Stop

    second = RunFolder(target, force=True, before_step=before)
    assert second.work != target  # the new run goes beside the old one until complete
    _save_run(second, "new")
    assert _run_in(target) == "old"
    with contextlib.suppress(Stop):
        second.commit()
    # The next run on this folder (or a reader after it) finds one whole run, old or new.
    RunFolder(target, force=True)
    expected = {"retire": "old", "swap": "old", "clean": "new", None: "new"}[stop_at]
    assert _run_in(target) == expected


def test_a_file_write_stopped_midway_keeps_the_earlier_file(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from cocarry.analysis.atomic_write import replace_atomically

    path = tmp_path / "summary.json"
    write_text_atomically(path, '{"run": 1}')

    def half(tmp: Path) -> None:
        tmp.write_text('{"ru')
        raise Stop

    with pytest.raises(Stop):
        replace_atomically(path, half)
    assert path.read_text() == '{"run": 1}'
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]


def test_figures_of_an_earlier_run_do_not_stay(tmp_path) -> None:  # type: ignore[no-untyped-def]
    figures = tmp_path / "figures"
    figures.mkdir()
    (figures / "walking.png").write_bytes(b"old")
    replace_folder_atomically(figures, lambda tmp: (tmp / "trajectory.png").write_bytes(b"new"))
    assert [p.name for p in figures.iterdir()] == ["trajectory.png"]


def test_default_folders_are_unique_and_the_latest_is_found(tmp_path) -> None:  # type: ignore[no-untyped-def]
    first = default_run_folder("two_doors", "proactive", "dyad", 0, root=tmp_path)
    assert first == tmp_path / "two_doors-proactive-dyad-seed0"
    RunFolder(first)
    pq.write_table(pa.table({"t": [0.0]}), first / "log.parquet")
    second = default_run_folder("two_doors", "proactive", "dyad", 0, root=tmp_path)
    assert second == tmp_path / "two_doors-proactive-dyad-seed0-2"
    RunFolder(second)
    pq.write_table(pa.table({"t": [0.0]}), second / "log.parquet")
    os.utime(first / "log.parquet", (1e9, 1e9))
    assert latest_run(tmp_path) == second


def _error(capsys, argv: list[str]) -> str:  # type: ignore[no-untyped-def]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("cocarry: error:") and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1, err
    return err


def test_unusable_output_folders_are_refused_before_the_run(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    run = ["run", "turn_in_place", "-q", "--no-figures", "--out"]
    err = _error(capsys, [*run, str(tmp_path / "missing" / "run")])
    assert "parent folder" in err and "does not exist" in err
    (tmp_path / "file").write_text("x")
    assert "is an existing file" in _error(capsys, [*run, str(tmp_path / "file")])
    taken = tmp_path / "taken"
    taken.mkdir()
    (taken / "log.parquet").write_text("x")
    assert "already holds a run: --force" in _error(capsys, [*run, str(taken)])
    assert (taken / "log.parquet").read_text() == "x"
    read_only = tmp_path / "read_only"
    read_only.mkdir()
    read_only.chmod(0o555)
    if os.access(read_only, os.W_OK):  # root: a read-only pseudo file system instead
        read_only = Path("/sys/cocarry")
        if os.access("/sys", os.W_OK) and not Path("/sys").is_mount():
            pytest.skip("no read-only folder available")
    assert "cannot write" in _error(capsys, [*run, str(read_only / "run")])


def test_a_disk_too_full_is_refused_before_the_run(tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(OutputError, match="MB free on its disk"):
        RunFolder(tmp_path / "run", required_bytes=10**18)
    assert not (tmp_path / "run").exists()


def _write(path: Path, frame: pd.DataFrame, metadata: bytes) -> None:
    table = pa.Table.from_pandas(frame, preserve_index=False)
    pq.write_table(table.replace_schema_metadata({b"cocarry": metadata}), path)


def test_plot_on_bad_logs_is_a_one_line_error(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    good = rows_to_frame([{"t": 0.005 * i} for i in range(3)])
    _write(tmp_path / "json.parquet", good, b"{not json")
    assert "not valid JSON" in _error(capsys, ["plot", str(tmp_path / "json.parquet")])
    _write(tmp_path / "list.parquet", good, b"[1, 2]")
    assert "not a JSON object" in _error(capsys, ["plot", str(tmp_path / "list.parquet")])
    for rows in (0, 1):
        save_log(good.iloc[:rows], tmp_path / f"rows{rows}.parquet", {})
        err = _error(capsys, ["plot", str(tmp_path / f"rows{rows}.parquet")])
        assert f"{rows} row(s)" in err
    text = good.copy()
    text["X_x"] = ["a", "b", "c"]
    save_log(text, tmp_path / "types.parquet", {})
    assert "hold something else: X_x" in _error(capsys, ["plot", str(tmp_path / "types.parquet")])
    save_log(good, tmp_path / "params.parquet", {"scenario_parameters": {"duration_s": -1}})
    err = _error(capsys, ["plot", str(tmp_path / "params.parquet")])
    assert "scenario_parameters" in err and "duration_s" in err
    with pytest.raises(LogFormatError, match="no such file"):
        load_log_or_folder(tmp_path / "nothing")


def load_log_or_folder(path: Path) -> object:
    from cocarry.analysis.log_parts import resolve_log

    return resolve_log(path)


def test_plot_without_argument_plots_the_latest_run(tmp_path, capsys, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(tmp_path)
    assert "no run under runs/" in _error(capsys, ["plot"])
    assert main(["run", "turn_in_place", "--no-figures", "-q"]) == 0
    folder = Path("runs") / "turn_in_place-proactive-dyad-seed3"
    assert f"outputs in {folder}/" in capsys.readouterr().out
    assert main(["plot"]) == 0
    captured = capsys.readouterr()
    assert f"the latest run: {folder}/" in captured.err
    assert (folder / "figures" / "trajectory.png").exists()


def test_compare_run_twice_replaces_its_own_folders(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "compare"
    argv = ["compare", "turn_in_place", "--out", str(out), "--no-figures", "-q"]
    assert main(argv) == 0
    assert main(argv) == 0  # its folders are its own: replaced, not refused
    assert sorted(p.name for p in out.iterdir()) == [
        "adaptive",
        "compare.json",
        "learned",
        "oracle",
        "passive",
        "proactive",
    ]
