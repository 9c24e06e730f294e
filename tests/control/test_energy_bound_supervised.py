"""The energy bound of the variable impedance with the safety supervisor in the loop.

The supervisor changes the command after the law (speed, acceleration and reach limits, the
faded force of a bumpless start, a held force): the account is made on the force measured and
the motion commanded after it, the tank pays what the law's own balance does not explain, and
what neither the tank nor the storage can pay of a supervisor's change is booked as its own
(``supervisor_unpaid_j``). The check fails on any excess of ``W + S + T - U`` over
``S(0) + T(0)`` and on any tick with the tank below its floor.
"""

import dataclasses

import numpy as np
import pytest

from cocarry.control.energy_tank import EnergyTank, EnergyTankParameters
from cocarry.evaluation import draw_episode, load_population
from cocarry.scenario import load_scenario
from cocarry.scenario.fault import Fault
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.human.partner_population import PartnerPopulation

EXACT = 1e-9  # the account is an identity: only rounding is allowed


def _scheduled(scenario, faults=()):
    vi = dataclasses.replace(scenario.variable_impedance, enabled=True)
    return dataclasses.replace(
        scenario, variable_impedance=vi, faults=tuple(scenario.faults) + tuple(faults)
    )


def _excess(schedule) -> tuple[float, float]:
    """The largest excess of W + S + T over the bound S(0) + T(0) + U, and the tank's lowest
    level; checks the account's identity W + S + T + R = S(0) + T(0) + U at every tick."""
    trace = list(schedule.trace)
    floor = schedule.params.tank.floor_j
    for s in trace:
        total = s.port_work_j + s.storage_j + s.tank_j + s.reserve_j - s.supervisor_unpaid_j
        assert total == pytest.approx(schedule.bound_j, abs=1e-8), s.time_s
        assert s.reserve_j >= -EXACT
    excess = max(
        s.port_work_j + s.storage_j + max(s.tank_j, floor) - s.supervisor_unpaid_j for s in trace
    )
    return float(excess - schedule.bound_j), min(s.tank_j for s in trace)


def _assert_bound(sim):
    schedule = sim.controller.gain_schedule
    assert schedule is not None and sim.controller.safety is not None
    excess, tank_min = _excess(schedule)
    assert excess <= EXACT, f"bound exceeded by {excess:.3e} J"
    assert tank_min >= schedule.params.tank.floor_j - EXACT
    assert schedule.tank.deficit_j <= EXACT
    return schedule


# A spike and a bias step on the sensor (the supervisor compensates both), and random
# partners: the law is fed a cleaned force, the hands are limited, the bound holds.
FAULTS = {
    "spike": (Fault("force_spike", 9.0, 0.05, 300.0, "x"),),
    "bias step": (Fault("force_bias", 7.0, 60.0, 25.0, "y"),),
    "spike and bias": (
        Fault("force_bias", 6.0, 60.0, -20.0, "x"),
        Fault("force_spike", 11.0, 0.05, -250.0, "y"),
    ),
}


@pytest.mark.parametrize("faults", FAULTS)
@pytest.mark.parametrize("index", range(2))
def test_the_bound_holds_with_the_supervisor_under_random_partners_and_faults(index, faults):
    base = load_scenario("stop_and_go")
    human = list(PartnerPopulation().sample(base.human, 2, seed=11))[index]
    scenario = _scheduled(dataclasses.replace(base, human=human), FAULTS[faults])
    sim = DyadSimulator(scenario, seed=index, follower="adaptive")
    sim.run()
    schedule = _assert_bound(sim)
    # The faults did reach the supervisor and the schedule did act.
    assert sim.controller.safety.flags[
        "sensor_spike" if "spike" in faults else "sensor_bias"
    ].episodes
    assert min(s.damping[0] for s in schedule.trace) < 0.8 * 85.0
    # Whatever the supervisor's changes cost was paid (absorbed energy, tank, storage).
    assert schedule.tank.supervisor_unpaid_j == 0.0


