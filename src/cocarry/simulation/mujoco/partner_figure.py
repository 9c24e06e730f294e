"""The partner's visual body: the example-robot-data human posed each tick on the partner's hands.

The figure is ``models/human/human.xml`` (derived from ``human.urdf`` by
``models/human/convert.py``), added to the scene's ``MjSpec`` as visual-only bodies: every
geom has ``contype = conaffinity = 0``, group 1 and no mass, and every body is a mocap body
(or, for the statue, a jointless child of one), so the simulated system — robot and table — is
the same with and without the figure.

Posing is kinematic and analytic, from what the simulator knows each control tick:

* the root is at the partner's body position, facing ``facing_yaw_rad``; the torso and head
  stand upright;
* each arm reaches its hand's grip point (``{side}_grip``) to the given hand position with a
  two-link inverse kinematics (shoulder and elbow) in the plane holding the target and an
  "elbows down, back and out" direction; out of reach, the arm points straight at it;
* the legs swing with a sinusoidal gait whose phase advances with the walked distance: the
  step length and cadence follow the walking speed (``S = S_max sqrt(v / v_ref)``, the step
  rate ``v / 2S``), the swing knee bends, the feet stay level and the pelvis drops so that
  the lower foot is on the floor; standing still (the speed under
  :data:`STANDING_SPEED_M_S`), the legs are straight.

The joint angles go into the asset's own ``MjModel`` (its free root joint and hinges), whose
``mj_kinematics`` gives every segment's world pose, copied to the scene's mocap bodies.
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np

from cocarry.simulation.mujoco.errors import MujocoModelError
from cocarry.simulation.mujoco.humanoid_model import models_dir

#: The figure's asset, relative to the models folder.
HUMAN_MODEL_FILE = "human/human.xml"
#: The mocap body at the partner's feet (the figure faces its -x): the scene's partner body.
FIGURE_ROOT = "partner_body"
#: Prefix of the figure's bodies, geoms and meshes in the scene.
FIGURE_PREFIX = "partner_"
SIDES = ("left", "right")

# Gait (see the module docstring).
#: Longest step [m] (heel to heel), reached at :data:`STEP_SPEED_M_S`.
MAX_STEP_M = 0.55
#: Walking speed [m/s] above which the step length stays :data:`MAX_STEP_M`.
STEP_SPEED_M_S = 1.0
#: Below this speed [m/s] the figure stands (straight legs).
STANDING_SPEED_M_S = 0.03
#: Knee flexion [rad] at mid-swing for the longest step (scaled with the step length).
MAX_SWING_KNEE_RAD = 0.9
#: Time constant [s] of the low-pass filter of the walking speed.
SPEED_FILTER_S = 0.2
#: The walking direction (forward or backward) flips when the figure clearly moves the other
#: way: the displacement along its facing direction beyond this share of the displacement.
DIRECTION_HYSTERESIS = 0.2
# Elbow hint in the pelvis frame (ISB axes: X forward, Y up, Z right), with Z pointing out of
# the body: the plane of each arm holds the target and this direction.
ELBOW_HINT_ISB = (-0.4, -1.0, 0.6)

# Scene colours by segment.
SHIRT_RGBA = (0.25, 0.4, 0.75, 1.0)
TROUSERS_RGBA = (0.22, 0.24, 0.32, 1.0)
SKIN_RGBA = (0.85, 0.65, 0.5, 1.0)
SHOES_RGBA = (0.12, 0.1, 0.09, 1.0)
_SEGMENT_RGBA = {
    "pelvis": TROUSERS_RGBA,
    "upperleg": TROUSERS_RGBA,
    "lowerleg": TROUSERS_RGBA,
    "foot": SHOES_RGBA,
    "abdomen": SHIRT_RGBA,
    "thorax": SHIRT_RGBA,
    "clavicle": SHIRT_RGBA,
    "upperarm": SHIRT_RGBA,
    "lowerarm": SHIRT_RGBA,
    "head": SKIN_RGBA,
    "hand": SKIN_RGBA,
}

Vector = tuple[float, float, float] | np.ndarray


def human_model_path() -> Path:
    """Absolute path of the figure's asset; raises if it was not generated."""
    path = models_dir() / HUMAN_MODEL_FILE
    if not path.is_file():
        raise MujocoModelError(
            f"{path} not found: run `uv run python models/human/convert.py` to generate it"
        )
    return path


