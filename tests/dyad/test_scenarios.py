"""The scenarios end to end on the dyad simulator: success, force reduction, FSM invariants,
determinism."""

import numpy as np
import pandas as pd
import pytest

from cocarry.analysis import summarize
from cocarry.planning import DEFAULT_GRAPH, TemplatePlanner
from cocarry.scenario import load_scenario, shipped_scenarios
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def _run(name, seed=None, follower=None):
    scenario = load_scenario(name)
    sim = DyadSimulator(scenario, seed=seed, follower=follower)
    sim.run()
    return sim, summarize(sim.frame(), scenario.control.period_s)


def _taken_transitions(sim):
    for planner in sim.controller.roles.planners.values():
        if isinstance(planner, TemplatePlanner):
            yield from planner.fsm.history


@pytest.fixture(scope="module")
def two_doors():
    return _run("two_doors")


def test_two_doors_succeeds_without_collision(two_doors):
    sim, summary = two_doors
    assert summary["success"] and summary["collisions"] == 0
    roles = sim.frame()["role"].astype(str)
    assert {"follower", "leader"} <= set(roles)
    switch = sim.frame()["t"][roles == "leader"].iloc[0]
    assert 19.5 <= switch <= 21.0


def test_proactive_follower_force_is_well_below_passive(two_doors):
    _, summary = two_doors
    # Over the phase the robot follows: the measured figure is about 8 N against 21 N.
    assert summary["robot_force_frontal_rms_N"] < 0.6 * summary["passive_force_frontal_rms_N"]
    _, passive = _run("two_doors", follower="passive")
    assert summary["robot_force_frontal_rms_N"] < 0.6 * passive["robot_force_frontal_rms_N"]
    assert summary["human_force_rms_N"] < 0.6 * passive["human_force_rms_N"]


def test_power_signs_follow_the_paper(two_doors):
    _, summary = two_doors
    follower, leader = summary["phases"]["follower"], summary["phases"]["leader"]
    assert follower["robot_power_mean_W"] < 0.0  # the follower brakes: negative power
    assert leader["robot_power_mean_W"] > 0.0  # the leader drives
    assert leader["human_work_J"] < 0.0


# two_doors has its own test; faults is a fault catalogue, not a carry to succeed
# (tests/safety/test_fault_catalogue.py).
@pytest.mark.parametrize(
    "name", [n for n in shipped_scenarios() if n not in ("two_doors", "faults")]
)
def test_every_shipped_scenario_succeeds_and_beats_passive(name):
    sim, summary = _run(name)
    assert summary["success"], name
    assert summary["robot_force_frontal_rms_N"] < summary["passive_force_frontal_rms_N"]
    assert summary["recognition_accuracy"] > 0.6
    assert all(DEFAULT_GRAPH.allows(t.source, t.target) for t in _taken_transitions(sim))


@pytest.mark.parametrize("seed", [11, 12, 13])
def test_no_forbidden_transition_over_random_seeds(seed):
    for name in ("two_doors", "side_step", "walk_turn"):
        sim, _ = _run(name, seed=seed)
        taken = list(_taken_transitions(sim))
        assert taken
        assert all(DEFAULT_GRAPH.allows(t.source, t.target) for t in taken)


def test_same_seed_same_log_and_another_seed_another():
    a, _ = _run("stop_and_go", seed=3)
    b, _ = _run("stop_and_go", seed=3)
    c, _ = _run("stop_and_go", seed=4)
    pd.testing.assert_frame_equal(a.frame(), b.frame())
    n = min(len(a.frame()), len(c.frame()))
    assert not np.array_equal(a.frame()["F_x"].to_numpy()[:n], c.frame()["F_x"].to_numpy()[:n])
