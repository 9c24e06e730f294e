"""The change of frame of Section III.A: the local template frame to the world frame."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


def local_to_world_velocity(velocity_local: Vector, yaw: float) -> Vector:
    """Rotate (frontal, lateral, angular) in the frame of heading ``yaw`` into (x, y, z, yaw).

    The local frame has the robot's orientation and a fixed origin, so the rotation is a pure
    rotation about z; z, roll and pitch rates are set to zero (III.A).
    """
    c, s = math.cos(yaw), math.sin(yaw)
    f, lat, w = velocity_local
    return np.array([c * f - s * lat, s * f + c * lat, 0.0, w])


def local_to_world_acceleration(
    velocity_local: Vector, acceleration_local: Vector, yaw: float
) -> Vector:
    """Time derivative of :func:`local_to_world_velocity`, including the rotating frame term.

    d/dt (R(yaw) v) = R(yaw) dv + yaw_rate * R(yaw + pi/2) v.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    f, lat, w = velocity_local
    df, dlat, dw = acceleration_local
    return np.array(
        [
            c * df - s * dlat + w * (-s * f - c * lat),
            s * df + c * dlat + w * (c * f - s * lat),
            0.0,
            dw,
        ]
    )


def world_to_local_velocity(velocity_world: Vector, yaw: float) -> Vector:
    """(x, y, [z,] yaw) rates into (frontal, lateral, angular) in the frame of heading ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    vx, vy = velocity_world[0], velocity_world[1]
    return np.array([c * vx + s * vy, -s * vx + c * vy, velocity_world[-1]])
