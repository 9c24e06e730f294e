"""The commands of a brain-computer interface used as a poor joystick (paper, Section VI)."""

from __future__ import annotations

from enum import StrEnum


class BciCommand(StrEnum):
    """What the decoder outputs: a direction, with a fixed amplitude, or nothing."""

    STOP = "stop"
    FORWARD = "forward"
    BACKWARD = "backward"
    ROTATE_LEFT = "rotate_left"
    ROTATE_RIGHT = "rotate_right"
