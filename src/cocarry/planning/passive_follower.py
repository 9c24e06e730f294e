"""The passive baseline: the robot only damps, F = -B dX on the horizontal axes."""

from __future__ import annotations

import numpy as np

from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import Planner, PlannerObservation, PlannerOutput


class PassiveFollower(Planner):
    """Xd follows X on x, y and yaw with dXd = ddXd = 0, so (6) reduces to F = -B dX there.

    The vertical axis keeps the height it had when the planner started, so the robot still
    carries its share of the load (the feed-forward M (ddXd - G) of (4)).
    """

    name = "passive"

    def __init__(self) -> None:
        self._height = 0.0
        self._sample = DesiredTrajectory.at_rest(np.zeros(4))

    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        self._height = float(sample.position[2])
        self._sample = DesiredTrajectory.at_rest(sample.position)

    def step(self, observation: PlannerObservation) -> PlannerOutput:
        position = np.array(observation.position, dtype=float)
        position[2] = self._height
        self._sample = DesiredTrajectory.at_rest(position)
        return PlannerOutput(self._sample, None)
