"""From V to Xd: integration, and the bumpless hand-over between planners."""

import math

import numpy as np

from cocarry.planning import DesiredTrajectory, TemplateTrajectory


def test_constant_walk_turn_draws_a_circle():
    period = 0.005
    traj = TemplateTrajectory(20.0, period)
    traj.reset(DesiredTrajectory.at_rest(np.array([0.0, 0.0, 0.8, 0.0])))
    v, w = 0.4, 0.5
    for _ in range(int(20.0 / period)):
        s = traj.step(np.array([v, 0.0, w]))
    # Steady state: a circle of radius v / w about (0, v / w) (the start transient shifts it).
    r = v / w
    ends = []
    for _ in range(int(2 * math.pi / w / period)):
        s = traj.step(np.array([v, 0.0, w]))
        ends.append(s.position[:2].copy())
    ends = np.array(ends)
    center = ends.mean(axis=0)
    np.testing.assert_allclose(np.linalg.norm(ends - center, axis=1), r, rtol=2e-3)
    assert s.position[2] == 0.8  # the vertical axis is not moved by the template
    np.testing.assert_allclose(np.linalg.norm(s.velocity[:2]), v, rtol=1e-6)


def test_hand_over_keeps_xd_and_its_derivatives_continuous():
    period = 0.005
    a = TemplateTrajectory(5.0, period)
    a.reset(DesiredTrajectory.at_rest(np.array([1.0, 2.0, 0.8, 0.3])))
    for _ in range(150):  # mid-transient: velocity and acceleration both non-zero
        last = a.step(np.array([0.4, 0.1, 0.3]))
    b = TemplateTrajectory(5.0, period)
    b.reset(last)
    nxt_a = a.step(np.array([0.4, 0.1, 0.3]))
    nxt_b = b.step(np.array([0.4, 0.1, 0.3]))
    np.testing.assert_allclose(nxt_b.position, nxt_a.position, atol=1e-12)
    np.testing.assert_allclose(nxt_b.velocity, nxt_a.velocity, atol=1e-12)
    np.testing.assert_allclose(nxt_b.acceleration, nxt_a.acceleration, atol=1e-12)
