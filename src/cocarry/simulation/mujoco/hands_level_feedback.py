"""Keeping the carried table level: the hands' measured tilt fed back into their targets."""

from __future__ import annotations

import math

import numpy as np

from cocarry.errors import InvalidParameter


def tilt_in_heading_frame(z_axis_world: np.ndarray, yaw_rad: float) -> tuple[float, float]:
    """(roll, pitch) [rad] of a frame whose z axis is ``z_axis_world``, in the heading frame.

    For a rotation ``Rz(yaw) Ry(pitch) Rx(roll)`` the z axis is
    ``Rz(yaw) (cos(roll) sin(pitch), -sin(roll), cos(roll) cos(pitch))``.
    """
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    x = c * float(z_axis_world[0]) + s * float(z_axis_world[1])
    y = -s * float(z_axis_world[0]) + c * float(z_axis_world[1])
    z = float(z_axis_world[2])
    return -math.asin(max(-1.0, min(1.0, y))), math.atan2(x, z)


class HandsLevelFeedback:
    """An integral correction of the hands' roll and pitch that levels what they hold.

    The whole-body IK runs open loop on its own reference configuration: when the real robot
    leans (the stance leg's compliance, a foot rolling in single support), its rigidly held
    table rolls and pitches with it. Without the partner's former hidden tilt spring, that
    roll grew in the turns to 18 degrees and the table was dropped (measured on
    turn_in_place). The robot measures its hands' orientation (its joint encoders and IMU
    give their forward kinematics) and turns the hands' target frame against the measured
    tilt: ``c <- c - gain * tilt * dt``, bounded by ``max_rad``.

    Args:
        gain_per_s: Integral gain [1/s].
        max_rad: Bound of each correction angle [rad].
        period_s: Control period [s].
    """

    def __init__(self, gain_per_s: float, max_rad: float, period_s: float) -> None:
        if not gain_per_s > 0.0:
            raise InvalidParameter("gain_per_s", gain_per_s, "> 0")
        if not max_rad > 0.0:
            raise InvalidParameter("max_rad", max_rad, "> 0")
        self._step = gain_per_s * period_s
        self._max = max_rad
        self.roll_rad = 0.0
        self.pitch_rad = 0.0

    def reset(self) -> None:
        self.roll_rad = 0.0
        self.pitch_rad = 0.0

    def step(self, roll_measured_rad: float, pitch_measured_rad: float) -> None:
        """Integrate one tick of the measured tilt (heading frame) [rad]."""
        m = self._max
        self.roll_rad = max(-m, min(m, self.roll_rad - self._step * roll_measured_rad))
        self.pitch_rad = max(-m, min(m, self.pitch_rad - self._step * pitch_measured_rad))

    def rotation(self) -> np.ndarray:
        """The correction ``Ry(pitch) Rx(roll)`` (3x3), applied in the heading frame."""
        cr, sr = math.cos(self.roll_rad), math.sin(self.roll_rad)
        cp, sp = math.cos(self.pitch_rad), math.sin(self.pitch_rad)
        rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
        ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
        return ry @ rx
