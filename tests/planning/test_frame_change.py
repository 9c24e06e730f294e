"""The change of frame of III.A under rotation."""

import math

import numpy as np
import pytest

from cocarry.planning.frame_change import (
    local_to_world_acceleration,
    local_to_world_velocity,
    world_to_local_velocity,
)


@pytest.mark.parametrize(
    ("yaw", "local", "world"),
    [
        (0.0, (1.0, 0.0, 0.2), (1.0, 0.0, 0.0, 0.2)),
        (math.pi / 2, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0)),
        (math.pi / 2, (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0, 0.0)),
        (math.pi, (0.5, 0.2, -0.3), (-0.5, -0.2, 0.0, -0.3)),
    ],
)
def test_rotation(yaw, local, world):
    np.testing.assert_allclose(local_to_world_velocity(np.array(local), yaw), world, atol=1e-12)
    np.testing.assert_allclose(world_to_local_velocity(np.array(world), yaw), local, atol=1e-12)


def test_acceleration_is_the_derivative_of_the_rotated_velocity():
    def v_local(t):
        return np.array([0.3 + 0.1 * t, 0.05 * math.sin(t), 0.4 * math.cos(t)])

    def a_local(t):
        return np.array([0.1, 0.05 * math.cos(t), -0.4 * math.sin(t)])

    def yaw(t):
        return 0.2 + 0.4 * math.sin(t)  # the integral of the angular component

    h = 1e-6
    for t in (0.0, 0.7, 2.0):
        numeric = (
            local_to_world_velocity(v_local(t + h), yaw(t + h))
            - local_to_world_velocity(v_local(t - h), yaw(t - h))
        ) / (2 * h)
        np.testing.assert_allclose(
            local_to_world_acceleration(v_local(t), a_local(t), yaw(t)), numeric, atol=1e-6
        )


def test_the_integrator_applies_the_frame_change_it_documents():
    """TemplateTrajectory inlines the frame change on floats: it must agree with the
    reference functions above at every step, through a turning, accelerating transient."""
    from cocarry.planning import DesiredTrajectory, TemplateTrajectory

    traj = TemplateTrajectory(4.0, 0.005)
    traj.reset(DesiredTrajectory.at_rest(np.array([0.3, -0.2, 0.8, 0.4])))
    for k in range(600):
        template = np.array([0.4, 0.1, 0.5]) if k < 300 else np.array([-0.2, 0.0, -0.3])
        sample = traj.step(template)
        yaw = float(sample.position[3])
        v_local, a_local = traj.filter.output, traj.filter.rate
        np.testing.assert_allclose(
            sample.velocity, local_to_world_velocity(v_local, yaw), atol=1e-12
        )
        np.testing.assert_allclose(
            sample.acceleration, local_to_world_acceleration(v_local, a_local, yaw), atol=1e-12
        )
