"""Conditioning of the measured wrench before a planner reads its cues (beyond the paper)."""

from cocarry.sensing.gait_force_filter import GaitForceFilter
from cocarry.sensing.gait_force_parameters import GaitForceParameters
from cocarry.sensing.low_pass_filter import LowPassFilter

__all__ = ["GaitForceFilter", "GaitForceParameters", "LowPassFilter"]
