"""The human partner's intended motion, set live by a person's d-pad (partner mode)."""

from __future__ import annotations

import numpy as np

from cocarry.devices.joystick_state import JoystickState
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.joystick_leader import command_from_joystick
from cocarry.planning.planner_parameters import LeaderParameters, TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.template_trajectory import TemplateTrajectory
from cocarry.planning.velocity_filter import omega_from_rise_time


class LiveIntention:
    """An :class:`~cocarry.planning.IntendedTrajectory` integrated from d-pad commands.

    The d-pad has the leader's semantics (Section IV), applied to the table: up moves X
    along the robot's frontal axis (towards the person, who walks backward, as in the
    paper's first phase), left/right turn, shoulders step sideways, with the leader's
    constant amplitudes; the template is smoothed by (11) like the robot's own plans, so the
    intention is twice differentiable. Call :meth:`update` once per tick before the partner
    model samples it. A lost input means Stop.

    Args:
        template: Filter (11) parameters.
        leader: The amplitudes of the d-pad commands.
        period_s: Control period [s].
        initial_pose: X at t = 0 (x, y, z, yaw).
    """

    def __init__(
        self,
        template: TemplateParameters,
        leader: LeaderParameters,
        period_s: float,
        initial_pose: np.ndarray,
    ) -> None:
        self.leader = leader
        self.trajectory = TemplateTrajectory(omega_from_rise_time(template.rise_time_s), period_s)
        self.trajectory.reset(DesiredTrajectory.at_rest(np.asarray(initial_pose, dtype=float)))
        self.primitive = Primitive.STOP
        self._sample = self.trajectory.sample

    def update(self, joystick: JoystickState) -> None:
        """Advance one period with the person's d-pad state."""
        self.primitive, template = command_from_joystick(joystick, self.leader)
        self._sample = self.trajectory.step(np.array(template))

    def sample(self, time_s: float) -> DesiredTrajectory:
        return self._sample

    def label(self, time_s: float) -> Primitive:
        return self.primitive
