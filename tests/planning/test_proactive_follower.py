"""The proactive follower's reactive sequencing (III.C), on synthetic observations."""

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.planning import (
    DesiredTrajectory,
    FollowerParameters,
    PlannerObservation,
    Primitive,
    ProactiveFollower,
    TemplateParameters,
)

P = Primitive
PERIOD = 0.005


def _follower(**kw):
    f = ProactiveFollower(TemplateParameters(), FollowerParameters(**kw), PERIOD)
    f.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
    return f


def _obs(t, velocity=(0.0, 0.0, 0.0, 0.0), force=(0.0, 0.0, 0.0, 0.0), yaw=0.0):
    return PlannerObservation(
        t, np.array([0.0, 0.0, 0.8, yaw]), np.array(velocity), np.array(force)
    )


def test_a_frontal_velocity_above_threshold_starts_walk_with_the_default_template():
    f = _follower()
    f.step(_obs(0.5, velocity=(0.05, 0, 0, 0)))
    assert f.primitive == P.STOP
    f.step(_obs(0.6, velocity=(-0.09, 0, 0, 0)))  # backward
    assert f.primitive == P.WALK
    assert f.template == (-0.3, 0.0, 0.0)


def test_velocity_is_read_in_the_robot_frame():
    f = _follower()
    # Heading 90 degrees: a world +y velocity is frontal.
    f.step(_obs(0.5, velocity=(0.0, 0.12, 0, 0), yaw=np.pi / 2))
    assert f.primitive == P.WALK and f.template[0] > 0


def test_a_slowly_growing_push_triggers_on_the_higher_force_threshold():
    f = _follower()
    # The robot resists a forward push with a backward force; velocity stays low.
    f.step(_obs(0.5, velocity=(0.01, 0, 0, 0), force=(-29.0, 0, 0, 0)))
    assert f.primitive == P.STOP
    f.step(_obs(0.6, velocity=(0.01, 0, 0, 0), force=(-31.0, 0, 0, 0)))
    assert f.primitive == P.WALK and f.template[0] > 0


def test_self_transitions_every_period_update_v_from_the_measured_velocity():
    f = _follower()
    f.step(_obs(0.5, velocity=(0.1, 0, 0, 0)))
    assert f.template == (0.3, 0.0, 0.0)
    f.step(_obs(1.2, velocity=(0.42, 0.05, 0.01, 0)))
    assert f.template == (0.3, 0.0, 0.0)  # less than 1 s since the transition
    f.step(_obs(1.5, velocity=(0.42, 0.05, 0.01, 0)))
    assert f.primitive == P.WALK
    assert f.template == pytest.approx((0.42, 0.0, 0.0))  # projected on Walk's components
    assert [(h.source, h.target) for h in f.fsm.history] == [(P.STOP, P.WALK), (P.WALK, P.WALK)]


def test_slowing_down_ends_the_walk_and_stop_holds_v_zero():
    f = _follower()
    f.step(_obs(0.5, velocity=(0.1, 0, 0, 0)))
    f.step(_obs(0.6, velocity=(0.02, 0, 0, 0)))
    assert f.primitive == P.WALK  # min dwell
    f.step(_obs(0.9, velocity=(0.02, 0, 0, 0)))
    assert f.primitive == P.STOP and f.template == (0.0, 0.0, 0.0)


def test_angular_motion_while_walking_is_walk_turn_then_turn():
    f = _follower()
    f.step(_obs(0.5, velocity=(0.2, 0, 0, 0)))
    f.step(_obs(1.0, velocity=(0.2, 0, 0.3, 0.3)))
    assert f.primitive == P.WALK_TURN
    assert f.template[0] == pytest.approx(0.3) and f.template[2] == pytest.approx(0.3)
    f.step(_obs(1.5, velocity=(0.0, 0, 0, 0.3)))
    assert f.primitive == P.TURN and f.template[0] == 0.0


def test_rest_below_the_motion_threshold_is_required():
    with pytest.raises(InvalidParameter, match="rest_velocity"):
        FollowerParameters(rest_velocity=(0.1, 0.03, 0.06))
