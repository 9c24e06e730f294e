"""Foot force difference control: the feet's heights make the load follow the planned ZMP.

Kajita et al., "Biped walking stabilization based on linear inverted pendulum tracking"
(IROS 2010), Section IV.C: a position-controlled humanoid cannot set its feet's forces, but it
can set the difference of its feet's heights. The difference is driven by the error of the
load difference,

    d(dz)/dt = K ((f_L - f_R) - (f_L* - f_R*)) - dz / T,

and applied half to each foot (``z_L + dz / 2``, ``z_R - dz / 2``): the foot loaded more than
planned is raised, the other lowered. The planned loads split the measured total along the
planned ZMP: all on the stance foot in single support; in double support in proportion to
where the ZMP lies between the two feet. In single support this makes the landing compliant:
a swing foot that touches the floor before its planned touchdown (the body rolls towards it by
a degree, measured) is loaded against a planned zero, so it is raised instead of being driven
into the floor by the stiff leg servos (measured before: impacts of 1.2 to 4.7 kN, both feet
off the floor after them, wrist forces of 50 to 200 N). The leak ``T`` brings the difference
back to zero.
"""

from __future__ import annotations

import math

import numpy as np

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco.mujoco_parameters import FootForceControlParameters
from cocarry.walking.support_phase import SupportPhase


def planned_left_share(
    phase: SupportPhase, zmp_xy: np.ndarray, left_xy: np.ndarray, right_xy: np.ndarray
) -> float:
    """Share of the total load the left foot should carry, in [0, 1].

    Single support: 1 on the left, 0 on the right. Double support: the planned ZMP projected
    on the segment from the right foot's centre to the left one's.
    """
    if phase is SupportPhase.LEFT:
        return 1.0
    if phase is SupportPhase.RIGHT:
        return 0.0
    axis = np.asarray(left_xy, dtype=float)[:2] - np.asarray(right_xy, dtype=float)[:2]
    length_sq = float(axis @ axis)
    if length_sq < 1e-12:
        return 0.5
    along = float((np.asarray(zmp_xy, dtype=float)[:2] - np.asarray(right_xy)[:2]) @ axis)
    return min(1.0, max(0.0, along / length_sq))


class FootForceDifferenceControl:
    """The feet's height offsets that make the measured load difference follow the plan.

    Args:
        parameters: Gain, leak and bound.
        period_s: Control period [s].
    """

    def __init__(self, parameters: FootForceControlParameters, period_s: float) -> None:
        if not period_s > 0.0:
            raise InvalidParameter("period_s", period_s, "> 0")
        self.parameters = parameters
        self.period_s = float(period_s)
        #: Height difference z_L - z_R added to the planned feet [m].
        self.height_difference_m = 0.0
        #: Last planned and measured load differences f_L - f_R [N] (telemetry).
        self.planned_difference_n = 0.0
        self.measured_difference_n = 0.0

    def reset(self) -> None:
        self.height_difference_m = 0.0
        self.planned_difference_n = 0.0
        self.measured_difference_n = 0.0

    def step(
        self, left_share: float, left_load_n: float, right_load_n: float
    ) -> tuple[float, float]:
        """Advance one tick; returns the height offsets (left, right) [m] of the feet.

        Args:
            left_share: Planned share of the load on the left foot, in [0, 1].
            left_load_n: Measured vertical load on the left foot [N].
            right_load_n: Measured vertical load on the right foot [N].
        """
        if not 0.0 <= left_share <= 1.0:
            raise InvalidParameter("left_share", left_share, "in [0, 1]")
        if not (math.isfinite(left_load_n) and math.isfinite(right_load_n)):
            raise InvalidParameter("loads", (left_load_n, right_load_n), "finite")
        p = self.parameters
        total = max(left_load_n, 0.0) + max(right_load_n, 0.0)
        planned = (2.0 * left_share - 1.0) * total
        measured = left_load_n - right_load_n
        self.planned_difference_n = planned
        self.measured_difference_n = measured
        dz = self.height_difference_m
        dz += self.period_s * (p.gain_m_per_n_s * (measured - planned) - dz / p.time_constant_s)
        limit = p.max_height_difference_m
        self.height_difference_m = min(limit, max(-limit, dz))
        half = 0.5 * self.height_difference_m
        return (half, -half)
