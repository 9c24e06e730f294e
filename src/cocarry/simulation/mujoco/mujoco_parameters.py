"""Parameters of the MuJoCo humanoid backend: table, partner impedance, whole-body IK, host."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class TableParameters(Parameters):
    """The carried table: a rigid box top, grasped at its two short ends."""

    length_m: float = param(
        1.4, "m", "Length between the robot's end and the partner's end", gt=0.2, le=4.0
    )
    width_m: float = param(
        0.7, "m", "Width of the top (across the carrying direction)", gt=0.1, le=2.0
    )
    thickness_m: float = param(0.03, "m", "Thickness of the top", gt=0.005, le=0.2)
    mass_kg: float = param(10.0, "kg", "Mass of the table", gt=0.1, le=60.0)


@dataclass(frozen=True)
class PartnerImpedanceParameters(Parameters):
    """Impedance coupling the partner's hands to the partner's end of the table.

    The wrench applied on the table at its partner end is
    ``f = K (p_target - p) + B (v_target - v) + w e_z`` and, for the yaw,
    ``tau_z = K_yaw (yaw_target - yaw) + B_yaw (r_target - r)``; roll and pitch are held level.
    """

    stiffness_xyz: tuple[float, float, float] = param(
        (200.0, 200.0, 800.0), "N/m", "Translational stiffness per world axis", ge=0.0
    )
    damping_xyz: tuple[float, float, float] = param(
        (60.0, 60.0, 120.0), "N.s/m", "Translational damping per world axis", ge=0.0
    )
    stiffness_yaw: float = param(20.0, "N.m/rad", "Yaw stiffness", ge=0.0)
    damping_yaw: float = param(5.0, "N.m.s/rad", "Yaw damping", ge=0.0)
    stiffness_tilt: float = param(60.0, "N.m/rad", "Roll and pitch stiffness (hold level)", ge=0.0)
    damping_tilt: float = param(6.0, "N.m.s/rad", "Roll and pitch damping", ge=0.0)
    weight_share: float = param(
        0.5,
        "-",
        "Fraction of the table weight the partner carries as a feedforward",
        ge=0.0,
        le=1.0,
    )


@dataclass(frozen=True)
class WholeBodyIkParameters(Parameters):
    """Task costs of the whole-body IK; a larger cost means a higher priority."""

    foot_position_cost: float = param(1000.0, "1/m", "Feet position task cost", gt=0.0)
    foot_orientation_cost: float = param(1000.0, "1/rad", "Feet orientation task cost", gt=0.0)
    com_cost: tuple[float, float, float] = param(
        (200.0, 200.0, 20.0), "1/m", "CoM task cost per world axis", ge=0.0
    )
    hand_position_cost: float = param(50.0, "1/m", "Hands position task cost", gt=0.0)
    hand_orientation_cost: float = param(5.0, "1/rad", "Hands orientation task cost", ge=0.0)
    posture_cost: float = param(0.1, "1/rad", "Posture task cost (regularisation)", ge=0.0)
    damping: float = param(1e-3, "-", "Levenberg-Marquardt damping of the IK QP", ge=0.0)
    solver: str = param(
        "daqp", "-", "QP solver used by mink", choices=("daqp", "quadprog", "osqp", "proxqp")
    )


@dataclass(frozen=True)
class HumanoidHostParameters(Parameters):
    """Rates and components of the MuJoCo humanoid host."""

    physics_timestep_s: float = param(0.001, "s", "Physics timestep", gt=0.0, le=0.002)
    control_period_s: float = param(0.005, "s", "Control (sensing, IK) period", gt=0.0, le=0.02)
    wrench_noise_std_n: float = param(
        0.0, "N", "Std of white noise added to the wrist forces", ge=0.0
    )
    table: TableParameters = param(TableParameters(), "-", "The carried table")
    partner: PartnerImpedanceParameters = param(
        PartnerImpedanceParameters(), "-", "Partner's hands"
    )
    ik: WholeBodyIkParameters = param(WholeBodyIkParameters(), "-", "Whole-body IK")

    def validate(self) -> None:
        ratio = self.control_period_s / self.physics_timestep_s
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise InvalidParameter(
                "control_period_s",
                self.control_period_s,
                f"a whole multiple of physics_timestep_s = {self.physics_timestep_s}",
            )

    @property
    def substeps(self) -> int:
        """Physics steps per control tick."""
        return round(self.control_period_s / self.physics_timestep_s)
