"""The BCI leader of Section VI: the decoded direction sets the template V directly.

The paper's preliminary BCI experiment found the EEG interface too slow and too noisy for the
FSM, so the BCI chose the direction (forward/backward, rotate left/right) with a fixed
amplitude, i.e. V, bypassing the FSM. This planner does that: any primitive follows any other
at once (a complete graph, no detours through Stop), and V is the asked template.
"""

from __future__ import annotations

import itertools

from cocarry.planning.joystick_leader import command_from_joystick
from cocarry.planning.planner import PlannerObservation
from cocarry.planning.planner_parameters import LeaderParameters, TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.template_planner import TemplatePlanner
from cocarry.planning.transition_graph import TransitionGraph

#: Every transition allowed: the FSM does not constrain a BCI leader.
COMPLETE_GRAPH = TransitionGraph.from_pairs((a, b) for a, b in itertools.permutations(Primitive, 2))


class BciLeader(TemplatePlanner):
    """Leads from a BCI's decoded commands, seen as a d-pad (FORWARD -> up, ...)."""

    name = "bci"

    def __init__(
        self, template: TemplateParameters, leader: LeaderParameters, period_s: float
    ) -> None:
        super().__init__(template, period_s, COMPLETE_GRAPH)
        self.params = leader

    def decide(self, observation: PlannerObservation) -> None:
        target, template = command_from_joystick(observation.joystick, self.params)
        if target != self.fsm.current or target.project(template) != self.template:
            self.switch(target, template, observation.time_s)
