"""The oracle baseline: handed the partner's true intended trajectory, the upper bound."""

from __future__ import annotations

from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.intention import IntendedTrajectory
from cocarry.planning.planner import Planner, PlannerObservation, PlannerOutput


class OracleFollower(Planner):
    """Xd is the partner's intended trajectory at X; the vertical axis holds its start height."""

    name = "oracle"

    def __init__(self, intention: IntendedTrajectory) -> None:
        self.intention = intention
        self._height = 0.0

    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        self._height = float(sample.position[2])

    def step(self, observation: PlannerObservation) -> PlannerOutput:
        t = observation.time_s
        sample = self.intention.sample(t).copy()
        sample.position[2] = self._height
        sample.velocity[2] = 0.0
        sample.acceleration[2] = 0.0
        return PlannerOutput(sample, self.intention.label(t))
