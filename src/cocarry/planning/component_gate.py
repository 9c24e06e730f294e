"""Evidence-accumulating hysteresis on the three components of a velocity (adaptive follower).

A component turns on when the time integral of how far it is past its motion threshold
(in units of the threshold) reaches ``evidence_s``; the integral decays while below. It turns
off after ``rest_evidence_s`` spent below its (lower) rest threshold. A large excess turns a
component on quickly, a marginal one slowly: evidence over time instead of a fixed dwell.
"""

from __future__ import annotations

from collections.abc import Sequence


class ComponentGate:
    """On/off state of (frontal, lateral, angular).

    Args:
        motion: Thresholds that start a component.
        rest: Lower thresholds that end it.
        evidence_s: Evidence needed to start [s].
        rest_evidence_s: Time below ``rest`` that ends it [s].
        period_s: Update period [s].
    """

    def __init__(
        self,
        motion: Sequence[float],
        rest: Sequence[float],
        evidence_s: float,
        rest_evidence_s: float,
        period_s: float,
    ) -> None:
        self.motion = tuple(motion)
        self.rest = tuple(rest)
        self.evidence_s = evidence_s
        self.rest_evidence_s = rest_evidence_s
        self.period_s = period_s
        self.active = [False, False, False]
        self._evidence = [0.0, 0.0, 0.0]
        self._rest_time = [0.0, 0.0, 0.0]

    def reset(self) -> None:
        self.active = [False, False, False]
        self._evidence = [0.0, 0.0, 0.0]
        self._rest_time = [0.0, 0.0, 0.0]

    def step(self, velocity: Sequence[float]) -> tuple[bool, bool, bool]:
        dt = self.period_s
        for i in range(3):
            speed = abs(velocity[i])
            if not self.active[i]:
                excess = speed / self.motion[i] - 1.0
                self._evidence[i] = max(0.0, self._evidence[i] + excess * dt)
                if excess > 0.0 and self._evidence[i] >= self.evidence_s:
                    self.active[i] = True
                    self._rest_time[i] = 0.0
            else:
                self._rest_time[i] = self._rest_time[i] + dt if speed < self.rest[i] else 0.0
                if self._rest_time[i] >= self.rest_evidence_s - 1e-12:
                    self.active[i] = False
                    self._evidence[i] = 0.0
        return (self.active[0], self.active[1], self.active[2])
