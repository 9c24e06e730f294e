"""Every model of models/ loads, steps without MuJoCo warnings and keeps the URDF's limits."""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

from cocarry.simulation.mujoco import MODEL_FILES, HumanoidModel, MujocoModelError, warning_counts


@pytest.mark.parametrize("name", sorted(MODEL_FILES))
def test_model_loads_and_steps_without_warning(name: str) -> None:
    humanoid = HumanoidModel.load(name)
    data = humanoid.new_data()
    for _ in range(100):
        mujoco.mj_step(humanoid.model, data)
    assert warning_counts(data) == {}
    assert np.all(np.isfinite(data.qpos))


@pytest.mark.parametrize("keyframe", ["half_sitting", "carry"])
def test_scene_keyframes_step_without_warning(keyframe: str) -> None:
    humanoid = HumanoidModel.load("scene")
    data = humanoid.new_data(keyframe)
    for _ in range(100):
        mujoco.mj_step(humanoid.model, data)
    assert warning_counts(data) == {}


def _urdf_limits() -> dict[str, tuple[float, float, float]]:
    for entry in sys.path:
        urdf = (
            Path(entry)
            / "cmeel.prefix/share/example-robot-data/robots/talos_data/robots/talos_reduced.urdf"
        )
        if urdf.is_file():
            out = {}
            for joint in ET.parse(urdf).getroot().findall("joint"):
                limit = joint.find("limit")
                if joint.get("type") == "revolute" and limit is not None:
                    out[joint.get("name", "")] = (
                        float(limit.get("lower", "0")),
                        float(limit.get("upper", "0")),
                        float(limit.get("effort", "0")),
                    )
            return out
    pytest.skip("example-robot-data not installed")


def test_talos_keeps_urdf_limits_and_mass() -> None:
    robot = HumanoidModel.load("talos")
    model = robot.model
    limits = _urdf_limits()
    assert len(robot.actuated_joints) == 30
    for name in robot.actuated_joints:
        lower, upper, effort = limits[name]
        joint = robot.joint_id(name)
        actuator = robot.actuator_id(name)
        np.testing.assert_allclose(model.jnt_range[joint], [lower, upper])
        np.testing.assert_allclose(model.actuator_forcerange[actuator], [-effort, effort])
        np.testing.assert_allclose(model.actuator_ctrlrange[actuator], [lower, upper])
    assert model.body_subtreemass[robot.body_id("base_link")] == pytest.approx(90.272192, abs=1e-4)
    for side in ("left", "right"):
        robot.sensor_slice(f"wrist_{side}_ft_force")
        robot.sensor_slice(f"wrist_{side}_ft_torque")
        robot.site_id(f"{side}_hand")
        robot.site_id(f"{side}_sole_link")


def test_only_feet_and_table_collide() -> None:
    scene = HumanoidModel.load("scene")
    model = scene.model
    colliding = {
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g)
        for g in range(model.ngeom)
        if model.geom_contype[g] or model.geom_conaffinity[g]
    }
    assert colliding == {"floor", "left_foot", "right_foot", "table_top", "table_support_top"}


def test_unknown_names_raise() -> None:
    with pytest.raises(MujocoModelError):
        HumanoidModel.load("hrp2")
    robot = HumanoidModel.load("talos")
    with pytest.raises(MujocoModelError, match="no site named"):
        robot.site_id("nose")
