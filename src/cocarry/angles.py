"""Angles: the one wrap every layer uses (planners, walking, hosts)."""

from __future__ import annotations

import math


def wrap_angle(angle_rad: float) -> float:
    """``angle_rad`` wrapped to [-pi, pi) [rad]."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi
