"""Stiffness K and damping B of the admittance law (3), per axis, with Table II as defaults."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class AdmittanceGains(Parameters):
    """Constant diagonal K and B of (3). Defaults are the paper's Table II (HRP-2)."""

    stiffness_xy: float = param(40.0, "N/m", "K_xy, frontal and lateral stiffness", ge=0.0, le=1e5)
    stiffness_z: float = param(250.0, "N/m", "K_z, vertical stiffness", gt=0.0, le=1e5)
    stiffness_yaw: float = param(25.0, "N.m/rad", "K_theta, yaw stiffness", ge=0.0, le=1e5)
    damping_xy: float = param(85.0, "N.s/m", "B_xy, frontal and lateral damping", gt=0.0, le=1e5)
    damping_z: float = param(200.0, "N.s/m", "B_z, vertical damping", gt=0.0, le=1e5)
    damping_yaw: float = param(50.0, "N.m.s/rad", "B_theta, yaw damping", gt=0.0, le=1e5)

    @property
    def stiffness(self) -> NDArray[np.float64]:
        """K per axis (x, y, z, yaw), read-only."""
        k = np.array([self.stiffness_xy, self.stiffness_xy, self.stiffness_z, self.stiffness_yaw])
        k.flags.writeable = False
        return k

    @property
    def damping(self) -> NDArray[np.float64]:
        """B per axis (x, y, z, yaw), read-only."""
        b = np.array([self.damping_xy, self.damping_xy, self.damping_z, self.damping_yaw])
        b.flags.writeable = False
        return b
