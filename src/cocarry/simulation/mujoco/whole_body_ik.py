"""Whole-body inverse kinematics with task priorities, on mink: hands, CoM, feet, posture."""

from __future__ import annotations

import logging
from dataclasses import dataclass

import mink
import mujoco
import numpy as np

from cocarry.errors import SolverFailure
from cocarry.simulation.mujoco.humanoid_model import ROOT_JOINT, HumanoidModel
from cocarry.simulation.mujoco.mujoco_parameters import WholeBodyIkParameters

logger = logging.getLogger(__name__)

SIDES = ("left", "right")


@dataclass(frozen=True)
class WholeBodyTargets:
    """Targets of one IK solve, all in the world frame.

    Attributes:
        transform_left_hand_world: 4x4 pose of the ``left_hand`` site.
        transform_right_hand_world: 4x4 pose of the ``right_hand`` site.
        com_world: Centre of mass position [m] (from the walking pattern generator).
        transform_left_sole_world: 4x4 pose of the ``left_sole_link`` site.
        transform_right_sole_world: 4x4 pose of the ``right_sole_link`` site.
    """

    transform_left_hand_world: np.ndarray
    transform_right_hand_world: np.ndarray
    com_world: np.ndarray
    transform_left_sole_world: np.ndarray
    transform_right_sole_world: np.ndarray


