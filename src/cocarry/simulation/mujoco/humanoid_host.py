"""The MuJoCo humanoid loop: physics at 1 kHz, sensing and whole-body IK at 200 Hz."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable

import mujoco
import numpy as np

from cocarry.errors import SolverFailure
from cocarry.simulation.mujoco.carry_posture import solve_carry_posture
from cocarry.simulation.mujoco.errors import MujocoModelError
from cocarry.simulation.mujoco.hands_level_feedback import (
    HandsLevelFeedback,
    tilt_in_heading_frame,
)
from cocarry.simulation.mujoco.humanoid_model import HumanoidModel, warning_counts
from cocarry.simulation.mujoco.mujoco_parameters import HumanoidHostParameters, TableParameters
from cocarry.simulation.mujoco.partner_hands import PartnerHands, hands_editor
from cocarry.simulation.mujoco.sole_wrench import SoleWrench, SoleWrenchEstimator, add_sole_sensors
from cocarry.simulation.mujoco.table_grasp import TableGrasp
from cocarry.simulation.mujoco.table_support import TableSupport
from cocarry.simulation.mujoco.whole_body_ik import WholeBodyIk, WholeBodyTargets
from cocarry.simulation.mujoco.wrist_wrench import HandsWrench, WristWrenchEstimator

logger = logging.getLogger(__name__)

TIMED_COMPONENTS = ("sensing", "ik", "partner", "physics")
WARNING_PERIOD_S = 1.0
#: MuJoCo's warning counters are read every this many ticks (they accumulate; reading them
#: is a Python loop over the warning kinds, 3 % of the tick when done every tick, measured).
WARNING_CHECK_TICKS = 20


def table_editor(table: TableParameters):
    """An ``MjSpec`` edit giving the scene's table the size and mass of ``table``."""

    def edit(spec: mujoco.MjSpec) -> None:
        top = spec.geom("table_top")
        top.size = [table.length_m / 2, table.width_m / 2, table.thickness_m / 2]
        top.mass = table.mass_kg
        spec.site("table_robot_end").pos = [-table.length_m / 2, 0.0, 0.0]
        spec.site("table_partner_end").pos = [table.length_m / 2, 0.0, 0.0]

    return edit


def stiffen_servos(spec: mujoco.MjSpec, scale: float) -> None:
    """Multiply kp and kv of the legs' and torso's position servos by ``scale``."""
    if scale == 1.0:
        return
    for actuator in spec.actuators:
        if actuator.name.startswith(("leg_", "torso_")):
            # position actuator: force = kp * ctrl - kp * q - kv * qdot
            actuator.gainprm[0] *= scale
            actuator.biasprm[1] *= scale
            actuator.biasprm[2] *= scale


#: Geoms of the feet-floor contacts (the table top keeps the floor's setting too).
FOOT_CONTACT_GEOMS = ("left_foot", "right_foot", "floor")


def stiffen_foot_contacts(spec: mujoco.MjSpec, time_constant_s: float) -> None:
    """Give the feet and the floor a critically damped contact of ``time_constant_s``."""
    for name in FOOT_CONTACT_GEOMS:
        spec.geom(name).solref = [time_constant_s, 1.0]


def add_sole_torsional_friction(spec: mujoco.MjSpec, torsional_m: float | None) -> None:
    """Give the soles' contacts torsional friction ``torsional_m`` [m] (condim 4); None: none.

    A box foot touches the floor at its corners; turning in single support it rolls onto an
    edge, where the corners give no lever against a yaw torque, and the stance foot spun:
    in walk_turn (seed 4) the real feet turned up to 0.2 rad per step away from the IK's
    and drifted 0.4 m from them, the hands were left 0.4 m from X and the table was dropped
    (measured). A real sole is a rubber patch in contact over its area: for a disc under
    uniform pressure the torsional friction is ``(2/3) mu a`` times the normal force, with
    ``a`` the radius of a disc of the sole's area (TALOS: 0.21 m x 0.13 m, a = 0.093 m,
    mu = 1 for rubber on a floor: 0.06 m).
    """
    if torsional_m is None:
        return
    for name in FOOT_CONTACT_GEOMS:
        if name == "floor":
            continue
        geom = spec.geom(name)
        geom.condim = 4
        friction = list(geom.friction)
        geom.friction = [friction[0], torsional_m, friction[2]]


