"""The human partner's hands: a body gripping the table's end, moved by the partner's arms."""

from __future__ import annotations

import mujoco
import numpy as np

from cocarry.angles import wrap_angle
from cocarry.simulation.mujoco.humanoid_model import HumanoidModel
from cocarry.simulation.mujoco.mujoco_parameters import PartnerImpedanceParameters
from cocarry.simulation.mujoco.table_grasp import TABLE_BODY, weld_at_current_pose

E_Z = np.array([0.0, 0.0, 1.0])
HANDS_BODY = "partner_hands"
GRASP_EQUALITY = "partner_grasp"
#: The hands' joints (world slides, then yaw, pitch and roll hinges) and their actuators.
HAND_JOINTS = (
    "partner_x",
    "partner_y",
    "partner_z",
    "partner_yaw",
    "partner_pitch",
    "partner_roll",
)
HAND_ACTUATORS = (
    "partner_force_x",
    "partner_force_y",
    "partner_force_z",
    "partner_torque_yaw",
    "partner_torque_pitch",
    "partner_torque_roll",
)


def hand_limits(parameters: PartnerImpedanceParameters) -> np.ndarray:
    """The arms' wrench limits per hand actuator (x, y, z [N], yaw, pitch, roll [N.m])."""
    p = parameters
    return np.array(
        [
            p.force_limit_xy_n,
            p.force_limit_xy_n,
            p.force_limit_z_n,
            p.torque_limit_yaw_nm,
            p.torque_limit_pitch_nm,
            p.torque_limit_roll_nm,
        ]
    )


def hands_editor(parameters: PartnerImpedanceParameters):
    """An ``MjSpec`` edit giving the partner's arm actuators the limits and grip of ``parameters``.

    Every actuator is force-limited (``forcerange``). The pitch and roll actuators are position
    servos about the level pose (the grip's stiffness and damping, the damping integrated
    implicitly by MuJoCo); the others are affine actuators set by :class:`PartnerHands`.
    """
    p = parameters
    limits = hand_limits(p)
    grips = {
        "partner_torque_pitch": (p.grip_stiffness_pitch, p.grip_damping_pitch),
        "partner_torque_roll": (p.grip_stiffness_roll, p.grip_damping_roll),
    }

    def edit(spec: mujoco.MjSpec) -> None:
        for name, limit in zip(HAND_ACTUATORS, limits, strict=True):
            actuator = spec.actuator(name)
            if name in grips:
                stiffness, damping = grips[name]
                actuator.set_to_position(kp=stiffness, kv=damping)
            actuator.forcerange = [-float(limit), float(limit)]
            actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE

    return edit


class PartnerHands:
    """The partner's two hands, a body welded to the table's partner end, and the arms' wrench.

    The hands (``partner_hands``, 0.92 kg) have six joints to the world: slides along world x,
    y, z, then hinges about z (yaw), the turned y (pitch) and x (roll); the partner's arms are
    one motor actuator per joint, force-limited to a person's sustained wrench
    (``PartnerImpedanceParameters``). The grip is the weld ``partner_grasp`` between the hands
    and the table (a firm grasp; the compliance is the arms'). Nothing else acts: every
    component of the wrench the partner applies is an actuator force, logged.

    The arms' commands, set before each physics step by :meth:`apply`:

    * horizontal force, vertical force and yaw torque: either the impedance towards a target
      (:meth:`set_target`): ``f = K (p_target - p) + B (v_target - v) + s m g e_z``,
      ``tau_z = K_yaw (yaw_target - yaw) + B_yaw (r_target - r)``; or a wrench imposed by a
      human model (:meth:`apply_force`);
    * pitch and roll torques: the grip's own stiffness and damping about the level pose,
      ``tau = -K_grip angle - B_grip rate``, a person's wrists and the two hands' differential
      lift (see the parameters for the figures and sources): two position servos of MuJoCo
      (their damping integrated implicitly);
    * plus the weight of the hands themselves on the vertical actuator (the arms carry them).

    Each component is limited to the arm's (the motors' ``ctrlrange``, the servos'
    ``forcerange``).

    Args:
        humanoid: The loaded scene.
        parameters: Impedance gains, grip stiffness, weight share and wrench limits.
    """

    def __init__(self, humanoid: HumanoidModel, parameters: PartnerImpedanceParameters) -> None:
        model = humanoid.model
        self.parameters = parameters
        self._model = model
        self._table = humanoid.body_id(TABLE_BODY)
        self._hands = humanoid.body_id(HANDS_BODY)
        self._end = humanoid.site_id("table_partner_end")
        self._equality = humanoid.equality_id(GRASP_EQUALITY)
        self._joints = np.array([humanoid.joint_id(j) for j in HAND_JOINTS], dtype=int)
        self._qpos = np.array([model.jnt_qposadr[j] for j in self._joints], dtype=int)
        self._dof = np.array([model.jnt_dofadr[j] for j in self._joints], dtype=int)
        self.actuators = np.array([humanoid.actuator_id(a) for a in HAND_ACTUATORS], dtype=int)
        self._motors = self.actuators[:4]
        self._grips = self.actuators[4:]
        self._limits = hand_limits(parameters)
        self._weight_n = float(model.body_subtreemass[self._table]) * float(-model.opt.gravity[2])
        self.hands_weight_n = float(model.body_subtreemass[self._hands]) * float(
            -model.opt.gravity[2]
        )
        self._stiffness = np.array(parameters.stiffness_xyz)
        self._damping = np.array(parameters.damping_xyz)
        self._position_target_world = np.zeros(3)
        self._velocity_target_world = np.zeros(3)
        self._yaw_target = 0.0
        self._yaw_rate_target = 0.0
        self._direct: tuple[np.ndarray, float] | None = None
        self._ctrl = np.zeros(4)
        self._impedance_on = True
        self._set_impedance_gains(True)
        #: The arms' last applied wrench (actuator forces): x, y, z [N] (z net of the hands'
        #: weight), yaw, pitch, roll [N.m] about the hinge axes.
        self.last_wrench_joint = np.zeros(6)
        self._data: mujoco.MjData | None = None
        self.saturated = False

    # --- state of the table end -----------------------------------------------------------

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

    # --- grip -------------------------------------------------------------------------------

    def grip(self, data: mujoco.MjData) -> None:
        """Put the hands on the table's partner end, at rest, and activate the grip's weld."""
        position, yaw = self.end_pose(data)
        rotation = data.site_xmat[self._end].reshape(3, 3)
        # intrinsic z-y-x angles of the table end (level: pitch = roll = 0)
        pitch = float(np.arcsin(-np.clip(rotation[2, 0], -1.0, 1.0)))
        roll = float(np.arctan2(rotation[2, 1], rotation[2, 2]))
        data.qpos[self._qpos] = [*position, yaw, pitch, roll]
        data.qvel[self._dof] = 0.0
        mujoco.mj_kinematics(self._model, data)
        weld_at_current_pose(self._model, data, self._equality, self._hands, self._table)

    def is_gripping(self, data: mujoco.MjData) -> bool:
        return bool(data.eq_active[self._equality])

    # --- commands ---------------------------------------------------------------------------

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

    def apply_force(self, force_world: np.ndarray, torque_z_nm: float = 0.0) -> None:
        """Force mode: the partner's arms push the table end with this until the next target.

        Args:
            force_world: Force [N] on the table at its partner end, world frame.
            torque_z_nm: Torque [N.m] about the vertical (the yaw hinge).
        """
        self._direct = (np.array(force_world, dtype=float), float(torque_z_nm))

    def _set_impedance_gains(self, on: bool) -> None:
        # the arms' stiffness and damping as the actuators' bias (-K q - B qdot): MuJoCo then
        # integrates the damping implicitly (explicit, it made the stiff grip ring at 23 Hz)
        p = self.parameters
        stiffness = [*self._stiffness, p.stiffness_yaw] if on else [0.0] * 4
        damping = [*self._damping, p.damping_yaw] if on else [0.0] * 4
        bias = self._model.actuator_biasprm
        bias[self._motors, 1] = -np.asarray(stiffness)
        bias[self._motors, 2] = -np.asarray(damping)
        self._impedance_on = on

    def apply(self, data: mujoco.MjData) -> None:
        """Set the arms' actuators for the next physics step (limited by their ``forcerange``).

        Force mode: the imposed wrench. Impedance mode: the actuators' input is
        ``K q_target + B v_target + feedforward``, their bias ``-K q - B qdot`` (the hands'
        own joints: the arms act on the hands, which hold the table end through the grip).
        The pitch and roll servos hold the level pose (their target stays 0); the vertical
        actuator also carries the hands' weight.
        """
        ctrl = self._ctrl
        if self._direct is not None:
            if self._impedance_on:
                self._set_impedance_gains(False)
            ctrl[:3] = self._direct[0]
            ctrl[3] = self._direct[1]
        else:
            if not self._impedance_on:
                self._set_impedance_gains(True)
            p = self.parameters
            yaw = float(data.qpos[self._qpos[3]])
            # the yaw hinge is unbounded: the target taken within half a turn of it
            yaw_target = yaw + wrap_angle(float(self._yaw_target - yaw))
            ctrl[:3] = (
                self._stiffness * self._position_target_world
                + self._damping * self._velocity_target_world
                + p.weight_share * self._weight_n * E_Z
            )
            ctrl[3] = p.stiffness_yaw * yaw_target + p.damping_yaw * self._yaw_rate_target
        ctrl[2] += self.hands_weight_n
        data.ctrl[self._motors] = ctrl

    # --- what the partner applies, for the logs -------------------------------------------------

    @property
    def last_force_world(self) -> np.ndarray:
        """Force [N] the arms apply through the hands on the table, world (hands' weight out)."""
        return self.last_wrench_joint[:3].copy()

    def torque_world(self, data: mujoco.MjData) -> np.ndarray:
        """Torque [N.m] of the arms' last hinge torques, world frame (``J^T tau = g``)."""
        axes = data.xaxis[self._joints[3:]].T  # columns: yaw, pitch, roll axes, world
        return np.linalg.solve(axes.T, self.last_wrench_joint[3:])

    @property
    def last_torque_world(self) -> np.ndarray:
        """World torque [N.m] of the arms' last hinge torques (see :meth:`torque_world`)."""
        return np.zeros(3) if self._data is None else self.torque_world(self._data)

    def record(self, data: mujoco.MjData) -> None:
        """Read the arms' applied wrench (their actuators' forces), once per control tick."""
        self._data = data
        applied = data.actuator_force[self.actuators]
        self.saturated = bool(np.any(np.abs(applied) >= self._limits - 1e-9))
        self.last_wrench_joint = applied.copy()
        self.last_wrench_joint[2] -= self.hands_weight_n
