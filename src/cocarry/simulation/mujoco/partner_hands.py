"""The human partner's hands: an impedance coupling at the partner's end of the table."""

from __future__ import annotations

import mujoco
import numpy as np

from cocarry.simulation.mujoco.humanoid_model import HumanoidModel
from cocarry.simulation.mujoco.mujoco_parameters import PartnerImpedanceParameters
from cocarry.simulation.mujoco.spatial import cross3
from cocarry.simulation.mujoco.table_grasp import TABLE_BODY

E_Z = np.array([0.0, 0.0, 1.0])


def wrap_angle(angle_rad: float) -> float:
    """``angle_rad`` wrapped to [-pi, pi)."""
    return float((angle_rad + np.pi) % (2 * np.pi) - np.pi)


class PartnerHands:
    """Applies the partner's wrench on the table at its ``table_partner_end`` site.

    Two ways to drive it, both to be called before each physics step (:meth:`apply`):

    * impedance (default): :meth:`set_target` gives the pose and velocity the partner's hands
      want for the table end (from a human model); the wrench is
      ``f = K (p_target - p) + B (v_target - v) + s m g e_z`` with ``s`` the weight share,
      ``tau_z = K_yaw (yaw_target - yaw) + B_yaw (yaw_rate_target - omega_z)`` and a tilt
      spring-damper holding the table level;
    * force: :meth:`apply_force` imposes the wrench directly (the impedance is bypassed
      until the next :meth:`set_target`); the tilt spring-damper still holds the table
      level (roll and pitch only, so the planar wrench is the one imposed).

    The wrench goes to ``xfrc_applied`` of the table (moved to its centre of mass). A mocap
    body ``partner_hands`` (visual only) follows the table end.

    Args:
        humanoid: The loaded scene.
        parameters: Impedance gains and weight share.
    """

    def __init__(self, humanoid: HumanoidModel, parameters: PartnerImpedanceParameters) -> None:
        model = humanoid.model
        self.parameters = parameters
        self._model = model
        self._table = humanoid.body_id(TABLE_BODY)
        self._end = humanoid.site_id("table_partner_end")
        self._mocap = int(model.body_mocapid[humanoid.body_id("partner_hands")])
        self._weight_n = float(model.body_subtreemass[self._table]) * float(-model.opt.gravity[2])
        self._stiffness = np.array(parameters.stiffness_xyz)
        self._damping = np.array(parameters.damping_xyz)
        self._position_target_world = np.zeros(3)
        self._velocity_target_world = np.zeros(3)
        self._yaw_target = 0.0
        self._yaw_rate_target = 0.0
        self._direct: tuple[np.ndarray, np.ndarray] | None = None
        self._velocity6 = np.zeros(6)
        self.last_force_world = np.zeros(3)
        self.last_torque_world = np.zeros(3)

    def end_pose(self, data: mujoco.MjData) -> tuple[np.ndarray, float]:
        """Position [m] and yaw [rad] of the table's partner end, world frame."""
        rotation = data.site_xmat[self._end].reshape(3, 3)
        return data.site_xpos[self._end].copy(), float(np.arctan2(rotation[1, 0], rotation[0, 0]))

    def end_velocity(self, data: mujoco.MjData) -> tuple[np.ndarray, float]:
        """Linear velocity [m/s] and yaw rate [rad/s] of the table's partner end, world frame."""
        velocity6 = np.zeros(6)
        mujoco.mj_objectVelocity(
            self._model, data, mujoco.mjtObj.mjOBJ_SITE, self._end, velocity6, 0
        )
        return velocity6[3:].copy(), float(velocity6[2])

    def hold_current(self, data: mujoco.MjData) -> None:
        """Target the current pose of the table end, at rest."""
        position, yaw = self.end_pose(data)
        self.set_target(position, yaw)

    def set_target(
        self,
        position_world: np.ndarray,
        yaw_rad: float,
        velocity_world: np.ndarray | None = None,
        yaw_rate_rad_s: float = 0.0,
    ) -> None:
        """Impedance mode: where the partner's hands want the table end.

        Args:
            position_world: Target position [m] of the partner's end of the table.
            yaw_rad: Target yaw [rad] of the table.
            velocity_world: Target velocity [m/s]; zero if omitted.
            yaw_rate_rad_s: Target yaw rate [rad/s].
        """
        self._position_target_world = np.array(position_world, dtype=float)
        self._velocity_target_world = (
            np.zeros(3) if velocity_world is None else np.array(velocity_world, dtype=float)
        )
        self._yaw_target = float(yaw_rad)
        self._yaw_rate_target = float(yaw_rate_rad_s)
        self._direct = None

    def apply_force(self, force_world: np.ndarray, torque_world: np.ndarray | None = None) -> None:
        """Force mode: the partner applies this wrench at the table end until the next target.

        Args:
            force_world: Force [N] on the table at its partner end.
            torque_world: Torque [N.m] on the table; zero if omitted.
        """
        torque = np.zeros(3) if torque_world is None else np.array(torque_world, dtype=float)
        self._direct = (np.array(force_world, dtype=float), torque)

    def wrench(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """The partner's wrench (force [N], torque [N.m]) on the table at its end, world frame."""
        p = self.parameters
        mujoco.mj_objectVelocity(
            self._model, data, mujoco.mjtObj.mjOBJ_SITE, self._end, self._velocity6, 0
        )
        omega_world = self._velocity6[:3]
        velocity_world = self._velocity6[3:]
        z_table = data.site_xmat[self._end].reshape(3, 3)[:, 2]
        omega_tilt = omega_world - omega_world[2] * E_Z
        # the partner's hands keep the table level (the robot's wrists cannot hold its pitch)
        tilt = p.stiffness_tilt * cross3(z_table, E_Z) - p.damping_tilt * omega_tilt
        if self._direct is not None:
            return self._direct[0], self._direct[1] + tilt
        position, yaw = self.end_pose(data)
        force = (
            self._stiffness * (self._position_target_world - position)
            + self._damping * (self._velocity_target_world - velocity_world)
            + p.weight_share * self._weight_n * E_Z
        )
        torque = tilt.copy()
        torque[2] = p.stiffness_yaw * wrap_angle(self._yaw_target - yaw) + p.damping_yaw * (
            self._yaw_rate_target - omega_world[2]
        )
        return force, torque

    def apply(self, data: mujoco.MjData) -> None:
        """Write the wrench into ``xfrc_applied`` of the table and move the visual hands."""
        force, torque = self.wrench(data)
        self.last_force_world = force
        self.last_torque_world = torque
        position = data.site_xpos[self._end]
        data.xfrc_applied[self._table, :3] = force
        data.xfrc_applied[self._table, 3:] = torque + cross3(
            position - data.xipos[self._table], force
        )
        data.mocap_pos[self._mocap] = position
        data.mocap_quat[self._mocap] = data.xquat[self._table]
