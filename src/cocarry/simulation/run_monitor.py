"""What every simulation host does after its physics, each control tick: walls, goal, log.

The dyad simulator and the MuJoCo humanoid share it, so that collisions, the goal, the end of
a run and the log row mean the same on both backends.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.analysis.controller_row import controller_values
from cocarry.analysis.run_log import RunRecorder
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_text import joystick_text
from cocarry.planning.intention import IntendedTrajectory
from cocarry.safety.safety_supervisor import SAFETY_SIGNALS
from cocarry.scenario.scenario import Scenario
from cocarry.scheme.carry_controller import CarryController, ControllerOutput
from cocarry.scheme.role import Role
from cocarry.simulation.human.partner_model import PartnerModel
from cocarry.walking.walking_state import WalkingState
from cocarry.world.clearance_guard import ClearanceGuard
from cocarry.world.collision import Point
from cocarry.world.goal_region import GoalRegion
from cocarry.world.world_map import WorldMap

Vector = NDArray[np.float64]
#: Four numbers (x, y, z, yaw or fx, fy, fz, tau_z) of a host: an array or a list of floats.
Values = Vector | Sequence[float]
log = logging.getLogger(__name__)
_NO_SAFETY = [math.nan] * len(SAFETY_SIGNALS)


@dataclass(slots=True)
class Contacts:
    """This tick's overlaps with the walls, and whether the whole table is in the goal."""

    table: bool
    robot: bool
    partner: bool
    in_goal: bool


