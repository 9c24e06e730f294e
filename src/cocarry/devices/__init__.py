"""Input devices: everything that produces joystick states for the leader planner."""

from cocarry.devices.bci_command import BciCommand
from cocarry.devices.bci_source import BciParameters, BciSource
from cocarry.devices.button_latch import ButtonLatch
from cocarry.devices.button_mapping import ButtonMapping
from cocarry.devices.evdev_gamepad import EvdevGamepad, EvdevGamepadParameters
from cocarry.devices.gamepad_event_source import EvdevEventSource, GamepadEventSource
from cocarry.devices.gamepad_mapping import GamepadMapping
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import DISCONNECTED, RELEASED, Button, JoystickState
from cocarry.devices.keyboard_device import KeyboardDevice, KeyboardParameters
from cocarry.devices.keyboard_mapping import KeyboardMapping
from cocarry.devices.scripted_operator import OPERATOR_SIGNALS, OperatorStep, ScriptedOperator
from cocarry.devices.scripted_timeline import ScriptedTimeline, TimelineEvent
from cocarry.devices.timeout_watchdog import TimeoutWatchdog, TimeoutWatchdogParameters

__all__ = [
    "DISCONNECTED",
    "OPERATOR_SIGNALS",
    "RELEASED",
    "BciCommand",
    "BciParameters",
    "BciSource",
    "Button",
    "ButtonLatch",
    "ButtonMapping",
    "EvdevEventSource",
    "EvdevGamepad",
    "EvdevGamepadParameters",
    "GamepadEventSource",
    "GamepadMapping",
    "InputDevice",
    "JoystickState",
    "KeyboardDevice",
    "KeyboardMapping",
    "KeyboardParameters",
    "OperatorStep",
    "ScriptedOperator",
    "ScriptedTimeline",
    "TimelineEvent",
    "TimeoutWatchdog",
    "TimeoutWatchdogParameters",
]
