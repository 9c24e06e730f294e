"""What the walking pattern generator outputs every control tick."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from cocarry.walking.footstep import Footstep
from cocarry.walking.support_phase import SupportPhase

FloatArray = NDArray[np.float64]


@dataclass(slots=True)
class WalkingState:
    """The walking pattern at one control tick, world frame.

    A value: the generator makes a new one every tick and never changes one it handed out
    (not frozen, as a frozen dataclass costs three times as much to build at control rate).

    Attributes:
        time_s: Generator time [s].
        com_position: (3,) CoM position [m] (z is the constant CoM height).
        com_velocity: (3,) CoM velocity [m/s].
        com_acceleration: (3,) CoM acceleration [m/s^2].
        zmp: (2,) ZMP [m].
        left_foot_pose: (x [m], y [m], z [m], yaw [rad]) of the left foot centre.
        right_foot_pose: Same for the right foot.
        support_phase: Double, left or right support.
        timing_phase: State of the step timing machine (``standing``, ``swing``...).
        body_yaw: Yaw of the robot frame [rad], integrated from the reference yaw rate.
        reference_velocity_local: The (saturated) reference applied (vx, vy, wz).
        footsteps_planned: Landings previewed by the last successful MPC solve.
        safe_stop: True while a fault forces the robot to stop.
        mpc_status: Status of the last solve.
        mpc_build_time_s: Build time of the last solve [s].
        mpc_solve_time_s: Solver time of the last solve [s].
        mpc_iterations: Solver iterations of the last solve.
    """

    time_s: float
    com_position: FloatArray
    com_velocity: FloatArray
    com_acceleration: FloatArray
    zmp: FloatArray
    left_foot_pose: FloatArray
    right_foot_pose: FloatArray
    support_phase: SupportPhase
    timing_phase: str
    body_yaw: float
    reference_velocity_local: tuple[float, float, float]
    footsteps_planned: tuple[Footstep, ...] = field(default_factory=tuple)
    safe_stop: bool = False
    mpc_status: str = ""
    mpc_build_time_s: float = 0.0
    mpc_solve_time_s: float = 0.0
    mpc_iterations: int = 0

    @property
    def is_walking(self) -> bool:
        """False only while standing still in double support."""
        return self.timing_phase != "standing"

    @property
    def feet_yaw(self) -> float:
        """Mean yaw of the two feet [rad]."""
        return 0.5 * (float(self.left_foot_pose[3]) + float(self.right_foot_pose[3]))

    def telemetry(self) -> dict[str, float | str]:
        """Flat dict of stable names (SI units)."""
        out: dict[str, float | str] = {"time_s": self.time_s}
        for i, axis in enumerate("xyz"):
            out[f"com_{axis}"] = float(self.com_position[i])
        for i, axis in enumerate("xyz"):
            out[f"com_v{axis}"] = float(self.com_velocity[i])
        out["zmp_x"], out["zmp_y"] = float(self.zmp[0]), float(self.zmp[1])
        for name, pose in (
            ("left_foot", self.left_foot_pose),
            ("right_foot", self.right_foot_pose),
        ):
            for i, axis in enumerate(("x", "y", "z", "yaw")):
                out[f"{name}_{axis}"] = float(pose[i])
        out["support_phase"] = self.support_phase.value
        out["timing_phase"] = self.timing_phase
        out["body_yaw"] = self.body_yaw
        for name, value in zip(
            ("ref_vx", "ref_vy", "ref_wz"), self.reference_velocity_local, strict=True
        ):
            out[name] = float(value)
        nxt = self.footsteps_planned[0] if self.footsteps_planned else None
        out["next_footstep_x"] = nxt.x if nxt else math.nan
        out["next_footstep_y"] = nxt.y if nxt else math.nan
        out["next_footstep_yaw"] = nxt.yaw if nxt else math.nan
        out["footsteps_planned"] = float(len(self.footsteps_planned))
        out["safe_stop"] = 1.0 if self.safe_stop else 0.0
        out["mpc_status"] = self.mpc_status
        out["mpc_build_time_s"] = self.mpc_build_time_s
        out["mpc_solve_time_s"] = self.mpc_solve_time_s
        out["mpc_iterations"] = float(self.mpc_iterations)
        return out
