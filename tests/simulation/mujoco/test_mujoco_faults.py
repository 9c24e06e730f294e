"""Fault injection on the MuJoCo humanoid: the same [[faults]] hooks as the dyad's (issue 12)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cocarry.errors import CocarryError
from cocarry.scenario import load_scenario
from cocarry.scenario.fault import Fault
from cocarry.simulation.mujoco.mujoco_parameters import MujocoSimulatorParameters
from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator

SUPERVISED = MujocoSimulatorParameters(supervised=True)


def _scenario(*faults: Fault, duration_s: float = 5.0):
    scenario = load_scenario("straight_walk")
    return dataclasses.replace(scenario, duration_s=duration_s, faults=faults)


# slow: about 10 s of wall time
def test_spike_nan_and_a_walking_failure_on_the_humanoid_stay_within_the_limits() -> None:
    sim = MujocoSimulator(
        _scenario(
            Fault(kind="force_spike", start_s=3.0, duration_s=0.1, value=500.0),
            Fault(kind="force_nan", start_s=3.6, duration_s=0.02),
            Fault(kind="walking_solver_failure", start_s=4.0, duration_s=0.3),
        ),
        parameters=SUPERVISED,
    )
    sim.run()
    frame = sim.frame()
    limits = sim.scenario.safety
    assert sim.failure is None
    assert frame.sensor_spike.max() == 1 and frame.sensor_nan.max() == 1
    assert frame.walking_failure.max() == 1
    assert np.isfinite(frame[["X_x", "X_y", "X_z", "X_yaw"]].to_numpy()).all()
    assert np.hypot(frame.dX_x, frame.dX_y).max() <= limits.max_speed_m_s + 1e-9


def test_partner_faults_are_refused_on_the_humanoid_with_a_clear_error() -> None:
    with pytest.raises(CocarryError, match=r"partner_release.*dyad"):
        MujocoSimulator(_scenario(Fault(kind="partner_release", start_s=3.0, duration_s=1.0)))