@pytest.mark.parametrize("index", [12, 43])
def test_the_bound_holds_where_the_supervisor_limits_the_hands(index):
    """Train episodes where the supervisor's limits changed the command while the tank was
    full: before the account was made on the commanded motion, W + S + T rose above the bound
    (train 12 by 0.5 mJ under the speed and reach limits, train 43 by 1.4 J while the reach
    limit dragged the hands back to the walking body against an 85 N push)."""
    episode = draw_episode(load_population(None), "train", index, 0)
    sim = DyadSimulator(_scheduled(episode.scenario), follower="adaptive")
    sim.run()
    schedule = _assert_bound(sim)
    assert schedule.tank.supervisor_drawn_j > 0.1  # the supervisor's changes cost energy
    # All of it paid from what the robot had absorbed, the tank and the storage.
    assert schedule.tank.supervisor_unpaid_j == 0.0


def test_without_the_supervisor_nothing_is_booked_to_it():
    base = load_scenario("stop_and_go")
    scenario = _scheduled(
        dataclasses.replace(base, safety=dataclasses.replace(base.safety, enabled=False))
    )
    sim = DyadSimulator(scenario, follower="adaptive")
    sim.run()
    schedule = sim.controller.gain_schedule
    assert schedule is not None and sim.controller.safety is None
    excess, tank_min = _excess(schedule)
    assert excess <= EXACT and tank_min >= schedule.params.tank.floor_j - EXACT
    assert schedule.tank.supervisor_drawn_j == 0.0 and schedule.tank.supervisor_unpaid_j == 0.0


def test_a_draw_is_paid_from_the_energy_absorbed_and_not_kept_first():
    tank = EnergyTank(EnergyTankParameters(initial_j=0.5, capacity_j=1.0, intake=0.5))
    tank.charge(1.0)  # 0.5 J to the tank (full: 1.0 J), 0.5 J to R
    assert (tank.energy_j, tank.reserve_j) == (1.0, 0.5)
    tank.charge(0.4)  # the tank is full: all of it to R
    assert tank.reserve_j == pytest.approx(0.9) and tank.spilled_j == pytest.approx(0.2)
    tank.draw(1.2, supervisor=True)
    assert tank.reserve_j == 0.0 and tank.energy_j == pytest.approx(0.7)
    assert tank.supervisor_drawn_j == pytest.approx(1.2) and tank.supervisor_unpaid_j == 0.0


def test_a_draw_below_the_floor_is_paid_from_the_storage_then_booked_to_the_supervisor():
    params = EnergyTankParameters(initial_j=0.1, capacity_j=1.0, floor_j=0.01)
    tank = EnergyTank(params)
    k = np.array([40.0, 40.0, 250.0, 25.0])
    error = np.array([0.1, 0.0, 0.0, 0.0])  # S_x = 1/2 40 0.01 = 0.2 J
    tank.draw(0.15)  # the tank is 0.06 J short of its floor: K_x pays it
    out = tank.limit_stiffness(k, k, error, np.array([True, True, False, True]))
    assert tank.energy_j == pytest.approx(0.01)
    assert 0.5 * (k[0] - out[0]) * 0.01 == pytest.approx(0.06)
    assert out[2] == 250.0 and tank.supervisor_unpaid_j == 0.0
    # A supervisor's draw beyond tank and storage: the rest is booked, the tank stays at its floor.
    tank.draw(1.0, supervisor=True)
    out = tank.limit_stiffness(out, out, error, np.array([True, True, False, True]))
    assert out[0] == 0.0 and tank.energy_j == pytest.approx(0.01)
    assert tank.supervisor_unpaid_j == pytest.approx(1.0 - 0.14)
    assert tank.deficit_j <= EXACT
    # The same draw not made by the supervisor is a deficit: the guarantee is broken.
    other = EnergyTank(params)
    other.draw(1.0)
    other.limit_stiffness(k, k, np.zeros(4))
    assert other.deficit_j == pytest.approx(0.91)  # 0.1 - 1.0 against the floor 0.01
