"""Visual-only additions to the scene for a scenario: its walls and the partner's body."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import mujoco

from cocarry.simulation.world.wall import Wall

WALL_HEIGHT_M = 1.0
WALL_RGBA = (0.75, 0.72, 0.65, 0.55)
PARTNER_BODY = "partner_body"
# A simple standing person: legs, torso and head capsules, 1.7 m tall, facing -x of its frame
# (towards the table when the table points along +x from the robot).
_PERSON_GEOMS = (
    ("partner_legs", mujoco.mjtGeom.mjGEOM_CAPSULE, (0.11, 0.40, 0.0), (0.0, 0.0, 0.50)),
    ("partner_torso", mujoco.mjtGeom.mjGEOM_CAPSULE, (0.17, 0.22, 0.0), (0.0, 0.0, 1.20)),
    ("partner_head", mujoco.mjtGeom.mjGEOM_SPHERE, (0.11, 0.0, 0.0), (0.0, 0.0, 1.60)),
)


def scenario_scene_editor(
    walls: Sequence[Wall], partner_body: bool = True
) -> Callable[[mujoco.MjSpec], None]:
    """An ``MjSpec`` edit adding the walls (boxes) and a mocap partner body, collision-free.

    Walls and the partner's body are for rendering only (``contype = conaffinity = 0``):
    collisions with walls are checked on footprints by :class:`WorldMap`, as in the dyad
    simulator, so the two backends count them the same way.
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
        if partner_body:
            body = world.add_body(name=PARTNER_BODY, mocap=True)
            for name, kind, size, pos in _PERSON_GEOMS:
                body.add_geom(
                    name=name,
                    type=kind,
                    size=list(size),
                    pos=list(pos),
                    rgba=[0.25, 0.4, 0.75, 1.0],
                    contype=0,
                    conaffinity=0,
                    group=1,
                )

    return edit
