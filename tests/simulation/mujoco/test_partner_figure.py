"""The partner's visual figure: the converted asset, no effect on the dynamics, reach, gait."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from cocarry.simulation.mujoco import HumanoidModel, MujocoModelError, warning_counts
from cocarry.simulation.mujoco.humanoid_model import MODELS_ENV, models_dir
from cocarry.simulation.mujoco.partner_figure import (
    FIGURE_PREFIX,
    FIGURE_ROOT,
    HUMAN_MODEL_FILE,
    PartnerFigure,
)
from cocarry.simulation.mujoco.scene_decor import STATUE_HANDS_OFFSET_M, scenario_scene_editor

PERIOD_S = 0.005


@pytest.fixture(scope="module")
def figure() -> PartnerFigure:
    return PartnerFigure()


def figure_scene(figure: PartnerFigure) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """An empty world holding only the articulated figure, bound."""
    spec = mujoco.MjSpec()
    figure.add_articulated(spec)
    model = spec.compile()
    figure.bind(model)
    figure.reset()
    return model, mujoco.MjData(model)


def hands_ahead(
    body_xy: np.ndarray, yaw: float, reach_m: float = 0.35, height_m: float = 0.88
) -> tuple[np.ndarray, np.ndarray]:
    """Left and right hand targets ``reach_m`` ahead of a body facing ``yaw``, 0.4 m apart."""
    ahead = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    left = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    centre = np.array([*body_xy, height_m]) + reach_m * ahead
    return centre + 0.2 * left, centre - 0.2 * left


def joint_value(figure: PartnerFigure, name: str) -> float:
    joint = mujoco.mj_name2id(figure.model, mujoco.mjtObj.mjOBJ_JOINT, name)
    return float(figure.data.qpos[figure.model.jnt_qposadr[joint]])


def sole_heights(figure: PartnerFigure) -> list[float]:
    model, data = figure.model, figure.data
    return [
        float(data.site_xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"{s}_sole")][2])
        for s in ("left", "right")
    ]


# --- the asset ----------------------------------------------------------------------------


def test_asset_loads_and_steps_without_warning() -> None:
    model = mujoco.MjModel.from_xml_path(str(models_dir() / HUMAN_MODEL_FILE))
    data = mujoco.MjData(model)
    assert model.njnt == 37  # the free root and the URDF's 36 hinges
    for _ in range(200):
        mujoco.mj_step(model, data)
    assert warning_counts(data) == {}
    assert np.all(np.isfinite(data.qpos))
    geoms = range(model.ngeom)
    assert all(model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0 for g in geoms)


def test_conversion_is_reproducible(tmp_path: Path) -> None:
    if not any((Path(p) / "cmeel.prefix/share/example-robot-data").is_dir() for p in sys.path):
        pytest.skip("example-robot-data not installed")
    committed = models_dir() / "human"
    subprocess.run(
        [sys.executable, str(committed / "convert.py"), "--output-dir", str(tmp_path)],
        check=True,
        capture_output=True,
    )
    assert (tmp_path / "human.xml").read_text() == (committed / "human.xml").read_text()
    made = sorted(p.name for p in (tmp_path / "meshes").iterdir())
    assert made == sorted(p.name for p in (committed / "meshes").iterdir())
    for name in made:
        assert (tmp_path / "meshes" / name).read_bytes() == (
            committed / "meshes" / name
        ).read_bytes()


def test_missing_asset_says_how_to_make_it(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(MODELS_ENV, str(tmp_path))
    with pytest.raises(MujocoModelError, match=r"models/human/convert\.py"):
        PartnerFigure()


# --- in the scene: visual only ----------------------------------------------------------


@pytest.mark.parametrize("mode", ["articulated", "statue"])
def test_figure_changes_nothing_in_the_dynamics(figure: PartnerFigure, mode: str) -> None:
    bare = HumanoidModel.load("scene", scenario_scene_editor([], partner_body=False))
    edit = (
        scenario_scene_editor([], partner_figure=figure)
        if mode == "articulated"
        else scenario_scene_editor([], partner_body=True)
    )
    dressed = HumanoidModel.load("scene", edit)
    assert (dressed.model.nq, dressed.model.nv) == (bare.model.nq, bare.model.nv)
    runs = []
    for scene in (bare, dressed):
        data = scene.new_data("carry")
        if scene is dressed and mode == "articulated":
            figure.bind(scene.model)
            figure.reset()
            end = data.site_xpos[scene.site_id("table_partner_end")]
            figure.pose(data, np.array([end[0] + 0.35, end[1]]), math.pi, end, end, 0.0)
        for _ in range(20):
            mujoco.mj_step(scene.model, data)
        assert warning_counts(data) == {}
        runs.append((data.qacc.copy(), data.qpos.copy(), data.ncon))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2]
    model = dressed.model
    figure_bodies = [
        b
        for b in range(model.nbody)
        if (mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or "").startswith(FIGURE_PREFIX)
        and mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) != "partner_hands"
    ]
    assert len(figure_bodies) == 1 + len(figure.segments)
    for body in figure_bodies:
        assert model.body_mass[body] == 0.0
        assert model.body_dofnum[body] == 0
    for geom in range(model.ngeom):
        if model.geom_bodyid[geom] in figure_bodies:
            assert model.geom_contype[geom] == 0 and model.geom_conaffinity[geom] == 0
            assert model.geom_group[geom] == 1


def test_statue_moves_with_its_root_and_holds_the_partner_hands() -> None:
    scene = HumanoidModel.load("scene", scenario_scene_editor([], partner_body=True))
    model = scene.model
    data = scene.new_data("carry")
    mujoco.mj_forward(model, data)
    # the simulator's placement of the partner's body: behind the table end, table's yaw
    end = data.site_xpos[scene.site_id("table_partner_end")].copy()
    root = int(model.body_mocapid[scene.body_id(FIGURE_ROOT)])
    data.mocap_pos[root] = [end[0] + STATUE_HANDS_OFFSET_M, end[1], 0.0]
    data.mocap_quat[root] = [1.0, 0.0, 0.0, 0.0]
    mujoco.mj_kinematics(model, data)
    figure = PartnerFigure()
    for side in ("left", "right"):
        hand = scene.body_id(f"{FIGURE_PREFIX}{side}_hand")
        grip = figure.model.site_pos[
            mujoco.mj_name2id(figure.model, mujoco.mjtObj.mjOBJ_SITE, f"{side}_grip")
        ]
        grip_world = data.xpos[hand] + data.xmat[hand].reshape(3, 3) @ grip
        target = data.geom_xpos[
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"partner_hand_{side}")
        ]
        assert np.linalg.norm(grip_world - target) < 0.02
    foot = scene.body_id(f"{FIGURE_PREFIX}left_foot")
    assert data.xpos[foot][0] == pytest.approx(end[0] + STATUE_HANDS_OFFSET_M, abs=0.1)


# --- posing ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("reach_m", "height_m", "yaw"),
    [(0.35, 0.88, 0.0), (0.25, 0.95, 2.0), (0.45, 1.0, -1.0), (0.15, 1.1, math.pi)],
)
def test_hands_reach_their_targets(
    figure: PartnerFigure, reach_m: float, height_m: float, yaw: float
) -> None:
    model, data = figure_scene(figure)
    body = np.array([0.7, -1.2])
    left, right = hands_ahead(body, yaw, reach_m, height_m)
    figure.pose(data, body, yaw, left, right, 0.0)
    assert np.linalg.norm(figure.grip_world("left") - left) < 0.02
    assert np.linalg.norm(figure.grip_world("right") - right) < 0.02
    # the scene's mocap bodies carry the computed pose
    mujoco.mj_kinematics(model, data)
    hand = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{FIGURE_PREFIX}left_hand")
    source = mujoco.mj_name2id(figure.model, mujoco.mjtObj.mjOBJ_BODY, "left_hand")
    np.testing.assert_allclose(data.xpos[hand], figure.data.xpos[source], atol=1e-12)


def test_out_of_reach_the_arm_points_at_the_hand(figure: PartnerFigure) -> None:
    _, data = figure_scene(figure)
    body = np.zeros(2)
    left, right = hands_ahead(body, 0.0, reach_m=1.5)
    figure.pose(data, body, 0.0, left, right, 0.0)
    for side, target in (("left", left), ("right", right)):
        shoulder = figure.data.xpos[
            mujoco.mj_name2id(figure.model, mujoco.mjtObj.mjOBJ_BODY, f"{side}_upperarm")
        ]
        grip = figure.grip_world(side)
        to_grip, to_target = grip - shoulder, target - shoulder
        cosine = to_grip @ to_target / np.linalg.norm(to_grip) / np.linalg.norm(to_target)
        assert cosine > 0.999


def test_standing_still_the_legs_are_straight(figure: PartnerFigure) -> None:
    _, data = figure_scene(figure)
    body = np.array([2.0, 1.0])
    left, right = hands_ahead(body, 0.5)
    for tick in range(50):
        figure.pose(data, body, 0.5, left, right, tick * PERIOD_S)
    for side in ("left", "right"):
        for joint in ("hip_Z", "knee_Z", "ankle_Z", "hip_X", "hip_Y"):
            assert joint_value(figure, f"{side}_{joint}") == 0.0
    assert figure.data.qpos[2] == figure.model.qpos0[2]
    np.testing.assert_allclose(sole_heights(figure), 0.0, atol=1e-9)


def walk(
    figure: PartnerFigure, data: mujoco.MjData, speed_m_s: float, seconds: float, yaw: float
) -> list[tuple[float, float, float]]:
    """Walk along ``yaw`` (faced forwards), then stand 2 s; (left knee, right knee, soles min)."""
    out = []
    direction = np.array([math.cos(yaw), math.sin(yaw)])
    ticks = round(seconds / PERIOD_S)
    for tick in range(ticks + round(2.0 / PERIOD_S)):
        body = direction * speed_m_s * PERIOD_S * min(tick, ticks)
        left, right = hands_ahead(body, yaw)
        figure.pose(data, body, yaw, left, right, tick * PERIOD_S)
        out.append(
            (
                joint_value(figure, "left_knee_Z"),
                joint_value(figure, "right_knee_Z"),
                min(sole_heights(figure)),
            )
        )
        if tick < ticks:
            assert np.linalg.norm(figure.grip_world("left") - left) < 0.02
    return out


@pytest.mark.parametrize("speed_m_s", [0.3, -0.5, 1.2])
def test_walking_swings_the_legs_then_stands(figure: PartnerFigure, speed_m_s: float) -> None:
    _, data = figure_scene(figure)
    samples = np.array(walk(figure, data, speed_m_s, 4.0, 0.3))
    walking = samples[round(1.0 / PERIOD_S) : round(4.0 / PERIOD_S)]
    # the knees bend in turn, each about half of the time
    for knee in (0, 1):
        assert walking[:, knee].max() > 0.3
        assert 0.3 < np.mean(walking[:, knee] > 0.0) < 0.7
    assert np.all(walking[:, 0] * walking[:, 1] == 0.0)  # one swing leg at a time
    # a foot stays on the floor: the lower sole within 1 cm of it
    assert np.all(np.abs(walking[:, 2]) < 0.01)
    # stopped for 2 s: straight again
    assert samples[-1, 0] == 0.0 and samples[-1, 1] == 0.0
    assert samples[-1, 2] == pytest.approx(0.0, abs=1e-9)


def test_posing_is_deterministic(figure: PartnerFigure) -> None:
    poses = []
    for _ in range(2):
        _, data = figure_scene(figure)
        for tick in range(400):
            t = tick * PERIOD_S
            body = np.array([0.4 * t, 0.1 * math.sin(t)])
            yaw = 0.2 * t
            left, right = hands_ahead(body, yaw)
            figure.pose(data, body, yaw, left, right, t)
        poses.append((data.mocap_pos.copy(), data.mocap_quat.copy()))
    np.testing.assert_array_equal(poses[0][0], poses[1][0])
    np.testing.assert_array_equal(poses[0][1], poses[1][1])


def test_pose_needs_bind_and_forward_time(figure: PartnerFigure) -> None:
    fresh = PartnerFigure()
    data = mujoco.MjData(figure.model)
    with pytest.raises(MujocoModelError, match="bind"):
        fresh.pose(data, np.zeros(2), 0.0, np.zeros(3), np.zeros(3), 0.0)
    _, data = figure_scene(figure)
    left, right = hands_ahead(np.zeros(2), 0.0)
    figure.pose(data, np.zeros(2), 0.0, left, right, 1.0)
    with pytest.raises(MujocoModelError, match="time went back"):
        figure.pose(data, np.zeros(2), 0.0, left, right, 0.5)
