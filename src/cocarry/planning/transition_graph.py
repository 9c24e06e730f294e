"""The primitive FSM graph (the paper's Fig. 2, which the text does not give), as data.

Chosen graph (self-transitions, which update V, are allowed everywhere):

    Stop      -> Walk, Side, Turn
    Walk      -> Stop, Walk/Turn
    Side      -> Stop, Walk
    Turn      -> Stop, Walk/Turn
    Walk/Turn -> Stop, Walk, Turn

Side never follows Walk or Walk/Turn (the robot stops before side-stepping, III.A), Side and
Turn are only entered from Stop or left towards walking, and Side -> Walk is allowed because
Table I plays Stop, Side, Walk. Stop is reachable from everywhere, so any planner can always
reach a safe state.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from cocarry.errors import CocarryError
from cocarry.planning.primitive import Primitive

P = Primitive

DEFAULT_TRANSITIONS: tuple[tuple[Primitive, Primitive], ...] = (
    (P.STOP, P.WALK),
    (P.STOP, P.SIDE),
    (P.STOP, P.TURN),
    (P.WALK, P.STOP),
    (P.WALK, P.WALK_TURN),
    (P.SIDE, P.STOP),
    (P.SIDE, P.WALK),
    (P.TURN, P.STOP),
    (P.TURN, P.WALK_TURN),
    (P.WALK_TURN, P.STOP),
    (P.WALK_TURN, P.WALK),
    (P.WALK_TURN, P.TURN),
)


@dataclass(frozen=True)
class TransitionGraph:
    """Allowed transitions between distinct primitives; self-transitions are always allowed."""

    edges: frozenset[tuple[Primitive, Primitive]]

    @classmethod
    def from_pairs(
        cls, pairs: Iterable[tuple[Primitive | str, Primitive | str]]
    ) -> TransitionGraph:
        edges = set()
        names = ", ".join(p.value for p in Primitive)
        for a, b in pairs:
            try:
                pa, pb = Primitive(a), Primitive(b)
            except ValueError:
                raise CocarryError(
                    f"transition graph: ({a}, {b}): primitives are {names}"
                ) from None
            if pa == pb:
                raise CocarryError(f"transition graph: self-transition {pa} is implicit")
            edges.add((pa, pb))
        graph = cls(frozenset(edges))
        for p in Primitive:
            if p != P.STOP and not graph.allows(p, P.STOP):
                raise CocarryError(f"transition graph: Stop must be reachable from {p}")
        return graph

    def allows(self, source: Primitive, target: Primitive) -> bool:
        return source == target or (source, target) in self.edges

    def successors(self, source: Primitive) -> tuple[Primitive, ...]:
        return tuple(p for p in Primitive if p != source and (source, p) in self.edges)


DEFAULT_GRAPH = TransitionGraph.from_pairs(DEFAULT_TRANSITIONS)
