"""Parameters of the robot's control scheme: rate, gains, load sharing, start-up."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.control.admittance_gains import AdmittanceGains
from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class ControlParameters(Parameters):
    """How the admittance law is run."""

    rate_hz: float = param(200.0, "Hz", "control rate", ge=10.0, le=5000.0)
    gains: AdmittanceGains = param(AdmittanceGains(), "-", "K and B of (3), Table II")
    sharing: str = param(
        "collaborative",
        "-",
        "collaborative: this robot predicts mass_share of M as in (7); standalone: all of M",
        choices=["collaborative", "standalone"],
    )
    mass_share: float = param(
        0.5, "-", "share of M the robot predicts when collaborative", gt=0.0, le=1.0
    )
    mass_estimation_s: float = param(
        1.0,
        "s",
        "window from t = 0 over which M is estimated, the robot holding alone",
        gt=0.05,
        le=30.0,
    )
    mass_estimated_holding: str = param(
        "alone",
        "-",
        "how the object is held while M is estimated: 'alone' the robot holds all of it "
        "(M = F_z / g); 'share' the partner (or a support) already holds its part, the "
        "robot its share of (7) (M = F_z / (g mass_share))",
        choices=["alone", "share"],
    )
    startup_s: float = param(
        2.0,
        "s",
        "the hands hold still until then (the partner takes hold); then (3) engages",
        gt=0.05,
        le=60.0,
    )

    def validate(self) -> None:
        if self.startup_s < self.mass_estimation_s:
            raise InvalidParameter(
                "startup_s", self.startup_s, f">= mass_estimation_s = {self.mass_estimation_s}"
            )

    @property
    def period_s(self) -> float:
        return 1.0 / self.rate_hz

    @property
    def share(self) -> float:
        """The fraction of M this robot feeds forward in (4)."""
        return self.mass_share if self.sharing == "collaborative" else 1.0
