"""The safety supervisor between the admittance output and the hands (issue 12)."""

from cocarry.safety.desired_limiter import DesiredLimiter
from cocarry.safety.intervention import Intervention, SafetyEvent
from cocarry.safety.legs_status import LegsStatus
from cocarry.safety.motion_limiter import MotionLimiter
from cocarry.safety.safety_mode import SafetyMode
from cocarry.safety.safety_parameters import SafetyParameters
from cocarry.safety.safety_supervisor import SAFETY_SIGNALS, SafetySupervisor
from cocarry.safety.sensor_monitor import SensorCheck, SensorMonitor
from cocarry.safety.wrench_crosscheck import WrenchCrossCheck

__all__ = [
    "SAFETY_SIGNALS",
    "DesiredLimiter",
    "Intervention",
    "LegsStatus",
    "MotionLimiter",
    "SafetyEvent",
    "SafetyMode",
    "SafetyParameters",
    "SafetySupervisor",
    "SensorCheck",
    "SensorMonitor",
    "WrenchCrossCheck",
]
