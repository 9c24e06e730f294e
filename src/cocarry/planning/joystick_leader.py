"""The leader planner of Section IV: the same FSM, its transitions triggered by a d-pad."""

from __future__ import annotations

import logging
from collections import deque

from mypy_extensions import mypyc_attr

from cocarry.devices.joystick_state import Button, JoystickState
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import PlannerObservation
from cocarry.planning.planner_parameters import LeaderParameters, TemplateParameters
from cocarry.planning.primitive import Primitive
from cocarry.planning.template_planner import TemplatePlanner
from cocarry.planning.transition_graph import DEFAULT_GRAPH, TransitionGraph

P = Primitive
log = logging.getLogger(__name__)


def command_from_joystick(
    state: JoystickState, params: LeaderParameters
) -> tuple[Primitive, tuple[float, float, float]]:
    """The primitive and template V a d-pad state asks for (constant amplitudes, IV).

    Up/down walk forward/backward, left/right turn, a diagonal walks while turning, the side
    buttons step sideways (only alone: there is no diagonal Walk/Side). Nothing pressed, an
    incoherent combination or a lost device is Stop.
    """
    if not state.connected:
        return P.STOP, (0.0, 0.0, 0.0)
    pressed = state.pressed
    frontal = (Button.UP in pressed) - (Button.DOWN in pressed)
    angular = (Button.LEFT in pressed) - (Button.RIGHT in pressed)
    lateral = (Button.SIDE_LEFT in pressed) - (Button.SIDE_RIGHT in pressed)
    if lateral and not frontal and not angular:
        return P.SIDE, (0.0, lateral * params.side_speed, 0.0)
    if lateral:
        return P.STOP, (0.0, 0.0, 0.0)
    if frontal and angular:
        return P.WALK_TURN, (frontal * params.walk_speed, 0.0, angular * params.turn_rate)
    if frontal:
        return P.WALK, (frontal * params.walk_speed, 0.0, 0.0)
    if angular:
        return P.TURN, (0.0, 0.0, angular * params.turn_rate)
    return P.STOP, (0.0, 0.0, 0.0)


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class JoystickLeader(TemplatePlanner):
    """Leads the dyad from the operator's d-pad.

    When the asked primitive is not reachable in one transition (Walk -> Side), the planner
    follows the shortest path of the graph, staying ``transit_dwell_s`` in each intermediate
    primitive. Losing the device makes it go to Stop (and stay compliant); the loss and the
    recovery are logged once each.
    """

    name = "joystick"

    def __init__(
        self,
        template: TemplateParameters,
        leader: LeaderParameters,
        period_s: float,
        graph: TransitionGraph = DEFAULT_GRAPH,
    ) -> None:
        super().__init__(template, period_s, graph)
        self.params = leader
        self._connected = True
        self.command = P.STOP
        self._in_transit = False
        self._last_state: JoystickState | None = None
        self._last_command = (P.STOP, (0.0, 0.0, 0.0))

    def start(self, time_s: float, sample: DesiredTrajectory) -> None:
        super().start(time_s, sample)
        self._last_state = None
        self._in_transit = False

    def _next_hop(self, target: Primitive) -> Primitive:
        """First primitive on the shortest path of the graph from the current one to target."""
        graph = self.fsm.graph
        source = self.fsm.current
        previous: dict[Primitive, Primitive] = {}
        queue = deque([source])
        while queue:
            node = queue.popleft()
            for nxt in graph.successors(node):
                if nxt != source and nxt not in previous:
                    previous[nxt] = node
                    queue.append(nxt)
        hop = target
        while previous[hop] != source:
            hop = previous[hop]
        return hop

    def decide(self, observation: PlannerObservation) -> None:
        state = observation.joystick
        t = observation.time_s
        if state.connected != self._connected:
            self._connected = state.connected
            if state.connected:
                log.warning("t=%.3f s: leader input recovered", t)
            else:
                log.warning("t=%.3f s: leader input lost: going to Stop, compliant", t)
        if state != self._last_state:
            self._last_state = state
            self._last_command = command_from_joystick(state, self.params)
        elif not self._in_transit:
            return  # same input, and the last decision already holds
        target, template = self._last_command
        self.command = target
        current = self.fsm.current
        if target == current:
            self._in_transit = False
            if target.project(template) != self.template:
                self.switch(current, template, t)  # same primitive, new direction
            return
        if self._in_transit and self.fsm.time_in_state(t) < self.params.transit_dwell_s:
            return
        hop = target if self.fsm.allows(target) else self._next_hop(target)
        self._in_transit = hop != target
        self.switch(hop, template, t)

    def telemetry(self) -> dict[str, float | str]:
        out = super().telemetry()
        out["joystick_command"] = str(self.command)
        out["joystick_connected"] = float(self._connected)
        return out
