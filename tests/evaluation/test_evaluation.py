"""The evaluation over a population: same table whatever the engine and the workers, resume
after a real interruption, and an episode re-run alone equals its row."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from cocarry.cli import main
from cocarry.errors import CocarryError
from cocarry.evaluation.episode_task import TIMING_COLUMNS
from cocarry.evaluation.evaluation_run import EvaluationConfig, evaluate

# Short episodes (one or two moves), so that the engines can be compared on real runs.
SMALL_POPULATION = """
name = "small"
duration_margin_s = 2.0

[intention]
moves = [1, 2]
start_stop_s = [2.2, 2.4]
stop_s = [0.5, 1.0]
final_stop_s = 2.5
walk_s = [1.5, 2.5]
side_s = [1.5, 2.0]
turn_angle_deg = [20.0, 40.0]
curve_angle_deg = [20.0, 40.0]

[room]
two_doors_weight = 0.0
"""
FOLLOWERS = ("passive", "oracle")
EPISODES = 3


def _config(out: Path, population: Path, **changes: object) -> EvaluationConfig:
    base = {
        "out": out,
        "episodes": EPISODES,
        "split": "test",
        "seed": 3,
        "followers": FOLLOWERS,
        "population_file": population,
        "quiet": True,
    }
    base.update(changes)
    return EvaluationConfig(**base)  # type: ignore[arg-type]


def _comparable(frame: pd.DataFrame) -> pd.DataFrame:
    return frame.drop(columns=[*TIMING_COLUMNS, "scenario_file"]).reset_index(drop=True)


@pytest.fixture(scope="module")
def population(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("population") / "small.toml"
    path.write_text(SMALL_POPULATION, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory, population: Path) -> pd.DataFrame:
    """The evaluation in this process, one worker."""
    out = tmp_path_factory.mktemp("reference")
    result = evaluate(_config(out, population))
    assert result.session_runs == EPISODES * len(FOLLOWERS)
    return result.frame


def test_the_outputs_are_written(reference: pd.DataFrame, tmp_path: Path) -> None:
    assert len(reference) == EPISODES * len(FOLLOWERS)
    for column in (
        "episode", "split", "seed", "follower", "success", "collisions", "completion_time_s",
        "robot_force_frontal_rms_N", "passive_force_frontal_rms_N", "human_force_rms_N",
        "recognition_accuracy", "detection_latency_s", "failure", "scenario_file",
        "partner.force_limit_n", "object.mass_kg", "room.kind", "primitive_switches",
        "truth_segments", "recognition_after_reaction",
    ):  # fmt: skip
        assert column in reference.columns, column
    folder = Path(reference["scenario_file"].iloc[0]).parent.parent
    assert (folder / "episodes.parquet").is_file()
    report = (folder / "report.md").read_text(encoding="utf-8")
    assert "## Summary per follower" in report and "| oracle |" in report
    assert (folder / "figures" / "distributions.png").is_file()
    assert (folder / "figures" / "reduction_vs_parameters.png").is_file()
    # The oracle follows the drawn intention: it succeeds and beats passive on every episode.
    oracle = reference[reference["follower"] == "oracle"].set_index("episode")
    passive = reference[reference["follower"] == "passive"].set_index("episode")
    assert oracle["success"].all()
    assert (oracle["robot_force_frontal_rms_N"] < 0.5 * passive["robot_force_frontal_rms_N"]).all()
    # Chatter: the oracle reports the truth, so it switches once per change of the truth;
    # passive reports no primitive at all.
    assert (oracle["truth_segments"] >= 2).all()
    assert (oracle["primitive_switches"] == oracle["truth_segments"] - 1).all()
    assert passive["primitive_switches"].isna().all()
    assert (passive["truth_segments"] == oracle["truth_segments"]).all()
    assert "## Primitive chatter" in report
    assert (oracle["recognition_after_reaction"] == 1.0).all()
    assert passive["recognition_after_reaction"].isna().all()


def test_same_table_whatever_the_engine_and_the_workers(
    reference: pd.DataFrame, population: Path, tmp_path: Path
) -> None:
    pool = evaluate(_config(tmp_path / "pool", population, workers=2)).frame
    pd.testing.assert_frame_equal(_comparable(pool), _comparable(reference))
    ray = evaluate(_config(tmp_path / "ray", population, engine="ray", workers=2)).frame
    pd.testing.assert_frame_equal(_comparable(ray), _comparable(reference))


def test_resume_after_an_interruption(
    reference: pd.DataFrame, population: Path, tmp_path: Path
) -> None:
    out = tmp_path / "interrupted"
    command = [
        sys.executable, "-m", "cocarry.cli", "evaluate", "--population", str(population),
        "--episodes", str(EPISODES), "--seed", "3", "--followers", ",".join(FOLLOWERS),
        "--out", str(out), "-q",
    ]  # fmt: skip
    rows = out / "rows"
    for _attempt in range(3):
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline and len(list(rows.glob("*.json"))) < 2:
            if process.poll() is not None:
                break
            time.sleep(0.05)
        process.send_signal(signal.SIGINT)
        _, stderr = process.communicate(timeout=60)
        if process.returncode != 0:
            break
        # On a starved machine the whole evaluation may end before the signal: again.
        shutil.rmtree(out)
    assert process.returncode == 130, stderr.decode()
    before = len(list(rows.glob("*.json")))
    assert 2 <= before < EPISODES * len(FOLLOWERS)
    with pytest.raises(CocarryError, match="--resume"):
        evaluate(_config(out, population))
    with pytest.raises(CocarryError, match="another seed"):
        evaluate(_config(out, population, seed=4, resume=True))
    result = evaluate(_config(out, population, resume=True))
    assert result.session_runs == EPISODES * len(FOLLOWERS) - before
    pd.testing.assert_frame_equal(_comparable(result.frame), _comparable(reference))
    manifest = json.loads((out / "evaluation.json").read_text(encoding="utf-8"))
    assert [s["finished"] for s in manifest["sessions"]] == [False, True]
    # Nothing left to do: a second resume runs nothing and gives the same table.
    again = evaluate(_config(out, population, resume=True))
    assert again.session_runs == 0
    pd.testing.assert_frame_equal(_comparable(again.frame), _comparable(reference))


def test_a_folder_written_before_the_chatter_columns_resumes(
    reference: pd.DataFrame, tmp_path: Path, population: Path
) -> None:
    """Rows without ``primitive_switches`` / ``truth_segments`` (an earlier cocarry) load,
    nothing is re-run, and the report says the chatter is not in them."""
    folder = Path(reference["scenario_file"].iloc[0]).parent.parent
    out = tmp_path / "old"
    (out / "rows").mkdir(parents=True)
    (out / "evaluation.json").write_text(
        (folder / "evaluation.json").read_text(encoding="utf-8"), encoding="utf-8"
    )
    for path in (folder / "rows").glob("*.json"):
        row = json.loads(path.read_text(encoding="utf-8"))
        del row["primitive_switches"], row["truth_segments"]
        (out / "rows" / path.name).write_text(json.dumps(row), encoding="utf-8")
    result = evaluate(_config(out, population, resume=True))
    assert result.session_runs == 0
    assert "primitive_switches" not in result.frame.columns
    report = (out / "report.md").read_text(encoding="utf-8")
    assert "earlier cocarry" in report and "| oracle |" in report


def test_an_episode_re_run_alone_equals_its_row(reference: pd.DataFrame, tmp_path: Path) -> None:
    row = reference[reference["follower"] == "passive"].iloc[1]
    out = tmp_path / "alone"
    code = main(
        [
            "run",
            row["scenario_file"],
            "--follower",
            "passive",
            "--out",
            str(out),
            "--no-figures",
            "-q",
        ]
    )
    assert code == 0
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert summary["seed"] == row["seed"]
    for key in ("success", "collisions", "completion_time_s", "robot_force_frontal_rms_N",
                "passive_force_frontal_rms_N", "human_force_rms_N"):  # fmt: skip
        assert summary[key] == row[key], key


def test_bad_flags_are_clear_errors(population: Path, tmp_path: Path) -> None:
    with pytest.raises(CocarryError, match="--followers"):
        evaluate(_config(tmp_path / "a", population, followers=("passive", "psychic")))
    with pytest.raises(CocarryError, match="--split"):
        evaluate(_config(tmp_path / "b", population, split="validation"))
    with pytest.raises(CocarryError, match="--workers"):
        evaluate(_config(tmp_path / "c", population, workers=0))
    assert os.environ.get("RAY_ADDRESS") is None


def test_an_out_that_is_not_an_evaluation_folder_is_refused(
    population: Path, tmp_path: Path
) -> None:
    a_file = tmp_path / "notes.txt"
    a_file.write_text("mine\n")
    with pytest.raises(CocarryError, match="existing file, not a folder"):
        evaluate(_config(a_file, population))
    assert a_file.read_text() == "mine\n"
    other = tmp_path / "other"
    other.mkdir()
    (other / "data.csv").write_text("1,2\n")
    for resume in (False, True):
        with pytest.raises(CocarryError, match="holds other files"):
            evaluate(_config(other, population, resume=resume))
    assert sorted(p.name for p in other.iterdir()) == ["data.csv"]
