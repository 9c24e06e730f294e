"""Visual-only additions to the scene for a scenario: its walls and the partner's body."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import mujoco

from cocarry.scene.human_parameters import HumanParameters
from cocarry.simulation.mujoco.partner_figure import FIGURE_ROOT, PartnerFigure
from cocarry.world.wall import Wall

WALL_HEIGHT_M = 1.0
WALL_RGBA = (0.75, 0.72, 0.65, 0.55)
#: The mocap body at the partner's feet; the figure faces its -x (towards the table when the
#: frame's yaw is the table's).
PARTNER_BODY = FIGURE_ROOT
#: The statue's body is this far behind its hands [m]: the partner model's default.
STATUE_HANDS_OFFSET_M = HumanParameters().footprint_offset_m


def scenario_scene_editor(
    walls: Sequence[Wall],
    partner_body: bool = True,
    partner_figure: PartnerFigure | None = None,
) -> Callable[[mujoco.MjSpec], None]:
    """An ``MjSpec`` edit adding the walls (boxes) and the partner's body, collision-free.

    Walls and the partner's body are for rendering only (``contype = conaffinity = 0``, no
    mass): collisions with walls are checked on footprints by :class:`WorldMap`, as in the
    dyad simulator, so the two backends count them the same way.

    The partner's body is the example-robot-data human (:class:`PartnerFigure`), rooted at the
    mocap body :data:`PARTNER_BODY`:

    * with ``partner_figure``, articulated: one mocap body per segment, posed each tick by
      ``partner_figure.pose`` (after ``partner_figure.bind(model)``);
    * else, if ``partner_body``, a statue standing :data:`STATUE_HANDS_OFFSET_M` behind the
      scene's partner hands (``partner_hands``, at their height), moved by setting the
      position and yaw of :data:`PARTNER_BODY` alone.
    """

    def edit(spec: mujoco.MjSpec) -> None:
        world = spec.worldbody
        for i, wall in enumerate(walls):
            cx, cy = wall.center
            half = wall.angle / 2
            world.add_geom(
                name=f"wall_{i}",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[wall.length / 2 + wall.thickness / 2, wall.thickness / 2, WALL_HEIGHT_M / 2],
                pos=[cx, cy, WALL_HEIGHT_M / 2],
                quat=[math.cos(half), 0.0, 0.0, math.sin(half)],
                rgba=list(WALL_RGBA),
                contype=0,
                conaffinity=0,
                group=1,
            )
        if partner_figure is not None:
            partner_figure.add_articulated(spec)
        elif partner_body:
            # the hands' height: the table's partner end (the hands' body is at the origin,
            # moved by its joints)
            height = float(spec.body("table").pos[2] + spec.site("table_partner_end").pos[2])
            hands = [
                (-STATUE_HANDS_OFFSET_M, float(spec.geom(f"partner_hand_{side}").pos[1]), height)
                for side in ("left", "right")
            ]
            PartnerFigure().add_statue(spec, hands[0], hands[1])

    return edit
