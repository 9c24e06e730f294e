"""The proactive follower of Section III.C: reactive sequencing of primitives from haptic cues."""

from __future__ import annotations

import math
from dataclasses import dataclass

from mypy_extensions import mypyc_attr

from cocarry.errors import ForbiddenTransition
from cocarry.planning.haptic_cues import Cue, CueReading, read_cues
from cocarry.planning.planner import PlannerObservation
from cocarry.planning.planner_parameters import FollowerParameters, TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.template_planner import TemplatePlanner
from cocarry.planning.transition_graph import DEFAULT_GRAPH, TransitionGraph

P = Primitive
C = Cue


@dataclass(frozen=True)
class CueRule:
    """``[source, cues, target]``: in ``source``, when all ``cues`` hold, go to ``target``."""

    source: Primitive
    cues: tuple[Cue, ...]
    target: Primitive


# The follower's sequencing as data. Among the rules that hold, the strongest wins (a rule's
# strength is that of its weakest cue), ties going to the earlier rule.
FOLLOWER_RULES: tuple[CueRule, ...] = (
    CueRule(P.STOP, (C.FRONTAL_MOTION,), P.WALK),
    CueRule(P.STOP, (C.ANGULAR_MOTION,), P.TURN),
    CueRule(P.STOP, (C.LATERAL_MOTION,), P.SIDE),
    CueRule(P.WALK, (C.ANGULAR_MOTION,), P.WALK_TURN),
    CueRule(P.WALK, (C.FRONTAL_REST,), P.STOP),
    CueRule(P.WALK_TURN, (C.FRONTAL_REST, C.ANGULAR_REST), P.STOP),
    CueRule(P.WALK_TURN, (C.ANGULAR_REST,), P.WALK),
    CueRule(P.WALK_TURN, (C.FRONTAL_REST,), P.TURN),
    CueRule(P.TURN, (C.FRONTAL_MOTION,), P.WALK_TURN),
    CueRule(P.TURN, (C.ANGULAR_REST,), P.STOP),
    CueRule(P.SIDE, (C.FRONTAL_MOTION,), P.WALK),
    CueRule(P.SIDE, (C.LATERAL_REST,), P.STOP),
)


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class ProactiveFollower(TemplatePlanner):
    """Guesses the partner's intended motion as a primitive sequence (III.C).

    - A transition to a different primitive sets V to a fixed default, with the sign of the
      partner's intended motion.
    - Every ``self_transition_period_s`` a self-transition sets V to the object's measured
      velocity, projected on the primitive's components.
    - In Stop, V = 0: the robot is a pure admittance about a fixed Xd.
    """

    name = "proactive"

    def __init__(
        self,
        template: TemplateParameters,
        follower: FollowerParameters,
        period_s: float,
        graph: TransitionGraph = DEFAULT_GRAPH,
        rules: tuple[CueRule, ...] = FOLLOWER_RULES,
    ) -> None:
        super().__init__(template, period_s, graph)
        for rule in rules:
            if not graph.allows(rule.source, rule.target):
                raise ForbiddenTransition(f"rule {rule} is not an edge of the transition graph")
        self.params = follower
        self.rules = rules
        self._rules_from = {p: [r for r in rules if r.source == p] for p in Primitive}
        self.last_cues: CueReading | None = None

    def _default_template(
        self, target: Primitive, reading: CueReading
    ) -> tuple[float, float, float]:
        d = reading.direction
        t = self.template_params
        frontal = d[0] * t.walk_speed
        if target == P.WALK_TURN and self.fsm.current == P.WALK:
            frontal = self.template[0]  # keep the walking speed already learnt
        angular = d[2] * t.turn_rate
        if target == P.WALK and self.fsm.current == P.WALK_TURN:
            frontal = self.template[0]
        return target.project((frontal, d[1] * t.side_speed, angular))

    def decide(self, observation: PlannerObservation) -> None:
        t = observation.time_s
        fsm = self.fsm
        may_switch = fsm.time_in_state(t) >= self.params.min_dwell_s
        self_due = t - fsm.last_transition_s >= self.params.self_transition_period_s - 1e-9
        if not (may_switch or self_due):
            return
        yaw = float(observation.position[3])
        c, s = math.cos(yaw), math.sin(yaw)
        vx, vy, _, w = observation.velocity.tolist()
        fx, fy, _, tau = observation.force.tolist()
        # The change of frame of world_to_local_velocity, on plain floats.
        v_local = (c * vx + s * vy, -s * vx + c * vy, w)
        f_local = (c * fx + s * fy, -s * fx + c * fy, tau)
        reading = read_cues(v_local, f_local, self.params, self.template)
        self.last_cues = reading
        current = fsm.current
        if may_switch:
            best: CueRule | None = None
            best_strength = 0.0
            for rule in self._rules_from[current]:
                strength = min(reading.strength[c] for c in rule.cues)
                if strength >= 1.0 and strength > best_strength:
                    best, best_strength = rule, strength
            if best is not None:
                self.switch(best.target, self._default_template(best.target, reading), t)
                return
        if self_due:
            measured = (float(v_local[0]), float(v_local[1]), float(v_local[2]))
            self.switch(current, measured, t)

    def telemetry(self) -> dict[str, float | str]:
        out = super().telemetry()
        if self.last_cues is not None:
            for cue, value in self.last_cues.strength.items():
                out[f"cue_{cue}"] = value
        return out


__all__ = ["FOLLOWER_RULES", "CueRule", "ProactiveFollower"]
