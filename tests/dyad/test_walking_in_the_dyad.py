"""The robot walks in the dyad simulator: its body follows the hands (V.B), logged."""

import dataclasses

import numpy as np

from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def test_the_body_walks_behind_the_hands_and_is_logged():
    scenario = load_scenario("walk_turn")
    sim = DyadSimulator(scenario)
    sim.run()
    frame = sim.frame()
    offset = scenario.walking.regulator.hands_offset_m
    yaw = frame["hands_yaw"].to_numpy()
    wanted = np.stack(
        [frame["hands_x"] - offset * np.cos(yaw), frame["hands_y"] - offset * np.sin(yaw)], axis=1
    )
    com = frame[["com_x", "com_y"]].to_numpy()
    gap = np.linalg.norm(com - wanted, axis=1)
    # Walking at 0.3 m/s with dead-zones and the stride sway: within 0.3 m all along,
    # and back within the dead-zones plus sway once stopped.
    assert gap.max() < 0.3
    assert gap[-1] < 0.1
    assert {"double", "left", "right"} <= set(frame["support_phase"].astype(str))
    left_lifted = frame["left_foot_z"].max()
    assert 0.01 < left_lifted < 0.2
    assert np.allclose(frame[["robot_body_x", "robot_body_y"]].to_numpy(), com)


def test_without_legs_the_walking_columns_are_empty():
    scenario = load_scenario("turn_in_place")
    scenario = dataclasses.replace(
        scenario, walking=dataclasses.replace(scenario.walking, enabled=False)
    )
    sim = DyadSimulator(scenario)
    sim.run()
    frame = sim.frame()
    assert frame["com_x"].isna().all()
    assert set(frame["support_phase"].astype(str)) == {"none"}
