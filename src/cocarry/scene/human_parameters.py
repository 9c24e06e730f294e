"""Parameters of the simulated human partner."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class HumanParameters(Parameters):
    """An impedance-driven partner holding the far edge of the table.

    As a leader it pulls its grasp towards the grasp point of its intended trajectory; as a
    follower it is compliant and anticipates the table's velocity from what it perceived one
    reaction delay ago. It carries ``load_share`` of the table's weight and inertia.
    """

    stiffness_xy: float = param(150.0, "N/m", "leading arm stiffness, horizontal", ge=0.0, le=5e3)
    damping_xy: float = param(60.0, "N.s/m", "leading arm damping, horizontal", ge=0.0, le=5e3)
    stiffness_yaw: float = param(
        15.0, "N.m/rad", "leading wrist stiffness about z", ge=0.0, le=500.0
    )
    damping_yaw: float = param(
        15.0, "N.m.s/rad", "leading two-hand grip damping about z", ge=0.0, le=500.0
    )
    stiffness_z: float = param(400.0, "N/m", "vertical arm stiffness", ge=0.0, le=1e4)
    damping_z: float = param(80.0, "N.s/m", "vertical arm damping", ge=0.0, le=1e4)
    follower_stiffness_xy: float = param(20.0, "N/m", "following arm stiffness", ge=0.0, le=5e3)
    follower_damping_xy: float = param(40.0, "N.s/m", "following arm damping", ge=0.0, le=5e3)
    follower_stiffness_yaw: float = param(
        3.0, "N.m/rad", "following wrist stiffness", ge=0.0, le=500.0
    )
    follower_damping_yaw: float = param(
        3.0, "N.m.s/rad", "following wrist damping", ge=0.0, le=500.0
    )
    follower_drag: float = param(
        15.0,
        "N.s/m",
        "a following partner's resistance to being led, relative to the ground",
        ge=0.0,
        le=500.0,
    )
    anticipation_s: float = param(
        0.3,
        "s",
        "how far ahead a following partner extrapolates the perceived velocity",
        ge=0.0,
        le=2.0,
    )
    perception_smoothing_s: float = param(
        0.25,
        "s",
        "time constant with which a following partner smooths the perceived motion",
        gt=0.0,
        le=5.0,
    )
    reaction_delay_s: float = param(0.12, "s", "perception-to-action delay", ge=0.0, le=1.0)
    role_switch_delay_s: float = param(
        0.5, "s", "time to notice that the robot took or gave up the lead", ge=0.0, le=5.0
    )
    force_limit_n: float = param(80.0, "N", "largest horizontal force", gt=0.0, le=1000.0)
    torque_limit_nm: float = param(25.0, "N.m", "largest torque about z", gt=0.0, le=200.0)
    force_noise_std_n: float = param(
        1.0, "N", "white noise on each force component", ge=0.0, le=50.0
    )
    load_share: float = param(
        0.5, "-", "share of the table's weight and inertia carried", ge=0.0, le=1.0
    )
    grasp_time_s: float = param(
        1.2, "s", "when the partner takes hold of the table", ge=0.0, le=60.0
    )
    grasp_ramp_s: float = param(0.5, "s", "time over which its grip builds up", gt=0.0, le=10.0)
    footprint_radius_m: float = param(
        0.25, "m", "radius of the partner's body footprint", gt=0.05, le=1.5
    )
    footprint_offset_m: float = param(
        0.35,
        "m",
        "distance from the grasp point to the body centre, away from the table",
        ge=0.0,
        le=2.0,
    )
