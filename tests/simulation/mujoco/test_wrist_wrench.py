"""Static test: the wrench reconstructed at X from the wrist sensors matches the applied forces."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.simulation.mujoco import HumanoidHost


def test_static_wrench_at_x_matches_the_applied_forces() -> None:
    host = HumanoidHost()
    data, scene = host.data, host.scene
    mass = host.parameters.table.mass_kg
    gravity_world = host.model.opt.gravity.copy()
    # the partner pulls the table end 4 cm forward and 3 cm to the right of where it is:
    # a known, non-trivial wrench (its grip also holds the table level, within its limits)
    position, yaw = host.partner.end_pose(data)
    host.partner.set_target(position + np.array([0.04, -0.03, 0.0]), yaw + 0.05)
    host.run(3.0)
    samples = []
    partner = []
    for _ in range(40):
        host.step()
        samples.append(host.wrench_estimator.estimate(data))
        partner.append((host.partner.last_force_world, host.partner.last_torque_world))
    table = scene.body_id("table")
    assert np.linalg.norm(data.cvel[table]) < 5e-3, "the table must be at rest"
    force = np.mean([w.force_world for w in samples], axis=0)
    torque = np.mean([w.torque_world for w in samples], axis=0)
    force_partner = np.mean([f for f, _ in partner], axis=0)
    torque_partner = np.mean([t for _, t in partner], axis=0)
    assert abs(force_partner[0]) > 5.0
    assert abs(force_partner[1]) > 1.0
    x_world = samples[-1].position_x_world
    end = data.site_xpos[scene.site_id("table_partner_end")]
    com = data.xipos[table]
    # static balance of the table: hands + partner + gravity = 0, moments about X
    expected_force = -(force_partner + mass * gravity_world)
    expected_torque = -(
        torque_partner
        + np.cross(end - x_world, force_partner)
        + np.cross(com - x_world, mass * gravity_world)
    )
    np.testing.assert_allclose(force, expected_force, atol=0.3)
    np.testing.assert_allclose(torque, expected_torque, atol=0.3)
    # the planar wrench's fourth component is the torque about z (averaged: a partner's
    # pull leaves a micro-vibration of the grasp, a few N at 23 Hz, docs/mujoco.md)
    planar_tz = np.mean([w.planar()[3] for w in samples])
    assert planar_tz == pytest.approx(expected_torque[2], abs=0.3)
