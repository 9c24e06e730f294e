"""The controller: start-up mass estimate, bumpless role switching, sensor faults."""

import logging

import numpy as np
import pytest

from cocarry.control import STANDARD_GRAVITY
from cocarry.devices import Button, JoystickState
from cocarry.errors import InvalidParameter
from cocarry.planning import (
    FollowerParameters,
    JoystickLeader,
    LeaderParameters,
    ProactiveFollower,
    TemplateParameters,
)
from cocarry.scheme import CarryController, ControlParameters, Role, RoleManager

POSE = np.array([0.0, 0.0, 0.8, 0.0])


def _controller(params=None):
    params = params or ControlParameters()
    period = params.period_s
    roles = RoleManager(
        {
            Role.FOLLOWER: ProactiveFollower(TemplateParameters(), FollowerParameters(), period),
            Role.LEADER: JoystickLeader(TemplateParameters(), LeaderParameters(), period),
        },
        Role.FOLLOWER,
    )
    return CarryController(params, roles, POSE)


def _weight(mass):
    return np.array([0.0, 0.0, mass * STANDARD_GRAVITY, 0.0])


def test_mass_is_estimated_at_start_up_and_shared():
    ctrl = _controller()
    t, dt = 0.0, ctrl.params.period_s
    while t < ctrl.params.startup_s - 1e-9:
        out = ctrl.step(t, _weight(12.0))
        assert not out.running and np.array_equal(out.position, POSE)
        t += dt
    out = ctrl.step(t, _weight(6.0))  # the partner has taken its half
    assert out.running
    assert ctrl.mass_estimate_kg == pytest.approx(12.0)
    np.testing.assert_allclose(ctrl.law.mass, [6.0, 6.0, 6.0, 0.0])  # (7) share, II.D yaw
    # Holding its half of the weight, the robot stays where it is.
    for _ in range(400):
        t += dt
        out = ctrl.step(t, _weight(6.0))
    np.testing.assert_allclose(out.position, POSE, atol=1e-9)


def test_mass_estimated_while_the_partner_holds_its_share():
    # the object's other end already held: the wrists measure the robot's share of (7)
    ctrl = _controller(ControlParameters(mass_estimated_holding="share"))
    t, dt = 0.0, ctrl.params.period_s
    while t < ctrl.params.startup_s - 1e-9:
        ctrl.step(t, _weight(6.0))
        t += dt
    assert ctrl.step(t, _weight(6.0)).running
    assert ctrl.mass_estimate_kg == pytest.approx(12.0)
    np.testing.assert_allclose(ctrl.law.mass, [6.0, 6.0, 6.0, 0.0])


def test_invalid_mass_estimation_holding_names_the_key():
    with pytest.raises(InvalidParameter, match="mass_estimated_holding"):
        ControlParameters.from_dict({"mass_estimated_holding": "both"})


def test_role_switch_is_bumpless_and_keeps_the_same_law():
    ctrl = _controller()
    law = ctrl.law
    dt = ctrl.params.period_s
    t = 0.0
    x0 = []
    push = np.array([-12.0, 0.0, 6.0 * STANDARD_GRAVITY, 0.0])  # a partner pulling forward
    for k in range(1400):
        force = _weight(12.0) if t < ctrl.params.startup_s else push
        key = (
            JoystickState(frozenset({Button.LEADERSHIP, Button.UP}))
            if k >= 1000
            else JoystickState()
        )
        out = ctrl.step(t, force, key)
        x0.append(out.equilibrium.copy())
        if k == 999:
            assert out.role == Role.FOLLOWER and out.primitive.value == "walk"
        t += dt
    assert ctrl.role == Role.LEADER and ctrl.law is law
    jumps = np.abs(np.diff(np.array(x0)[800:1200], axis=0)).max(axis=1)
    at_switch = jumps[1000 - 800 - 1]
    assert at_switch <= 1.5 * np.median(jumps) + 1e-6


def test_a_nan_from_the_sensor_holds_the_last_value_and_is_logged(caplog):
    ctrl = _controller()
    t, dt = 0.0, ctrl.params.period_s
    for _ in range(int(ctrl.params.startup_s / dt) + 10):
        ctrl.step(t, _weight(10.0))
        t += dt
    with caplog.at_level(logging.WARNING):
        for k in range(20):
            bad = np.array([np.nan, 0.0, np.inf, 0.0]) if k < 10 else _weight(10.0)
            out = ctrl.step(t, bad)
            assert np.all(np.isfinite(out.position))
            assert out.sensor_fault == (k < 10)
            t += dt
    messages = [r.getMessage() for r in caplog.records]
    assert sum("fault" in m for m in messages) == 1 and sum("recovered" in m for m in messages) == 1
