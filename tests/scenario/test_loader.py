"""Scenario files: every shipped one loads; each class of bad input names file, key, allowed."""

from pathlib import Path

import pytest

from cocarry.errors import InvalidParameter, ScenarioError
from cocarry.scenario import load_scenario, scenario_path, shipped_scenarios

BASE = scenario_path("two_doors").read_text()


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    return path


def test_shipped_scenarios_load():
    names = shipped_scenarios()
    assert {
        "two_doors",
        "straight_walk",
        "side_step",
        "turn_in_place",
        "walk_turn",
        "stop_and_go",
    } <= set(names)
    for name in names:
        assert load_scenario(name).name == name


@pytest.mark.parametrize(
    ("edit", "key", "allowed"),
    [
        # unknown key
        (("duration_s = 50.0", "duration_s = 50.0\nspeed = 3"), "speed", "keys:"),
        # wrong type
        (("duration_s = 50.0", 'duration_s = "long"'), "duration_s", "a number"),
        # negative gain
        (
            ("[robot]", "[control.gains]\nstiffness_xy = -40.0\n\n[robot]"),
            "control.gains.stiffness_xy",
            ">= 0",
        ),
        # out of range
        (("[robot]", "[control]\nrate_hz = 1.0\n\n[robot]"), "control.rate_hz", ">= 10"),
        # wrong length
        (
            ("initial_pose = [0.0, 0.0, 0.0]", "initial_pose = [0.0, 0.0]"),
            "robot.initial_pose",
            "length 3",
        ),
        # unknown choice
        (('device = "operator"', 'device = "telepathy"'), "roles.device", "one of"),
        # bad operator condition
        (('until = "y >= 2.2"', 'until = "altitude >= 2.2"'), "until", "SIGNAL"),
        # impossible geometry: a door narrower than the table
        (("width = 1.1", "width = 0.5"), "doors[0].width", "could never pass"),
        # impossible geometry: the start overlaps a wall
        (
            ("initial_pose = [0.0, 0.0, 0.0]", "initial_pose = [-1.3, 0.0, 0.0]"),
            "robot.initial_pose",
            "does not overlap",
        ),
        # impossible geometry: an empty goal
        (("max_corner = [4.6, 6.0]", "max_corner = [1.0, 6.0]"), "max_corner", "> min_corner"),
        # beyond the paper: bad planner and schedule parameters
        (
            ("[robot]", "[planner.path_leader.motion_planner]\niterations = 0\n\n[robot]"),
            "planner.path_leader.motion_planner.iterations",
            ">= 1",
        ),
        (
            ("[robot]", '[planner.rotation_centre]\nmode = "magic"\n\n[robot]'),
            "planner.rotation_centre.mode",
            "one of",
        ),
        (
            ("[robot]", "[variable_impedance]\ndamping_confident = 0.0\n\n[robot]"),
            "variable_impedance.damping_confident",
            "> 0.05",
        ),
        (
            ("[robot]", "[roles.arbiter]\nidle_s = -1.0\n\n[robot]"),
            "roles.arbiter.idle_s",
            "> 0",
        ),
        # inconsistent: the partner grasps while the robot weighs the table
        (
            ("[robot]", "[human]\ngrasp_time_s = 0.2\n\n[robot]"),
            "human.grasp_time_s",
            "mass_estimation_s",
        ),
    ],
)
def test_invalid_input_names_file_key_and_what_is_allowed(tmp_path, edit, key, allowed):
    old, new = edit
    assert old in BASE
    path = _write(tmp_path, BASE.replace(old, new, 1))
    with pytest.raises(InvalidParameter) as info:
        load_scenario(path)
    message = str(info.value)
    assert str(path) in message
    assert key in message
    assert allowed in message


def test_malformed_toml(tmp_path):
    path = _write(tmp_path, BASE + "\n[[walls]\n")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        load_scenario(path)


def test_unknown_scenario_and_missing_file(tmp_path):
    with pytest.raises(ScenarioError, match="shipped ones are"):
        load_scenario("no_such_scenario")
    with pytest.raises(ScenarioError, match="no such scenario file"):
        load_scenario(tmp_path / "missing.toml")


def test_a_leader_needs_a_device(tmp_path):
    path = _write(
        tmp_path,
        BASE.replace(
            'initial = "follower"\ndevice = "operator"', 'initial = "leader"\ndevice = "none"'
        ),
    )
    with pytest.raises(InvalidParameter, match=r"roles\.device"):
        load_scenario(path)


def test_the_planner_device_needs_a_goal(tmp_path):
    text = BASE.replace('device = "operator"', 'device = "planner"')
    text = text[: text.index("[goal]")]
    path = _write(tmp_path, text)
    with pytest.raises(InvalidParameter, match="goal"):
        load_scenario(path)