class RunMonitor:
    """Checks walls and goal, writes the log row, and says when a run is over.

    Args:
        scenario: The run's scenario (walls, doors, goal, footprints, settle time).
        recorder: Where the log rows go.
    """

    def __init__(self, scenario: Scenario, recorder: RunRecorder) -> None:
        self.scenario = scenario
        self.recorder = recorder
        self.world = WorldMap(scenario.walls, scenario.doors, scenario.goal or GoalRegion())
        self.has_goal = scenario.goal is not None
        self.table_half = np.array([0.5 * scenario.table.length_m, 0.5 * scenario.table.width_m])
        self._table_half_xy = (0.5 * scenario.table.length_m, 0.5 * scenario.table.width_m)
        self.collisions = 0
        self.goal_time_s: float | None = None
        self._colliding = False
        self._damping_xy = scenario.control.gains.damping_xy
        self._robot_radius = scenario.robot.footprint_radius_m
        self._partner_radius = scenario.human.footprint_radius_m
        boxes = self.world.boxes
        self._table_guard = ClearanceGuard(boxes, math.hypot(*self.table_half.tolist()))
        self._robot_guard = ClearanceGuard(boxes, self._robot_radius)
        self._partner_guard = ClearanceGuard(boxes, self._partner_radius)
        # The last joystick state logged and its word (states are immutable values).
        self._joystick: object = None
        self._joystick_text = ""

    def check(
        self,
        time_s: float,
        table_center: Point,
        yaw: float,
        robot_body: Point,
        partner_body: Point | None,
    ) -> Contacts:
        """Walls and goal for the table (centre, heading) and both footprints.

        A collision is counted and logged when it starts; the goal time is that of the
        table's last entry into the goal region (it is forgotten if the table leaves).
        """
        # Each exact test is skipped while its shape is provably far from every wall.
        world = self.world
        tx, ty = float(table_center[0]), float(table_center[1])
        hit_table = not self._table_guard.clear(tx, ty) and world.rectangle_hits(
            (tx, ty), self.table_half, yaw
        )
        rx, ry = float(robot_body[0]), float(robot_body[1])
        hit_robot = not self._robot_guard.clear(rx, ry) and world.circle_hits(
            (rx, ry), self._robot_radius
        )
        hit_partner = False
        if partner_body is not None:
            qx, qy = float(partner_body[0]), float(partner_body[1])
            hit_partner = not self._partner_guard.clear(qx, qy) and world.circle_hits(
                (qx, qy), self._partner_radius
            )
        colliding = hit_table or hit_robot or hit_partner
        if colliding and not self._colliding:
            self.collisions += 1
            what = [
                name
                for name, hit in (
                    ("table", hit_table),
                    ("robot", hit_robot),
                    ("partner", hit_partner),
                )
                if hit
            ]
            log.warning("t=%.3f s: collision of the %s with a wall", time_s, " and ".join(what))
        self._colliding = colliding
        in_goal = self.has_goal and world.rectangle_in_goal((tx, ty), self._table_half_xy, yaw)
        if in_goal and self.goal_time_s is None:
            self.goal_time_s = time_s
            log.info("t=%.3f s: table in the goal region", time_s)
        elif not in_goal and self.goal_time_s is not None:
            self.goal_time_s = None  # it left again: the last entry is what counts
            log.info("t=%.3f s: table left the goal region", time_s)
        return Contacts(hit_table, hit_robot, hit_partner, in_goal)

    def finished(
        self,
        time_s: float,
        intention: IntendedTrajectory | None,
        leader_device: InputDevice | None,
    ) -> bool:
        """The table has settled in the goal and the scripted leaders are done, or time is up."""
        if time_s >= self.scenario.duration_s - 1e-9:
            return True
        if (
            self.goal_time_s is None
            or time_s - self.goal_time_s < self.scenario.settle_after_goal_s
        ):
            return False
        duration = getattr(intention, "duration_s", 0.0)
        if time_s < duration:
            return False
        return bool(getattr(leader_device, "finished", True))

    def record(
        self,
        time_s: float,
        out: ControllerOutput,
        controller: CarryController,
        partner: PartnerModel | None,
        true_wrench: Values,
        partner_wrench: Values,
        hands_pose: Values,
        grasp_pose: Values,
        grasp_velocity: Values,
        robot_body: Point,
        partner_body: Point | None,
        contacts: Contacts,
        walking: WalkingState | None,
        extra: Sequence[float] = (),
    ) -> None:
        """Write this tick's row, in the order of the log schema.

        ``extra`` (after the walking columns): the values of the recorder's optional columns
        (e.g. ``PARTNER_HOLD_COLUMNS``), in its order.
        """
        # One list per row, built from the arrays' ``tolist`` and plain floats: at control
        # rate, this is cheaper than any per-value conversion. The controller's 28 columns come
        # first, from the mapping the bag replay shares (X, dX, Xd, dXd, ddXd, X0, F).
        values: list[float] = [time_s]
        values += controller_values(out)
        # Read in place: X_yaw, dX_x, dX_y, dXd_x, dXd_y, F_x, F_y (controller_row's order).
        x_yaw, vx, vy = values[4], values[5], values[6]
        dxd_x, dxd_y, force_x, force_y = values[13], values[14], values[25], values[26]
        wrench = (
            partner_wrench.tolist() if isinstance(partner_wrench, np.ndarray) else partner_wrench
        )
        cf, sf = math.cos(x_yaw), math.sin(x_yaw)
        hx, hy = float(wrench[0]), float(wrench[1])
        v_frontal = cf * vx + sf * vy
        # The host's own signals: numpy arrays or lists of floats.
        values += true_wrench.tolist() if isinstance(true_wrench, np.ndarray) else true_wrench
        values += wrench
        values += hands_pose.tolist() if isinstance(hands_pose, np.ndarray) else hands_pose
        values += (
            float(grasp_pose[0]),
            float(grasp_pose[1]),
            float(grasp_velocity[0]),
            float(grasp_velocity[1]),
            float(robot_body[0]),
            float(robot_body[1]),
        )
        if partner_body is None:
            values += (math.nan, math.nan)
        else:
            values += (float(partner_body[0]), float(partner_body[1]))
        values += out.template.tolist()
        values += (
            v_frontal,
            cf * dxd_x + sf * dxd_y,
            cf * force_x + sf * force_y,
            -self._damping_xy * v_frontal,
            cf * hx + sf * hy,
            1.0 if contacts.table else 0.0,
            1.0 if contacts.robot else 0.0,
            1.0 if contacts.partner else 0.0,
            1.0 if contacts.in_goal else 0.0,
            1.0 if out.sensor_fault else 0.0,
            1.0 if out.running else 0.0,
            controller.mass_estimate_kg,
        )
        safety = controller.safety
        values += safety.signals() if safety is not None else _NO_SAFETY
        texts = _texts(time_s, out, controller, partner)
        if walking is not None:
            values += walking.com_position[:2].tolist()
            values += walking.com_velocity[:2].tolist()
            values += walking.zmp.tolist()
            values += walking.left_foot_pose.tolist()
            values += walking.right_foot_pose.tolist()
            values += walking.reference_velocity_local
            values.append(1.0 if walking.safe_stop else 0.0)
            support = str(walking.support_phase)
        else:
            support = "none"
        joystick = controller.joystick
        if joystick is not self._joystick:
            self._joystick, self._joystick_text = joystick, joystick_text(joystick)
        texts = (*texts, support, self._joystick_text)
        values += extra
        self.recorder.append(values, texts)


def _texts(
    time_s: float, out: ControllerOutput, controller: CarryController, partner: PartnerModel | None
) -> tuple[str, ...]:
    """primitive, planner, role, ground-truth intention, partner's role."""
    if out.role == Role.LEADER:
        intention = str(getattr(controller.roles.planner, "command", "none"))
    elif partner is not None and partner.leading:
        label = partner.intention_label(time_s)
        intention = str(label) if label is not None else "none"
    else:
        intention = "none"
    partner_role = "none" if partner is None else "leader" if partner.leading else "follower"
    primitive = str(out.primitive) if out.primitive else "none"
    return (primitive, out.planner, str(out.role), intention, partner_role)
