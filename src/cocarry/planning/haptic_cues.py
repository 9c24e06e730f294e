"""Haptic cues of the proactive follower (III.C): thresholds on the measured velocity and force.

A cue has a strength: >= 1 when it holds (how far past its threshold), 0 when it does not.
Motion cues hold when the local velocity exceeds its motion threshold or the local force its
(higher) force threshold; rest cues when the velocity is below the rest threshold.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray

from cocarry.planning.planner_parameters import FollowerParameters

Vector = NDArray[np.float64]


class Cue(StrEnum):
    FRONTAL_MOTION = "frontal_motion"
    LATERAL_MOTION = "lateral_motion"
    ANGULAR_MOTION = "angular_motion"
    FRONTAL_REST = "frontal_rest"
    LATERAL_REST = "lateral_rest"
    ANGULAR_REST = "angular_rest"


_MOTION = (Cue.FRONTAL_MOTION, Cue.LATERAL_MOTION, Cue.ANGULAR_MOTION)
_REST = (Cue.FRONTAL_REST, Cue.LATERAL_REST, Cue.ANGULAR_REST)


@dataclass(frozen=True)
class CueReading:
    """Strength of every cue, and the direction (+1/-1) of the intended motion per component."""

    strength: dict[Cue, float]
    direction: tuple[float, float, float]

    def holds(self, cue: Cue) -> bool:
        return self.strength[cue] >= 1.0


def read_cues(
    velocity_local: Sequence[float],
    force_local: Sequence[float],
    params: FollowerParameters,
    template: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> CueReading:
    """Evaluate the cues.

    Args:
        velocity_local: dX as (frontal, lateral, angular) in the robot's frame.
        force_local: The measured robot force F as (frontal, lateral, torque) in that frame.
        params: Thresholds.
        template: The current V; a component also rests when the partner holds the object
            below ``rest_fraction`` of it (the robot's own plan keeps dX up otherwise).
    """
    strength: dict[Cue, float] = {}
    direction = []
    motion_v, motion_f, rest_v = params.motion_velocity, params.motion_force, params.rest_velocity
    fraction = params.rest_fraction
    for i, (v, f, vt) in enumerate(zip(velocity_local, force_local, template, strict=True)):
        v_ratio = abs(v) / motion_v[i]
        f_ratio = abs(f) / motion_f[i]
        ratio = max(v_ratio, f_ratio)
        strength[_MOTION[i]] = ratio if ratio >= 1.0 else 0.0
        rest = max(rest_v[i], fraction * abs(vt))
        strength[_REST[i]] = 1.0 if abs(v) < rest else 0.0
        # The robot's force opposes the partner's push, so a force cue points against F.
        if v_ratio >= f_ratio:
            direction.append(1.0 if v >= 0.0 else -1.0)
        else:
            direction.append(-1.0 if f >= 0.0 else 1.0)
    return CueReading(strength, (direction[0], direction[1], direction[2]))
