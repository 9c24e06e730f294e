"""A carrying posture with shorter levers on the arms: hands lower and nearer, grippers down.

TALOS's elbows (17.9 N.m), forearm rolls (3 N.m) and wrists (6.6 N.m) hold the table's weight
on levers set by the posture: a joint's torque from a vertical force at the grasp is that force
times the joint axis' horizontal distance to the grasp. In the scene's ``carry`` keyframe the
forearms are near horizontal and the grippers point forward, so each hand's load acts 0.39 m
ahead of the elbow and a gripper's length ahead of the wrist; with 42 N per hand (8.6 kg of the
robot's share) the static torques are 1.36 x the elbows' limit, 1.45 x the forearm rolls' and
1.63 x the wrists' (``tau = g(q) + J_z^T F``, :func:`static_arm_torque_ratios`). This posture
lowers the hands and brings them nearer the body (the forearms inclined down) and pitches the
grippers down (78 degrees with the defaults), so that the grasp is below the wrist: the load
then acts near the wrist and elbow axes and more of it goes to the shoulders (44.6 and
22.3 N.m) and the torso; the largest ratio at 42 N is 0.69 (elbow; ``torso_2`` 0.73 -> 0.59).
The same torque and joint limits hold; the posture is solved once with mink (feet and CoM
kept, hands at the new targets, every joint ``joint_margin_rad`` inside its range).

The trade: with the grasp below the wrist, a frontal force at the hands (the interaction
force along the carrying direction, tens of newtons while walking) acts on the gripper's
length about the forearm roll and the wrist, which it did not in the keyframe (the gripper
along the force): 30 N per hand alone takes the forearm rolls to 1.5-1.7 x their limit
(keyframe: the elbows to 0.72 x). The static figures are a model (forces at the hand sites,
no moment; the welded grasp also carries one). Measured on the population's train episodes
(docs/mujoco.md, "The lowered carrying posture"): more successes and fewer falls with the
robot's share at 8.5-12.5 kg and with lighter ones, none above 12.5 kg, the wrists much
longer at their torque limit.
"""

from __future__ import annotations

import functools

import mink
import mujoco
import numpy as np

from cocarry.simulation.mujoco.errors import MujocoModelError
from cocarry.simulation.mujoco.humanoid_model import HumanoidModel
from cocarry.simulation.mujoco.mujoco_parameters import CarryPostureParameters

SIDES = (("left", 1.0), ("right", -1.0))
#: Iterations of the posture's IK (converged: the hands within 1 mm of their targets).
SOLVE_ITERATIONS = 300
SOLVE_STEP_S = 0.02
#: How far the solved posture may leave the targets (hands, feet, CoM) before it is refused [m].
SOLVE_TOLERANCE_M = 0.005


def gripper_rotation(sign: float, pitch_rad: float) -> np.ndarray:
    """World rotation of a gripper frame: fingers forward, then pitched down by ``pitch_rad``.

    The gripper's z axis (fingers to wrist) points backward in the ``carry`` keyframe; the
    right gripper frame is the left one turned half a turn about z (as in the URDF).
    """
    forward = np.array([[0.0, 0.0, -1.0], [0.0, sign, 0.0], [sign, 0.0, 0.0]])
    c, s = np.cos(pitch_rad), np.sin(pitch_rad)
    pitch = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return pitch @ forward


def solve_carry_posture(
    robot: HumanoidModel, carry_qpos: np.ndarray, parameters: CarryPostureParameters
) -> np.ndarray:
    """Robot qpos of the lowered carry: feet and CoM of ``carry_qpos``, hands at the targets.

    Args:
        robot: The robot alone (``HumanoidModel.load("talos")``).
        carry_qpos: Robot qpos of the scene's ``carry`` keyframe (the start of the solve).
        parameters: Where the hands go, relative to the feet's middle, and the grippers' pitch.

    Returns:
        The robot's qpos (floating base included), in the robot model's layout.

    Raises:
        MujocoModelError: The targets are not reached within ``SOLVE_TOLERANCE_M`` (e.g.
            grippers not pitched with the hands this low: the solve ends in a twisted
            posture, a hand 0.1 m off and the CoM moved by 5 cm).
    """
    return _solve_cached(robot.model, tuple(float(v) for v in carry_qpos), parameters).copy()


