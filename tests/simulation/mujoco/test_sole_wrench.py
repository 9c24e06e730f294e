"""The sole force-torque sensors read the floor's reaction; the feet-floor contact settings."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco.humanoid_host import FOOT_CONTACT_GEOMS, HumanoidHost
from cocarry.simulation.mujoco.mujoco_parameters import HumanoidHostParameters


# slow: about 2 s of wall time
def test_standing_the_soles_carry_the_robot_and_its_share_of_the_table() -> None:
    host = HumanoidHost()
    host.run(1.0)
    soles = host.last_sole_wrenches
    robot_weight = float(np.sum(host.robot.model.body_mass)) * 9.81
    # the partner's hands carry half of the table (weight_share 0.5)
    expected = robot_weight + 0.5 * host.parameters.table.mass_kg * 9.81
    total = soles["left"].normal_n + soles["right"].normal_n
    assert total == pytest.approx(expected, rel=0.03)
    for side in ("left", "right"):
        assert soles[side].in_contact
        # the centre of pressure lies on the 0.21 x 0.13 m sole
        x, y = soles[side].cop_local
        assert abs(x) < 0.105 and abs(y) < 0.065
    # the contact-based reaction agrees with the sensors (the ground truth)
    model, data = host.model, host.data
    geoms = {host.scene.model.geom(f"{s}_foot").id: s for s in ("left", "right")}
    from_contacts = {"left": 0.0, "right": 0.0}
    wrench = np.zeros(6)
    for i in range(data.ncon):
        contact = data.contact[i]
        side = geoms.get(contact.geom1, geoms.get(contact.geom2))
        if side is not None:
            mujoco.mj_contactForce(model, data, i, wrench)
            from_contacts[side] += float(contact.frame.reshape(3, 3)[:, 2] @ wrench[:3])
    for side in ("left", "right"):
        assert soles[side].normal_n == pytest.approx(from_contacts[side], rel=0.03, abs=5.0)


def test_feet_floor_contact_settings_are_applied() -> None:
    parameters = HumanoidHostParameters(foot_contact_time_constant_s=0.004, friction_impratio=5.0)
    host = HumanoidHost(parameters)
    for name in FOOT_CONTACT_GEOMS:
        assert host.model.geom(name).solref[0] == pytest.approx(0.004)
    assert host.model.opt.impratio == pytest.approx(5.0)


def test_a_contact_stiffer_than_the_timestep_allows_raises() -> None:
    with pytest.raises(InvalidParameter, match="foot_contact_time_constant_s"):
        HumanoidHostParameters(foot_contact_time_constant_s=0.001)
