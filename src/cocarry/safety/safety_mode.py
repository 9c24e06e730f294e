"""What the supervisor lets the robot do now."""

from __future__ import annotations

from enum import IntEnum


class SafetyMode(IntEnum):
    """The supervisor's mode; the value is the ``safety_mode`` log column.

    ENGAGED: the law runs on the planner's Xd, within the limits. COMPLIANT: the force is
    over its limit; Xd is X itself, so the hands only yield (a damper), they never push.
    HOLD: the force cannot be measured (NaN, stuck, bad tare) for longer than the grace
    time, or the partner has let go: a protective stop (ISO 10218-1 category 2), the hands
    come to rest within the acceleration limit and stay (without a force measurement no
    compliance is possible). SAFE_STOP: the legs failed; the hands only yield (as
    COMPLIANT), never beyond the reach limit, and the run ends after ``safe_stop_end_s``.
    """

    STARTUP = -1
    ENGAGED = 0
    COMPLIANT = 1
    HOLD = 2
    SAFE_STOP = 3
