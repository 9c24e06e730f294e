"""Write ``models/scene.xml``: floor, light, TALOS, the table, its stand and the partner's hands.

Called by ``convert.py``. The ``carry`` keyframe (arms forward, hands at the table's robot end)
is solved here with mink, from the SRDF half-sitting posture, so that the committed scene
starts in a consistent state: feet flat, CoM above the feet centre, table between the hands.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import mink
import mujoco
import numpy as np

# Default table of the scenario (see docs/mujoco.md): a rigid top carried at its two ends.
TABLE_LENGTH_M = 1.4
TABLE_WIDTH_M = 0.7
TABLE_THICKNESS_M = 0.03
TABLE_MASS_KG = 10.0
# Carrying posture: hands' middle X in front of the pelvis, hands this far apart.
HANDS_MIDDLE_WORLD_M = (0.42, 0.0, 0.88)
HANDS_SEPARATION_M = 0.40
# The stand the table's partner end rests on at start-up (removed once the partner holds it):
# a box under the end, half-sizes [m]; its top is the table's bottom face.
SUPPORT_HALF_M = (0.025, 0.30, 0.40)
# One hand of a 75 kg adult: 0.61 % of the body mass (de Leva 1996, after Zatsiorsky).
PARTNER_HAND_MASS_KG = 0.46
# The two hands' inertia [kg m^2] about their middle (roll, pitch, yaw): the hands 0.4 m
# apart (roll, yaw), each a 0.18 m segment turning about its wrist (pitch, m l^2 / 3).
PARTNER_HANDS_INERTIA = (0.037, 0.01, 0.037)

SCENE_TEMPLATE = """<mujoco model="cocarry_scene">
  <include file="talos/talos.xml"/>
  <option timestep="0.001" integrator="implicitfast"/>
  <statistic center="1.0 0 0.8" extent="3.0"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global offwidth="1280" offheight="720" azimuth="135" elevation="-20"/>
  </visual>
  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0"
      width="512" height="512"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
      width="512" height="512" mark="edge" markrgb="0.8 0.8 0.8"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true" reflectance="0.1"/>
    <material name="wood" rgba="0.62 0.45 0.28 1"/>
    <material name="skin" rgba="0.85 0.65 0.5 1"/>
    <material name="stand" rgba="0.35 0.35 0.38 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="2"/>
    <camera name="overview" pos="1.1 -3.2 2.2" xyaxes="1 0 0 0 0.55 0.83"/>
    <body name="table" pos="{table_pos}">
      <freejoint name="table_joint"/>
      <geom name="table_top" type="box" size="{half_size}" mass="{mass}" material="wood"
        contype="2" conaffinity="1"/>
      <site name="table_centre" size="0.01" group="4"/>
      <site name="table_robot_end" pos="{robot_end}" size="0.01" group="4"/>
      <site name="table_partner_end" pos="{partner_end}" size="0.01" group="4"/>
    </body>
    <body name="table_support" mocap="true" pos="{support_pos}">
      <geom name="table_support_top" type="box" size="{support_half}" pos="0 0 -{support_half_z}"
        material="stand" contype="1" conaffinity="2"/>
    </body>
    <body name="partner_hands" pos="0 0 0">
      <joint name="partner_x" type="slide" axis="1 0 0"/>
      <joint name="partner_y" type="slide" axis="0 1 0"/>
      <joint name="partner_z" type="slide" axis="0 0 1"/>
      <joint name="partner_yaw" type="hinge" axis="0 0 1"/>
      <joint name="partner_pitch" type="hinge" axis="0 1 0"/>
      <joint name="partner_roll" type="hinge" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="{hands_mass}" diaginertia="{hands_inertia}"/>
      <geom name="partner_hand_left" type="sphere" size="0.045" pos="0 -0.2 0" material="skin"
        density="0" contype="0" conaffinity="0" group="1"/>
      <geom name="partner_hand_right" type="sphere" size="0.045" pos="0 0.2 0" material="skin"
        density="0" contype="0" conaffinity="0" group="1"/>
    </body>
  </worldbody>
  <equality>
    <weld name="grasp_left" body1="wrist_left_ft_link" body2="table" active="false"
      solref="0.005 1"/>
    <weld name="grasp_right" body1="wrist_right_ft_link" body2="table" active="false"
      solref="0.005 1"/>
    <weld name="partner_grasp" body1="partner_hands" body2="table" active="false"
      solref="0.002 1"/>
  </equality>
  <actuator>
    <general name="partner_force_x" joint="partner_x" biastype="affine" forcerange="-150 150"/>
    <general name="partner_force_y" joint="partner_y" biastype="affine" forcerange="-150 150"/>
    <general name="partner_force_z" joint="partner_z" biastype="affine" forcerange="-230 230"/>
    <general name="partner_torque_yaw" joint="partner_yaw" biastype="affine"
      forcerange="-25 25"/>
    <position name="partner_torque_pitch" joint="partner_pitch" kp="8" kv="0.5"
      forcerange="-10 10"/>
    <position name="partner_torque_roll" joint="partner_roll" kp="50" kv="5"
      forcerange="-25 25"/>
  </actuator>
