"""The learned baseline: the adaptive follower's decision on a regressed intention."""

from __future__ import annotations

from cocarry.planning.adaptive_follower import AdaptiveFollower
from cocarry.planning.intention_regressor import IntentionRegressor, RegressorModel
from cocarry.planning.learned_parameters import LearnedFollowerParameters
from cocarry.planning.planner_parameters import TemplateParameters


class LearnedFollower(AdaptiveFollower):
    """Plays the intended velocity that a model trained on the population regresses from a
    window of F and dX (what behaviour-cloned force-to-velocity policies do).

    The decision (activity by evidence, primitive, smoothing) is the adaptive follower's, so
    the two differ only in how the intention is estimated. No intended pose is regressed, so
    Xd is not pulled onto one.

    Args:
        template: Saturation limits of V.
        follower: The model file and the decision's parameters.
        period_s: Control period [s].
        lever_m: Distance from X to the partner's grasp [m] (not used by the regressor).
        velocity_limits: What the legs can follow (see :class:`AdaptiveFollower`).
    """

    name = "learned"

    def __init__(
        self,
        template: TemplateParameters,
        follower: LearnedFollowerParameters,
        period_s: float,
        lever_m: float,
        velocity_limits: tuple[float, float, float, float] | None = None,
    ) -> None:
        model = RegressorModel.load(follower.model or None)
        regressor = IntentionRegressor(model)
        super().__init__(
            template,
            follower.decision,
            period_s,
            lever_m,
            regressor,
            velocity_limits=velocity_limits,
        )


__all__ = ["LearnedFollower"]
