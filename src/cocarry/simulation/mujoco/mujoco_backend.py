"""Registers the MuJoCo humanoid as the ``"mujoco"`` simulation backend (at import).

Also ``"mujoco-low-carry"``: the same humanoid starting from (and its IK's posture task
keeping) the lowered carrying posture (``CarryPostureParameters``, ``carry_posture.py``;
docs/mujoco.md, "The lowered carrying posture"), a variant to compare against the default.
"""

from __future__ import annotations

import dataclasses

from cocarry.scenario.scenario import Scenario
from cocarry.simulation.backends import Simulator, register_backend
from cocarry.simulation.mujoco.mujoco_parameters import (
    CarryPostureParameters,
    MujocoSimulatorParameters,
)
from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator


def make_mujoco_simulator(
    scenario: Scenario, seed: int | None = None, follower: str | None = None
) -> Simulator:
    """The backend factory: TALOS in MuJoCo running ``scenario``."""
    return MujocoSimulator(scenario, seed=seed, follower=follower)


def low_carry_parameters() -> MujocoSimulatorParameters:
    """The backend's defaults with the lowered carrying posture enabled."""
    defaults = MujocoSimulatorParameters()
    host = dataclasses.replace(
        defaults.host,
        carry_posture=dataclasses.replace(CarryPostureParameters(), enabled=True),
    )
    return dataclasses.replace(defaults, host=host)


def make_low_carry_simulator(
    scenario: Scenario, seed: int | None = None, follower: str | None = None
) -> Simulator:
    """The backend factory of ``mujoco-low-carry``: TALOS in the lowered carrying posture."""
    return MujocoSimulator(
        scenario, seed=seed, follower=follower, parameters=low_carry_parameters()
    )


register_backend("mujoco", make_mujoco_simulator)
register_backend("mujoco-low-carry", make_low_carry_simulator)
