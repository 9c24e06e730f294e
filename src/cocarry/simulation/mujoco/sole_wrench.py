"""The ground's reaction on each foot, from a force-torque sensor at the sole (ankle F/T)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from cocarry.simulation.mujoco.humanoid_model import HumanoidModel

SIDES = ("left", "right")
#: Below this normal force [N] a foot is not in contact (no centre of pressure).
CONTACT_THRESHOLD_N = 20.0


def sole_sensor_names(side: str) -> tuple[str, str]:
    """Names of the force and torque sensors at the ``{side}_sole_link`` site."""
    return (f"{side}_sole_ft_force", f"{side}_sole_ft_torque")


def add_sole_sensors(spec: mujoco.MjSpec) -> None:
    """An ``MjSpec`` edit: a force and a torque sensor at each ``{side}_sole_link`` site.

    TALOS has a force-torque sensor in each ankle; MuJoCo's ``force``/``torque`` sensors at
    the sole site measure the wrench between the foot body and the leg, expressed at the
    sole, as that sensor does (the foot's own weight included, compensated below).
    """
    for side in SIDES:
        force, torque = sole_sensor_names(side)
        site = f"{side}_sole_link"
        spec.add_sensor(
            name=force,
            type=mujoco.mjtSensor.mjSENS_FORCE,
            objtype=mujoco.mjtObj.mjOBJ_SITE,
            objname=site,
        )
        spec.add_sensor(
            name=torque,
            type=mujoco.mjtSensor.mjSENS_TORQUE,
            objtype=mujoco.mjtObj.mjOBJ_SITE,
            objname=site,
        )


@dataclass(frozen=True)
class SoleWrench:
    """The floor's reaction on one foot.

    Attributes:
        force_world: (3,) force of the floor on the foot [N], world frame (z up: the load).
        cop_local: (2,) centre of pressure (x forward, y left) [m] in the sole frame; NaN
            when the foot is not in contact.
    """

    force_world: np.ndarray
    cop_local: np.ndarray

    @property
    def normal_n(self) -> float:
        """Vertical load on the foot [N]."""
        return float(self.force_world[2])

    @property
    def in_contact(self) -> bool:
        return self.normal_n > CONTACT_THRESHOLD_N


class SoleWrenchEstimator:
    """Reads the two sole sensors (added by :func:`add_sole_sensors`) as the floor's reaction.

    The sensor measures the wrench of the foot on the leg at the sole site; the floor's
    reaction is its opposite plus the foot's weight (static compensation, as for the wrists).
    The centre of pressure follows from the torque about the sole point, which lies on the
    sole's face: ``p_x = -tau_y / f_z``, ``p_y = tau_x / f_z`` (sole frame).

    Args:
        scene: The scene model, with the sole sensors.
        gravity_m_s2: Gravity [m/s^2].
    """

    def __init__(self, scene: HumanoidModel, gravity_m_s2: float = 9.81) -> None:
        model = scene.model
        self._sites = {side: scene.site_id(f"{side}_sole_link") for side in SIDES}
        self._slices = {
            side: tuple(scene.sensor_slice(name) for name in sole_sensor_names(side))
            for side in SIDES
        }
        self._foot_weight_n = {
            side: float(model.body_mass[model.site_bodyid[self._sites[side]]]) * gravity_m_s2
            for side in SIDES
        }

    def estimate(
        self, data: mujoco.MjData, sensordata: np.ndarray | None = None
    ) -> dict[str, SoleWrench]:
        """The floor's reaction on each foot.

        Args:
            data: The simulation data (the sole frames).
            sensordata: The readings to use (e.g. a tick's average); the current ones if
                omitted.
        """
        readings = data.sensordata if sensordata is None else sensordata
        out = {}
        for side in SIDES:
            force_slice, torque_slice = self._slices[side]
            rotation = data.site_xmat[self._sites[side]].reshape(3, 3)
            force_sole = -np.asarray(readings[force_slice], dtype=float)
            torque_sole = -np.asarray(readings[torque_slice], dtype=float)
            force_world = rotation @ force_sole
            force_world[2] += self._foot_weight_n[side]
            normal = float(force_world[2])
            if normal > CONTACT_THRESHOLD_N:
                cop = np.array([-torque_sole[1] / normal, torque_sole[0] / normal])
            else:
                cop = np.full(2, np.nan)
            out[side] = SoleWrench(force_world, cop)
        return out
