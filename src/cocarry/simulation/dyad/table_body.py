"""The carried table: a rigid body in the plane (x, y, yaw) plus the vertical axis.

The robot's hands hold one short edge, at X; the partner holds the opposite edge, ``length``
further along the table's axis, which is the robot's frontal axis.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.control.axes import STANDARD_GRAVITY
from cocarry.scene.table_parameters import TableParameters

Vector = NDArray[np.float64]
#: Four numbers (x, y, z, yaw): a list inside the dyad host, an array from elsewhere.
Values = Vector | Sequence[float]


def _floats(values: Values) -> Sequence[float]:
    return values.tolist() if isinstance(values, np.ndarray) else values


class TableBody:
    """Newton-Euler of the table whose robot edge follows the hands rigidly (firm grasp)."""

    def __init__(self, params: TableParameters) -> None:
        self.params = params
        self.half_extents = np.array([0.5 * params.length_m, 0.5 * params.width_m])
        self._yaw_inertia = params.yaw_inertia_center

    def partner_grasp(self, pose: Values, velocity: Values) -> tuple[list[float], list[float]]:
        """Pose (x, y, z, yaw) and velocity of the partner's grasp point."""
        x, y, z, yaw = _floats(pose)
        vx, vy, vz, w = _floats(velocity)
        c, s = math.cos(yaw), math.sin(yaw)
        length = self.params.length_m
        p = [x + length * c, y + length * s, z, yaw]
        v = [vx - length * w * s, vy + length * w * c, vz, w]
        return p, v

    def robot_wrench(
        self, pose: Values, acceleration: Values, velocity: Values, partner_wrench: Values
    ) -> list[float]:
        """The wrench (fx, fy, fz, tau_z) at X that the robot's hands apply on the table.

        The table's motion is imposed by the hands; the partner applies ``partner_wrench``
        (fx, fy, fz, tau_z) at its grasp point. The robot supplies the rest of the rigid-body
        dynamics, including the rotational terms that the controller does not compensate (II.D).
        """
        p = self.params
        m = p.mass_kg
        h = 0.5 * p.length_m
        yaw = float(pose[3])
        c, s = math.cos(yaw), math.sin(yaw)
        ax, ay, az, dw = _floats(acceleration)
        w = float(velocity[3])
        hx, hy, hz, htau = _floats(partner_wrench)
        # Acceleration of the centre: a_X + h (dw u_perp - w^2 u).
        acx = ax + h * (-dw * s - w * w * c)
        acy = ay + h * (dw * c - w * w * s)
        fx = m * acx - hx
        fy = m * acy - hy
        fz = m * (az + STANDARD_GRAVITY) - hz
        # Torque balance about the centre; X is at -h u and the partner at +h u from it.
        u_cross_fr = c * fy - s * fx
        u_cross_fh = c * hy - s * hx
        tau = self._yaw_inertia * dw - htau + h * u_cross_fr - h * u_cross_fh
        return [fx, fy, fz, tau]
