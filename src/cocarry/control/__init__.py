"""The trajectory-referenced admittance law (Section II): pure math, no host knowledge."""

from cocarry.control.admittance_gains import AdmittanceGains
from cocarry.control.admittance_law import AdmittanceLaw, AdmittanceState
from cocarry.control.axes import AXES, GRAVITY, STANDARD_GRAVITY
from cocarry.control.mass_estimator import MassEstimator

__all__ = [
    "AXES",
    "GRAVITY",
    "STANDARD_GRAVITY",
    "AdmittanceGains",
    "AdmittanceLaw",
    "AdmittanceState",
    "MassEstimator",
]
