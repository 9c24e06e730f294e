"""The lowered carrying posture: feet and CoM kept, hands at the targets, shorter arm levers."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from cocarry.simulation.mujoco import (
    HumanoidHost,
    HumanoidHostParameters,
    HumanoidModel,
    MujocoModelError,
)
from cocarry.simulation.mujoco.carry_posture import (
    SIDES,
    solve_carry_posture,
    static_arm_torque_ratios,
)
from cocarry.simulation.mujoco.mujoco_parameters import CarryPostureParameters

#: Downward force per hand of the static check [N]: 8.6 kg of the robot's share of the table.
FORCE_PER_HAND_N = 42.0


@pytest.fixture(scope="module")
def postures() -> tuple[HumanoidModel, np.ndarray, np.ndarray, CarryPostureParameters]:
    scene = HumanoidModel.load("scene")
    robot = HumanoidModel.load("talos")
    robot_qpos, scene_qpos = robot.qpos_map_to(scene)
    carry = np.zeros(robot.model.nq)
    carry[robot_qpos] = scene.model.key_qpos[scene.keyframe_id("carry")][scene_qpos]
    parameters = CarryPostureParameters(enabled=True)
    return robot, carry, solve_carry_posture(robot, carry, parameters), parameters


def _kinematics(robot: HumanoidModel, qpos: np.ndarray) -> mujoco.MjData:
    data = mujoco.MjData(robot.model)
    data.qpos[:] = qpos
    mujoco.mj_forward(robot.model, data)
    return data


def test_feet_and_com_stay_and_hands_reach_the_targets(postures) -> None:
    robot, carry, lowered, p = postures
    before, after = _kinematics(robot, carry), _kinematics(robot, lowered)
    for side, _ in SIDES:
        site = f"{side}_sole_link"
        np.testing.assert_allclose(after.site(site).xpos, before.site(site).xpos, atol=1e-3)
        np.testing.assert_allclose(after.site(site).xmat, before.site(site).xmat, atol=1e-3)
    np.testing.assert_allclose(after.subtree_com[0], before.subtree_com[0], atol=2e-3)
    soles = [before.site(f"{side}_sole_link").xpos for side, _ in SIDES]
    middle = 0.5 * (soles[0] + soles[1])
    for side, sign in SIDES:
        target = [
            middle[0] + p.hands_ahead_m,
            middle[1] + sign * p.hands_separation_m / 2,
            p.hands_height_m,
        ]
        np.testing.assert_allclose(after.site(f"{side}_hand").xpos, target, atol=3e-3)


def test_joints_inside_their_limits_with_the_margin(postures) -> None:
    robot, _, lowered, p = postures
    model = robot.model
    for joint in range(model.njnt):
        if not model.jnt_limited[joint] or model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_HINGE:
            continue
        low, high = model.jnt_range[joint]
        q = lowered[model.jnt_qposadr[joint]]
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, joint)
        # the keyframe's own shoulders start on a limit; the solve moves everything inside
        assert low + p.joint_margin_rad - 1e-3 <= q <= high - p.joint_margin_rad + 1e-3, name


def test_static_arm_torques_below_the_limits_where_the_keyframe_is_above(postures) -> None:
    robot, carry, lowered, _ = postures
    keyframe = static_arm_torque_ratios(robot, carry, FORCE_PER_HAND_N)
    posture = static_arm_torque_ratios(robot, lowered, FORCE_PER_HAND_N)
    assert max(abs(v) for v in keyframe.values()) > 1.0
    assert max(abs(v) for v in posture.values()) < 0.9
    assert any(name.startswith("torso_") for name in posture)


def test_a_frontal_force_loads_the_forearm_rolls_more_in_the_posture(postures) -> None:
    # the trade of the pitched-down grippers (carry_posture.py): documented, pinned here
    robot, carry, lowered, _ = postures
    keyframe = static_arm_torque_ratios(robot, carry, 0.0, 30.0)
    posture = static_arm_torque_ratios(robot, lowered, 0.0, 30.0)
    assert max(abs(v) for v in keyframe.values()) < 1.0
    assert abs(posture["arm_left_5_joint"]) > 1.0
    assert abs(posture["arm_right_5_joint"]) > 1.0


def test_a_posture_out_of_reach_is_refused(postures) -> None:
    # the hands this low and near with the grippers forward: the solve ends twisted
    robot, carry, _, _ = postures
    with pytest.raises(MujocoModelError, match="not reached"):
        solve_carry_posture(robot, carry, CarryPostureParameters(enabled=True, grip_pitch_rad=0.0))


def test_host_starts_in_the_posture_with_the_table_level_at_the_hands() -> None:
    parameters = HumanoidHostParameters(carry_posture=CarryPostureParameters(enabled=True))
    host = HumanoidHost(parameters)
    assert host.carry_qpos is not None
    table = host.scene.body_id("table")
    x_world = host.wrench_estimator.hands_middle_world(host.data)
    assert x_world[2] == pytest.approx(parameters.carry_posture.hands_height_m, abs=3e-3)
    assert host.hands_middle_target[2] == pytest.approx(x_world[2])
    assert host.data.xmat[table][8] == pytest.approx(1.0, abs=1e-9)  # level
    assert host.partner.is_gripping(host.data)
    log = host.run(1.0)
    assert host.grasp.is_attached(host.data)
    assert np.ptp([row["pelvis_height_m"] for row in log]) < 0.02
    tilt = np.arccos(min(1.0, float(host.data.xmat[table][8])))
    assert tilt < np.radians(1.0)
