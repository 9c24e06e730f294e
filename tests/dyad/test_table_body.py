"""The table's rigid-body dynamics: statics, and the power balance of the two partners."""

import math

import numpy as np
import pytest

from cocarry.control import STANDARD_GRAVITY
from cocarry.simulation.dyad import TableBody, TableParameters

TABLE = TableBody(TableParameters(length_m=1.2, width_m=0.6, mass_kg=10.0))


def test_inertia_from_size():
    assert TableParameters().yaw_inertia_center == pytest.approx(10.0 * (1.44 + 0.36) / 12)


def test_static_lateral_push_at_the_far_end():
    pose = np.array([0.0, 0.0, 0.75, 0.0])
    wrench = TABLE.robot_wrench(pose, np.zeros(4), np.zeros(4), np.array([0.0, 5.0, 49.0, 0.0]))
    # The robot holds the push and its moment about its hands, and the rest of the weight.
    np.testing.assert_allclose(wrench, [0.0, -5.0, 10 * STANDARD_GRAVITY - 49.0, -1.2 * 5.0])


def test_power_balance_over_a_rigid_motion():
    """The work of both partners' wrenches equals the change of kinetic energy."""
    rng = np.random.default_rng(1)
    dt = 1e-4
    work = 0.0
    energy = []
    for k in range(20000):
        t = k * dt
        pose = np.array([0.3 * math.sin(t), 0.2 * t * t, 0.75, 0.8 * math.sin(1.3 * t)])
        vel = np.array([0.3 * math.cos(t), 0.4 * t, 0.0, 1.04 * math.cos(1.3 * t)])
        acc = np.array([-0.3 * math.sin(t), 0.4, 0.0, -1.352 * math.sin(1.3 * t)])
        partner = np.array([*rng.normal(0, 5, 2), 49.0, rng.normal(0, 1)])
        robot = TABLE.robot_wrench(pose, acc, vel, partner)
        _grasp_pose, grasp_vel = TABLE.partner_grasp(pose, vel)
        power = (
            robot[:2] @ vel[:2]
            + robot[3] * vel[3]
            + partner[:2] @ grasp_vel[:2]
            + partner[3] * vel[3]
        )
        work += power * dt
        h = 0.6
        c, s = math.cos(pose[3]), math.sin(pose[3])
        vc = vel[:2] + h * vel[3] * np.array([-s, c])
        energy.append(0.5 * 10.0 * vc @ vc + 0.5 * TABLE.params.yaw_inertia_center * vel[3] ** 2)
    assert work == pytest.approx(energy[-1] - energy[0], rel=1e-3)
