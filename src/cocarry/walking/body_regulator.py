"""The regulator that makes the body follow the hands (the paper's Section V.B)."""

from __future__ import annotations

import math

from cocarry.errors import InvalidParameter
from cocarry.walking.body_regulator_parameters import BodyFollowsHandsParameters
from cocarry.walking.walking_state import WalkingState


def _dead_zone(error: float, width: float) -> float:
    if error > width:
        return error - width
    if error < -width:
        return error + width
    return 0.0


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


class BodyFollowsHandsRegulator:
    """Reference velocity for the walking MPC that keeps the body a fixed offset behind the hands.

    The desired CoM is ``hands_offset_m`` behind the hands along their x axis, and the desired
    feet yaw is the hands' yaw. The error is expressed in the robot frame; on each axis a
    proportional gain acts on the error beyond a dead-zone, so that the regulator does not
    chase the walking sway. On the lateral axis an integral term removes the static error the
    dead-zone leaves: the error is integrated over each walk cycle and the term is updated once
    per cycle, so the sway averages out. The integral only runs while walking and is reset when
    the robot stands with every error inside its dead-zone.

    Args:
        params: Regulator parameters.
    """

    def __init__(self, params: BodyFollowsHandsParameters | None = None) -> None:
        self.params = params or BodyFollowsHandsParameters()
        self.lateral_integral_m_s = 0.0
        self._cycle_sum = 0.0
        self._cycle_time = 0.0
        self._last_time: float | None = None
        self.error_local = (0.0, 0.0, 0.0)

    def reset(self) -> None:
        """Clear the integral term."""
        self.lateral_integral_m_s = 0.0
        self._cycle_sum = 0.0
        self._cycle_time = 0.0
        self._last_time = None

    def step(
        self, hands_pose_world: tuple[float, float, float], walking_state: WalkingState
    ) -> tuple[float, float, float]:
        """Reference velocity (vx [m/s], vy [m/s], wz [rad/s]) in the robot frame.

        Args:
            hands_pose_world: (x [m], y [m], yaw [rad]) of the middle of the hands.
            walking_state: Current output of the walking pattern generator.
        """
        if len(hands_pose_world) != 3 or not all(math.isfinite(v) for v in hands_pose_world):
            raise InvalidParameter("hands_pose_world", hands_pose_world, "three finite numbers")
        p = self.params
        hx, hy, hyaw = (float(v) for v in hands_pose_world)
        desired_x = hx - p.hands_offset_m * math.cos(hyaw)
        desired_y = hy - p.hands_offset_m * math.sin(hyaw)
        ex_w = desired_x - float(walking_state.com_position[0])
        ey_w = desired_y - float(walking_state.com_position[1])
        yaw = walking_state.body_yaw
        c, s = math.cos(yaw), math.sin(yaw)
        ex, ey = c * ex_w + s * ey_w, -s * ex_w + c * ey_w
        eyaw = _wrap(hyaw - walking_state.feet_yaw)
        self.error_local = (ex, ey, eyaw)

        dt = 0.0 if self._last_time is None else walking_state.time_s - self._last_time
        self._last_time = walking_state.time_s
        vx = p.gain_x * _dead_zone(ex, p.dead_zone_x_m)
        vy = p.gain_y * _dead_zone(ey, p.dead_zone_y_m)
        wz = p.gain_yaw * _dead_zone(eyaw, p.dead_zone_yaw_rad)
        if walking_state.is_walking:
            self._cycle_sum += ey * dt
            self._cycle_time += dt
            if self._cycle_time >= p.walk_cycle_s - 1e-9:
                limit = p.lateral_integral_limit_m_s
                integral = self.lateral_integral_m_s + p.lateral_integral_gain * self._cycle_sum
                self.lateral_integral_m_s = min(max(integral, -limit), limit)
                self._cycle_sum = 0.0
                self._cycle_time = 0.0
        elif vx == 0.0 and vy == 0.0 and wz == 0.0:
            self.lateral_integral_m_s = 0.0
            self._cycle_sum = 0.0
            self._cycle_time = 0.0
        return (vx, vy + self.lateral_integral_m_s, wz)
