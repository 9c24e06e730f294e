"""No hidden force: every force in the scene is a listed body, actuator, contact or weld."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cocarry.scenario import load_scenario
from cocarry.simulation.mujoco import HumanoidHost
from cocarry.simulation.mujoco.force_audit import ForceAudit
from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator


@pytest.fixture(scope="module")
def audited_run():
    # start-up (the table on its stand, then on the partner's hands), the stand taken away,
    # the admittance engaged and the first steps: every 10th tick audited
    scenario = dataclasses.replace(load_scenario("straight_walk"), duration_s=4.0)
    sim = MujocoSimulator(scenario)
    host = sim.host
    audit = ForceAudit(host.scene, host.robot.actuated_joints)
    results = []
    while not sim.done:
        sim.step()
        if sim.step_index % 10 == 0:
            weight = host.partner.hands_weight_n
            logged = host.partner.last_wrench_joint + np.array([0.0, 0.0, weight, 0, 0, 0])
            results.append((sim.time_s, audit.audit(host.data), logged))
    return sim, results


def test_no_unlisted_force_in_a_run(audited_run) -> None:
    sim, results = audited_run
    assert sim.failure is None
    assert sim.host.support.removed
    for t, result, _ in results:
        assert result.unlisted == [], f"t={t:.3f} s"
        # the listed forces explain the motion: M qacc + c = sum of them
        assert result.residual < 1e-6, f"t={t:.3f} s: residual {result.residual}"
        assert result.over_limit == [], f"t={t:.3f} s"


def test_the_partner_wrench_logged_is_the_one_applied(audited_run) -> None:
    sim, results = audited_run
    for t, result, logged in results:
        # the arms' motors: exactly the logged forces (the same inputs)
        np.testing.assert_allclose(result.partner_wrench_joint[:4], logged[:4], atol=1e-9)
        # the grip's servos depend on the state, recomputed here
        assert np.all(np.abs(result.partner_wrench_joint[4:] - logged[4:]) < 0.5), f"t={t}"
    frame = sim.frame()
    for column in ("Fh_x", "Fh_y", "Fh_z", "Fh_yaw", "Fh_pitch", "Fh_roll", "partner_saturated"):
        assert np.isfinite(frame[column]).all()
    limits = sim.host.parameters.partner
    assert frame["Fh_pitch"].abs().max() <= limits.torque_limit_pitch_nm + 1e-9
    assert frame["Fh_roll"].abs().max() <= limits.torque_limit_roll_nm + 1e-9
    # after the partner's grasp the partner carries about half the table
    late = frame[frame["t"] > 3.0]
    weight = sim.scenario.table.mass_kg * 9.80665
    assert late["Fh_z"].mean() == pytest.approx(0.5 * weight, rel=0.25)


def test_the_audit_finds_a_hidden_force() -> None:
    host = HumanoidHost()
    audit = ForceAudit(host.scene, host.robot.actuated_joints)
    host.run(0.05)
    assert audit.audit(host.data).unlisted == []
    table = host.scene.body_id("table")
    host.data.xfrc_applied[table, 3:] = [0.0, 5.0, 0.0]  # a tilt hold
    found = audit.audit(host.data)
    assert any("xfrc_applied" in item and "table" in item for item in found.unlisted)
    assert found.residual > 1.0
    host.data.xfrc_applied[:] = 0.0
    host.data.qfrc_applied[0] = 3.0
    assert any("qfrc_applied" in item for item in audit.audit(host.data).unlisted)
