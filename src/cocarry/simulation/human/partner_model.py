"""The interface of a partner model: the part a researcher swaps to test the robot."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from mypy_extensions import mypyc_attr
from numpy.typing import NDArray

from cocarry.planning.primitive import Primitive
from cocarry.scheme.role import Role

Vector = NDArray[np.float64]


@dataclass(slots=True)
class GraspState:
    """The partner's grasp point: pose (x, y, z, yaw) and velocity, world frame."""

    pose: Vector
    velocity: Vector


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class PartnerModel(ABC):
    """Produces the wrench the partner applies at its grasp point, every control tick."""

    @abstractmethod
    def step(self, time_s: float, grasp: GraspState, robot_role: Role) -> Vector:
        """Wrench (fx, fy, fz, tau_z) in the world frame at the partner's grasp [N], [N.m]."""

    def step_values(
        self,
        time_s: float,
        pose: Sequence[float],
        velocity: Sequence[float],
        robot_role: Role,
    ) -> Vector | Sequence[float]:
        """The same wrench as :meth:`step`, the grasp given as four floats each.

        A host that keeps its numbers as plain floats calls this; a model may override it
        to work on floats and return them (fx, fy, fz, tau_z), the result is the same.
        """
        return self.step(time_s, GraspState(np.array(pose), np.array(velocity)), robot_role)

    @abstractmethod
    def intention_label(self, time_s: float) -> Primitive | None:
        """Ground-truth primitive while the partner leads, else None."""

    @property
    @abstractmethod
    def leading(self) -> bool:
        """Whether the partner currently leads."""

    def telemetry(self) -> dict[str, float | str]:
        return {}
