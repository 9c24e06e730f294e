"""A partner who hands the lead over to the robot and takes it back, by its own script.

Beyond the paper, to test automatic role switching. The partner is the impedance partner
(:class:`ImpedanceHuman`), but whether it leads is set by its hand-over script, not by the
robot's role, and the script is the ground truth of who should lead:

- until the first hand-over, it leads along its intention;
- at a hand-over (``robot`` from ``time_s`` on) it stops leading and goes compliant: it
  follows with its following impedance, as it does when a joystick gives the robot the lead;
  with a goal given, it first nudges the table towards the goal's centre: a push of
  ``push_n`` along the unit vector from its grasp to the goal, for ``push_s``, on top of its
  following force, its wrists cancelling the push's moment about the robot's hands (the
  haptic "you go ahead" the role arbiter reads);
- at a take-back (``partner``) it holds the table where it is, stiffly (it resists whatever
  the robot does); it then leads from there.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param
from cocarry.planning.intention import IntendedTrajectory
from cocarry.planning.primitive import Primitive
from cocarry.scene.human_parameters import HumanParameters
from cocarry.scheme.role import Role
from cocarry.simulation.human.impedance_human import ImpedanceHuman

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class HandoverEvent(Parameters):
    """From ``time_s`` on, ``leader`` should lead (ground truth)."""

    time_s: float = param(0.0, "s", "when the role changes", ge=0.0, le=1e5)
    leader: str = param("robot", "-", "who should lead from then on", choices=["robot", "partner"])


class HandoverPartner(ImpedanceHuman):
    """An impedance partner whose role follows its hand-over script.

    Args:
        params: Gains, delays, limits.
        intention: What it intends while it leads at the start.
        events: The hand-over script, in time order.
        table_length_m: X to the partner's grasp [m].
        table_mass_kg: Table mass [kg].
        period_s: Control period [s].
        rng: Random generator.
        goal_xy: Centre (x, y) of the goal [m] the hand-over nudges towards; None: no nudge.
        push_n: The nudge's force [N].
        push_s: The nudge's duration [s].
    """

    def __init__(
        self,
        params: HumanParameters,
        intention: IntendedTrajectory,
        events: Sequence[HandoverEvent],
        table_length_m: float,
        table_mass_kg: float,
        period_s: float,
        rng: np.random.Generator,
        goal_xy: tuple[float, float] | None = None,
        push_n: float = 1.2,
        push_s: float = 1.5,
    ) -> None:
        super().__init__(params, intention, table_length_m, table_mass_kg, period_s, rng)
        if push_n < 0.0 or push_s < 0.0:
            raise InvalidParameter("push_n, push_s", [push_n, push_s], "values >= 0")
        self.goal_xy = goal_xy
        self.push_n = push_n
        self.push_s = push_s
        times = [e.time_s for e in events]
        if times != sorted(times):
            raise InvalidParameter("handover", times, "events in increasing time order")
        self.events = tuple(events)
        self._times = times
        self._hold: list[float] | None = None

    def true_leader(self, time_s: float) -> Role:
        """Who should lead at ``time_s``, as the robot's role: LEADER once handed over."""
        i = bisect.bisect_right(self._times, time_s + 1e-9) - 1
        robot = i >= 0 and self.events[i].leader == "robot"
        return Role.LEADER if robot else Role.FOLLOWER

    def true_switches(self) -> int:
        """Changes of who should lead in the script."""
        roles = [Role.FOLLOWER] + [self.true_leader(t) for t in self._times]
        return sum(a != b for a, b in itertools.pairwise(roles))

    def step_values(
        self,
        time_s: float,
        pose: Sequence[float],
        velocity: Sequence[float],
        robot_role: Role,
    ) -> list[float]:
        # ImpedanceHuman.step calls this too, so the nudge is in both paths.
        wrench = super().step_values(time_s, pose, velocity, robot_role)
        if self.goal_xy is None or self._leading:
            return wrench
        i = bisect.bisect_right(self._times, time_s + 1e-9) - 1
        if i >= 0 and time_s - self._times[i] < self.push_s:
            gx = self.goal_xy[0] - float(pose[0])
            gy = self.goal_xy[1] - float(pose[1])
            norm = math.hypot(gx, gy)
            if norm > 0.0:
                # step_values returns a new list every tick: pushed on in place.
                px, py = self.push_n * gx / norm, self.push_n * gy / norm
                wrench[0] += px
                wrench[1] += py
                # Both hands: the wrist cancels the push's moment about the robot's hands, so
                # the nudge moves the table without turning it.
                yaw = float(pose[3])
                wrench[3] -= self.length * (math.cos(yaw) * py - math.sin(yaw) * px)
        return wrench

    def intention_label(self, time_s: float) -> Primitive | None:
        if not self._leading:
            return None
        return Primitive.STOP if self._hold is not None else self.intention.label(time_s)

    def _update_role(
        self, time_s: float, robot_role: Role, pose: list[float], velocity: list[float]
    ) -> None:
        lead = self.true_leader(time_s) == Role.FOLLOWER
        if lead != self._leading:
            self._leading = lead
            self._follow_target = list(pose)
            self._velocity_estimate = list(velocity)
            self._trend_estimate = [0.0, 0.0, 0.0, 0.0]
            # Taking back: hold the table where it is now.
            self._hold = list(pose) if lead and time_s > 0.0 else None

    def _intended_grasp(self, time_s: float) -> tuple[list[float], list[float], list[float]]:
        if self._hold is not None:
            return list(self._hold), [0.0] * 4, [0.0] * 4
        return super()._intended_grasp(time_s)
