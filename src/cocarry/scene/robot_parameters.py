"""The simulated robot of the dyad simulator: where it stands, its hand servo and its sensor."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class RobotParameters(Parameters):
    """The robot as the dyad simulator sees it.

    The hands are position-servoed to the admittance output X by a critically damped
    second-order servo; the wrist sensing is summed into one wrench at X, delayed, noisy and
    low-pass filtered.
    """

    initial_pose: tuple[float, float, float] = param(
        (0.0, 0.0, 0.0), "m, m, rad", "X at start-up (x, y, yaw); z is the table height", length=3
    )
    servo_bandwidth: float = param(30.0, "rad/s", "hand position servo bandwidth", gt=1.0, le=1e4)
    force_noise_std: tuple[float, float, float, float] = param(
        (0.5, 0.5, 0.5, 0.1), "N, N, N, N.m", "white noise on the measured wrench", ge=0.0, length=4
    )
    force_latency_s: float = param(0.005, "s", "sensing latency", ge=0.0, le=0.5)
    force_cutoff_hz: float = param(
        3.0, "Hz", "first-order low-pass of the wrist sensing", gt=0.05, le=1000.0
    )
    footprint_radius_m: float = param(
        0.3, "m", "radius of the robot's body footprint", gt=0.05, le=1.5
    )
    footprint_offset_m: float = param(
        0.35, "m", "distance from the hands X back to the body centre", ge=0.0, le=2.0
    )
