"""The stand the table's partner end rests on at start-up, taken away once the partner holds it."""

from __future__ import annotations

import mujoco
import numpy as np

from cocarry.simulation.mujoco.humanoid_model import HumanoidModel
from cocarry.simulation.mujoco.table_grasp import TABLE_BODY

SUPPORT_BODY = "table_support"
SUPPORT_GEOM = "table_support_top"
#: Where the stand goes once taken away: below the floor, out of every contact [m].
AWAY_HEIGHT_M = -10.0


class TableSupport:
    """A stand (a mocap body with a contact box) under the table's partner end.

    At start-up the table is where a real one would be: its robot end in the robot's hands,
    its partner end resting on the stand (the robot's wrists then carry about half its
    weight, which is what its sensors measure for the mass estimate). The stand's top is
    frictionless (a contact with a normal force only, as a trolley on free casters): it
    carries the end's weight and no horizontal force, so that while the robot estimates the
    mass the horizontal force at its wrists is zero in truth, which is what the safety
    supervisor's tare assumes (with friction, the hands' hold pulled 45 N against the
    stand and the tare took that for a sensor offset). From ``removal_s`` the
    stand is lowered at ``lowering_speed_m_s`` by ``lowering_m`` (the table's partner end is
    then the partner's hands' alone), then carried away.

    Args:
        humanoid: The loaded scene.
        removal_s: When the lowering starts [s].
        lowering_speed_m_s: Lowering speed [m/s].
        lowering_m: How far it is lowered before it is carried away [m].
    """

    def __init__(
        self,
        humanoid: HumanoidModel,
        removal_s: float,
        lowering_speed_m_s: float = 0.2,
        lowering_m: float = 0.1,
    ) -> None:
        model = humanoid.model
        self._model = model
        self._table = humanoid.body_id(TABLE_BODY)
        self._end = humanoid.site_id("table_partner_end")
        self._mocap = int(model.body_mocapid[humanoid.body_id(SUPPORT_BODY)])
        geom = model.geom(SUPPORT_GEOM)
        self.geom = int(geom.id)
        # the stand's contact is the stand's alone: normal force only (condim 1), chosen over
        # the table top's by priority
        model.geom_condim[self.geom] = 1
        table_geom = int(model.body_geomadr[self._table])
        model.geom_priority[self.geom] = int(model.geom_priority[table_geom]) + 1
        self._half_x = float(geom.size[0])
        self.removal_s = removal_s
        self._speed = lowering_speed_m_s
        self._lowering = lowering_m
        self._top_world = np.zeros(3)
        self.removed = False

    def place(self, data: mujoco.MjData) -> None:
        """Put the stand under the table's partner end, its top on the table's bottom face."""
        mujoco.mj_kinematics(self._model, data)
        rotation = data.xmat[self._table].reshape(3, 3)
        thickness = float(self._model.geom_size[self._model.body_geomadr[self._table]][2])
        end = data.site_xpos[self._end]
        self._top_world = end - rotation @ np.array([self._half_x, 0.0, thickness])
        data.mocap_pos[self._mocap] = self._top_world
        data.mocap_quat[self._mocap] = data.xquat[self._table]
        self.removed = False

    def step(self, data: mujoco.MjData, time_s: float) -> None:
        """Move the stand for time ``time_s`` [s] (lowered, then away)."""
        if self.removed or time_s < self.removal_s:
            return
        lowered = self._speed * (time_s - self.removal_s)
        if lowered >= self._lowering:
            data.mocap_pos[self._mocap] = [0.0, 0.0, AWAY_HEIGHT_M]
            self.removed = True
            return
        data.mocap_pos[self._mocap] = self._top_world - np.array([0.0, 0.0, lowered])
