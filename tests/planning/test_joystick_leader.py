"""The joystick leader (IV): d-pad semantics, detours through Stop, loss of the device."""

import logging

import numpy as np
import pytest

from cocarry.devices import DISCONNECTED, Button, JoystickState
from cocarry.planning import (
    DesiredTrajectory,
    JoystickLeader,
    LeaderParameters,
    PlannerObservation,
    Primitive,
    TemplateParameters,
    command_from_joystick,
)

P = Primitive
B = Button
LEADER = LeaderParameters()


def _js(*buttons):
    return JoystickState(frozenset(buttons))


@pytest.mark.parametrize(
    ("buttons", "primitive", "template"),
    [
        ((), P.STOP, (0.0, 0.0, 0.0)),
        ((B.UP,), P.WALK, (0.3, 0.0, 0.0)),
        ((B.DOWN,), P.WALK, (-0.3, 0.0, 0.0)),
        ((B.LEFT,), P.TURN, (0.0, 0.0, 0.3)),
        ((B.RIGHT,), P.TURN, (0.0, 0.0, -0.3)),
        ((B.UP, B.LEFT), P.WALK_TURN, (0.3, 0.0, 0.3)),
        ((B.SIDE_LEFT,), P.SIDE, (0.0, 0.2, 0.0)),
        ((B.SIDE_RIGHT, B.UP), P.STOP, (0.0, 0.0, 0.0)),  # no diagonal Walk/Side
        ((B.UP, B.DOWN), P.STOP, (0.0, 0.0, 0.0)),
    ],
)
def test_d_pad_semantics_with_constant_amplitudes(buttons, primitive, template):
    assert command_from_joystick(_js(*buttons), LEADER) == (primitive, template)


def _run(leader, schedule, until):
    t = 0.0
    seen = []
    while t < until:
        state = next(s for start, s in reversed(schedule) if t >= start)
        leader.step(PlannerObservation(t, np.zeros(4), np.zeros(4), np.zeros(4), state))
        seen.append((round(t, 3), leader.primitive))
        t += 0.005
    return seen


def test_walk_to_side_goes_through_stop_and_dwells_there():
    leader = JoystickLeader(TemplateParameters(), LEADER, 0.005)
    leader.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
    seen = _run(leader, [(0.0, _js(B.UP)), (1.0, _js(B.SIDE_LEFT))], 2.5)
    history = [(h.source, h.target) for h in leader.fsm.history]
    assert history == [(P.STOP, P.WALK), (P.WALK, P.STOP), (P.STOP, P.SIDE)]
    stop_at = next(t for t, p in seen if t >= 1.0 and p == P.STOP)
    side_at = next(t for t, p in seen if p == P.SIDE)
    assert side_at - stop_at == pytest.approx(LEADER.transit_dwell_s, abs=0.006)


def test_walk_turn_from_stop_goes_through_walk():
    leader = JoystickLeader(TemplateParameters(), LEADER, 0.005)
    leader.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
    _run(leader, [(0.0, _js(B.UP, B.LEFT))], 1.0)
    assert [h.target for h in leader.fsm.history] == [P.WALK, P.WALK_TURN]


def test_losing_the_device_stops_and_is_logged_once(caplog):
    leader = JoystickLeader(TemplateParameters(), LEADER, 0.005)
    leader.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
    with caplog.at_level(logging.WARNING):
        _run(leader, [(0.0, _js(B.UP)), (0.5, DISCONNECTED), (1.5, _js(B.UP))], 2.0)
    messages = [r.getMessage() for r in caplog.records]
    assert sum("lost" in m for m in messages) == 1
    assert sum("recovered" in m for m in messages) == 1
    targets = [h.target for h in leader.fsm.history]
    assert targets[:2] == [P.WALK, P.STOP] and targets[-1] == P.WALK
