"""A nested table that sets some keys keeps its field's declared defaults for the others."""

from __future__ import annotations

from pathlib import Path

from cocarry.planning.planner_parameters import LeaderParameters
from cocarry.scenario import load_scenario
from cocarry.simulation.mujoco.mujoco_parameters import MujocoSimulatorParameters
from cocarry.walking.body_regulator_parameters import BodyFollowsHandsParameters


def test_a_partial_nested_table_starts_from_the_fields_default(tmp_path: Path) -> None:
    # the leader's own amplitudes are 0.2 m/s and 0.2 rad/s, not LeaderParameters' 0.3 / 0.3:
    # setting the speed alone must not change the arcs' radius behind the user's back
    assert LeaderParameters().turn_rate != 0.2
    base = Path(__file__).resolve().parents[2] / "src/cocarry/scenario/data/straight_walk.toml"
    path = tmp_path / "leader.toml"
    path.write_text(
        base.read_text(encoding="utf-8")
        + "\n[planner.path_leader.amplitudes]\nwalk_speed = 0.25\n",
        encoding="utf-8",
    )
    scenario = load_scenario(path)
    amplitudes = scenario.planner.path_leader.amplitudes
    assert amplitudes.walk_speed == 0.25
    assert amplitudes.turn_rate == 0.2


def test_the_humanoids_regulator_keeps_its_rest_delay_when_a_gain_is_set() -> None:
    humanoid = MujocoSimulatorParameters().regulator
    assert humanoid.rest_after_s == 0.4  # the humanoid's, not the generic regulator's 0
    assert BodyFollowsHandsParameters().rest_after_s == 0.0
    tuned = MujocoSimulatorParameters.from_dict({"regulator": {"gain_x": 2.5}}).regulator
    assert tuned.gain_x == 2.5
    assert tuned.rest_after_s == 0.4
