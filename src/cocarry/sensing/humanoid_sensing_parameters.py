"""Parameters of how the adaptive follower reads the walking humanoid's wrists."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class HumanoidSensingParameters(Parameters):
    """The adaptive follower's settings the MuJoCo humanoid's host puts on top of the scenario's.

    On the dyad none of these apply (its host never reads them). ``enabled = false`` gives the
    raw behaviour on the humanoid: the scenario's ``planner.adaptive`` as it is.
    """

    enabled: bool = param(
        True,
        "-",
        "the humanoid's host sets the fields below on planner.adaptive (false: the "
        "scenario's, the dyad's settings)",
    )
    lever_noise: bool = param(
        True,
        "-",
        "both Kalman filters give their yaw channel the lateral force's noise through the "
        "lever, hypot(sigma_tau, L sigma_f) (estimator.lever_noise, belief_estimator.lever_noise)",
    )
    partner_stiffness: float = param(
        200.0,
        "N/m",
        "the played estimate's nominal partner stiffness (estimator.partner_stiffness)",
        gt=0.0,
        le=5e3,
    )
    partner_damping: float = param(
        100.0,
        "N.s/m",
        "the played estimate's nominal partner damping (estimator.partner_damping)",
        gt=0.0,
        le=5e3,
    )
    partner_delay_s: float = param(
        0.4,
        "s",
        "the played estimate's nominal partner reaction delay (estimator.partner_delay_s)",
        ge=0.0,
        le=1.0,
    )
    belief_cutoff_hz: float = param(
        0.5,
        "Hz",
        "low-pass on the dX and F the believed primitive's filter reads (belief_cutoff_hz); "
        "0: unfiltered",
        ge=0.0,
        le=50.0,
    )
    belief_evidence_s: float = param(
        0.25,
        "s",
        "evidence needed to start a believed component (belief_evidence_s)",
        ge=0.0,
        le=2.0,
    )
    belief_motion_velocity: tuple[float, float, float] = param(
        (0.04, 0.1, 0.1),
        "m/s, m/s, rad/s",
        "estimate that starts a believed component (belief_motion_velocity)",
        gt=0.0,
        length=3,
    )
    belief_rest_velocity: tuple[float, float, float] = param(
        (0.025, 0.06, 0.06),
        "m/s, m/s, rad/s",
        "estimate that ends a believed component (belief_rest_velocity)",
        gt=0.0,
        length=3,
    )

    def validate(self) -> None:
        for i in range(3):
            if self.belief_rest_velocity[i] >= self.belief_motion_velocity[i]:
                raise InvalidParameter(
                    f"belief_rest_velocity[{i}]",
                    self.belief_rest_velocity[i],
                    f"< belief_motion_velocity[{i}] = {self.belief_motion_velocity[i]}",
                )
