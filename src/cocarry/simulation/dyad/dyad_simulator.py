"""The fast dyad simulator: a table carried by the controlled robot and a simulated partner.

Each control tick: the robot's sensor gives F; the controller (the same object every host
uses) returns X; the hands' servo moves; the partner's model applies its wrench; the table's
rigid-body dynamics give the true wrench the hands apply; walls are checked; a log row is
written.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pandas as pd

from cocarry.analysis.run_log import RunRecorder
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import RELEASED, JoystickState
from cocarry.planning.primitive import Primitive
from cocarry.scenario.builders import (
    build_controller,
    build_intention,
    build_leader_device,
    initial_pose,
)
from cocarry.scenario.scenario import Scenario
from cocarry.scheme.role import Role
from cocarry.simulation.dyad.force_sensor import ForceSensor
from cocarry.simulation.dyad.hand_servo import HandServo
from cocarry.simulation.dyad.table_body import TableBody
from cocarry.simulation.human.impedance_human import ImpedanceHuman
from cocarry.simulation.human.partner_model import GraspState, PartnerModel
from cocarry.simulation.world.goal_region import GoalRegion
from cocarry.simulation.world.world_map import WorldMap
from cocarry.walking.body_regulator import BodyFollowsHandsRegulator
from cocarry.walking.walking_pattern_generator import WalkingPatternGenerator
from cocarry.walking.walking_state import WalkingState

log = logging.getLogger(__name__)


class DyadSimulator:
    """Runs one scenario with one seed.

    Args:
        scenario: The validated scenario.
        seed: Seed of every random stream of the run (sensor noise, partner noise).
        follower: Overrides the scenario's follower planner (proactive, passive, oracle).
        leader_device: Overrides the scenario's leader input device.
        partner: Overrides the partner model (default: ImpedanceHuman on the scenario script).
    """

    def __init__(
        self,
        scenario: Scenario,
        seed: int | None = None,
        follower: str | None = None,
        leader_device: InputDevice | None = None,
        partner: PartnerModel | None = None,
    ) -> None:
        self.scenario = scenario
        self.seed = scenario.seed if seed is None else seed
        self.follower = follower or scenario.planner.follower
        self.period_s = scenario.control.period_s
        rng = np.random.default_rng(self.seed)
        sensor_rng, human_rng, device_rng = rng.spawn(3)
        self.intention = build_intention(scenario) if scenario.has_partner else None
        self.controller = build_controller(scenario, self.intention, self.follower)
        self.leader_device = leader_device or build_leader_device(scenario, device_rng)
        self.table = TableBody(scenario.table)
        pose0 = initial_pose(scenario)
        self.servo = HandServo(scenario.robot.servo_bandwidth, self.period_s, pose0)
        m = scenario.table.mass_kg
        self.sensor = ForceSensor(
            np.array(scenario.robot.force_noise_std),
            scenario.robot.force_latency_s,
            scenario.robot.force_cutoff_hz,
            self.period_s,
            sensor_rng,
            initial=np.array([0.0, 0.0, m * 9.80665, 0.0]),
        )
        self.partner: PartnerModel | None
        if partner is not None:
            self.partner = partner
        elif scenario.has_partner and self.intention is not None:
            self.partner = ImpedanceHuman(
                scenario.human, self.intention, scenario.table.length_m, m, self.period_s, human_rng
            )
        else:
            self.partner = None
        self.walker: WalkingPatternGenerator | None = None
        self.regulator: BodyFollowsHandsRegulator | None = None
        self.walking_state: WalkingState | None = None
        if scenario.walking.enabled:
            x, y, yaw = scenario.robot.initial_pose
            back = scenario.walking.regulator.hands_offset_m
            body = (x - back * math.cos(yaw), y - back * math.sin(yaw), yaw)
            self.walker = WalkingPatternGenerator(
                scenario.walking.pattern_generator, self.period_s, body
            )
            self.regulator = BodyFollowsHandsRegulator(scenario.walking.regulator)
            self.walking_state = self.walker.state()
        self.world = WorldMap(scenario.walls, scenario.doors, scenario.goal or GoalRegion())
        self.has_goal = scenario.goal is not None
        steps = math.ceil(scenario.duration_s / self.period_s) + 1
        self.recorder = RunRecorder(steps)
        self.step_index = 0
        self.goal_time_s: float | None = None
        self.done = False
        self.partner_wrench = np.zeros(4)
        self.true_wrench = np.zeros(4)
        self.joystick: JoystickState = RELEASED
        self.collisions = 0
        self._colliding = False
        self._damping_xy = scenario.control.gains.damping_xy
        self._table_half = self.table.half_extents
        self._robot_offset = scenario.robot.footprint_offset_m
        self._robot_radius = scenario.robot.footprint_radius_m
        self._partner_offset = scenario.human.footprint_offset_m
        self._partner_radius = scenario.human.footprint_radius_m

    @property
    def time_s(self) -> float:
        return self.step_index * self.period_s

    def observation(self) -> dict[str, float]:
        """Named signals of the scene, for closed-loop operators and live displays."""
        pose, vel = self.servo.pose, self.servo.velocity
        return {
            "x": float(pose[0]),
            "y": float(pose[1]),
            "yaw_deg": math.degrees(pose[3]),
            "speed": math.hypot(vel[0], vel[1]),
            "yaw_rate_deg": math.degrees(vel[3]),
        }

    def step(self) -> None:
        """Advance one control tick and record it."""
        t = self.time_s
        force = self.sensor.read()
        if self.leader_device is not None:
            self.joystick = self.leader_device.read(t, self.observation())
        out = self.controller.step(t, force, self.joystick)
        self.servo.step(out.position)
        pose, vel, acc = self.servo.pose, self.servo.velocity, self.servo.acceleration
        grasp_pose, grasp_vel = self.table.partner_grasp(pose, vel)
        if self.partner is not None:
            self.partner_wrench = self.partner.step(t, GraspState(grasp_pose, grasp_vel), out.role)
        self.true_wrench = self.table.robot_wrench(pose, acc, vel, self.partner_wrench)
        self.sensor.push(self.true_wrench)

        px, py, _, yaw = pose.tolist()
        ux, uy = math.cos(yaw), math.sin(yaw)
        h = self._table_half[0]
        center = (px + h * ux, py + h * uy)
        if (
            self.walker is not None
            and self.regulator is not None
            and self.walking_state is not None
        ):
            # V.B: the body follows the hands; the pattern generator walks it there.
            reference = self.regulator.step((px, py, yaw), self.walking_state)
            self.walking_state = self.walker.step(reference)
            robot_body = tuple(self.walking_state.com_position[:2].tolist())
        else:
            back = self._robot_offset
            robot_body = (px - back * ux, py - back * uy)
        ahead = self._partner_offset
        gx, gy = float(grasp_pose[0]), float(grasp_pose[1])
        human_body = (gx + ahead * ux, gy + ahead * uy)
        hit_table = self.world.rectangle_hits(center, self._table_half, yaw)
        hit_robot = self.world.circle_hits(robot_body, self._robot_radius)
        hit_human = self.partner is not None and self.world.circle_hits(
            human_body, self._partner_radius
        )
        colliding = hit_table or hit_robot or hit_human
        if colliding and not self._colliding:
            self.collisions += 1
            what = [
                n
                for n, hit in (("table", hit_table), ("robot", hit_robot), ("partner", hit_human))
                if hit
            ]
            log.warning("t=%.3f s: collision of the %s with a wall", t, " and ".join(what))
        self._colliding = colliding
        in_goal = self.has_goal and self.world.rectangle_in_goal(center, self._table_half, yaw)
        if in_goal and self.goal_time_s is None:
            self.goal_time_s = t
            log.info("t=%.3f s: table in the goal region", t)
        elif not in_goal and self.goal_time_s is not None:
            self.goal_time_s = None  # it left again: the last entry is what counts
            log.info("t=%.3f s: table left the goal region", t)

        x_yaw = float(out.position[3])
        cf, sf = math.cos(x_yaw), math.sin(x_yaw)
        v = out.velocity
        dv = out.desired.velocity
        fu = out.force_used
        fh = self.partner_wrench
        v_frontal = cf * float(v[0]) + sf * float(v[1])
        vd_frontal = cf * float(dv[0]) + sf * float(dv[1])
        f_frontal = cf * float(fu[0]) + sf * float(fu[1])
        fh_frontal = cf * float(fh[0]) + sf * float(fh[1])
        d = out.desired
        # One flat list in the order of the log schema (cheaper than stacking arrays).
        values = [t]
        for part in (
            out.position,
            out.velocity,
            d.position,
            d.velocity,
            d.acceleration,
            out.equilibrium,
            out.force_used,
            self.true_wrench,
            self.partner_wrench,
            pose,
            grasp_pose[:2],
            grasp_vel[:2],
        ):
            values.extend(part.tolist())
        values.extend(robot_body)
        values.extend(human_body if self.partner is not None else (math.nan, math.nan))
        values.extend(out.template.tolist())
        values += (
            v_frontal,
            vd_frontal,
            f_frontal,
            -self._damping_xy * v_frontal,
            fh_frontal,
            float(hit_table),
            float(hit_robot),
            float(hit_human),
            float(in_goal),
            float(out.sensor_fault),
            float(out.running),
            self.controller.mass_estimate_kg,
        )
        texts = self._texts(t, out.primitive, out.planner, out.role)
        w = self.walking_state
        if w is not None:
            for part in (
                w.com_position[:2],
                w.com_velocity[:2],
                w.zmp,
                w.left_foot_pose,
                w.right_foot_pose,
            ):
                values.extend(part.tolist())
            values.extend(w.reference_velocity_local)
            values.append(float(w.safe_stop))
            texts = (*texts, str(w.support_phase))
        self.recorder.append(values, texts)
        self.step_index += 1
        if (
            self.goal_time_s is not None
            and t - self.goal_time_s >= self.scenario.settle_after_goal_s
            and self._leaders_finished(t)
        ):
            self.done = True
        if self.time_s > self.scenario.duration_s + 1e-9:
            self.done = True

    def _leaders_finished(self, t: float) -> bool:
        """Whether the scripted leaders (partner intention, operator) have nothing left to do."""
        if self.intention is not None and t < self.intention.duration_s:
            return False
        return bool(getattr(self.leader_device, "finished", True))

    def _texts(
        self, t: float, primitive: Primitive | None, planner: str, role: Role
    ) -> tuple[str, ...]:
        if role == Role.LEADER:
            leader = self.controller.roles.planner
            intention = str(getattr(leader, "command", "none"))
        elif self.partner is not None and self.partner.leading:
            label = self.partner.intention_label(t)
            intention = str(label) if label is not None else "none"
        else:
            intention = "none"
        if self.partner is None:
            human_role = "none"
        else:
            human_role = "leader" if self.partner.leading else "follower"
        return (str(primitive) if primitive else "none", planner, str(role), intention, human_role)

    def frame(self) -> pd.DataFrame:
        """The run's log so far, in the log schema."""
        return self.recorder.frame()

    def run(self, progress: Callable[[float], Any] | None = None) -> None:
        """Step until the scenario ends; ``progress`` gets the fraction done now and then."""
        total = self.scenario.duration_s
        next_report = 0.0
        while not self.done:
            self.step()
            if progress is not None and self.time_s >= next_report:
                progress(min(self.time_s / total, 1.0))
                next_report += total / 50.0
        if progress is not None:
            progress(1.0)
