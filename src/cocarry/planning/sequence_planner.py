"""The standalone planner: plays a fixed primitive sequence, e.g. the paper's Table I."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from cocarry.errors import ForbiddenTransition, InvalidParameter
from cocarry.parameters import Parameters, param
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import PlannerObservation
from cocarry.planning.planner_parameters import TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.template_planner import TemplatePlanner
from cocarry.planning.transition_graph import DEFAULT_GRAPH, TransitionGraph


@dataclass(frozen=True)
class SequenceStep(Parameters):
    """One primitive of a standalone sequence, held for ``duration_s``."""

    primitive: str = param("stop", "-", "primitive name", choices=[p.value for p in Primitive])
    template: tuple[float, float, float] = param(
        (0.0, 0.0, 0.0), "m/s, m/s, rad/s", "V (frontal, lateral, angular)", length=3
    )
    duration_s: float = param(1.0, "s", "how long the primitive is held", gt=0.0, le=3600.0)

    def validate(self) -> None:
        prim = Primitive(self.primitive)
        if prim.project(self.template) != tuple(self.template):
            raise InvalidParameter(
                "template", list(self.template), f"only the components {prim} uses"
            )


# The paper's Table I, with durations (the paper gives none) chosen to draw a Fig. 3 path.
TABLE_I: tuple[SequenceStep, ...] = (
    SequenceStep("stop", (0.0, 0.0, 0.0), 1.0),
    SequenceStep("walk", (0.5, 0.0, 0.0), 3.0),
    SequenceStep("walk", (0.4, 0.0, 0.0), 3.0),
    SequenceStep("stop", (0.0, 0.0, 0.0), 3.0),
    SequenceStep("side", (0.0, 0.4, 0.0), 3.0),
    SequenceStep("walk", (0.5, 0.0, 0.0), 3.0),
    SequenceStep("walk_turn", (0.5, 0.0, 0.5), 3.0),
    SequenceStep("stop", (0.0, 0.0, 0.0), 4.0),
)


class SequencePlanner(TemplatePlanner):
    """Plays ``steps`` in order from the time it starts; stays in the last one afterwards.

    Raises:
        ForbiddenTransition: At construction, if the sequence takes a transition the graph
            does not allow.
    """

    name = "sequence"

    def __init__(
        self,
        steps: Sequence[SequenceStep],
        template: TemplateParameters,
        period_s: float,
        graph: TransitionGraph = DEFAULT_GRAPH,
    ) -> None:
        super().__init__(template, period_s, graph)
        if not steps:
            raise InvalidParameter("steps", [], "at least one step")
        previous = Primitive.STOP
        for i, step in enumerate(steps):
            prim = Primitive(step.primitive)
            if not graph.allows(previous, prim):
                raise ForbiddenTransition(f"sequence step {i}: {previous} -> {prim}")
            previous = prim
        self.steps = tuple(steps)
        self._index = -1
        self._next_change_s = 0.0

    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        super().start(time_s, sample)
        self._index = -1
        self._next_change_s = time_s

    @property
    def total_duration_s(self) -> float:
        return sum(step.duration_s for step in self.steps)

    def decide(self, observation: PlannerObservation) -> None:
        t = observation.time_s
        if self._index + 1 < len(self.steps) and t >= self._next_change_s - 1e-9:
            self._index += 1
            step = self.steps[self._index]
            self.switch(Primitive(step.primitive), step.template, t)
            self._next_change_s += step.duration_s
