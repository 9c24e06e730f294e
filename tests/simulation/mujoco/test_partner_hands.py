"""The partner's hands: a body on the table end, force-limited arms, the stand at start-up."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco import HumanoidHost, HumanoidHostParameters


def test_the_arms_wrench_is_limited_and_the_saturation_reported() -> None:
    host = HumanoidHost()
    limits = host.parameters.partner
    host.run(0.1)
    assert not host.partner.saturated
    # a pull far beyond a person's: the arms give their limit, no more
    host.partner.apply_force(np.array([500.0, 0.0, 500.0]), 100.0)
    host.step()
    applied = host.partner.last_wrench_joint
    assert host.partner.saturated
    assert applied[0] == pytest.approx(limits.force_limit_xy_n)
    assert applied[2] + host.partner.hands_weight_n == pytest.approx(limits.force_limit_z_n)
    assert applied[3] == pytest.approx(limits.torque_limit_yaw_nm)
    assert not np.any(host.data.xfrc_applied)


def test_the_stand_is_taken_away_and_the_table_held() -> None:
    host = HumanoidHost(HumanoidHostParameters(support_removal_s=0.2))
    table = host.scene.body_id("table")
    start = float(host.data.xpos[table][2])
    host.run(0.15)
    assert not host.support.removed
    host.run(1.0)
    assert host.support.removed
    # the partner's impedance and the robot's hands hold it without the stand
    assert abs(float(host.data.xpos[table][2]) - start) < 0.03


def test_invalid_partner_limit_names_the_key() -> None:
    with pytest.raises(InvalidParameter, match=r"partner\.torque_limit_pitch_nm"):
        HumanoidHostParameters.from_dict({"partner": {"torque_limit_pitch_nm": 0.0}})
