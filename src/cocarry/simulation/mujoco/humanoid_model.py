"""Load the MuJoCo models of ``models/`` by name and read their elements by name."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path

import mujoco
import numpy as np

from cocarry.simulation.mujoco.errors import MujocoModelError

MODELS_ENV = "COCARRY_MODELS_DIR"
# Model name -> file, relative to the models folder.
MODEL_FILES = {"scene": "scene.xml", "talos": "talos/talos.xml"}
ROOT_JOINT = "root_joint"
#: Name prefix of the model's custom numerics holding each joint's URDF velocity limit.
VELOCITY_LIMIT_PREFIX = "velocity_limit:"


def models_dir() -> Path:
    """The folder holding the MJCF models (``$COCARRY_MODELS_DIR`` or the repository's)."""
    override = os.environ.get(MODELS_ENV)
    if override:
        return Path(override).resolve()
    return Path(__file__).resolve().parents[4] / "models"


def model_path(name: str) -> Path:
    """Absolute path of the model ``name`` (one of :data:`MODEL_FILES`)."""
    if name not in MODEL_FILES:
        raise MujocoModelError(f"unknown model {name!r}: known models are {sorted(MODEL_FILES)}")
    path = models_dir() / MODEL_FILES[name]
    if not path.is_file():
        raise MujocoModelError(f"model file {path} not found (set {MODELS_ENV}?)")
    return path


class HumanoidModel:
    """A compiled MuJoCo model with name-based access to the TALOS joints, sites and sensors.

    Attributes:
        model: The compiled ``mujoco.MjModel``.
        name: The name it was loaded under, or ``"custom"``.
        actuated_joints: Names of the actuated joints, in actuator order.
    """

    def __init__(self, model: mujoco.MjModel, name: str = "custom") -> None:
        self.model = model
        self.name = name
        self.actuated_joints: tuple[str, ...] = tuple(
            self._name(mujoco.mjtObj.mjOBJ_JOINT, int(model.actuator_trnid[i, 0]))
            for i in range(model.nu)
        )
        qpos = [self.joint_qpos_address(j) for j in self.actuated_joints]
        self._actuated_qpos = np.array(qpos, dtype=int)
        self._actuated_qpos.setflags(write=False)
        self._actuated_dof = np.array(
            [model.jnt_dofadr[self.joint_id(j)] for j in self.actuated_joints], dtype=int
        )
        self._actuated_dof.setflags(write=False)

    @classmethod
    def load(
        cls, name: str = "scene", edit: Callable[[mujoco.MjSpec], None] | None = None
    ) -> HumanoidModel:
        """Load a model of ``models/`` by name.

        Args:
            name: ``"scene"`` (robot, table, partner hands) or ``"talos"`` (the robot alone).
            edit: Optional function editing the ``MjSpec`` before compilation (e.g. the table
                size), so the committed files stay the single source of the model.
        """
        path = model_path(name)
        try:
            spec = mujoco.MjSpec.from_file(str(path))
            if edit is not None:
                edit(spec)
            model = spec.compile()
        except ValueError as exc:
            raise MujocoModelError(f"{path}: {exc}") from exc
        return cls(model, name)

    # --- ids by name ---------------------------------------------------------------------

    def _id(self, kind: mujoco.mjtObj, name: str) -> int:
        index = mujoco.mj_name2id(self.model, kind, name)
        if index < 0:
            label = str(kind).rsplit("mjOBJ_", 1)[-1].lower()
            raise MujocoModelError(f"model {self.name!r} has no {label} named {name!r}")
        return int(index)

    def _name(self, kind: mujoco.mjtObj, index: int) -> str:
        return mujoco.mj_id2name(self.model, kind, index) or ""

    def joint_id(self, name: str) -> int:
        return self._id(mujoco.mjtObj.mjOBJ_JOINT, name)

    def body_id(self, name: str) -> int:
        return self._id(mujoco.mjtObj.mjOBJ_BODY, name)

    def site_id(self, name: str) -> int:
        return self._id(mujoco.mjtObj.mjOBJ_SITE, name)

    def actuator_id(self, name: str) -> int:
        return self._id(mujoco.mjtObj.mjOBJ_ACTUATOR, name)

    def equality_id(self, name: str) -> int:
        return self._id(mujoco.mjtObj.mjOBJ_EQUALITY, name)

    def keyframe_id(self, name: str) -> int:
        return self._id(mujoco.mjtObj.mjOBJ_KEY, name)

    def joint_qpos_address(self, name: str) -> int:
        return int(self.model.jnt_qposadr[self.joint_id(name)])

    def free_joint_qpos(self, name: str) -> slice:
        """qpos slice (position, then w-x-y-z quaternion) of a free joint."""
        joint = self.joint_id(name)
        if self.model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_FREE:
            raise MujocoModelError(f"joint {name!r} is not a free joint")
        start = int(self.model.jnt_qposadr[joint])
        return slice(start, start + 7)

    def free_joint_qvel(self, name: str) -> slice:
        """qvel slice (linear world velocity, then angular velocity in the body frame)."""
        start = int(self.model.jnt_dofadr[self.joint_id(name)])
        return slice(start, start + 6)

    def sensor_data(self, data: mujoco.MjData, name: str) -> np.ndarray:
        """A copy of the sensor ``name``'s output in ``data``."""
        return data.sensordata[self.sensor_slice(name)]

    def sensor_slice(self, name: str) -> slice:
        """Slice of ``data.sensordata`` holding the sensor ``name``."""
        sensor = self._id(mujoco.mjtObj.mjOBJ_SENSOR, name)
        start = int(self.model.sensor_adr[sensor])
        return slice(start, start + int(self.model.sensor_dim[sensor]))

    # --- actuated joints -----------------------------------------------------------------

    @property
    def actuated_qpos_addresses(self) -> np.ndarray:
        """qpos address of each actuated joint, in actuator order (read-only)."""
        return self._actuated_qpos

    @property
    def actuated_dof_addresses(self) -> np.ndarray:
        """qvel address of each actuated joint, in actuator order (read-only)."""
        return self._actuated_dof

    def actuated_positions(self, qpos: np.ndarray) -> np.ndarray:
        """Actuated joint positions [rad] of a qpos vector, in actuator order."""
        return np.asarray(qpos)[self._actuated_qpos].copy()

    def qpos_map_to(
        self, other: HumanoidModel, joints: Sequence[str] | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Matching qpos addresses (self, other) of the named joints, free joints included.

        Args:
            other: The model to map to.
            joints: Names of the joints to map; every joint of ``self`` by default.
        """
        names = joints or [self._name(mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(self.model.njnt)]
        mine: list[int] = []
        theirs: list[int] = []
        for name in names:
            # int(): numpy integers do not hash like the mjtJoint enum members
            width = {
                int(mujoco.mjtJoint.mjJNT_FREE): 7,
                int(mujoco.mjtJoint.mjJNT_BALL): 4,
            }.get(int(self.model.jnt_type[self.joint_id(name)]), 1)
            a = self.joint_qpos_address(name)
            b = other.joint_qpos_address(name)
            mine.extend(range(a, a + width))
            theirs.extend(range(b, b + width))
        return np.array(mine, dtype=int), np.array(theirs, dtype=int)

    def velocity_limits(self) -> dict[str, float]:
        """URDF velocity limit [rad/s] of each actuated joint (the model's custom numerics).

        Raises:
            MujocoModelError: An actuated joint has no ``velocity_limit:<joint>`` numeric
                (a model not generated by ``models/talos/convert.py``).
        """
        out = {}
        for joint in self.actuated_joints:
            index = mujoco.mj_name2id(
                self.model, mujoco.mjtObj.mjOBJ_NUMERIC, VELOCITY_LIMIT_PREFIX + joint
            )
            if index < 0:
                raise MujocoModelError(
                    f"model {self.name!r} has no numeric {VELOCITY_LIMIT_PREFIX + joint!r} "
                    "(the URDF velocity limit; regenerate with models/talos/convert.py)"
                )
            out[joint] = float(self.model.numeric_data[self.model.numeric_adr[index]])
        return out

    def new_data(self, keyframe: str | None = None) -> mujoco.MjData:
        """A fresh ``MjData``, reset to ``keyframe`` if given, with its kinematics computed."""
        data = mujoco.MjData(self.model)
        if keyframe is not None:
            mujoco.mj_resetDataKeyframe(self.model, data, self.keyframe_id(keyframe))
        mujoco.mj_forward(self.model, data)
        return data


def warning_counts(data: mujoco.MjData) -> dict[str, int]:
    """Non-zero MuJoCo warning counters of ``data``, by warning name (e.g. ``BADQACC``)."""
    out = {}
    for name, warning in mujoco.mjtWarning.__members__.items():
        if name == "mjNWARNING":
            continue
        count = int(data.warning[int(warning)].number)
        if count:
            out[name.removeprefix("mjWARN_")] = count
    return out
