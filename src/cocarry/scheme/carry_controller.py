"""The robot's controller: planner -> Xd -> admittance law (3)-(4) -> X, at control rate.

This object is the same in every host (dyad simulator, physics humanoid, live app). A host
calls :meth:`CarryController.step` with the time, the force measured at X and the leader's
joystick state, and position-controls the hands to the returned X.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from cocarry.control.admittance_law import AdmittanceLaw
from cocarry.control.axes import GRAVITY
from cocarry.control.confidence_impedance import ConfidenceImpedance
from cocarry.control.mass_estimator import MassEstimator
from cocarry.devices.joystick_state import RELEASED, JoystickState
from cocarry.errors import InvalidParameter
from cocarry.planning.desired_trajectory import DesiredTrajectory
from cocarry.planning.planner import PlannerObservation, PlannerOutput
from cocarry.planning.primitive import Primitive
from cocarry.safety.legs_status import LegsStatus
from cocarry.safety.safety_supervisor import SafetySupervisor
from cocarry.scheme.control_parameters import ControlParameters
from cocarry.scheme.role import Role
from cocarry.scheme.role_arbiter import RoleArbiter
from cocarry.scheme.role_manager import RoleManager

Vector = NDArray[np.float64]
log = logging.getLogger(__name__)


@dataclass(slots=True)
class ControllerOutput:
    """One tick: the hands' command X and what produced it."""

    position: Vector  # X, the command for the hands (x, y, z, yaw), world
    velocity: Vector  # dX
    desired: DesiredTrajectory  # Xd, dXd, ddXd
    equilibrium: Vector  # X0 of (4)
    force_used: Vector  # the measurement fed to the law (after the fault guard)
    primitive: Primitive | None
    template: Vector
    role: Role
    planner: str
    running: bool  # False during the start-up hold
    sensor_fault: bool


class CueFilter(Protocol):
    """Conditions what a planner reads, once per tick: the measured wrench (fx, fy, fz,
    tau_z) and the velocity dX (the law's output, which carries F through (3))."""

    def step(self, wrench: Vector, velocity: Vector) -> tuple[Vector, Vector]: ...


