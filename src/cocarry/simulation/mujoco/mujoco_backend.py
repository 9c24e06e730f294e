"""Registers the MuJoCo humanoid as the ``"mujoco"`` simulation backend (at import)."""

from __future__ import annotations

from cocarry.scenario.scenario import Scenario
from cocarry.simulation.backends import Simulator, register_backend
from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator


def make_mujoco_simulator(
    scenario: Scenario, seed: int | None = None, follower: str | None = None
) -> Simulator:
    """The backend factory: TALOS in MuJoCo running ``scenario``."""
    return MujocoSimulator(scenario, seed=seed, follower=follower)


register_backend("mujoco", make_mujoco_simulator)
