"""The admittance law (3)-(4): exact update, closed loop (5), gains, faults."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cocarry.control import GRAVITY, AdmittanceGains, AdmittanceLaw
from cocarry.errors import InvalidParameter, SensorFault

GAINS = AdmittanceGains()


def _rk4(f, t, y, dt):
    k1 = f(t, y)
    k2 = f(t + 0.5 * dt, y + 0.5 * dt * k1)
    k3 = f(t + 0.5 * dt, y + 0.5 * dt * k2)
    k4 = f(t + dt, y + dt * k3)
    return y + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def test_table_ii_defaults():
    assert GAINS.stiffness.tolist() == [40.0, 40.0, 250.0, 25.0]
    assert GAINS.damping.tolist() == [85.0, 85.0, 200.0, 50.0]
    assert not GAINS.stiffness.flags.writeable


def test_update_is_the_exact_solution_of_3_for_held_inputs():
    """B dX + K X = K X0 - F with constant inputs: X(t) = Xe + (X(0) - Xe) exp(-K t / B)."""
    period = 0.005
    law = AdmittanceLaw(GAINS, period)
    law.set_mass(np.zeros(4))
    law.reset(np.array([0.2, -0.1, 0.05, 0.3]))
    xd = np.array([1.0, 0.5, -0.2, 0.0])
    force = np.array([4.0, -3.0, 10.0, 1.0])
    k, b = GAINS.stiffness, GAINS.damping
    x_eq = xd - force / k
    for i in range(1, 400):
        law.step(force, xd, np.zeros(4), np.zeros(4))
        t = i * period
        expected = x_eq + (np.array([0.2, -0.1, 0.05, 0.3]) - x_eq) * np.exp(-k / b * t)
        np.testing.assert_allclose(law.state.position, expected, atol=1e-12)
        np.testing.assert_allclose(
            law.state.velocity, (k * xd - force - k * law.state.position) / b, atol=1e-12
        )


@pytest.mark.parametrize("stiffness_xy", [40.0, 0.0])
def test_step_reports_the_equilibrium_of_4(stiffness_xy):
    """last_equilibrium is X0 of (4): K X0 = M (ddXd - G) + B dXd + K Xd (Xd where K = 0)."""
    gains = AdmittanceGains(stiffness_xy=stiffness_xy)
    law = AdmittanceLaw(gains, 0.005)
    law.set_mass(np.array([5.0, 5.0, 5.0, 0.0]))
    law.reset(np.zeros(4))
    xd, dxd, ddxd = np.array([0.3, -0.2, 0.7, 0.1]), np.array([0.2, 0.1, 0.0, 0.3]), np.ones(4)
    law.step(np.array([1.0, 2.0, 49.0, 0.5]), xd, dxd, ddxd)
    k, b, m = gains.stiffness, gains.damping, np.array([5.0, 5.0, 5.0, 0.0])
    drive = m * (ddxd - GRAVITY) + b * dxd + k * xd
    expected = np.where(k > 0.0, drive / np.where(k > 0.0, k, 1.0), xd)
    np.testing.assert_allclose(law.last_equilibrium, expected, rtol=1e-12)
    np.testing.assert_allclose(law.equilibrium(law.drive(xd, dxd, ddxd), xd), expected)


def test_zero_stiffness_axis_is_a_pure_damper():
    gains = AdmittanceGains(stiffness_xy=0.0)
    law = AdmittanceLaw(gains, 0.01)
    law.reset(np.zeros(4))
    force = np.array([-8.5, 0.0, 0.0, 0.0])  # the robot pushes back 8.5 N
    law.step(force, np.zeros(4), np.zeros(4), np.zeros(4))
    # F = -B dX  ->  dX = -F / B = 0.1 m/s
    assert law.state.velocity[0] == pytest.approx(0.1)
    assert law.state.position[0] == pytest.approx(0.001)


@pytest.mark.parametrize("axis", [0, 2])
def test_closed_loop_5_matches_its_exact_solution(axis):
    """With the object's dynamics (2) and X0 from (4), the error obeys (5):
    M e'' + B e' + K e = 0, e = X - Xd, whatever Xd is."""
    period = 0.005
    mass = 6.0
    law = AdmittanceLaw(GAINS, period)
    law.set_mass(np.full(4, mass))
    k, b = GAINS.stiffness[axis], GAINS.damping[axis]

    def desired(t):
        xd = np.zeros(4)
        dxd = np.zeros(4)
        ddxd = np.zeros(4)
        xd[axis], dxd[axis], ddxd[axis] = 0.4 * math.sin(t), 0.4 * math.cos(t), -0.4 * math.sin(t)
        return xd, dxd, ddxd

    def plant(t, y):
        x, v = np.zeros(4), np.zeros(4)
        x[axis], v[axis] = y
        law.state.position, law.state.velocity = x, v
        xd, dxd, ddxd = desired(t)
        # (3) with X0 of (4): the force the robot applies on the object.
        force = law.force(law.drive(xd, dxd, ddxd))[axis]
        # (2) M (X'' - G) = F: the object carried alone.
        return np.array([y[1], force / mass + GRAVITY[axis]])

    e0, de0 = 0.3, -0.2
    y = np.array([e0, 0.4 + de0])  # Xd(0) = 0, dXd(0) = 0.4
    disc = math.sqrt(b * b - 4.0 * mass * k)
    r1, r2 = (-b + disc) / (2 * mass), (-b - disc) / (2 * mass)
    c2 = (de0 - r1 * e0) / (r2 - r1)
    c1 = e0 - c2
    dt = 1e-3
    worst = 0.0
    for i in range(3000):
        t = i * dt
        y = _rk4(plant, t, y, dt)
        t1 = t + dt
        exact = c1 * math.exp(r1 * t1) + c2 * math.exp(r2 * t1)
        worst = max(worst, abs((y[0] - 0.4 * math.sin(t1)) - exact))
    assert worst < 1e-8


def test_non_finite_force_is_a_sensor_fault():
    law = AdmittanceLaw(GAINS, 0.005)
    with pytest.raises(SensorFault):
        law.step(np.array([np.nan, 0, 0, 0]), np.zeros(4), np.zeros(4), np.zeros(4))


@pytest.mark.parametrize("period", [0.0, -0.005, math.inf, math.nan])
def test_invalid_period(period):
    with pytest.raises(InvalidParameter, match="period_s"):
        AdmittanceLaw(GAINS, period)


@pytest.mark.parametrize(
    ("key", "value"),
    [("stiffness_xy", -1.0), ("damping_xy", 0.0), ("stiffness_z", 0.0), ("damping_yaw", math.nan)],
)
def test_invalid_gains(key, value):
    with pytest.raises(InvalidParameter, match=key):
        AdmittanceGains(**{key: value})


def test_invalid_mass():
    law = AdmittanceLaw(GAINS, 0.005)
    with pytest.raises(InvalidParameter):
        law.set_mass(np.array([1.0, -1.0, 1.0, 0.0]))
