"""Wrist force-torque sensing as on HRP-2: compensate, transport to X, sum (the F of (3))."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from cocarry.simulation.mujoco.humanoid_model import HumanoidModel
from cocarry.simulation.mujoco.spatial import cross3

SIDES = ("left", "right")


@dataclass(frozen=True)
class HandsWrench:
    """The wrench the robot's hands apply on the object, at X, in the world frame.

    Attributes:
        force_world: Force [N] of the hands on the object.
        torque_world: Torque [N.m] of the hands on the object about X.
        position_x_world: X, the middle of the hands [m].
    """

    force_world: np.ndarray
    torque_world: np.ndarray
    position_x_world: np.ndarray

    def planar(self) -> np.ndarray:
        """``(fx, fy, fz, tau_z)`` [N, N, N, N.m]: the components the admittance law uses."""
        return np.array([*self.force_world, self.torque_world[2]])


class WristWrenchEstimator:
    """Gravity-compensated wrist wrenches, transported to the hands' middle X and summed.

    MuJoCo's ``force``/``torque`` sensor at ``wrist_{side}_ft`` gives, in the site frame, the
    wrench the forearm applies on the sensor's tool side (the subtree of
    ``wrist_{side}_ft_link``: sensor flange, gripper). In static equilibrium that subtree
    obeys ``w_forearm + w_gravity + w_object = 0``, so the wrench of the hand on the object
    is ``w_forearm + w_gravity``: the measured wrench with the tool's weight, applied at its
    centre of mass, added back. As on the real robot, the tool's inertial forces are ignored
    (static compensation). Each hand's wrench is then moved from its sensor to X
    (``tau_X = tau_sensor + (p_sensor - X) x f``) and the two are summed.

    Args:
        humanoid: The loaded scene or robot.
    """

    def __init__(self, humanoid: HumanoidModel) -> None:
        model = humanoid.model
        self._humanoid = humanoid
        self._site = {s: humanoid.site_id(f"wrist_{s}_ft") for s in SIDES}
        self._hand_site = {s: humanoid.site_id(f"{s}_hand") for s in SIDES}
        self._tool_body = {s: humanoid.body_id(f"wrist_{s}_ft_link") for s in SIDES}
        self._tool_mass = {s: float(model.body_subtreemass[self._tool_body[s]]) for s in SIDES}
        self._gravity_world = np.array(model.opt.gravity, dtype=float)
        self._force_sensor = {s: humanoid.sensor_slice(f"wrist_{s}_ft_force") for s in SIDES}
        self._torque_sensor = {s: humanoid.sensor_slice(f"wrist_{s}_ft_torque") for s in SIDES}

    def hands_middle_world(self, data: mujoco.MjData) -> np.ndarray:
        """X, the middle of the two hands' grasp sites [m], world frame."""
        return 0.5 * (
            data.site_xpos[self._hand_site["left"]] + data.site_xpos[self._hand_site["right"]]
        )

    @property
    def tool_mass_kg(self) -> dict[str, float]:
        """Mass [kg] beyond each wrist sensor (flange and gripper)."""
        return dict(self._tool_mass)

    def tool_velocity_world(self, data: mujoco.MjData, side: str) -> np.ndarray:
        """Linear velocity [m/s] of the centre of mass of the tool beyond ``side``'s sensor."""
        velocity6 = np.zeros(6)
        mujoco.mj_objectVelocity(
            self._humanoid.model,
            data,
            mujoco.mjtObj.mjOBJ_BODY,
            self._tool_body[side],
            velocity6,
            0,
        )
        return velocity6[3:].copy()

    def hand_on_object(
        self,
        data: mujoco.MjData,
        side: str,
        sensordata: np.ndarray | None = None,
        tool_acceleration_world: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One hand's compensated wrench on the object about its sensor.

        Args:
            data: The simulation state (sensor frames, tool pose).
            side: ``"left"`` or ``"right"``.
            sensordata: Readings to use instead of ``data.sensordata`` (e.g. averaged).
            tool_acceleration_world: Acceleration [m/s^2] of the tool's centre of mass;
                static compensation if omitted.

        Returns:
            (force_world [N], torque_world [N.m] about the sensor, sensor position_world [m]).
        """
        readings = data.sensordata if sensordata is None else sensordata
        site = self._site[side]
        rotation_site_world = data.site_xmat[site].reshape(3, 3)
        position_site_world = data.site_xpos[site].copy()
        force_world = rotation_site_world @ readings[self._force_sensor[side]]
        torque_world = rotation_site_world @ readings[self._torque_sensor[side]]
        specific = self._gravity_world
        if tool_acceleration_world is not None:
            specific = specific - tool_acceleration_world
        # (dynamic) balance of the tool: w_object_on_hand = w_forearm + m (g - a)
        load_world = self._tool_mass[side] * specific
        com_world = data.subtree_com[self._tool_body[side]]
        force_world = force_world + load_world
        torque_world = torque_world + cross3(com_world - position_site_world, load_world)
        return force_world, torque_world, position_site_world

    def estimate(
        self,
        data: mujoco.MjData,
        sensordata: np.ndarray | None = None,
        tool_acceleration_world: dict[str, np.ndarray] | None = None,
    ) -> HandsWrench:
        """The summed wrench of both hands on the object, about X, in the world frame.

        Args:
            data: The simulation state.
            sensordata: Readings to use instead of ``data.sensordata`` (e.g. averaged).
            tool_acceleration_world: Per side, the tool's acceleration [m/s^2] for the
                dynamic compensation; static compensation if omitted.
        """
        x_world = self.hands_middle_world(data)
        force = np.zeros(3)
        torque = np.zeros(3)
        for side in SIDES:
            acceleration = (
                None if tool_acceleration_world is None else tool_acceleration_world[side]
            )
            f, tau, p = self.hand_on_object(data, side, sensordata, acceleration)
            force += f
            torque += tau + cross3(p - x_world, f)
        return HandsWrench(force, torque, x_world)