class CarryController:
    """Start-up mass estimation, role manager and admittance law, wired once.

    Args:
        params: Rate, gains, sharing, start-up window.
        roles: The planners per role and the initial role.
        initial_pose: X at start-up (x, y, z, yaw), where the hands hold the object.
        gain_schedule: Beyond the paper: K and B scheduled by the follower's confidence, with
            an energy tank; None (default): the paper's constant gains.
        role_arbiter: Beyond the paper: roles switched from haptic cues (the leadership key
            still wins); None (default): the key alone switches roles.
        safety: The safety supervisor between the law and the hands (issue 12); None runs
            the paper's scheme unsupervised.
    """

    def __init__(
        self,
        params: ControlParameters,
        roles: RoleManager,
        initial_pose: Vector,
        gain_schedule: ConfidenceImpedance | None = None,
        role_arbiter: RoleArbiter | None = None,
        safety: SafetySupervisor | None = None,
    ) -> None:
        pose = np.asarray(initial_pose, dtype=float)
        if pose.shape != (4,) or not np.all(np.isfinite(pose)):
            raise InvalidParameter("initial_pose", list(np.ravel(pose)), "4 finite values")
        self.params = params
        self.roles = roles
        self.gain_schedule = gain_schedule
        self.role_arbiter = role_arbiter
        self.law = (
            AdmittanceLaw(params.gains, params.period_s)
            if gain_schedule is None
            else gain_schedule.law
        )
        self.initial_pose = pose
        self.mass_estimator = MassEstimator()
        self.mass_estimate_kg = math.nan
        self.running = False
        self._last_force = np.zeros(4)
        self._have_force = False
        self._fault = False
        self._desired = DesiredTrajectory.at_rest(pose)
        self._zero = np.zeros(4)
        self.joystick: JoystickState = RELEASED  # the last input given (logged, replayed)
        self.law.reset(pose)
        self.safety = safety
        if safety is not None:
            safety.start_hold(pose)
        #: Optional conditioning of F and dX before the planner reads them (e.g. the gait's
        #: own dynamics removed, cocarry.sensing); the law always uses the raw F. None: raw.
        self.cue_filter: CueFilter | None = None

    @property
    def desired(self) -> DesiredTrajectory:
        """The last Xd sample; a planner taking over starts from it (bumpless switching)."""
        return self._desired

    @property
    def role(self) -> Role:
        return self.roles.role

    def _guard(self, force: Vector, time_s: float) -> Vector:
        """Replace a non-finite measurement by the last finite one; log fault start and end."""
        values = np.asarray(force, dtype=float).reshape(-1).tolist()
        isfinite = math.isfinite
        finite = (
            len(values) == 4
            and isfinite(values[0])
            and isfinite(values[1])
            and isfinite(values[2])
            and isfinite(values[3])
        )
        if finite != (not self._fault):
            self._fault = not finite
            if self._fault:
                log.warning(
                    "t=%.3f s: force sensor fault (%s): holding the last value", time_s, force
                )
            else:
                log.warning("t=%.3f s: force sensor recovered", time_s)
        if finite:
            self._last_force = np.array(values)
            self._have_force = True
        return self._last_force

    def _starting(self, time_s: float, force: Vector, usable: bool) -> bool:
        """The start-up, shared by both ticks: True while the hands hold the object still
        (its vertical force, when ``usable``, feeds the mass estimate); at its end the law
        engages (:meth:`_start`) and False is returned."""
        p = self.params
        if time_s < p.startup_s - 1e-9:
            if usable and time_s < p.mass_estimation_s - 1e-9:
                self.mass_estimator.add(float(force[2]))
            return True
        self._start(time_s)
        return False

    def _start(self, time_s: float) -> None:
        mass = self.mass_estimator.estimate()
        if self.params.mass_estimated_holding == "share":
            # (7) what the wrists carried is this robot's share of M
            mass /= self.params.mass_share
        self.mass_estimate_kg = mass
        share = self.params.share * mass
        # (7) each partner predicts its share of M; II.D: the yaw inertia is not compensated.
        self.law.set_mass(np.array([share, share, share, 0.0]))
        self.law.reset(self.initial_pose)
        self._desired = DesiredTrajectory.at_rest(self.initial_pose)
        self.roles.start(time_s, self._desired)
        self.running = True
        log.info("t=%.3f s: estimated M = %.3f kg; admittance engaged", time_s, mass)

    def step(
        self,
        time_s: float,
        force_measured: Vector,
        joystick: JoystickState = RELEASED,
        legs: LegsStatus | None = None,
    ) -> ControllerOutput:
        """One control tick.

        Args:
            time_s: Host time in [s], starting at 0 at start-up.
            force_measured: F at X (fx, fy, fz, tau_z), world frame, [N] and [N.m]: the force
                the robot's hands apply on the object. NaN/inf are a logged sensor fault.
            joystick: The leader's input device state.
            legs: The robot's body and walking health, for the supervisor's reach limit and
                safe stop (None: a host without legs).
        """
        self.joystick = joystick
        if self.safety is not None:
            return self._step_supervised(self.safety, time_s, force_measured, joystick, legs)
        force = self._guard(force_measured, time_s)
        if not self.running and self._starting(time_s, force, self._have_force and not self._fault):
            return self._output(force, None, np.zeros(3), "startup")
        planned = self._plan(time_s, force, joystick)
        d = planned.trajectory
        self._schedule_gains(time_s, planned, d, force)
        self.law.step(force, d.position, d.velocity, d.acceleration)
        return self._output(force, planned.primitive, planned.template, self.roles.planner.name)

    def _plan(self, time_s: float, force: Vector, joystick: JoystickState) -> PlannerOutput:
        """Roles (key, then the haptic arbiter if any), then the active planner's Xd."""
        self.roles.on_joystick(joystick, time_s, self._desired)
        s = self.law.state
        if self.role_arbiter is not None:
            self.role_arbiter.step(time_s, self.roles, self._desired, s.position, force)
        if self.cue_filter is None:
            observation = PlannerObservation(time_s, s.position, s.velocity, force, joystick)
        else:
            cue_force, cue_velocity = self.cue_filter.step(force, s.velocity)
            observation = PlannerObservation(time_s, s.position, cue_velocity, cue_force, joystick)
        planned = self.roles.planner.step(observation)
        self._desired = planned.trajectory
        return planned

    def _schedule_gains(
        self, time_s: float, planned: PlannerOutput, d: DesiredTrajectory, force: Vector
    ) -> None:
        if self.gain_schedule is None:
            return
        s = self.law.state
        self.gain_schedule.update(
            time_s,
            planned.primitive,
            planned.template,
            s.position,
            s.velocity,
            d.position,
            d.velocity,
            force,
            self.law.mass * (d.acceleration - GRAVITY),
        )

    def _step_supervised(
        self,
        safety: SafetySupervisor,
        time_s: float,
        force_measured: Vector,
        joystick: JoystickState,
        legs: LegsStatus | None,
    ) -> ControllerOutput:
        """The same tick with the safety supervisor between the law and the hands."""
        p = self.params
        estimating = time_s < p.mass_estimation_s - 1e-9
        check = safety.measure(time_s, force_measured, taring=estimating and not self.running)
        force = check.force
        self._fault = not check.valid
        if not self.running:
            if self._starting(time_s, force, check.valid):
                return self._output(force, None, np.zeros(3), "startup")
            safety.engage(time_s, self.initial_pose, force, self.mass_estimate_kg, p.share)
        s = self.law.state
        leading = self.roles.role == Role.LEADER
        if safety.update(time_s, s.position, check, legs, joystick, leading):
            self._desired = DesiredTrajectory.at_rest(s.position)
            self.roles.start(time_s, self._desired)
        planned = self._plan(time_s, force, joystick)
        d = safety.desired(time_s, planned.trajectory, s.position)
        self._schedule_gains(time_s, planned, d, force)
        self.law.step(safety.law_force(time_s, force), d.position, d.velocity, d.acceleration)
        position, velocity = safety.limit(time_s, s.position, s.velocity, legs)
        self.law.state.position, self.law.state.velocity = position, velocity
        return self._output(force, planned.primitive, planned.template, self.roles.planner.name)

    def _output(
        self, force: Vector, primitive: Primitive | None, template: Vector, planner: str
    ) -> ControllerOutput:
        d = self._desired
        law = self.law
        if self.running:
            equilibrium = law.last_equilibrium
        else:
            equilibrium = law.equilibrium(
                law.drive(d.position, d.velocity, d.acceleration), d.position
            )
        return ControllerOutput(
            position=law.state.position,
            velocity=law.state.velocity,
            desired=d,
            equilibrium=equilibrium,
            force_used=force,
            primitive=primitive,
            template=template,
            role=self.roles.role,
            planner=planner,
            running=self.running,
            sensor_fault=self._fault,
        )
