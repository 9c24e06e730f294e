"""Role switching (Section II.C, IV): swapping the planner, never the control law."""

from __future__ import annotations

import logging
import math

from cocarry.devices.joystick_state import Button, JoystickState
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import Planner
from cocarry.scheme.role import Role

log = logging.getLogger(__name__)


class RoleManager:
    """Holds one planner per role; the leadership key toggles between follower and leader.

    A planner that takes over starts from the last Xd sample (position, velocity and
    acceleration) of the one it replaces, so X0 of (4) has no jump: the switch is bumpless.
    """

    def __init__(self, planners: dict[Role, Planner], initial: Role) -> None:
        if initial not in planners:
            raise KeyError(f"no planner for the initial role {initial}")
        self.planners = dict(planners)
        self.role = initial
        self._key_was_down = False
        #: When the leadership key was last pressed (its rising edge) [s]; what the role
        #: arbiter reads to stay silent after a press.
        self.last_key_press_s = -math.inf
        self.switches: list[tuple[float, Role, Role]] = []

    @property
    def planner(self) -> Planner:
        return self.planners[self.role]

    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        self.planner.start(time_s, sample)

    def set_role(self, role: Role, time_s: float, last_sample: DesiredTrajectory) -> bool:
        """Switch to ``role``; returns False (and logs) when there is no planner for it."""
        if role == self.role:
            return True
        if role not in self.planners:
            log.warning(
                "t=%.3f s: no %s planner configured; role stays %s", time_s, role, self.role
            )
            return False
        log.info("t=%.3f s: role %s -> %s", time_s, self.role, role)
        self.switches.append((time_s, self.role, role))
        self.role = role
        self.planners[role].start(time_s, last_sample)
        return True

    def on_joystick(
        self, state: JoystickState, time_s: float, last_sample: DesiredTrajectory
    ) -> None:
        """Toggle the role on a press (rising edge) of the leadership key."""
        down = state.connected and Button.LEADERSHIP in state.pressed
        if down and not self._key_was_down:
            self.last_key_press_s = time_s
            target = Role.FOLLOWER if self.role == Role.LEADER else Role.LEADER
            self.set_role(target, time_s, last_sample)
        self._key_was_down = down
