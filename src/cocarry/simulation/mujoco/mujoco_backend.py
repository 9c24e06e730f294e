"""Registers the MuJoCo humanoid as the ``"mujoco"`` simulation backend (at import).

``"mujoco"`` runs the humanoid with its defaults: since issue 11's sixth pass they carry the
table in the lowered carrying posture (``CarryPostureParameters``, ``carry_posture.py``;
docs/mujoco.md, "The lowered carrying posture"). Two named variants:

- ``"mujoco-low-carry"``: the lowered posture, named (the same as ``"mujoco"`` today; kept so
  that commands and result folders written while it was opt-in keep running the same robot);
- ``"mujoco-keyframe"``: the scene's ``carry`` keyframe, the default until then (forearms
  near horizontal, X 0.88 m high): the earlier humanoid figures are reproduced with it.
"""

from __future__ import annotations

import dataclasses

from cocarry.scenario.scenario import Scenario
from cocarry.simulation.backends import Simulator, register_backend
from cocarry.simulation.mujoco.mujoco_parameters import (
    MujocoSimulatorParameters,
)
from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator


def make_mujoco_simulator(
    scenario: Scenario, seed: int | None = None, follower: str | None = None
) -> Simulator:
    """The backend factory: TALOS in MuJoCo running ``scenario``."""
    return MujocoSimulator(scenario, seed=seed, follower=follower)


def posture_parameters(lowered: bool) -> MujocoSimulatorParameters:
    """The backend's defaults with the lowered carrying posture on (True) or off (False)."""
    defaults = MujocoSimulatorParameters()
    host = dataclasses.replace(
        defaults.host,
        carry_posture=dataclasses.replace(defaults.host.carry_posture, enabled=lowered),
    )
    return dataclasses.replace(defaults, host=host)


def low_carry_parameters() -> MujocoSimulatorParameters:
    """The backend's defaults with the lowered carrying posture enabled."""
    return posture_parameters(True)


def keyframe_parameters() -> MujocoSimulatorParameters:
    """The backend's defaults carrying in the scene's ``carry`` keyframe (posture off)."""
    return posture_parameters(False)


def make_low_carry_simulator(
    scenario: Scenario, seed: int | None = None, follower: str | None = None
) -> Simulator:
    """The backend factory of ``mujoco-low-carry``: TALOS in the lowered carrying posture."""
    return MujocoSimulator(
        scenario, seed=seed, follower=follower, parameters=low_carry_parameters()
    )


def make_keyframe_simulator(
    scenario: Scenario, seed: int | None = None, follower: str | None = None
) -> Simulator:
    """The backend factory of ``mujoco-keyframe``: TALOS carrying in the ``carry`` keyframe."""
    return MujocoSimulator(scenario, seed=seed, follower=follower, parameters=keyframe_parameters())


register_backend("mujoco", make_mujoco_simulator)
register_backend("mujoco-low-carry", make_low_carry_simulator)
register_backend("mujoco-keyframe", make_keyframe_simulator)