def transform(position_world: np.ndarray, yaw_rad: float) -> np.ndarray:
    """4x4 homogeneous transform of a level frame at ``position_world`` turned by ``yaw_rad``."""
    c, s = np.cos(yaw_rad), np.sin(yaw_rad)
    out = np.eye(4)
    out[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    out[:3, 3] = position_world
    return out


class HumanoidHost:
    """TALOS carrying the table with the partner's hands, in MuJoCo.

    Each :meth:`step` is one control tick: solve the whole-body IK towards the current
    targets, set the position actuators, run ``substeps`` physics steps with the partner's
    wrench applied before each, then read the wrist sensors (:attr:`last_wrench`, the F of
    the admittance law for the next tick). The targets are X, the hands' middle, as
    ``(x, y, z, yaw)`` (the admittance controller's output), the CoM and the two soles (the
    pattern generator's).

    Args:
        parameters: Rates, table, partner, IK.
        rng: Source of the sensor noise (only used if ``wrench_noise_std_n > 0``).
        keyframe: Scene keyframe to start from (``"carry"``: arms forward, table held); with
            ``parameters.carry_posture.enabled`` (the default) the lowered carrying posture
            solved from it is the start and the posture task's reference instead.
        hands_middle_start_world: ``(x, y, yaw)`` [m, m, rad] where X starts: the whole robot
            is moved on the floor so that its hands' middle is there (the starting posture's
            X if omitted).
        scene_edit: Optional further ``MjSpec`` edit of the scene (walls, visuals).
    """

    def __init__(
        self,
        parameters: HumanoidHostParameters | None = None,
        rng: np.random.Generator | None = None,
        keyframe: str = "carry",
        hands_middle_start_world: tuple[float, float, float] | None = None,
        scene_edit: Callable[[mujoco.MjSpec], None] | None = None,
    ) -> None:
        self.parameters = parameters or HumanoidHostParameters()
        p = self.parameters
        self._rng = rng if rng is not None else np.random.default_rng(0)
        self._start = hands_middle_start_world
        edit_table = table_editor(p.table)
        edit_hands = hands_editor(p.partner)

        def edit(spec: mujoco.MjSpec) -> None:
            edit_table(spec)
            edit_hands(spec)
            stiffen_servos(spec, p.leg_servo_stiffness_scale)
            stiffen_foot_contacts(spec, p.foot_contact_time_constant_s)
            add_sole_torsional_friction(spec, p.sole_torsional_friction_m)
            add_sole_sensors(spec)
            if scene_edit is not None:
                scene_edit(spec)

        self.scene = HumanoidModel.load("scene", edit=edit)
        self.scene.model.opt.timestep = p.physics_timestep_s
        self.scene.model.opt.impratio = p.friction_impratio
        self.scene.model.opt.cone = (
            mujoco.mjtCone.mjCONE_ELLIPTIC
            if p.friction_cone == "elliptic"
            else mujoco.mjtCone.mjCONE_PYRAMIDAL
        )
        self.robot = HumanoidModel.load("talos")
        self.model = self.scene.model
        self.data = mujoco.MjData(self.model)
        self._keyframe = keyframe
        self._robot_qpos, self._scene_qpos = self.robot.qpos_map_to(self.scene)
        self.wrench_estimator = WristWrenchEstimator(self.scene)
        self.sole_estimator = SoleWrenchEstimator(self.scene)
        self.grasp = TableGrasp(self.scene)
        self.partner = PartnerHands(self.scene, p.partner)
        self.support = TableSupport(self.scene, p.support_removal_s)
        # the robot's actuators come first in the scene (talos.xml is included first)
        robot_actuators = [self.scene.actuator_id(j) for j in self.robot.actuated_joints]
        if robot_actuators != list(range(self.robot.model.nu)):
            raise MujocoModelError("the scene's first actuators must be the robot's, in order")
        self._robot_ctrl = slice(0, self.robot.model.nu)
        self.level = (
            HandsLevelFeedback(p.hands_level_gain_per_s, p.hands_level_max_rad, p.control_period_s)
            if p.hands_level_gain_per_s is not None
            else None
        )
        self._hand_sites = {s: self.scene.site_id(f"{s}_hand") for s in ("left", "right")}
        key_qpos = self.model.key_qpos[self.scene.keyframe_id(keyframe)]
        posture = np.zeros(self.robot.model.nq)
        posture[self._robot_qpos] = key_qpos[self._scene_qpos]
        #: The robot's starting posture (robot qpos) when it is not the keyframe's: the
        #: lowered carry (``CarryPostureParameters``); None: the keyframe's.
        self.carry_qpos: np.ndarray | None = None
        if p.carry_posture.enabled:
            posture = solve_carry_posture(self.robot, posture, p.carry_posture)
            self.carry_qpos = posture
        self.ik = WholeBodyIk(self.robot, p.ik, posture)
        self._pelvis = self.scene.body_id("base_link")
        self._sole_sites = {s: self.scene.site_id(f"{s}_sole_link") for s in ("left", "right")}
        self.timings_s = dict.fromkeys(TIMED_COMPONENTS, 0.0)
        self.ticks = 0
        self.last_wrench: HandsWrench | None = None
        self.last_sole_wrenches: dict[str, SoleWrench] = {}
        self._tool_velocity: dict[str, np.ndarray] = {}
        self._ctrl_previous = np.zeros(self.robot.model.nu)
        self._sensordata_sum = np.zeros(self.model.nsensordata)
        self._last_warning_time = -np.inf
        self._warnings_seen: dict[str, int] = {}
        self.reset()

    # --- set-up --------------------------------------------------------------------------

    def reset(self) -> None:
        """Back to the starting posture, the table grasped at the hands, its far end on its stand.

        The partner's hands grip the table's partner end (they carry only their own weight
        until a partner model or :meth:`PartnerHands.set_target` commands them).
        """
        model, data = self.model, self.data
        mujoco.mj_resetDataKeyframe(model, data, self.scene.keyframe_id(self._keyframe))
        if self.carry_qpos is not None:
            # the lowered carry: the joints there and the position servos holding them
            data.qpos[self._scene_qpos] = self.carry_qpos[self._robot_qpos]
            data.ctrl[self._robot_ctrl] = self.robot.actuated_positions(self.carry_qpos)
        mujoco.mj_forward(model, data)
        if self._start is not None:
            self._move_robot_on_floor(self._start)
        self.grasp.place_table_at_hands(data)
        self.grasp.attach(data)
        self.support.place(data)
        self.partner.grip(data)
        mujoco.mj_forward(model, data)
        self.partner.hold_current(data)
        self.ik.reset(self.robot_qpos())
        self.targets = self.ik.current_targets()
        x_world = self.wrench_estimator.hands_middle_world(data)
        _, yaw = self.partner.end_pose(data)
        self.hands_middle_target = np.array([*x_world, yaw])
        inverse_x = np.linalg.inv(transform(x_world, yaw))
        self._transform_hand_x = {
            "left": inverse_x @ self.targets.transform_left_hand_world,
            "right": inverse_x @ self.targets.transform_right_hand_world,
        }
        self.timings_s = dict.fromkeys(TIMED_COMPONENTS, 0.0)
        self.ticks = 0
        self._ctrl_previous = data.ctrl[self._robot_ctrl].copy()
        self._tool_velocity = self._tool_velocities()
        self.last_wrench = self.wrench_estimator.estimate(data)
        self.last_sole_wrenches = self.sole_estimator.estimate(data)
        self._warnings_seen = {}
        if self.level is not None:
            self.level.reset()

    def _move_robot_on_floor(self, hands_middle_world: tuple[float, float, float]) -> None:
        # a rigid motion of the floating base about z: X goes to (x, y), turned by yaw
        x, y, yaw = (float(v) for v in hands_middle_world)
        data = self.data
        x_now = self.wrench_estimator.hands_middle_world(data)
        root = self.scene.free_joint_qpos("root_joint")
        base = data.qpos[root].copy()
        c, s = np.cos(yaw), np.sin(yaw)
        dx, dy = base[0] - x_now[0], base[1] - x_now[1]
        base[0], base[1] = x + c * dx - s * dy, y + s * dx + c * dy
        turned = np.zeros(4)
        mujoco.mju_mulQuat(turned, np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)]), base[3:])
        base[3:] = turned
        data.qpos[root] = base
        mujoco.mj_forward(self.model, data)

    def sole_pose_planar(self, side: str) -> tuple[float, float, float]:
        """Measured (x [m], y [m], yaw [rad]) of the ``{side}_sole_link`` site, world frame."""
        site = self._sole_sites[side]
        rotation = self.data.site_xmat[site].reshape(3, 3)
        position = self.data.site_xpos[site]
        return (
            float(position[0]),
            float(position[1]),
            float(np.arctan2(rotation[1, 0], rotation[0, 0])),
        )

    def robot_qpos(self) -> np.ndarray:
        """The simulated robot's qpos, in the robot model's layout."""
        out = np.zeros(self.robot.model.nq)
        out[self._robot_qpos] = self.data.qpos[self._scene_qpos]
        return out

    # --- targets -------------------------------------------------------------------------

    def set_hands_middle_target(
        self, pose_x_world: np.ndarray, offset_world: np.ndarray | None = None
    ) -> None:
        """X target ``(x, y, z, yaw)`` [m, m, m, rad]: the admittance controller's output.

        Args:
            pose_x_world: X.
            offset_world: Optional 4x4 world transform applied to X's frame before the hands
                targets are taken from it (the IK's frame moved under the hands, blended
                out: ``ReanchorBlend``); :attr:`hands_middle_target` stays X.
        """
        pose = np.asarray(pose_x_world, dtype=float)
        self.hands_middle_target = pose.copy()
        frame = transform(pose[:3], float(pose[3]))
        if self.level is not None:
            # the hands' frame turned against the tilt they measure (HandsLevelFeedback)
            frame[:3, :3] = frame[:3, :3] @ self.level.rotation()
        if offset_world is not None:
            frame = np.asarray(offset_world, dtype=float) @ frame
        self.targets = WholeBodyTargets(
            transform_left_hand_world=frame @ self._transform_hand_x["left"],
            transform_right_hand_world=frame @ self._transform_hand_x["right"],
            com_world=self.targets.com_world,
            transform_left_sole_world=self.targets.transform_left_sole_world,
            transform_right_sole_world=self.targets.transform_right_sole_world,
        )

    def set_com_target(self, com_world: np.ndarray) -> None:
        """CoM target [m], world frame (the walking pattern generator's)."""
        self.targets = WholeBodyTargets(
            self.targets.transform_left_hand_world,
            self.targets.transform_right_hand_world,
            np.asarray(com_world, dtype=float).copy(),
            self.targets.transform_left_sole_world,
            self.targets.transform_right_sole_world,
        )

    def set_sole_targets(
        self, transform_left_sole_world: np.ndarray, transform_right_sole_world: np.ndarray
    ) -> None:
        """4x4 sole poses, world frame (the walking pattern generator's footsteps)."""
        self.targets = WholeBodyTargets(
            self.targets.transform_left_hand_world,
            self.targets.transform_right_hand_world,
            self.targets.com_world,
            np.asarray(transform_left_sole_world, dtype=float).copy(),
            np.asarray(transform_right_sole_world, dtype=float).copy(),
        )

    # --- loop ----------------------------------------------------------------------------

    @property
    def time_s(self) -> float:
        return float(self.data.time)

    def sense(self, sensordata: np.ndarray | None = None) -> HandsWrench:
        """The F of the admittance law: the hands' wrench on the table, at X, world frame.

        Args:
            sensordata: The wrist readings to use (the tick's average); the current ones if
                omitted.
        """
        p = self.parameters
        acceleration = None
        if p.compensate_tool_inertia:
            # the tick's mean acceleration of each tool, consistent with averaged readings
            velocity = self._tool_velocities()
            acceleration = {
                side: (velocity[side] - self._tool_velocity[side]) / p.control_period_s
                for side in velocity
            }
            self._tool_velocity = velocity
        wrench = self.wrench_estimator.estimate(self.data, sensordata, acceleration)
        std = self.parameters.wrench_noise_std_n
        if std > 0.0:
            noisy = wrench.force_world + self._rng.normal(0.0, std, 3)
            wrench = HandsWrench(noisy, wrench.torque_world, wrench.position_x_world)
        return wrench

    def _tool_velocities(self) -> dict[str, np.ndarray]:
        return {
            side: self.wrench_estimator.tool_velocity_world(self.data, side)
            for side in ("left", "right")
        }

    def step(self) -> dict[str, float]:
        """One control tick; returns its telemetry under stable names."""
        p = self.parameters
        data = self.data
        t0 = time.perf_counter()
        previous = self._ctrl_previous
        target = previous
        try:
            target = self.ik.solve(self.targets, p.control_period_s)
        except SolverFailure:
            # safe behaviour: keep the previous joint targets
            self._warn("ik", "whole-body IK failed; joint targets held")
        t1 = time.perf_counter()
        n = p.substeps
        average = p.average_wrist_sensing
        sums = self._sensordata_sum
        sums[:] = 0.0
        ctrl = data.ctrl
        robot = self._robot_ctrl
        self.support.step(data, self.time_s)
        # the partner's arms: their input is constant over the tick (a human model's wrench,
        # or the impedance's targets; its stiffness and damping act at every physics step
        # through the actuators' bias)
        self.partner.apply(data)
        t_partner = time.perf_counter()
        # joint targets ramped over the tick, as a joint controller faster than the IK does:
        # a step every tick excites the arms at 200 Hz, and the wrist sensors sampled once per
        # tick alias that into a force proportional to the hands' velocity (measured:
        # 280 N.s/m, more than B)
        ramp = (target - previous) / n if p.interpolate_joint_targets else None
        if ramp is None:
            ctrl[robot] = target
        else:
            ctrl[robot] = previous
        for _ in range(n):
            if ramp is not None:
                ctrl[robot] += ramp
            mujoco.mj_step(self.model, data)
            if average:
                sums += data.sensordata
        partner_s = t_partner - t1
        self._ctrl_previous = np.array(target, dtype=float)
        self.partner.record(data)
        t2 = time.perf_counter()
        # the wrist readings averaged over the tick (anti-aliasing before the 200 Hz sampling)
        readings = sums / n if average else None
        self.last_wrench = self.sense(readings)
        self.last_sole_wrenches = self.sole_estimator.estimate(data, readings)
        if self.level is not None:
            self.level.step(*self.hands_tilt())
        t3 = time.perf_counter()
        self.timings_s["ik"] += t1 - t0
        self.timings_s["partner"] += partner_s
        self.timings_s["physics"] += t2 - t1 - partner_s
        self.timings_s["sensing"] += t3 - t2
        self.ticks += 1
        if self.ticks % WARNING_CHECK_TICKS == 0:
            self._check_warnings()
        return self.telemetry()

    def hands_tilt(self) -> tuple[float, float]:
        """Measured (roll, pitch) [rad] of the hands' frame X, in its heading frame.

        From the hand sites' orientations (the robot's forward kinematics of its measured
        joints and base), each mapped back to X's frame by its grasp offset.
        """
        data = self.data
        z_axis = np.zeros(3)
        for side, site in self._hand_sites.items():
            rotation = data.site_xmat[site].reshape(3, 3)
            # X's rotation implied by this hand: R_hand (R_hand in X)^-1
            z_axis += rotation @ self._transform_hand_x[side][:3, :3].T[:, 2]
        yaw = float(self.hands_middle_target[3])
        return tilt_in_heading_frame(z_axis / np.linalg.norm(z_axis), yaw)

    def run(self, duration_s: float) -> list[dict[str, float]]:
        """Run control ticks for ``duration_s`` [s]; returns the telemetry of each tick."""
        ticks = round(duration_s / self.parameters.control_period_s)
        return [self.step() for _ in range(ticks)]

    def telemetry(self) -> dict[str, float]:
        """The signals of the last tick, under stable names."""
        data = self.data
        wrench = self.last_wrench
        out = {
            "time_s": self.time_s,
            "pelvis_height_m": float(data.xpos[self._pelvis][2]),
            "table_height_m": float(data.xpos[self.scene.body_id("table")][2]),
        }
        x_world = self.wrench_estimator.hands_middle_world(data)
        for i, axis in enumerate("xyz"):
            out[f"x_{axis}_m"] = float(x_world[i])
            out[f"x_target_{axis}_m"] = float(self.hands_middle_target[i])
        if wrench is not None:
            fx, fy, fz, tz = wrench.planar()
            out |= {"f_x_n": fx, "f_y_n": fy, "f_z_n": fz, "tau_z_nm": tz}
        force = self.partner.last_force_world
        out |= {f"partner_f_{a}_n": float(force[i]) for i, a in enumerate("xyz")}
        torque = self.partner.last_wrench_joint[3:]
        out |= {
            f"partner_tau_{a}_nm": float(torque[i]) for i, a in enumerate(("yaw", "pitch", "roll"))
        }
        return out

    def real_time_factor(self) -> float:
        """Simulated time over the wall time spent in the timed components so far."""
        spent = sum(self.timings_s.values())
        return self.ticks * self.parameters.control_period_s / spent if spent > 0 else float("inf")

    def _check_warnings(self) -> None:
        counts = warning_counts(self.data)
        new = {k: v for k, v in counts.items() if v > self._warnings_seen.get(k, 0)}
        if new:
            self._warnings_seen = counts
            self._warn("mujoco", f"MuJoCo warnings: {new}")

    def _warn(self, what: str, message: str) -> None:
        # rate-limited: at most one warning per WARNING_PERIOD_S of simulated time
        if self.time_s - self._last_warning_time >= WARNING_PERIOD_S:
            self._last_warning_time = self.time_s
            logger.warning("t=%.3f s %s: %s", self.time_s, what, message)