def _segment_rgba(body: str) -> tuple[float, float, float, float]:
    segment = body.rsplit("_", 1)[-1]
    if segment not in _SEGMENT_RGBA:
        raise MujocoModelError(f"no colour for the figure's segment {body!r}")
    return _SEGMENT_RGBA[segment]


class PartnerFigure:
    """The human figure of the partner: added to a scene spec, posed every control tick.

    Use, in a scene: :meth:`add_articulated` to the ``MjSpec``, :meth:`bind` to the compiled
    model, then :meth:`pose` each tick. :meth:`add_statue` instead adds a rigid figure holding
    fixed hand positions, moved by its root mocap body alone.

    Args:
        path: The asset (default: ``models/human/human.xml``).
    """

    def __init__(self, path: Path | None = None) -> None:
        self.path = human_model_path() if path is None else Path(path)
        if not self.path.is_file():
            raise MujocoModelError(f"{self.path} not found: run models/human/convert.py")
        try:
            self._spec = mujoco.MjSpec.from_file(str(self.path))
            self.model = self._spec.compile()
        except ValueError as exc:
            raise MujocoModelError(f"{self.path}: {exc}") from exc
        self.data = mujoco.MjData(self.model)
        model = self.model
        if model.nmocap or model.jnt_type[0] != mujoco.mjtJoint.mjJNT_FREE:
            raise MujocoModelError(f"{self.path}: expected a free root joint and no mocap body")
        #: The asset's bodies, in order, without the world: one scene body each.
        self.segments: tuple[str, ...] = tuple(
            mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or ""
            for b in range(1, model.nbody)
        )
        self._standing_height = float(model.qpos0[2])
        self._base_quat = tuple(float(v) for v in model.qpos0[3:7])
        # hip to knee, knee to ankle
        self._thigh = float(np.linalg.norm(self._body_pos("left_lowerleg")))
        self._shank = float(np.linalg.norm(self._body_pos("left_foot")))
        self._leg_length = self._thigh + self._shank
        # arms: shoulder in the pelvis frame (joints at 0), link lengths, forearm offset
        self._arms: list[tuple[tuple[float, float, float], float, float, float, float]] = []
        for side in SIDES:
            upper = self._body_pos(f"{side}_lowerarm")
            fore = self._body_pos(f"{side}_hand") + self._site_pos(f"{side}_grip")
            if abs(upper[0]) > 1e-9 or abs(upper[2]) > 1e-9 or upper[1] >= 0.0:
                raise MujocoModelError(f"{self.path}: the {side} upper arm must lie along -Y")
            shoulder = self._standing_point(f"{side}_upperarm")
            self._arms.append(
                (
                    shoulder,
                    float(-upper[1]),
                    float(math.hypot(fore[0], fore[1])),
                    # the grip is ahead of the forearm's axis by this angle
                    math.atan2(float(fore[0]), float(-fore[1])),
                    1.0 if shoulder[2] > 0.0 else -1.0,  # ISB Z out of the body
                )
            )
        # qpos addresses and axis signs of the values _solve computes, in its order: the root,
        # each leg's hip, knee and ankle about +Z, each arm's shoulder Z, X, Y and elbow Z
        addresses = list(range(7))
        signs = [1.0] * 7
        hinges = [("hip_Z", 2), ("knee_Z", 2), ("ankle_Z", 2)]
        hinges += [("shoulder_Z", 2), ("shoulder_X", 0), ("shoulder_Y", 1), ("elbow_Z", 2)]
        for group in (hinges[:3], hinges[3:]):
            for side in SIDES:
                for suffix, axis in group:
                    address, sign = self._hinge(f"{side}_{suffix}", axis)
                    addresses.append(address)
                    signs.append(sign)
        self._addresses = np.array(addresses, dtype=int)
        self._signs = np.array(signs)
        self._scene_root: int | None = None
        self._scene_segments: slice | np.ndarray | None = None
        self.reset()

    # --- asset reading -------------------------------------------------------------------

    def _body_pos(self, name: str) -> np.ndarray:
        body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, name)
        if body < 0:
            raise MujocoModelError(f"{self.path}: no body {name!r}")
        return np.array(self.model.body_pos[body], dtype=float)

    def _site_pos(self, name: str) -> np.ndarray:
        site = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
        if site < 0:
            raise MujocoModelError(f"{self.path}: no site {name!r} (regenerate the asset)")
        return np.array(self.model.site_pos[site], dtype=float)

    def _standing_point(self, body: str) -> tuple[float, float, float]:
        """A body's origin in the pelvis frame (ISB axes) with every joint at 0."""
        data = self.data
        data.qpos[:] = 0.0
        data.qpos[3] = 1.0
        mujoco.mj_kinematics(self.model, data)
        point = data.xpos[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, body)]
        return (float(point[0]), float(point[1]), float(point[2]))

    def _hinge(self, name: str, axis: int) -> tuple[int, float]:
        """qpos address and sign of the hinge ``name``, about the ISB ``axis`` (+1 or -1)."""
        joint = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if joint < 0:
            raise MujocoModelError(f"{self.path}: no joint {name!r}")
        direction = self.model.jnt_axis[joint]
        if abs(abs(float(direction[axis])) - 1.0) > 1e-9:
            raise MujocoModelError(f"{self.path}: joint {name!r} is not about axis {axis}")
        return int(self.model.jnt_qposadr[joint]), float(direction[axis])

    # --- scene building ------------------------------------------------------------------

    def _add_meshes(self, spec: mujoco.MjSpec) -> None:
        mesh_dir = self.path.parent / (self._spec.meshdir or "")
        for mesh in self._spec.meshes:
            spec.add_mesh(
                name=FIGURE_PREFIX + mesh.name,
                file=str((mesh_dir / mesh.file).resolve()),
                scale=list(mesh.scale),
            )

    def _add_geoms(self, target: mujoco.MjsBody, segment: str) -> None:
        source = self._spec.body(segment)
        rgba = list(_segment_rgba(segment))
        for geom in source.geoms:
            target.add_geom(
                name=FIGURE_PREFIX + geom.name,
                type=mujoco.mjtGeom.mjGEOM_MESH,
                meshname=FIGURE_PREFIX + geom.meshname,
                pos=list(geom.pos),
                quat=list(geom.quat),
                rgba=rgba,
                contype=0,
                conaffinity=0,
                group=1,
                density=0.0,
            )

    def add_articulated(self, spec: mujoco.MjSpec) -> None:
        """Add the root mocap body and one mocap body per segment, posed by :meth:`pose`."""
        self._add_meshes(spec)
        spec.worldbody.add_body(name=FIGURE_ROOT, mocap=True)
        for segment in self.segments:
            body = spec.worldbody.add_body(name=FIGURE_PREFIX + segment, mocap=True)
            self._add_geoms(body, segment)

    def add_statue(
        self, spec: mujoco.MjSpec, left_hand_root: Vector, right_hand_root: Vector
    ) -> None:
        """Add a rigid figure on the root mocap body, standing and reaching fixed hands.

        Moving the root mocap body alone (position on the floor, yaw; the figure faces its -x)
        moves the whole figure.

        Args:
            spec: The scene.
            left_hand_root: Where the left hand holds [m], in the root body's frame.
            right_hand_root: Where the right hand holds [m], in the root body's frame.
        """
        self._add_meshes(spec)
        root = spec.worldbody.add_body(name=FIGURE_ROOT, mocap=True)
        self.reset()
        self._solve(0.0, 0.0, math.pi, left_hand_root, right_hand_root, 0.0, 0.0)
        for index, segment in enumerate(self.segments, start=1):
            body = root.add_body(
                name=FIGURE_PREFIX + segment,
                pos=[float(v) for v in self.data.xpos[index]],
                quat=[float(v) for v in self.data.xquat[index]],
            )
            self._add_geoms(body, segment)

    def bind(self, model: mujoco.MjModel) -> None:
        """Find the mocap bodies :meth:`add_articulated` added in the compiled scene ``model``."""

        def mocap(name: str) -> int:
            body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
            if body < 0 or model.body_mocapid[body] < 0:
                raise MujocoModelError(
                    f"the scene has no mocap body {name!r}: add the figure with add_articulated"
                )
            return int(model.body_mocapid[body])

        self._scene_root = mocap(FIGURE_ROOT)
        ids = [mocap(FIGURE_PREFIX + segment) for segment in self.segments]
        first = ids[0]
        consecutive = ids == list(range(first, first + len(ids)))
        self._scene_segments = (
            slice(first, first + len(ids)) if consecutive else np.array(ids, dtype=int)
        )

    # --- posing --------------------------------------------------------------------------

    def reset(self) -> None:
        """Forget the walking state: the next :meth:`pose` starts standing."""
        self._last_time_s: float | None = None
        self._last_xy = (0.0, 0.0)
        self._speed_m_s = 0.0
        self._phase = 0.0
        self._direction = 1.0

    def pose(
        self,
        data: mujoco.MjData,
        body_xy: Vector | tuple[float, float],
        facing_yaw_rad: float,
        left_hand_world: Vector,
        right_hand_world: Vector,
        time_s: float,
    ) -> None:
        """Pose the figure in the scene's ``data`` (its mocap bodies), for this control tick.

        Deterministic: the same calls give the same poses. The gait state advances with the
        distance walked since the previous call (:meth:`reset` forgets it).

        Args:
            data: The scene's data (of the model given to :meth:`bind`).
            body_xy: The partner's body position on the floor [m], world frame.
            facing_yaw_rad: The direction the partner faces [rad] (towards the table).
            left_hand_world: Where the left hand holds [m] (its grip point), world frame.
            right_hand_world: Where the right hand holds [m], world frame.
            time_s: The simulated time [s] (non-decreasing between calls).
        """
        if self._scene_segments is None or self._scene_root is None:
            raise MujocoModelError("PartnerFigure.pose before bind(model)")
        x, y = float(body_xy[0]), float(body_xy[1])
        yaw = float(facing_yaw_rad)
        self._advance_gait(x, y, yaw, float(time_s))
        self._solve(x, y, yaw, left_hand_world, right_hand_world, self._phase, self._speed_m_s)
        fk = self.data
        data.mocap_pos[self._scene_segments] = fk.xpos[1:]
        data.mocap_quat[self._scene_segments] = fk.xquat[1:]
        half = 0.5 * (yaw - math.pi)
        data.mocap_pos[self._scene_root] = (x, y, 0.0)
        data.mocap_quat[self._scene_root] = (math.cos(half), 0.0, 0.0, math.sin(half))

    def grip_world(self, side: str) -> np.ndarray:
        """World position [m] of the ``side`` hand's grip point in the last pose."""
        site = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, f"{side}_grip")
        if site < 0:
            raise MujocoModelError(f"no hand {side!r}: one of {SIDES}")
        return self.data.site_xpos[site].copy()

    def _advance_gait(self, x: float, y: float, yaw: float, time_s: float) -> None:
        last = self._last_time_s
        if last is not None and time_s < last:
            raise MujocoModelError(f"time went back from {last} s to {time_s} s: reset() first")
        dx, dy = x - self._last_xy[0], y - self._last_xy[1]
        self._last_xy = (x, y)
        self._last_time_s = time_s
        if last is None or time_s == last:
            return
        dt = time_s - last
        distance = math.hypot(dx, dy)
        forward = dx * math.cos(yaw) + dy * math.sin(yaw)
        if forward * self._direction < -DIRECTION_HYSTERESIS * distance:
            self._direction = -self._direction
        self._speed_m_s += dt / (SPEED_FILTER_S + dt) * (distance / dt - self._speed_m_s)
        speed = max(self._speed_m_s, STANDING_SPEED_M_S)
        step = MAX_STEP_M * math.sqrt(min(speed / STEP_SPEED_M_S, 1.0))
        # one gait cycle is two steps
        self._phase = (self._phase + self._direction * math.pi * speed / step * dt) % (
            2.0 * math.pi
        )

    def _solve(
        self,
        x: float,
        y: float,
        yaw: float,
        left_hand: Vector,
        right_hand: Vector,
        phase: float,
        speed_m_s: float,
    ) -> None:
        """Joint angles into the asset's qpos, then its forward kinematics."""
        # legs
        if speed_m_s < STANDING_SPEED_M_S:
            share = 0.0
        else:
            share = math.sqrt(min(speed_m_s / STEP_SPEED_M_S, 1.0))
        hip = math.asin(share * MAX_STEP_M / (2.0 * self._leg_length)) * math.sin(phase)
        swing_knee = share * MAX_SWING_KNEE_RAD * math.cos(phase)
        left_knee = max(0.0, swing_knee)
        right_knee = max(0.0, -swing_knee)
        # the lower foot on the floor: the pelvis drops by the longer leg's shortening
        thigh, shank = self._thigh, self._shank
        left_extent = thigh * math.cos(hip) + shank * math.cos(hip - left_knee)
        right_extent = thigh * math.cos(hip) + shank * math.cos(hip + right_knee)
        height = self._standing_height - (self._leg_length - max(left_extent, right_extent))
        # root: the pelvis above (x, y), the figure's +X (forward) along the facing yaw
        c, s = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
        bw, bx, by, bz = self._base_quat
        values = [
            x,
            y,
            height,
            c * bw - s * bz,
            c * bx - s * by,
            c * by + s * bx,
            c * bz + s * bw,
            # hip flexion and knee flexion about +Z and -Z; the feet stay flat
            hip,
            -left_knee,
            left_knee - hip,
            -hip,
            -right_knee,
            right_knee + hip,
        ]
        # arms, in the pelvis frame (ISB axes: X forward, Y up, Z right)
        cy, sy = math.cos(yaw), math.sin(yaw)
        for arm, hand in enumerate((left_hand, right_hand)):
            hx, hy = float(hand[0]) - x, float(hand[1]) - y
            values.extend(
                self._reach(arm, cy * hx + sy * hy, float(hand[2]) - height, sy * hx - cy * hy)
            )
        self.data.qpos[self._addresses] = np.multiply(values, self._signs)
        mujoco.mj_kinematics(self.model, self.data)

    def _reach(
        self, arm: int, tx: float, ty: float, tz: float
    ) -> tuple[float, float, float, float]:
        """Shoulder Z-X-Y and elbow Z rotations [rad] (about +axes) putting the grip at t.

        ``t`` is in the pelvis frame, ISB axes. The shoulder rotation ``Rz(a) Rx(b) Ry(c)``
        maps the upper arm's -Y onto its direction ``u`` and its X onto ``p``, the in-plane
        normal of ``u`` on the hand's side, so that the elbow (about the upper arm's Z)
        bends in the arm plane.
        """
        (sx, sy, sz), upper, fore, offset, out = self._arms[arm]
        dx, dy, dz = tx - sx, ty - sy, tz - sz
        reach = math.sqrt(dx * dx + dy * dy + dz * dz)
        if reach < 1e-9:
            dx, dy, dz, reach = 0.0, -1.0, 0.0, 1.0
        dx, dy, dz = dx / reach, dy / reach, dz / reach
        reach = min(max(reach, abs(upper - fore) + 1e-9), upper + fore)
        cos_bend = (reach * reach - upper * upper - fore * fore) / (2.0 * upper * fore)
        bend = math.acos(min(1.0, max(-1.0, cos_bend)))
        cos_alpha = (upper * upper + reach * reach - fore * fore) / (2.0 * upper * reach)
        cos_alpha = min(1.0, max(-1.0, cos_alpha))
        sin_alpha = math.sqrt(1.0 - cos_alpha * cos_alpha)
        # the elbow side: the hint's component normal to the target direction
        ex, ey, ez = ELBOW_HINT_ISB[0], ELBOW_HINT_ISB[1], out * ELBOW_HINT_ISB[2]
        along = ex * dx + ey * dy + ez * dz
        nx, ny, nz = ex - along * dx, ey - along * dy, ez - along * dz
        norm = math.sqrt(nx * nx + ny * ny + nz * nz)
        if norm < 1e-9:  # target along the hint: bend backwards
            nx, ny, nz, norm = -dy, dx, 0.0, math.hypot(dx, dy) or 1.0
        nx, ny, nz = nx / norm, ny / norm, nz / norm
        ux = cos_alpha * dx + sin_alpha * nx
        uy = cos_alpha * dy + sin_alpha * ny
        uz = cos_alpha * dz + sin_alpha * nz
        px = sin_alpha * dx - cos_alpha * nx
        py = sin_alpha * dy - cos_alpha * ny
        pz = sin_alpha * dz - cos_alpha * nz
        b = math.asin(min(1.0, max(-1.0, -uz)))
        a = math.atan2(ux, -uy)
        ca, sa = math.cos(a), math.sin(a)
        cb, sb = math.cos(b), math.sin(b)
        local_x = ca * px + sa * py
        local_z = -sb * (-sa * px + ca * py) + cb * pz
        c = math.atan2(-local_z, local_x)
        return a, b, c, bend - offset
