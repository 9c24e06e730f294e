"""The four controlled axes of X: the pose of the middle of the robot's hands.

Every per-axis vector in cocarry is ordered (x, y, z, yaw), in the world frame unless its name
says otherwise. x and y are horizontal [m], z vertical [m] (compliant axis), yaw [rad] about z.
"""

from __future__ import annotations

from typing import Final

import numpy as np

AXES: Final = ("x", "y", "z", "yaw")
X: Final = 0
Y: Final = 1
Z: Final = 2
YAW: Final = 3
HORIZONTAL: Final = (X, Y, YAW)

STANDARD_GRAVITY: Final = 9.80665  # [m/s^2]

# The gravity vector G of (2), per axis: only z is affected.
GRAVITY: Final = np.array([0.0, 0.0, -STANDARD_GRAVITY, 0.0])
GRAVITY.flags.writeable = False
