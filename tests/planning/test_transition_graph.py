"""The FSM graph: its stated properties, and refusal of forbidden transitions."""

import itertools

import pytest

from cocarry.errors import CocarryError, ForbiddenTransition
from cocarry.planning import DEFAULT_GRAPH, Primitive, PrimitiveFSM, TransitionGraph

P = Primitive


def test_side_never_follows_walk_and_there_is_no_diagonal():
    assert not DEFAULT_GRAPH.allows(P.WALK, P.SIDE)
    assert not DEFAULT_GRAPH.allows(P.WALK_TURN, P.SIDE)
    assert {p.value for p in Primitive} == {"stop", "walk", "side", "turn", "walk_turn"}
    assert Primitive.SIDE.project((0.3, 0.2, 0.1)) == (0.0, 0.2, 0.0)


def test_table_i_sequence_is_allowed_and_stop_is_reachable_everywhere():
    seq = [P.STOP, P.WALK, P.WALK, P.STOP, P.SIDE, P.WALK, P.WALK_TURN, P.STOP]
    assert all(DEFAULT_GRAPH.allows(a, b) for a, b in itertools.pairwise(seq))
    assert all(DEFAULT_GRAPH.allows(p, P.STOP) for p in Primitive)


def test_fsm_refuses_a_forbidden_transition():
    fsm = PrimitiveFSM()
    fsm.transition(P.WALK, 1.0)
    with pytest.raises(ForbiddenTransition, match="walk -> side"):
        fsm.transition(P.SIDE, 2.0)
    assert fsm.current == P.WALK
    fsm.transition(P.WALK, 2.0)  # self-transition
    assert fsm.entered_at_s == 1.0 and fsm.last_transition_s == 2.0


def test_graph_validation():
    with pytest.raises(CocarryError, match="reachable"):
        TransitionGraph.from_pairs([("stop", "walk")])
    with pytest.raises(CocarryError, match="primitives are"):
        TransitionGraph.from_pairs([("stop", "diagonal")])
