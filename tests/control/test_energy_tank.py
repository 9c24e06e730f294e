"""Variable impedance: the energy tank never goes negative and bounds the energy the robot gives."""

import dataclasses

import numpy as np
import pytest

from cocarry.control.admittance_gains import AdmittanceGains
from cocarry.control.admittance_law import AdmittanceLaw
from cocarry.control.confidence_impedance import ConfidenceImpedance, VariableImpedanceParameters
from cocarry.control.energy_tank import EnergyTank, EnergyTankParameters
from cocarry.control.variable_admittance_law import VariableAdmittanceLaw
from cocarry.errors import InvalidParameter
from cocarry.planning.primitive import Primitive
from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.human.partner_population import PartnerPopulation

PERIOD = 0.005


def _check(schedule, tolerance=1e-6):
    trace = list(schedule.trace)
    tank = np.array([s.tank_j for s in trace])
    total = np.array([s.port_work_j + s.storage_j + s.tank_j for s in trace])
    assert tank.min() >= schedule.params.tank.floor_j - 1e-12
    # W + S + T never exceeds S(0) + T(0): the schedule gives no energy of its own.
    assert total.max() <= schedule.bound_j + tolerance


# The schedule's switches beyond the first version: B above Table II's when uncertain, x and
# y lowered by direction, a delay before confidence, the translation's agreement as a vector.
FIRST_VERSION = {
    "agreement": "axes",
    "reset_on": "primitive",
    "directional": False,
    "damping_uncertain": 1.0,
}
OPTIONS = {
    "first version": FIRST_VERSION,
    "defaults": {},
    "all switches": {
        "damping_uncertain": 1.3,
        "directional": True,
        "confidence_delay_s": 0.5,
        "agreement": "vector",
        "reset_on": "components",
        "stiffness_confident": 0.3,
    },
}


@pytest.mark.parametrize("options", OPTIONS)
@pytest.mark.parametrize("seed", range(6))
def test_the_bound_holds_against_random_partners_and_plans(seed, options):
    """Random forces, random primitive guesses and templates, random Xd: the tank stays above
    its floor and W + S + T <= S(0) + T(0)."""
    rng = np.random.default_rng(seed)
    params = VariableImpedanceParameters(
        enabled=True, tank=EnergyTankParameters(initial_j=0.2, capacity_j=0.5), **OPTIONS[options]
    )
    schedule = ConfidenceImpedance(params, AdmittanceGains(), PERIOD)
    law = schedule.law
    law.set_mass(np.array([5.0, 5.0, 5.0, 0.0]))
    law.reset(np.array([0.0, 0.0, 0.75, 0.0]))
    xd = np.array([0.0, 0.0, 0.75, 0.0])
    dxd = np.zeros(4)
    force = np.zeros(4)
    primitive, template = Primitive.STOP, np.zeros(3)
    for k in range(4000):
        t = k * PERIOD
        if rng.random() < 0.01:  # a new guess of the partner's intention
            primitive = Primitive(rng.choice([p.value for p in Primitive]))
            template = rng.normal(0.0, 0.3, 3) * np.array(primitive.project((1.0, 1.0, 1.0)))
        # A partner pushing and pulling at random (a bounded random walk), plus shocks.
        force = np.clip(force + rng.normal(0.0, 4.0, 4), -60.0, 60.0)
        force[2] = 5.0 * 9.80665 + rng.normal(0.0, 2.0)
        if rng.random() < 0.005:
            force[:2] += rng.normal(0.0, 40.0, 2)
        dxd = 0.98 * dxd + rng.normal(0.0, 0.02, 4) * np.array([1.0, 1.0, 0.0, 1.0])
        xd = xd + dxd * PERIOD
        s = law.state
        feedforward = law.mass * (np.zeros(4) - np.array([0.0, 0.0, -9.80665, 0.0]))
        schedule.update(t, primitive, template, s.position, s.velocity, xd, dxd, force, feedforward)
        law.step(force, xd, dxd, np.zeros(4))
    _check(schedule, tolerance=1e-3 * schedule.bound_j + 1e-3)


def test_an_empty_tank_refuses_stiffness_rises():
    tank = EnergyTank(EnergyTankParameters(initial_j=0.05, capacity_j=1.0, floor_j=0.0))
    error = np.array([0.5, 0.0, 0.0, 0.0])
    # Raising K_x from 10 to 40 with e = 0.5 m would cost 1/2 * 30 * 0.25 = 3.75 J.
    k = tank.limit_stiffness(np.array([10.0, 40, 250, 25]), np.array([40.0, 40, 250, 25]), error)
    assert 10.0 < k[0] < 40.0
    assert tank.energy_j == pytest.approx(0.0, abs=1e-12)
    assert tank.refused_j == pytest.approx(3.75 - 0.05)
    # Lowering K gives the energy back.
    k = tank.limit_stiffness(k, np.array([10.0, 40, 250, 25]), error)
    assert tank.energy_j == pytest.approx(0.05)


