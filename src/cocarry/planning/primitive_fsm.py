"""The finite-state machine that sequences primitives, checking every transition."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from cocarry.errors import ForbiddenTransition
from cocarry.planning.primitive import Primitive
from cocarry.planning.transition_graph import DEFAULT_GRAPH, TransitionGraph


@dataclass(frozen=True)
class Transition:
    """One transition taken at ``time_s``; ``source == target`` for a self-transition."""

    time_s: float
    source: Primitive
    target: Primitive


class PrimitiveFSM:
    """Holds the current primitive and refuses any transition its graph does not allow."""

    def __init__(
        self, graph: TransitionGraph = DEFAULT_GRAPH, initial: Primitive = Primitive.STOP
    ) -> None:
        self.graph = graph
        self.current = initial
        self.entered_at_s = 0.0
        self.last_transition_s = 0.0
        # Bounded so that a long live session cannot grow without limit.
        self.history: deque[Transition] = deque(maxlen=100_000)

    def reset(self, initial: Primitive = Primitive.STOP, time_s: float = 0.0) -> None:
        self.current = initial
        self.entered_at_s = time_s
        self.last_transition_s = time_s
        self.history.clear()

    def allows(self, target: Primitive) -> bool:
        return self.graph.allows(self.current, target)

    def transition(self, target: Primitive, time_s: float) -> Transition:
        """Take a transition (or a self-transition).

        Raises:
            ForbiddenTransition: The graph has no edge from the current primitive to target.
        """
        if not self.graph.allows(self.current, target):
            raise ForbiddenTransition(f"{self.current} -> {target} at t = {time_s:.3f} s")
        record = Transition(time_s, self.current, target)
        if target != self.current:
            self.entered_at_s = time_s
        self.current = target
        self.last_transition_s = time_s
        self.history.append(record)
        return record

    def time_in_state(self, time_s: float) -> float:
        return time_s - self.entered_at_s
