"""The machinery shared by the planners that sequence primitives: FSM, template V, (11)."""

from __future__ import annotations

from abc import abstractmethod

import numpy as np
from mypy_extensions import mypyc_attr

from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import Planner, PlannerObservation, PlannerOutput
from cocarry.planning.planner_parameters import TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.primitive_fsm import PrimitiveFSM
from cocarry.planning.template_trajectory import TemplateTrajectory
from cocarry.planning.transition_graph import DEFAULT_GRAPH, TransitionGraph
from cocarry.planning.velocity_filter import omega_from_rise_time


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class TemplatePlanner(Planner):
    """A planner whose output is a primitive sequence and a piecewise-constant template V.

    Subclasses implement :meth:`decide`, which may call :meth:`switch` at most once per tick;
    this base turns V into Xd through (11), the frame change and integration.
    """

    def __init__(
        self,
        template: TemplateParameters,
        period_s: float,
        graph: TransitionGraph = DEFAULT_GRAPH,
    ) -> None:
        self.template_params = template
        self.period_s = period_s
        self.fsm = PrimitiveFSM(graph)
        self.trajectory = TemplateTrajectory(omega_from_rise_time(template.rise_time_s), period_s)
        self.template = (0.0, 0.0, 0.0)
        self._template_array = np.zeros(3)

    @property
    def primitive(self) -> Primitive:
        return self.fsm.current

    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        self.trajectory.reset(sample)
        self.fsm.reset(Primitive.STOP, time_s)
        self.template = (0.0, 0.0, 0.0)
        self._template_array = np.zeros(3)

    def switch(
        self, target: Primitive, template: tuple[float, float, float], time_s: float
    ) -> None:
        """Take a transition (FSM-checked) and set V, projected on the target's components."""
        self.fsm.transition(target, time_s)
        self.template = self.template_params.saturate(target.project(template))
        self._template_array = np.array(self.template)

    @abstractmethod
    def decide(self, observation: PlannerObservation) -> None:
        """Choose the next transition, if any, from the observation."""

    def step(self, observation: PlannerObservation) -> PlannerOutput:
        self.decide(observation)
        sample = self.trajectory.step(self.template)
        return PlannerOutput(sample, self.fsm.current, self._template_array)

    def telemetry(self) -> dict[str, float | str]:
        v = self.trajectory.velocity_local
        return {
            "primitive": str(self.fsm.current),
            "V_frontal": self.template[0],
            "V_lateral": self.template[1],
            "V_angular": self.template[2],
            "Vd_frontal": float(v[0]),
            "Vd_lateral": float(v[1]),
            "Vd_angular": float(v[2]),
        }
