"""The firm grasp of the table by both hands: two weld equality constraints."""

from __future__ import annotations

import logging

import mujoco
import numpy as np

from cocarry.simulation.mujoco.errors import GraspError
from cocarry.simulation.mujoco.humanoid_model import HumanoidModel

logger = logging.getLogger(__name__)

SIDES = ("left", "right")
TABLE_BODY = "table"
TABLE_JOINT = "table_joint"


def yaw_quaternion(yaw_rad: float) -> np.ndarray:
    """(w, x, y, z) quaternion of a rotation by ``yaw_rad`` about the world z axis."""
    return np.array([np.cos(yaw_rad / 2), 0.0, 0.0, np.sin(yaw_rad / 2)])


def weld_at_current_pose(
    model: mujoco.MjModel, data: mujoco.MjData, equality: int, body1: int, body2: int
) -> None:
    """Activate the weld ``equality`` (body1 to body2) at their current relative pose.

    The kinematics of ``data`` must be up to date (``mj_kinematics``).
    """
    inverse1 = np.zeros(4)
    mujoco.mju_negQuat(inverse1, data.xquat[body1])
    # relpose: pose of body2 in body1's frame
    position_rel = np.zeros(3)
    mujoco.mju_rotVecQuat(position_rel, data.xpos[body2] - data.xpos[body1], inverse1)
    quat_rel = np.zeros(4)
    mujoco.mju_mulQuat(quat_rel, inverse1, data.xquat[body2])
    # anchor at body2's origin: with a relpose, MuJoCo does not move body1's anchor along
    # with a non-zero one (checked: the table would jump)
    model.eq_data[equality, 0:3] = 0.0
    model.eq_data[equality, 3:6] = position_rel
    model.eq_data[equality, 6:10] = quat_rel
    data.eq_active[equality] = 1


class TableGrasp:
    """Welds ``grasp_left`` and ``grasp_right`` between the wrists and the table.

    The welds are inactive in the model; :meth:`attach` sets each weld's relative pose to the
    current one (no jump), anchored at the table's origin, and activates it. The
    table should first be brought to the hands with :meth:`place_table_at_hands`.

    Args:
        humanoid: The loaded scene (it must hold the table and the two welds).
    """

    def __init__(self, humanoid: HumanoidModel) -> None:
        self._humanoid = humanoid
        self._equality = {s: humanoid.equality_id(f"grasp_{s}") for s in SIDES}
        self._hand_site = {s: humanoid.site_id(f"{s}_hand") for s in SIDES}
        self._wrist_body = {s: humanoid.body_id(f"wrist_{s}_ft_link") for s in SIDES}
        self._table_body = humanoid.body_id(TABLE_BODY)
        self._table_qpos = humanoid.free_joint_qpos(TABLE_JOINT)
        self._table_qvel = humanoid.free_joint_qvel(TABLE_JOINT)
        self._robot_end = humanoid.site_id("table_robot_end")
        for side, eq in self._equality.items():
            if humanoid.model.eq_type[eq] != mujoco.mjtEq.mjEQ_WELD:
                raise GraspError(f"grasp_{side} is not a weld constraint")

    def is_attached(self, data: mujoco.MjData) -> bool:
        """Whether both welds are active."""
        return all(bool(data.eq_active[eq]) for eq in self._equality.values())

    def place_table_at_hands(self, data: mujoco.MjData) -> None:
        """Put the table, level and at rest, with its robot end at X, the hands' middle.

        The table's long axis is horizontal and perpendicular to the line between the hands.
        """
        model = self._humanoid.model
        mujoco.mj_kinematics(model, data)
        left = data.site_xpos[self._hand_site["left"]]
        right = data.site_xpos[self._hand_site["right"]]
        x_world = 0.5 * (left + right)
        across = left - right
        yaw = float(np.arctan2(-across[0], across[1]))
        quat = yaw_quaternion(yaw)
        # the robot end site is at (-length/2, 0, 0) in the table frame
        offset_table = -model.site_pos[self._robot_end]
        rotation = np.zeros(9)
        mujoco.mju_quat2Mat(rotation, quat)
        centre = x_world + rotation.reshape(3, 3) @ offset_table
        data.qpos[self._table_qpos] = np.concatenate([centre, quat])
        data.qvel[self._table_qvel] = 0.0
        mujoco.mj_forward(model, data)

    def attach(self, data: mujoco.MjData) -> None:
        """Activate both welds at the current relative poses of the wrists and the table."""
        model = self._humanoid.model
        mujoco.mj_kinematics(model, data)
        for side in SIDES:
            weld_at_current_pose(
                model, data, self._equality[side], self._wrist_body[side], self._table_body
            )
        logger.info("table grasped by both hands")

    def release(self, data: mujoco.MjData) -> None:
        """Deactivate both welds (the table is let go)."""
        if not self.is_attached(data):
            raise GraspError("release() called while the table is not grasped")
        for eq in self._equality.values():
            data.eq_active[eq] = 0
        logger.info("table released")