class WholeBodyIk:
    """Differential IK of TALOS: one QP per control tick, giving joint position targets.

    Priorities: the two feet are hard equality constraints of the QP (they must stay where
    the pattern generator puts them); the CoM, the hands and the posture are weighted tasks,
    in decreasing cost order; joint ranges and the URDF joint velocity limits (scaled by
    ``velocity_limit_scale``) are hard limits. The IK integrates its own
    reference configuration (floating base included), as the Stack of Tasks does on HRP-2:
    the position-controlled joints then realise it; :meth:`reset` re-synchronises it.

    Args:
        robot: The robot alone (``HumanoidModel.load("talos")``): the table's free joint and
            mass must not enter the IK.
        parameters: Task costs and solver.
        posture_qpos: Reference posture (robot qpos) of the posture task.
    """

    def __init__(
        self, robot: HumanoidModel, parameters: WholeBodyIkParameters, posture_qpos: np.ndarray
    ) -> None:
        self.robot = robot
        self.parameters = parameters
        p = parameters
        model = robot.model
        self.configuration = mink.Configuration(model, np.array(posture_qpos, dtype=float))
        self._feet = {
            s: mink.FrameTask(
                f"{s}_sole_link",
                "site",
                position_cost=p.foot_position_cost,
                orientation_cost=p.foot_orientation_cost,
            )
            for s in SIDES
        }
        self._hands = {
            s: mink.FrameTask(
                f"{s}_hand",
                "site",
                position_cost=p.hand_position_cost,
                orientation_cost=p.hand_orientation_cost,
            )
            for s in SIDES
        }
        # the pelvis kept at its posture's roll and pitch, turned with the feet: without it
        # the IK leans the whole body forward to reach X (measured: 20-30 degrees walking)
        self._pelvis = mink.FrameTask(
            "base_link", "body", position_cost=0.0, orientation_cost=p.pelvis_orientation_cost
        )
        initial = self.configuration
        self._pelvis_rotation_posture = initial.get_transform_frame_to_world(
            "base_link", "body"
        ).as_matrix()[:3, :3]
        self._feet_yaw_posture = self._feet_yaw(
            initial.get_transform_frame_to_world("left_sole_link", "site").as_matrix(),
            initial.get_transform_frame_to_world("right_sole_link", "site").as_matrix(),
        )
        self._com = mink.ComTask(cost=np.array(p.com_cost))
        self._posture = mink.PostureTask(model, cost=p.posture_cost)
        self._posture.set_target(np.array(posture_qpos, dtype=float))
        self._limits: list[mink.Limit] = [mink.ConfigurationLimit(model)]
        self.velocity_limits: dict[str, float] = {}
        if p.velocity_limit_scale is not None:
            # the robot's own joint speed limits (URDF), as hard limits of the QP
            self.velocity_limits = {
                joint: p.velocity_limit_scale * limit
                for joint, limit in robot.velocity_limits().items()
            }
            self._limits.append(mink.VelocityLimit(model, self.velocity_limits))
        self._tasks: list[mink.Task] = [self._com, *self._hands.values(), self._posture]
        if p.pelvis_orientation_cost > 0.0:
            self._tasks.append(self._pelvis)
        self._constraints: list[mink.Task] = list(self._feet.values())
        self._root = robot.free_joint_qpos(ROOT_JOINT)

    @staticmethod
    def _feet_yaw(transform_left_world: np.ndarray, transform_right_world: np.ndarray) -> float:
        heading = transform_left_world[:2, 0] + transform_right_world[:2, 0]
        return float(np.arctan2(heading[1], heading[0]))

    def reset(self, qpos_robot: np.ndarray) -> None:
        """Set the reference configuration (robot qpos, floating base included)."""
        self.configuration.update(np.array(qpos_robot, dtype=float))

    def move_reference_on_floor(
        self, translation_world: np.ndarray, yaw_rad: float, pivot_world: np.ndarray
    ) -> None:
        """Move the reference configuration rigidly on the floor (re-synchronise its frame).

        The floating base of the reference is turned by ``yaw_rad`` about the vertical through
        ``pivot_world`` and translated by ``translation_world``; the joints are unchanged.

        Args:
            translation_world: (dx, dy) [m], world frame.
            yaw_rad: Rotation about the vertical [rad].
            pivot_world: (x, y) [m] of the rotation's centre.
        """
        q = self.configuration.q.copy()
        root = self._root
        base = q[root]
        c, s = np.cos(yaw_rad), np.sin(yaw_rad)
        px, py = float(pivot_world[0]), float(pivot_world[1])
        rx, ry = base[0] - px, base[1] - py
        base[0] = px + c * rx - s * ry + float(translation_world[0])
        base[1] = py + s * rx + c * ry + float(translation_world[1])
        turned = np.zeros(4)
        mujoco.mju_mulQuat(
            turned, np.array([np.cos(yaw_rad / 2), 0.0, 0.0, np.sin(yaw_rad / 2)]), base[3:]
        )
        base[3:] = turned
        q[root] = base
        self.configuration.update(q)

    def sole_pose_planar(self, side: str) -> tuple[float, float, float]:
        """(x [m], y [m], yaw [rad]) of a sole site in the reference configuration."""
        transform = self.configuration.get_transform_frame_to_world(
            f"{side}_sole_link", "site"
        ).as_matrix()
        return (
            float(transform[0, 3]),
            float(transform[1, 3]),
            float(np.arctan2(transform[1, 0], transform[0, 0])),
        )

    def set_posture(self, qpos_robot: np.ndarray) -> None:
        """Set the posture task's reference (robot qpos)."""
        self._posture.set_target(np.array(qpos_robot, dtype=float))

    def current_targets(self) -> WholeBodyTargets:
        """Targets equal to the current reference configuration (hold still)."""
        c = self.configuration
        return WholeBodyTargets(
            transform_left_hand_world=c.get_transform_frame_to_world(
                "left_hand", "site"
            ).as_matrix(),
            transform_right_hand_world=c.get_transform_frame_to_world(
                "right_hand", "site"
            ).as_matrix(),
            com_world=c.data.subtree_com[1].copy(),
            transform_left_sole_world=c.get_transform_frame_to_world(
                "left_sole_link", "site"
            ).as_matrix(),
            transform_right_sole_world=c.get_transform_frame_to_world(
                "right_sole_link", "site"
            ).as_matrix(),
        )

    def solve(self, targets: WholeBodyTargets, dt_s: float) -> np.ndarray:
        """One IK step towards ``targets``; returns the actuated joint targets [rad].

        Args:
            targets: Task targets, world frame.
            dt_s: Control period [s]: the reference configuration is integrated over it.

        Returns:
            Joint position targets in actuator order.

        Raises:
            SolverFailure: if the QP has no solution (the reference is left unchanged).
        """
        self._feet["left"].set_target(mink.SE3.from_matrix(targets.transform_left_sole_world))
        self._feet["right"].set_target(mink.SE3.from_matrix(targets.transform_right_sole_world))
        self._hands["left"].set_target(mink.SE3.from_matrix(targets.transform_left_hand_world))
        self._hands["right"].set_target(mink.SE3.from_matrix(targets.transform_right_hand_world))
        self._com.set_target(np.asarray(targets.com_world, dtype=float))
        turn = (
            self._feet_yaw(targets.transform_left_sole_world, targets.transform_right_sole_world)
            - self._feet_yaw_posture
        )
        c, s = np.cos(turn), np.sin(turn)
        pelvis = np.eye(4)
        pelvis[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ (
            self._pelvis_rotation_posture
        )
        self._pelvis.set_target(mink.SE3.from_matrix(pelvis))
        try:
            velocity = mink.solve_ik(
                self.configuration,
                self._tasks,
                dt_s,
                self.parameters.solver,
                damping=self.parameters.damping,
                limits=self._limits,
                constraints=self._constraints,
            )
        except mink.NoSolutionFound as exc:
            raise SolverFailure(f"whole-body IK: {exc}") from exc
        self.configuration.integrate_inplace(velocity, dt_s)
        return self.joint_targets()

    def joint_targets(self) -> np.ndarray:
        """Actuated joint positions [rad] of the reference configuration, in actuator order."""
        return self.robot.actuated_positions(self.configuration.q)

    def task_errors(self) -> dict[str, float]:
        """Norm of each task's error at the reference configuration (telemetry)."""
        c = self.configuration
        out = {
            f"ik/{s}_sole_error": float(np.linalg.norm(t.compute_error(c)))
            for s, t in self._feet.items()
        }
        out |= {
            f"ik/{s}_hand_error": float(np.linalg.norm(t.compute_error(c)))
            for s, t in self._hands.items()
        }
        out["ik/com_error_m"] = float(np.linalg.norm(self._com.compute_error(c)))
        return out
