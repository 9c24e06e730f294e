"""The hands' share of a re-anchoring of the IK's frame, blended out instead of applied at once.

At each touchdown the footstep feedback moves the IK's reference configuration rigidly on the
floor, onto the landed foot (``WholeBodyIk.move_reference_on_floor``): the feet, the CoM and the
pelvis targets move with it, but X, the hands' target, is the admittance law's output in the
world and does not. Right after the move the IK's hands are therefore off their target by the
move itself (up to 2 cm and 0.07 rad about the landed foot, i.e. 5 cm at the hands), and the IK,
which corrects its error in one tick, jerked the arms and the torso by up to 0.2 rad in 5 ms at
every touchdown (measured on walk_turn: 63 mrad on average at touchdowns, 7 mrad otherwise).
The jerk shook the table, and the wrist force read it as the partner's cue.

:class:`ReanchorBlend` keeps the move as an offset of the hands' target that starts equal to it
(no jump: the IK's hands stay where they are) and decays to zero with a time constant, so the
hands reach X again smoothly. Successive moves compose.
"""

from __future__ import annotations

import math

import numpy as np

from cocarry.angles import wrap_angle
from cocarry.errors import InvalidParameter


class ReanchorBlend:
    """A planar rigid offset (yaw about a pivot, then a translation) decaying to identity.

    Args:
        time_constant_s: Time constant of the decay [s].
        period_s: Control period [s].
    """

    def __init__(self, time_constant_s: float, period_s: float) -> None:
        if not time_constant_s > 0.0:
            raise InvalidParameter("time_constant_s", time_constant_s, "> 0")
        if not period_s > 0.0:
            raise InvalidParameter("period_s", period_s, "> 0")
        self._decay = math.exp(-period_s / time_constant_s)
        self.yaw_rad = 0.0
        self.pivot_world = np.zeros(2)
        self.translation_world = np.zeros(2)

    def reset(self) -> None:
        self.yaw_rad = 0.0
        self.translation_world = np.zeros(2)

    @property
    def active(self) -> bool:
        return abs(self.yaw_rad) > 1e-9 or float(np.abs(self.translation_world).max()) > 1e-9

    def _apply(self, point: np.ndarray) -> np.ndarray:
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        r = point - self.pivot_world
        return (
            self.pivot_world
            + np.array([c * r[0] - s * r[1], s * r[0] + c * r[1]])
            + (self.translation_world)
        )

    def add_move(
        self, translation_world: np.ndarray, yaw_rad: float, pivot_world: np.ndarray
    ) -> None:
        """Compose a move of the IK's frame (yaw about ``pivot_world``, then the translation).

        The offset becomes ``move o offset``, expressed about the new pivot.
        """
        pivot = np.asarray(pivot_world, dtype=float)[:2]
        translation = np.asarray(translation_world, dtype=float)[:2]
        # where the current offset sends the new pivot, then the new move on top of it
        moved_pivot = self._apply(pivot)
        c, s = math.cos(yaw_rad), math.sin(yaw_rad)
        r = moved_pivot - pivot
        after = pivot + np.array([c * r[0] - s * r[1], s * r[0] + c * r[1]]) + translation
        self.yaw_rad = wrap_angle(self.yaw_rad + float(yaw_rad))
        self.pivot_world = pivot
        self.translation_world = after - pivot

    def step(self) -> np.ndarray:
        """The offset for this tick, as a 4x4 world transform; then decay it by one period."""
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        out = np.eye(4)
        out[:2, :2] = [[c, -s], [s, c]]
        out[:2, 3] = self.pivot_world - out[:2, :2] @ self.pivot_world + self.translation_world
        self.yaw_rad *= self._decay
        self.translation_world = self.translation_world * self._decay
        return out
