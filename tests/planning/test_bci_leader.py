"""The BCI leader (VI): V set directly, no FSM detours; a BCI decoder in front of a device."""

import dataclasses

import numpy as np

from cocarry.analysis import summarize
from cocarry.devices import (
    BciParameters,
    BciSource,
    Button,
    JoystickState,
    ScriptedTimeline,
    TimelineEvent,
)
from cocarry.devices.bci_decoder import BciDecoder
from cocarry.planning import (
    DesiredTrajectory,
    LeaderParameters,
    PlannerObservation,
    Primitive,
    TemplateParameters,
)
from cocarry.planning.bci_leader import BciLeader
from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def _obs(t, *buttons):
    return PlannerObservation(
        t, np.zeros(4), np.zeros(4), np.zeros(4), JoystickState(frozenset(buttons))
    )


def test_the_bci_leader_bypasses_the_fsm():
    leader = BciLeader(TemplateParameters(), LeaderParameters(), 0.005)
    leader.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
    leader.step(_obs(0.0, Button.UP))
    leader.step(_obs(0.005, Button.LEFT))  # Walk -> Turn: not an edge of the FSM graph
    assert [h.target for h in leader.fsm.history] == [Primitive.WALK, Primitive.TURN]
    assert leader.template == (0.0, 0.0, 0.3)


def test_the_decoder_lags_and_passes_the_leadership_key():
    intents = ScriptedTimeline([TimelineEvent(0.0, ()), TimelineEvent(1.0, ("up", "leadership"))])
    bci = BciSource(
        BciParameters(lag_s=0.5, lag_jitter_s=0.0, false_positive_rate_hz=0.0),
        np.random.default_rng(0),
    )
    decoder = BciDecoder(intents, bci)
    assert decoder.read(1.0, {}).pressed == frozenset({Button.LEADERSHIP})  # intent now
    assert decoder.read(1.45, {}).pressed == frozenset({Button.LEADERSHIP})  # not decoded yet
    assert decoder.read(1.5, {}).pressed == frozenset({Button.UP, Button.LEADERSHIP})


def test_two_doors_led_through_a_bci():
    base = load_scenario("two_doors")
    results = {}
    for label, bci in (
        ("quick", BciParameters(lag_s=0.3, lag_jitter_s=0.1, false_positive_rate_hz=0.0)),
        ("default", BciParameters()),
    ):
        scenario = dataclasses.replace(
            base, roles=dataclasses.replace(base.roles, leader_planner="bci", bci=bci)
        )
        sim = DyadSimulator(scenario)
        sim.run()
        results[label] = summarize(sim.frame(), scenario.control.period_s)
        assert sim.controller.roles.planners  # the same controller, another leader planner
    # A quick, clean BCI leads through door 2; the default one (1 s lag, false positives)
    # overshoots the turn: the paper found the BCI "not compatible" with the FSM timing.
    assert results["quick"]["success"]
    assert not results["default"]["success"]
