"""Evidence-accumulating hysteresis on the three components of a velocity (adaptive follower).

A component turns on when the time integral of how far it is past its motion threshold
(in units of the threshold) reaches ``evidence_s``; the integral decays while below. It turns
off after ``rest_evidence_s`` spent below its (lower) rest threshold. A large excess turns a
component on quickly, a marginal one slowly: evidence over time instead of a fixed dwell.

Optionally a component that has just turned off needs ``reversal_factor`` times the evidence
to turn on again in the other direction within ``reversal_window_s``: a motion that swings
back through rest (an overshoot pulled back) is not taken at once for a new motion.
"""

from __future__ import annotations

import math
from collections.abc import Sequence


class ComponentGate:
    """On/off state of (frontal, lateral, angular).

    Args:
        motion: Thresholds that start a component.
        rest: Lower thresholds that end it.
        evidence_s: Evidence needed to start [s].
        rest_evidence_s: Time below ``rest`` that ends it [s].
        period_s: Update period [s].
        reversal_factor: Evidence multiplier for a start against the direction of the last
            active motion, within ``reversal_window_s`` of its end (1: none).
        reversal_window_s: How long after a component ends the multiplier applies [s].
    """

    def __init__(
        self,
        motion: Sequence[float],
        rest: Sequence[float],
        evidence_s: float,
        rest_evidence_s: float,
        period_s: float,
        reversal_factor: float = 1.0,
        reversal_window_s: float = 0.0,
    ) -> None:
        self.motion = tuple(motion)
        self.rest = tuple(rest)
        self.evidence_s = evidence_s
        self.rest_evidence_s = rest_evidence_s
        self.period_s = period_s
        self.reversal_factor = reversal_factor
        self.reversal_window_s = reversal_window_s
        self.reset()

    def reset(self) -> None:
        self.active = [False, False, False]
        self._evidence = [0.0, 0.0, 0.0]
        self._rest_time = [0.0, 0.0, 0.0]
        #: Sign of the last active motion per component, and the time since it ended [s].
        self._last_sign = [0.0, 0.0, 0.0]
        self._since_off = [math.inf, math.inf, math.inf]

    def step(self, velocity: Sequence[float]) -> tuple[bool, bool, bool]:
        dt = self.period_s
        for i in range(3):
            v = velocity[i]
            speed = abs(v)
            if not self.active[i]:
                self._since_off[i] += dt
                excess = speed / self.motion[i] - 1.0
                self._evidence[i] = max(0.0, self._evidence[i] + excess * dt)
                needed = self.evidence_s
                if self._last_sign[i] * v < 0.0 and self._since_off[i] < self.reversal_window_s:
                    # (A11) back through rest against the last motion: more evidence.
                    needed *= self.reversal_factor
                if excess > 0.0 and self._evidence[i] >= needed:
                    self.active[i] = True
                    self._rest_time[i] = 0.0
            else:
                if v != 0.0:
                    self._last_sign[i] = 1.0 if v > 0.0 else -1.0
                self._rest_time[i] = self._rest_time[i] + dt if speed < self.rest[i] else 0.0
                if self._rest_time[i] >= self.rest_evidence_s - 1e-12:
                    self.active[i] = False
                    self._evidence[i] = 0.0
                    self._since_off[i] = 0.0
        return (self.active[0], self.active[1], self.active[2])
