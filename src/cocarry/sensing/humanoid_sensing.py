"""The adaptive follower's reading of the wrists, set for the walking humanoid (beyond the paper).

On the MuJoCo humanoid the wrist force carries the gait's own dynamics: the hands, held on a
body that sways and lands every 0.8 s, jitter sideways at 3-5 Hz (+-5 N, +-6 cm/s) and
through the lever ``L`` of the carried object the lateral force swings the yaw channel's
measurement ``-tau + L F_lat`` (A3) by +-7 N.m, while the nominal filter trusts it to
6 N.m. Read as the partner's intent, this set the played lateral and angular components on
during straight walks (a lateral gate open 41 % of the walk on a train episode) and the
robot into a lateral limit cycle that dropped the table (docs/control.md, "The adaptive
follower on the humanoid"). The host applies the settings of
:class:`HumanoidSensingParameters` on top of the scenario's ``planner.adaptive``.
"""

from __future__ import annotations

import dataclasses

from cocarry.planning.adaptive_parameters import AdaptiveFollowerParameters
from cocarry.sensing.humanoid_sensing_parameters import HumanoidSensingParameters


def adaptive_on_humanoid(
    adaptive: AdaptiveFollowerParameters, params: HumanoidSensingParameters
) -> AdaptiveFollowerParameters:
    """``adaptive`` with the humanoid's settings (unchanged when ``params.enabled`` is false)."""
    if not params.enabled:
        return adaptive
    return dataclasses.replace(
        adaptive,
        estimator=dataclasses.replace(
            adaptive.estimator,
            lever_noise=params.lever_noise,
            partner_stiffness=params.partner_stiffness,
            partner_damping=params.partner_damping,
            partner_delay_s=params.partner_delay_s,
        ),
        belief_estimator=dataclasses.replace(
            adaptive.belief_estimator, lever_noise=params.lever_noise
        ),
        belief_cutoff_hz=params.belief_cutoff_hz,
        belief_evidence_s=params.belief_evidence_s,
        belief_motion_velocity=params.belief_motion_velocity,
        belief_rest_velocity=params.belief_rest_velocity,
    )


__all__ = ["adaptive_on_humanoid"]
