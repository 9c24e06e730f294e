"""``evaluate --safety off``: every episode without the safety supervisor, said in the written
scenarios and the manifest, so a resume cannot mix the two."""

from __future__ import annotations

import json
import logging
from pathlib import Path

import pytest

from cocarry.cli import main
from cocarry.errors import CocarryError
from cocarry.evaluation.evaluation_run import EvaluationConfig, evaluate
from cocarry.scenario.loader import load_scenario

POPULATION = """
name = "tiny"
duration_margin_s = 1.0

[intention]
moves = [1, 1]
start_stop_s = [2.2, 2.3]
stop_s = [0.5, 0.6]
final_stop_s = 1.0
walk_s = [1.0, 1.2]

[room]
two_doors_weight = 0.0
"""


def test_safety_off_runs_the_papers_scheme_and_is_recorded(tmp_path: Path) -> None:
    population = tmp_path / "tiny.toml"
    population.write_text(POPULATION, encoding="utf-8")
    out = tmp_path / "off"
    config = EvaluationConfig(
        out=out,
        episodes=1,
        followers=("passive",),
        population_file=population,
        quiet=True,
        safety=False,
    )
    level = logging.getLogger("cocarry").level
    evaluate(config)
    # run in this process, the episodes leave the caller's logging as it was
    assert logging.getLogger("cocarry").level == level
    (scenario_file,) = (out / "scenarios").glob("*.toml")
    assert load_scenario(scenario_file).safety.enabled is False
    assert json.loads((out / "evaluation.json").read_text())["safety"] is False
    # Resuming the same folder with the supervisor on is refused.
    with pytest.raises(CocarryError, match="safety"):
        evaluate(EvaluationConfig(**{**config.__dict__, "safety": True, "resume": True}))


def test_a_bad_safety_flag_is_a_clear_error(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main(["evaluate", "--episodes", "1", "--safety", "maybe"])
    assert exit_info.value.code == 2
    assert "--safety" in capsys.readouterr().err