def test_bad_tank_and_gains_are_clear_errors():
    with pytest.raises(InvalidParameter, match="initial_j"):
        EnergyTank(EnergyTankParameters(initial_j=3.0, capacity_j=2.0))
    law = VariableAdmittanceLaw(AdmittanceGains(), PERIOD)
    with pytest.raises(InvalidParameter, match="B > 0"):
        law.set_gains(np.array([40.0, 40, 250, 25]), np.array([85.0, 0.0, 200, 50]))


def test_constant_gains_give_the_papers_law_step_for_step():
    """With the schedule's gains equal to Table II, the variable law is the paper's law."""
    a, b = (
        AdmittanceLaw(AdmittanceGains(), PERIOD),
        VariableAdmittanceLaw(AdmittanceGains(), PERIOD),
    )
    b.set_gains(AdmittanceGains().stiffness, AdmittanceGains().damping)
    rng = np.random.default_rng(0)
    for _ in range(200):
        f, xd = rng.normal(0, 10, 4), rng.normal(0, 1, 4)
        assert np.array_equal(
            a.step(f, xd, xd * 0.1, xd * 0.01), b.step(f, xd, xd * 0.1, xd * 0.01)
        )


def test_default_scenarios_keep_the_papers_constant_gains():
    sim = DyadSimulator(load_scenario("stop_and_go"))
    assert sim.controller.gain_schedule is None
    assert type(sim.controller.law) is AdmittanceLaw


@pytest.mark.parametrize("index", range(2))
def test_in_the_dyad_with_random_partners_the_tank_never_empties_below_its_floor(index):
    base = load_scenario("stop_and_go")
    human = list(PartnerPopulation().sample(base.human, 2, seed=5))[index]
    vi = dataclasses.replace(base.variable_impedance, enabled=True)
    scenario = dataclasses.replace(base, human=human, variable_impedance=vi)
    sim = DyadSimulator(scenario, seed=index)
    sim.run()
    schedule = sim.controller.gain_schedule
    assert schedule is not None
    _check(schedule, tolerance=1e-3 * schedule.bound_j + 1e-3)
    # The schedule did act: B went below Table II's while the follower was confident.
    assert min(s.damping[0] for s in schedule.trace) < 0.8 * 85.0


def _walk_gains(**options):
    """The gains after 3 s of a walk along world x that the object follows, V = 0.3 m/s, with
    the adaptive follower's small steering terms on the other components."""
    params = VariableImpedanceParameters(enabled=True, **options)
    schedule = ConfidenceImpedance(params, AdmittanceGains(), PERIOD)
    template = np.array([0.3, 0.01, 0.004])
    velocity = np.array([0.3, 0.0, 0.0, 0.003])
    for k in range(600):
        t = k * PERIOD
        x = np.array([0.3 * t, 0.0, 0.75, 0.0])
        schedule.update(
            t, Primitive.WALK, template, x, velocity, x, velocity, np.zeros(4), np.zeros(4)
        )
    return schedule.law.stiffness, schedule.law.damping


def test_small_steering_terms_give_no_confidence_with_the_vector_agreement():
    # axes: V_yaw = 0.004 rad/s met by 0.003 rad/s reads as confidence in a turn: B_yaw drops.
    _, b_axes = _walk_gains(**FIRST_VERSION)
    assert b_axes[3] < 0.8 * 50.0
    _, b_vector = _walk_gains(**{**FIRST_VERSION, "agreement": "vector"})
    assert b_vector[3] == pytest.approx(50.0)
    assert b_vector[0] == pytest.approx(0.45 * 85.0, rel=0.02)


def test_the_directional_schedule_leaves_the_axis_across_the_walk_alone():
    k, b = _walk_gains(agreement="vector", directional=True)
    assert b[0] == pytest.approx(0.45 * 85.0, rel=0.02)
    assert k[0] == pytest.approx(0.5 * 40.0, rel=0.02)
    assert b[1] > 0.99 * 85.0 and k[1] > 0.99 * 40.0


def test_the_uncertain_damping_and_the_delay():
    params = VariableImpedanceParameters(
        enabled=True, damping_uncertain=1.3, confidence_delay_s=1.0
    )
    schedule = ConfidenceImpedance(params, AdmittanceGains(), PERIOD)
    template, velocity = np.array([0.3, 0.0, 0.0]), np.array([0.3, 0.0, 0.0, 0.0])
    x = np.array([0.0, 0.0, 0.75, 0.0])
    args = (x, velocity, x, velocity, np.zeros(4), np.zeros(4))
    for k in range(int(0.9 / PERIOD)):  # held for less than the delay: no confidence yet
        schedule.update(k * PERIOD, Primitive.WALK, template, *args)
    assert schedule.law.damping[0] == pytest.approx(1.3 * 85.0)
    for k in range(int(0.9 / PERIOD), int(4.0 / PERIOD)):
        schedule.update(k * PERIOD, Primitive.WALK, template, *args)
    assert schedule.law.damping[0] == pytest.approx(0.45 * 85.0, rel=0.02)
