"""The carried table: a rigid body in the plane (x, y, yaw) plus the vertical axis.

The robot's hands hold one short edge, at X; the partner holds the opposite edge, ``length``
further along the table's axis, which is the robot's frontal axis.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.control.axes import STANDARD_GRAVITY
from cocarry.parameters import Parameters, param

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class TableParameters(Parameters):
    """Size and mass of the table; the yaw inertia is that of a uniform plate of that size."""

    length_m: float = param(1.2, "m", "distance between the two partners' grasps", gt=0.2, le=5.0)
    width_m: float = param(0.6, "m", "width across the partners' axis", gt=0.1, le=3.0)
    mass_kg: float = param(10.0, "kg", "mass", gt=0.1, le=200.0)
    height_m: float = param(0.75, "m", "height at which it is carried", gt=0.2, le=2.0)

    @property
    def yaw_inertia_center(self) -> float:
        """Inertia about the vertical axis through the centre [kg.m^2]."""
        return self.mass_kg * (self.length_m**2 + self.width_m**2) / 12.0


class TableBody:
    """Newton-Euler of the table whose robot edge follows the hands rigidly (firm grasp)."""

    def __init__(self, params: TableParameters) -> None:
        self.params = params
        self.half_extents = np.array([0.5 * params.length_m, 0.5 * params.width_m])

    def center(self, pose: Vector) -> Vector:
        """Planar centre (x, y) of the table for the hands' pose X (x, y, z, yaw)."""
        h = 0.5 * self.params.length_m
        return np.array([pose[0] + h * math.cos(pose[3]), pose[1] + h * math.sin(pose[3])])

    def partner_grasp(self, pose: Vector, velocity: Vector) -> tuple[Vector, Vector]:
        """Pose (x, y, z, yaw) and velocity of the partner's grasp point."""
        c, s = math.cos(pose[3]), math.sin(pose[3])
        length = self.params.length_m
        w = velocity[3]
        p = np.array([pose[0] + length * c, pose[1] + length * s, pose[2], pose[3]])
        v = np.array([velocity[0] - length * w * s, velocity[1] + length * w * c, velocity[2], w])
        return p, v

    def robot_wrench(
        self, pose: Vector, acceleration: Vector, velocity: Vector, partner_wrench: Vector
    ) -> Vector:
        """The wrench (fx, fy, fz, tau_z) at X that the robot's hands apply on the table.

        The table's motion is imposed by the hands; the partner applies ``partner_wrench``
        (fx, fy, fz, tau_z) at its grasp point. The robot supplies the rest of the rigid-body
        dynamics, including the rotational terms that the controller does not compensate (II.D).
        """
        p = self.params
        m = p.mass_kg
        h = 0.5 * p.length_m
        c, s = math.cos(pose[3]), math.sin(pose[3])
        w, dw = velocity[3], acceleration[3]
        # Acceleration of the centre: a_X + h (dw u_perp - w^2 u).
        acx = acceleration[0] + h * (-dw * s - w * w * c)
        acy = acceleration[1] + h * (dw * c - w * w * s)
        fx = m * acx - partner_wrench[0]
        fy = m * acy - partner_wrench[1]
        fz = m * (acceleration[2] + STANDARD_GRAVITY) - partner_wrench[2]
        # Torque balance about the centre; X is at -h u and the partner at +h u from it.
        u_cross_fr = c * fy - s * fx
        u_cross_fh = c * partner_wrench[1] - s * partner_wrench[0]
        tau = p.yaw_inertia_center * dw - partner_wrench[3] + h * u_cross_fr - h * u_cross_fh
        return np.array([fx, fy, fz, tau])