</mujoco>
"""


def _table_geometry(hands_middle: np.ndarray) -> dict[str, str]:
    half = np.array([TABLE_LENGTH_M, TABLE_WIDTH_M, TABLE_THICKNESS_M]) / 2
    centre = hands_middle + np.array([half[0], 0.0, 0.0])
    partner = centre + np.array([half[0], 0.0, 0.0])
    return {
        "table_pos": _fmt(centre),
        "half_size": _fmt(half),
        "mass": _fmt([TABLE_MASS_KG]),
        "robot_end": _fmt([-half[0], 0.0, 0.0]),
        "partner_end": _fmt([half[0], 0.0, 0.0]),
        "support_pos": _fmt(partner - np.array([SUPPORT_HALF_M[0], 0.0, half[2]])),
        "support_half": _fmt(SUPPORT_HALF_M),
        "support_half_z": _fmt([SUPPORT_HALF_M[2]]),
        "hands_mass": _fmt([2 * PARTNER_HAND_MASS_KG]),
        "hands_inertia": _fmt(PARTNER_HANDS_INERTIA),
    }


def _fmt(values: np.ndarray | list[float]) -> str:
    return " ".join(f"{float(v):.6g}" for v in values)


def _solve_carry(model: mujoco.MjModel, half_sitting: dict[str, list[float]]) -> np.ndarray:
    """qpos with the hands at the carrying targets, feet and CoM where half-sitting has them."""
    data = mujoco.MjData(model)
    qpos = model.qpos0.copy()
    adr = model.jnt_qposadr[model.joint("root_joint").id]
    qpos[adr : adr + 7] = [*half_sitting["root_joint"][:3], 1.0, 0.0, 0.0, 0.0]
    for name, value in half_sitting.items():
        if name != "root_joint":
            qpos[model.jnt_qposadr[model.joint(name).id]] = value[0]
    data.qpos[:] = qpos
    mujoco.mj_fwdPosition(model, data)
    configuration = mink.Configuration(model, qpos)
    feet = []
    for side in ("left", "right"):
        task = mink.FrameTask(
            f"{side}_sole_link", "site", position_cost=100.0, orientation_cost=100.0
        )
        task.set_target(configuration.get_transform_frame_to_world(f"{side}_sole_link", "site"))
        feet.append(task)
    com = mink.ComTask(cost=20.0)
    sole_mid = 0.5 * (data.site("left_sole_link").xpos + data.site("right_sole_link").xpos)
    com.set_target(np.array([sole_mid[0], sole_mid[1], data.subtree_com[0][2] - 0.02]))
    hands = []
    for side, sign in (("left", 1.0), ("right", -1.0)):
        task = mink.FrameTask(f"{side}_hand", "site", position_cost=10.0, orientation_cost=1.0)
        target = np.array(HANDS_MIDDLE_WORLD_M) + np.array(
            [0.0, sign * HANDS_SEPARATION_M / 2, 0.0]
        )
        # Fingers forward: the gripper's z axis (fingers to wrist) points backward; the right
        # gripper frame is the left one turned half a turn about z (as in the URDF).
        rot = np.array([[0.0, 0.0, -1.0], [0.0, sign, 0.0], [sign, 0.0, 0.0]])
        task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(rot), target))
        hands.append(task)
    posture = mink.PostureTask(model, cost=0.1)
    posture.set_target(qpos)
    tasks = [*feet, com, *hands, posture]
    limits = [mink.ConfigurationLimit(model)]
    for _ in range(400):
        velocity = mink.solve_ik(configuration, tasks, 0.02, "daqp", damping=1e-3, limits=limits)
        configuration.integrate_inplace(velocity, 0.02)
    return configuration.q.copy()


def write_scene(path: Path, half_sitting: dict[str, list[float]]) -> None:
    """Write the scene with ``half_sitting`` and ``carry`` keyframes."""
    draft = SCENE_TEMPLATE.format(**_table_geometry(np.array(HANDS_MIDDLE_WORLD_M)))
    path.write_text(draft)
    robot = mujoco.MjModel.from_xml_path(str(path.parent / "talos" / "talos.xml"))
    carry_robot = _solve_carry(robot, half_sitting)
    data = mujoco.MjData(robot)
    data.qpos[:] = carry_robot
    mujoco.mj_kinematics(robot, data)
    hands_middle = 0.5 * (data.site("left_hand").xpos + data.site("right_hand").xpos)
    text = SCENE_TEMPLATE.format(**_table_geometry(hands_middle))
    path.write_text(text)
    scene = mujoco.MjModel.from_xml_path(str(path))
    root = ET.fromstring(text)
    keyframe = ET.SubElement(root, "keyframe")
    half_q = carry_robot.copy()
    for name, value in half_sitting.items():
        if name != "root_joint":
            half_q[robot.jnt_qposadr[robot.joint(name).id]] = value[0]
    half_q[:7] = [*half_sitting["root_joint"][:3], 1.0, 0.0, 0.0, 0.0]
    for key_name, robot_q in (("half_sitting", half_q), ("carry", carry_robot)):
        qpos = scene.qpos0.copy()
        qpos[: robot.nq] = robot_q
        # the partner's hands at the table's partner end (their joints are world slides)
        end = scene.body_pos[scene.body("table").id] + np.array([TABLE_LENGTH_M / 2, 0.0, 0.0])
        for axis, value in zip("xyz", end, strict=True):
            qpos[scene.jnt_qposadr[scene.joint(f"partner_{axis}").id]] = value
        ctrl = [robot_q[robot.jnt_qposadr[robot.actuator_trnid[i, 0]]] for i in range(robot.nu)]
        ctrl += [0.0] * (scene.nu - robot.nu)
        ET.SubElement(
            keyframe,
            "key",
            {
                "name": key_name,
                "qpos": _fmt(qpos),
                "ctrl": _fmt(ctrl),
                "mpos": _fmt(scene.body_pos[scene.body("table_support").id]),
            },
        )
    ET.indent(root, space="  ")
    header = "<!-- Generated by models/talos/convert.py (scene_builder.py); do not edit. -->\n"
    path.write_text(header + ET.tostring(root, encoding="unicode") + "\n")
