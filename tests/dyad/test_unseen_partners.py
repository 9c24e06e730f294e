"""Partners the follower was not tuned on: other arm gains, delays, noise and load shares."""

import dataclasses

import numpy as np
import pytest

from cocarry.analysis import summarize
from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def _partners(count, seed=2024):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield {
            "stiffness_xy": float(rng.uniform(80.0, 300.0)),
            "damping_xy": float(rng.uniform(30.0, 120.0)),
            "stiffness_yaw": float(rng.uniform(20.0, 60.0)),
            "reaction_delay_s": float(rng.uniform(0.08, 0.25)),
            "force_noise_std_n": float(rng.uniform(0.5, 2.0)),
            "load_share": float(rng.uniform(0.4, 0.6)),
        }


@pytest.mark.parametrize("name", ["straight_walk", "walk_turn"])
def test_proactive_beats_passive_on_partners_it_was_not_tuned_on(name):
    base = load_scenario(name)
    for i, human in enumerate(_partners(3)):
        scenario = dataclasses.replace(base, human=dataclasses.replace(base.human, **human))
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