@functools.lru_cache(maxsize=8)
def _solve_cached(
    model: mujoco.MjModel, carry_qpos: tuple[float, ...], parameters: CarryPostureParameters
) -> np.ndarray:
    q0 = np.array(carry_qpos)
    configuration = mink.Configuration(model, q0)
    data = configuration.data
    feet: list[mink.Task] = []
    for side, _ in SIDES:
        task = mink.FrameTask(
            f"{side}_sole_link", "site", position_cost=100.0, orientation_cost=100.0
        )
        task.set_target(configuration.get_transform_frame_to_world(f"{side}_sole_link", "site"))
        feet.append(task)
    soles = [data.site(f"{side}_sole_link").xpos.copy() for side, _ in SIDES]
    feet_middle = 0.5 * (soles[0] + soles[1])
    com = mink.ComTask(cost=20.0)
    com.set_target(data.subtree_com[0].copy())
    hands: list[mink.Task] = []
    p = parameters
    for side, sign in SIDES:
        task = mink.FrameTask(f"{side}_hand", "site", position_cost=10.0, orientation_cost=1.0)
        target = np.array(
            [
                feet_middle[0] + p.hands_ahead_m,
                feet_middle[1] + sign * p.hands_separation_m / 2,
                p.hands_height_m,
            ]
        )
        rotation = mink.SO3.from_matrix(gripper_rotation(sign, p.grip_pitch_rad))
        task.set_target(mink.SE3.from_rotation_and_translation(rotation, target))
        hands.append(task)
    posture = mink.PostureTask(model, cost=0.1)
    posture.set_target(q0)
    tasks = [*feet, com, *hands, posture]
    # kept off the joints' limits: a wrist or the torso's pitch left at a limit has no range
    # left to level the table (the hands' level feedback, the IK's hand orientation)
    limits: list[mink.Limit] = [
        mink.ConfigurationLimit(model, min_distance_from_limits=p.joint_margin_rad)
    ]
    for _ in range(SOLVE_ITERATIONS):
        velocity = mink.solve_ik(
            configuration, tasks, SOLVE_STEP_S, "daqp", damping=1e-3, limits=limits
        )
        configuration.integrate_inplace(velocity, SOLVE_STEP_S)
    errors = {
        "feet": max(float(np.linalg.norm(task.compute_error(configuration)[:3])) for task in feet),
        "CoM": float(np.linalg.norm(com.compute_error(configuration))),
        "hands": max(
            float(np.linalg.norm(task.compute_error(configuration)[:3])) for task in hands
        ),
    }
    missed = {k: v for k, v in errors.items() if v > SOLVE_TOLERANCE_M}
    if missed:
        text = ", ".join(f"{k} {1000 * v:.0f} mm" for k, v in missed.items())
        raise MujocoModelError(f"the carry posture {parameters} is not reached: {text} off")
    return configuration.q.copy()


def static_arm_torque_ratios(
    robot: HumanoidModel,
    qpos: np.ndarray,
    force_per_hand_n: float,
    frontal_force_per_hand_n: float = 0.0,
) -> dict[str, float]:
    """Each arm and torso joint's static torque over its limit, a load at each hand.

    ``tau = g(q) + J_z^T F - J_x^T F_x`` for a downward force ``F`` (the table's weight on
    the grasp) and a force ``F_x`` along the world's x axis (the frontal interaction force:
    the table pulling the hands forward) on each ``{side}_hand`` site, the robot at rest.

    Args:
        robot: The robot alone.
        qpos: Its configuration.
        force_per_hand_n: Downward force at each hand [N].
        frontal_force_per_hand_n: Force along world x at each hand [N].

    Returns:
        ``{joint: tau / limit}`` for the arm and torso joints (signed).
    """
    model = robot.model
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_forward(model, data)
    tau = data.qfrc_bias.copy()
    for side, _ in SIDES:
        jacobian = np.zeros((3, model.nv))
        mujoco.mj_jacSite(model, data, jacobian, None, robot.site_id(f"{side}_hand"))
        tau += jacobian[2] * force_per_hand_n - jacobian[0] * frontal_force_per_hand_n
    out: dict[str, float] = {}
    for actuator in range(model.nu):
        joint = int(model.actuator_trnid[actuator, 0])
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, joint)
        if name.startswith(("arm_", "torso_")):
            limit = float(model.actuator_forcerange[actuator, 1])
            out[name] = float(tau[model.jnt_dofadr[joint]]) / limit
    return out
