"""Input devices: everything that produces joystick states for the leader planner."""

from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import DISCONNECTED, RELEASED, Button, JoystickState

__all__ = ["DISCONNECTED", "RELEASED", "Button", "InputDevice", "JoystickState"]
