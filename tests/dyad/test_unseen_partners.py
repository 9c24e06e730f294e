"""Partners the follower was not tuned on: other arm gains, delays, noise and load shares."""

import dataclasses

import pytest

from cocarry.analysis import summarize
from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.human import PartnerPopulation


@pytest.mark.parametrize("name", ["two_doors", "straight_walk", "walk_turn"])
def test_proactive_beats_passive_on_partners_it_was_not_tuned_on(name):
    base = load_scenario(name)
    for i, human in enumerate(PartnerPopulation().sample(base.human, 3, seed=2024)):
        scenario = dataclasses.replace(base, human=human)
        results = {}
        for follower in ("proactive", "passive"):
            sim = DyadSimulator(scenario, seed=100 + i, follower=follower)
            sim.run()
            results[follower] = summarize(sim.frame(), scenario.control.period_s)
        assert results["proactive"]["success"], human
        ratio = (
            results["proactive"]["robot_force_frontal_rms_N"]
            / results["passive"]["robot_force_frontal_rms_N"]
        )
        assert ratio < 0.7, (human, ratio)
