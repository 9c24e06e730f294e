"""Automatic role switching: latency on a scripted hand-over partner, no chatter, the key wins."""

import dataclasses

import numpy as np
import pytest

from cocarry.devices.joystick_state import RELEASED, Button, JoystickState
from cocarry.errors import InvalidParameter
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.joystick_leader import JoystickLeader
from cocarry.planning.planner_parameters import (
    FollowerParameters,
    LeaderParameters,
    TemplateParameters,
)
from cocarry.planning.primitive import Primitive
from cocarry.planning.proactive_follower import ProactiveFollower
from cocarry.scenario import load_scenario
from cocarry.scenario.builders import build_controller, build_intention
from cocarry.scheme.role import Role
from cocarry.scheme.role_arbiter import RoleArbiter, RoleArbiterParameters
from cocarry.scheme.role_manager import RoleManager
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.human.handover_partner import HandoverEvent, HandoverPartner


def goal_centre(scenario):
    """Where the hand-over partner nudges the table: the goal's centre."""
    lo, hi = scenario.goal.min_corner, scenario.goal.max_corner
    return (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]))


HAND_OVER, TAKE_BACK = 16.0, 24.0


def _arbitrated_two_doors():
    scenario = load_scenario("two_doors")
    roles = dataclasses.replace(
        scenario.roles,
        device="planner",
        operator=(),
        arbiter=dataclasses.replace(scenario.roles.arbiter, enabled=True),
    )
    return dataclasses.replace(scenario, roles=roles, duration_s=32.0)


@pytest.fixture(scope="module")
def take_back_run():
    scenario = _arbitrated_two_doors()
    events = (HandoverEvent(HAND_OVER, "robot"), HandoverEvent(TAKE_BACK, "partner"))
    partner = HandoverPartner(
        scenario.human,
        build_intention(scenario),
        events,
        scenario.table.length_m,
        scenario.table.mass_kg,
        scenario.control.period_s,
        np.random.default_rng(0),
        goal_xy=goal_centre(scenario),
    )
    sim = DyadSimulator(scenario, seed=0, partner=partner)
    sim.run()
    return sim, partner


def test_takes_over_after_a_hand_over_and_yields_to_resistance(take_back_run):
    sim, partner = take_back_run
    events = sim.controller.role_arbiter.events
    # Exactly one switch per ground-truth change: no chatter.
    assert len(events) == partner.true_switches() == 2
    take, give = events
    assert take.target == Role.LEADER and 0.0 < take.time_s - HAND_OVER <= 1.5
    assert give.target == Role.FOLLOWER and 0.0 < give.time_s - TAKE_BACK <= 1.0
    assert sim.collisions == 0


def test_no_switch_while_the_partner_leads(take_back_run):
    sim, _ = take_back_run
    frame = sim.frame()
    early = frame[(frame["t"] < HAND_OVER)]
    assert set(early["role"].astype(str)) == {"follower"}


def _manager():
    template, period = TemplateParameters(), 0.005
    follower = ProactiveFollower(template, FollowerParameters(), period)
    leader = JoystickLeader(template, LeaderParameters(), period)
    roles = RoleManager({Role.FOLLOWER: follower, Role.LEADER: leader}, Role.FOLLOWER)
    sample = DesiredTrajectory.at_rest(np.zeros(4))
    roles.start(0.0, sample)
    return roles, follower, sample


def test_the_leadership_key_overrides_the_arbiter():
    roles, follower, sample = _manager()
    arbiter = RoleArbiter(RoleArbiterParameters(enabled=True, override_s=10.0), lambda _: False)
    relaxed = np.zeros(4)
    key = JoystickState(frozenset({Button.LEADERSHIP}))
    t = 0.0
    # The partner led, then is relaxed in Stop: the arbiter would take over after idle_s...
    follower.fsm.transition(Primitive.WALK, 0.0)
    arbiter.step(t, roles, sample, np.zeros(4), relaxed)
    follower.fsm.transition(Primitive.STOP, 0.1)
    # ...but the operator presses the key at 0.2 s (leader), and again at 0.6 s (follower).
    for k in range(1, 800):
        t = k * 0.005
        state = key if 0.2 <= t < 0.3 or 0.6 <= t < 0.7 else RELEASED
        roles.on_joystick(state, t, sample)
        arbiter.step(t, roles, sample, np.zeros(4), relaxed)
    assert [s[2] for s in roles.switches] == [Role.LEADER, Role.FOLLOWER]
    assert arbiter.events == []  # silent for override_s after the key
    assert roles.role == Role.FOLLOWER


def test_hysteresis_and_minimum_time_in_a_role():
    roles, follower, sample = _manager()
    params = RoleArbiterParameters(enabled=True, min_role_s=2.0, resist_s=0.35)
    arbiter = RoleArbiter(params, lambda _: False, goal_xy=(5.0, 0.0))
    follower.fsm.transition(Primitive.WALK, 0.0)
    arbiter.step(0.0, roles, sample, np.zeros(4), np.zeros(4))
    follower.fsm.transition(Primitive.STOP, 0.0)
    # A relaxed partner nudging towards the goal (+x): the robot's force balances it.
    nudge = np.array([-1.0, 0.0, 0.0, 0.0])
    t, k = 0.0, 0
    while roles.role == Role.FOLLOWER and t < 10.0:
        k += 1
        t = k * 0.005
        arbiter.step(t, roles, sample, np.zeros(4), nudge)
    assert t == pytest.approx(params.idle_s, abs=0.011)
    # A strong pull at once: no yield before min_role_s, then after resist_s.
    pull = np.array([30.0, 0.0, 0.0, 0.0])
    took = t
    while roles.role == Role.LEADER:
        k += 1
        t = k * 0.005
        arbiter.step(t, roles, sample, np.zeros(4), pull)
    assert t - took == pytest.approx(params.min_role_s + params.resist_s, abs=0.011)
    # A brief pull (shorter than resist_s) is not resistance.
    assert len(arbiter.events) == 2


def test_the_arbiter_needs_the_planner_leader():
    scenario = load_scenario("stop_and_go")
    roles = dataclasses.replace(
        scenario.roles, arbiter=dataclasses.replace(scenario.roles.arbiter, enabled=True)
    )
    with pytest.raises(InvalidParameter, match=r"roles\.arbiter\.enabled"):
        build_controller(dataclasses.replace(scenario, roles=roles), None)


def test_a_relaxed_pause_without_a_nudge_is_not_a_hand_over():
    roles, follower, sample = _manager()
    arbiter = RoleArbiter(RoleArbiterParameters(enabled=True), lambda _: False, (5.0, 0.0))
    follower.fsm.transition(Primitive.WALK, 0.0)
    arbiter.step(0.0, roles, sample, np.zeros(4), np.zeros(4))
    follower.fsm.transition(Primitive.STOP, 0.0)
    away = np.array([1.0, 0.0, 0.0, 0.0])  # relaxed, but nudging away from the goal
    for k in range(1, 1200):  # 6 s relaxed in Stop
        force = np.zeros(4) if k < 600 else away
        arbiter.step(k * 0.005, roles, sample, np.zeros(4), force)
    assert roles.role == Role.FOLLOWER and arbiter.events == []
