"""Automatic role switching from haptic cues (beyond the paper, whose roles follow a key).

With no one at the joystick, the robot takes the lead towards the known goal when the
partner hands it over, and gives it back when the partner persistently resists or pulls
elsewhere. Both decisions need their cue to last (hysteresis in time) and the robot stays at
least ``min_role_s`` in a role; every switch is an event. A press of the leadership key always
wins: the key's toggle is applied by the :class:`RoleManager` and the arbiter then stays
silent for ``override_s``.

Cues (the partner's force is what the robot measures at X, the interaction):

- hand-over: the partner has led (the follower has guessed a motion since the last switch),
  then the follower has guessed Stop for ``idle_s`` and the force stayed below
  ``relaxed_force_n`` (the torque below ``relaxed_torque_nm``) all that time: the partner
  neither leads nor holds the table against the robot (a leader who pauses with an offset
  keeps a co-contraction force); and, over that window, the partner has nudged the table
  towards the goal: the mean of its push, read as ``-F`` (at rest the robot's force balances
  it), along the unit vector u from X to the goal's centre,

      (1 / idle_s) * integral over the window of (-F_xy) . u  >=  handover_push_n,

  a relaxed pause with no nudge (a leader who stops to think) is not a hand-over; and the
  table is not already in the goal. A window that ends without the nudge starts again;
- resistance: leading, the force the robot must apply exceeds ``resist_force_n`` for
  ``resist_s`` (the partner holds back or pulls elsewhere).

The leadership key's press is the role manager's (its rising edge, ``last_key_press_s``).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.parameters import Parameters, param
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.primitive import Primitive
from cocarry.scheme.role import Role
from cocarry.scheme.role_manager import RoleManager

Vector = NDArray[np.float64]
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RoleArbiterParameters(Parameters):
    """Thresholds and times of automatic role switching."""

    enabled: bool = param(
        False, "-", "switch roles from haptic cues (needs roles.device = planner, a goal)"
    )
    idle_s: float = param(
        1.0, "s", "time in Stop with a relaxed partner that hands the lead over", gt=0.0, le=30.0
    )
    relaxed_force_n: float = param(
        2.5, "N", "largest horizontal force of a relaxed partner", gt=0.0, le=100.0
    )
    relaxed_torque_nm: float = param(
        1.0, "N.m", "largest torque about z of a relaxed partner", gt=0.0, le=100.0
    )
    handover_push_n: float = param(
        0.6,
        "N",
        "mean push of a relaxed partner towards the goal over the idle window that hands the "
        "lead over (0: any relaxed pause hands over)",
        ge=0.0,
        le=100.0,
    )
    resist_force_n: float = param(
        12.0, "N", "horizontal force of a partner who resists the robot's lead", gt=0.0, le=500.0
    )
    resist_s: float = param(0.35, "s", "how long the resistance must last", gt=0.0, le=10.0)
    min_role_s: float = param(2.0, "s", "least time in a role before another switch", ge=0.0)
    override_s: float = param(
        10.0, "s", "the arbiter stays silent this long after a leadership key press", ge=0.0
    )


@dataclass(frozen=True)
class RoleEvent:
    """One switch: when, from which role to which, and why."""

    time_s: float
    source: Role
    target: Role
    cause: str


class RoleArbiter:
    """Decides the robot's role from the interaction, at control rate.

    Args:
        params: Thresholds and times.
        in_goal: Whether the table at X (x, y, z, yaw) is already in the goal.
        goal_xy: The goal's centre (x, y) [m], the direction of a hand-over's nudge.
    """

    def __init__(
        self,
        params: RoleArbiterParameters,
        in_goal: Callable[[Vector], bool],
        goal_xy: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        self.params = params
        self.in_goal = in_goal
        self.goal_xy = goal_xy
        self.events: list[RoleEvent] = []
        self._last_switch_s = -math.inf
        self._idle_since: float | None = None
        self._push_sum = 0.0
        self._push_ticks = 0
        self._resist_since: float | None = None
        self._partner_led = False

    def _switch(
        self, roles: RoleManager, target: Role, time_s: float, sample: DesiredTrajectory, why: str
    ) -> None:
        source = roles.role
        if roles.set_role(target, time_s, sample):
            self.events.append(RoleEvent(time_s, source, target, why))
            log.info("t=%.3f s: role arbiter: %s -> %s (%s)", time_s, source, target, why)
            self._last_switch_s = time_s
            self._idle_since = self._resist_since = None
            self._partner_led = False

    def step(
        self,
        time_s: float,
        roles: RoleManager,
        sample: DesiredTrajectory,
        position: Vector,
        force: Vector,
    ) -> None:
        """One tick, after the role manager has applied the leadership key.

        Args:
            time_s: Controller time [s].
            roles: The role manager, switched here.
            sample: The last Xd (where the next planner starts).
            position: X (x, y, z, yaw), world frame [m, rad].
            force: The robot's force on the object (fx, fy, fz, tau_z), world frame [N, N.m].
        """
        p = self.params
        if time_s - roles.last_key_press_s < p.override_s:
            self._idle_since = self._resist_since = None  # the key wins; the arbiter waits
            return
        if time_s - self._last_switch_s < p.min_role_s:
            return
        horizontal = math.hypot(float(force[0]), float(force[1]))
        if roles.role == Role.FOLLOWER and Role.LEADER in roles.planners:
            primitive = getattr(roles.planner, "primitive", None)
            if primitive is not None and primitive != Primitive.STOP:
                self._partner_led = True
            relaxed = (
                self._partner_led
                and primitive == Primitive.STOP
                and horizontal < p.relaxed_force_n
                and abs(float(force[3])) < p.relaxed_torque_nm
            )
            if not relaxed or self.in_goal(position):
                self._idle_since = None
                return
            if self._idle_since is None:
                self._idle_since = time_s
                self._push_sum, self._push_ticks = 0.0, 0
            gx = self.goal_xy[0] - float(position[0])
            gy = self.goal_xy[1] - float(position[1])
            norm = math.hypot(gx, gy)
            if norm > 0.0:
                self._push_sum -= (float(force[0]) * gx + float(force[1]) * gy) / norm
            self._push_ticks += 1
            if time_s - self._idle_since >= p.idle_s:
                if self._push_sum / self._push_ticks >= p.handover_push_n:
                    self._switch(roles, Role.LEADER, time_s, sample, "the partner handed over")
                else:
                    self._idle_since = None  # a pause, not a hand-over: watch a new window
        elif roles.role == Role.LEADER and Role.FOLLOWER in roles.planners:
            if horizontal < p.resist_force_n:
                self._resist_since = None
                return
            if self._resist_since is None:
                self._resist_since = time_s
            elif time_s - self._resist_since >= p.resist_s:
                self._switch(roles, Role.FOLLOWER, time_s, sample, "the partner resisted")
