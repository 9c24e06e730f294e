"""Variable impedance: K and B of (3) scheduled by the follower's confidence (beyond the paper).

The paper's gains are constant (Table II). Here, while a template planner holds a motion
primitive and the object moves as its template V says, the robot is confident in the
partner's intention: it lowers B (and K) on the axes of that motion, so the partner needs less
force to carry the table along it. When the primitive changes (a new, uncertain guess) the
confidence restarts from zero; when the planner goes to Stop the damping is raised for a while
so that the dyad stops firmly. Every rise of K is paid from an :class:`EnergyTank`, so the
schedule never makes the robot inject energy beyond the tank's bound.

The law (3) is diagonal in the world frame. By default (session 5, chosen on the train split
with the adaptive follower) the translation's confidence is the measured velocity's agreement
along V's direction (components of V under a minimum speed or rate give none), a new
primitive restarts only the group (translation, yaw) whose components it changes, x and y are
each lowered by the share of V's translation along them, and B is raised above Table II's at
zero confidence. The first version (the larger of the frontal and lateral agreements, every
non-zero V counting, both groups restarted, x and y together, Table II's B at zero
confidence) is ``agreement = "axes"``, ``reset_on = "primitive"``, ``directional = false``,
``damping_uncertain = 1``. z keeps its constant gains.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from cocarry.control.admittance_gains import AdmittanceGains
from cocarry.control.energy_tank import EnergyTank, EnergyTankParameters
from cocarry.control.variable_admittance_law import VariableAdmittanceLaw
from cocarry.parameters import Parameters, param
from cocarry.planning.primitive import Primitive

Vector = NDArray[np.float64]
#: The axes whose gains the schedule sets (x, y, yaw); z keeps Table II's.
_SCHEDULED = np.array([True, True, False, True])


@dataclass(frozen=True)
class VariableImpedanceParameters(Parameters):
    """The confidence schedule of K and B, and its energy tank."""

    enabled: bool = param(False, "-", "schedule K and B (false: the paper's constant Table II)")
    damping_confident: float = param(
        0.45, "-", "B at full confidence, as a fraction of Table II's", gt=0.05, le=1.0
    )
    stiffness_confident: float = param(
        0.5, "-", "K at full confidence, as a fraction of Table II's", ge=0.0, le=1.0
    )
    damping_uncertain: float = param(
        1.3,
        "-",
        "B at zero confidence (a new guess, Stop), as a fraction of Table II's (chosen on the "
        "train split with the adaptive follower; 1: Table II's, the first version)",
        ge=1.0,
        le=5.0,
    )
    directional: bool = param(
        True,
        "-",
        "lower x and y each by the share of the template's translation along it (a walk along "
        "world x leaves y at Table II's); false: x and y together (the first version)",
    )
    damping_stopping: float = param(
        1.0,
        "-",
        "B while stopping, as a fraction of Table II's (1: no boost; chosen on the train split)",
        ge=1.0,
        le=5.0,
    )
    stopping_s: float = param(1.0, "s", "how long after entering Stop B stays raised", ge=0.0)
    confidence_rise_s: float = param(
        0.6, "s", "time constant with which the confidence grows", gt=0.0, le=10.0
    )
    confidence_delay_s: float = param(
        0.0,
        "s",
        "time a primitive is held before its confidence starts to rise (0: at once)",
        ge=0.0,
        le=10.0,
    )
    reset_on: str = param(
        "components",
        "-",
        "components: a new primitive restarts only the group (translation, yaw) whose active "
        "components it changes; primitive: both (the first version)",
        choices=["primitive", "components"],
    )
    agreement: str = param(
        "vector",
        "-",
        "vector: the translation's ratio of measured velocity to V along V's direction and "
        "the yaw's, V under agreement_min_speed / _rate counting for none; axes: the larger "
        "of the frontal and lateral ratios and the yaw's, every non-zero V counting (the "
        "first version)",
        choices=["axes", "vector"],
    )
    agreement_min_speed: float = param(
        0.05, "m/s", "vector: least translation speed of V that gives confidence", ge=0.0
    )
    agreement_min_rate: float = param(
        0.05, "rad/s", "vector: least yaw rate of V that gives confidence", ge=0.0
    )
    agreement_floor: float = param(
        0.5,
        "-",
        "ratio of measured velocity to V below which there is no confidence",
        ge=0.0,
        lt=1.0,
    )
    tank: EnergyTankParameters = param(EnergyTankParameters(), "-", "the passivity tank")


@dataclass(slots=True)
class ImpedanceSample:
    """One tick of the schedule, for tests and plots."""

    time_s: float
    confidence_xy: float
    confidence_yaw: float
    stiffness: Vector
    damping: Vector
    tank_j: float
    storage_j: float
    port_work_j: float
    #: R: energy absorbed and not kept by the tank, less what paid the supervisor [J].
    reserve_j: float = 0.0
    #: U: energy of the supervisor's changes of the command nothing could pay (so far) [J].
    supervisor_unpaid_j: float = 0.0


class ConfidenceImpedance:
    """Sets the gains of a :class:`VariableAdmittanceLaw` every tick.

    Args:
        params: The schedule and the tank.
        gains: The nominal (Table II) gains.
        period_s: Control period [s].
    """

    def __init__(
        self, params: VariableImpedanceParameters, gains: AdmittanceGains, period_s: float
    ) -> None:
        self.params = params
        self.nominal_k = gains.stiffness.copy()
        self.nominal_b = gains.damping.copy()
        self.period_s = period_s
        self.law = VariableAdmittanceLaw(gains, period_s)
        self.tank = EnergyTank(params.tank)
        self.confidence = np.zeros(2)  # translation (x, y together), yaw
        self._primitive: Primitive | None = None
        self._stop_entered_s = -math.inf
        self._primitive_since_s = -math.inf
        self._rise = -math.expm1(-period_s / params.confidence_rise_s)
        self._last_error_rate = np.zeros(4)
        self._last_force = np.zeros(4)
        self._have_last = False
        #: Energy the feedback part of the robot's force gave the object, relative to Xd [J].
        self.port_work_j = 0.0
        self.storage0_j: float | None = None
        self._last_storage = 0.0
        self._last_measured = np.zeros(4)
        self.trace: deque[ImpedanceSample] = deque(maxlen=200_000)

    def storage(self, error: Vector) -> float:
        """S = 1/2 sum K e^2 over the scheduled axes, [J]."""
        e = np.asarray(error, dtype=float)
        return float(0.5 * np.sum(self.law.stiffness * e * e))

    @property
    def bound_j(self) -> float:
        """The most energy the scheduled feedback may give the object: S(0) + T(0)."""
        s0 = 0.0 if self.storage0_j is None else self.storage0_j
        return s0 + self.params.tank.initial_j

    def _target_confidence(
        self, primitive: Primitive | None, template: Vector, yaw: float, velocity: Vector
    ) -> Vector:
        if primitive is None or primitive == Primitive.STOP:
            return np.zeros(2)
        c, s = math.cos(yaw), math.sin(yaw)
        vx, vy, _, w = velocity.tolist()
        measured = (c * vx + s * vy, -s * vx + c * vy, w)
        floor = self.params.agreement_floor
        if self.params.agreement == "vector":
            return self._vector_agreement(template, measured)
        agreement = []
        for i in range(3):
            v = float(template[i])
            if abs(v) < 1e-6:
                agreement.append(0.0)
                continue
            ratio = measured[i] / v
            agreement.append(min(1.0, max(0.0, (ratio - floor) / (1.0 - floor))))
        return np.array([max(agreement[0], agreement[1]), agreement[2]])

    def _vector_agreement(self, template: Vector, measured: tuple[float, float, float]) -> Vector:
        """The translation's agreement along the template's (x, y) direction, the yaw rate's;
        a component of V under the minimum speed or rate gives none (the adaptive follower's
        steering terms are small and would make a ratio of two small numbers)."""
        p = self.params
        f, lat, ang = float(template[0]), float(template[1]), float(template[2])

        def scaled(ratio: float) -> float:
            return min(1.0, max(0.0, (ratio - p.agreement_floor) / (1.0 - p.agreement_floor)))

        norm = f * f + lat * lat
        translation = 0.0
        if norm >= p.agreement_min_speed**2:
            translation = scaled((measured[0] * f + measured[1] * lat) / norm)
        rotation = scaled(measured[2] / ang) if abs(ang) >= p.agreement_min_rate else 0.0
        return np.array([translation, rotation])

    def _axis_share(self, template: Vector, yaw: float) -> tuple[float, float, float, float]:
        """How much each world axis is along the template's translation (x, y, z, yaw)."""
        if not self.params.directional:
            return (1.0, 1.0, 1.0, 1.0)
        f, lat = float(template[0]), float(template[1])
        norm = f * f + lat * lat
        if norm <= 0.0:
            return (0.0, 0.0, 1.0, 1.0)
        c, s = math.cos(yaw), math.sin(yaw)
        wx, wy = c * f - s * lat, s * f + c * lat
        return (wx * wx / norm, wy * wy / norm, 1.0, 1.0)

    def update(
        self,
        time_s: float,
        primitive: Primitive | None,
        template: Vector,
        position: Vector,
        velocity: Vector,
        desired_position: Vector,
        desired_velocity: Vector,
        force: Vector,
        feedforward: Vector,
    ) -> None:
        """Choose K and B for the next step of the law.

        Args:
            time_s: Controller time [s].
            primitive: The planner's primitive (None: not a template planner: nominal gains).
            template: Its template V (frontal, lateral, angular).
            position: X now; velocity: dX now (world).
            desired_position: Xd for the step; desired_velocity: dXd.
            force: F measured (the robot's force on the object) [N], [N.m].
            feedforward: The feed-forward part M (ddXd - G) of F in (6) [N].
        """
        p = self.params
        dt = self.period_s
        error = np.asarray(position, dtype=float) - np.asarray(desired_position, dtype=float)
        error[3] = math.atan2(math.sin(error[3]), math.cos(error[3]))
        rate = np.asarray(velocity, dtype=float) - np.asarray(desired_velocity, dtype=float)
        port_force = np.asarray(force, dtype=float) - np.asarray(feedforward, dtype=float)
        if self._have_last:
            # What the damping dissipated and the port received over the last tick, on the
            # motion the hands were commanded (after the supervisor) and the force measured.
            mean_rate = 0.5 * (rate + self._last_error_rate)
            dissipated = float(np.sum(self.law.damping * mean_rate * mean_rate)) * dt
            self.tank.charge(dissipated)
            mean_force = 0.5 * (port_force + self._last_force)
            work = float(np.sum(mean_force * mean_rate)) * dt
            self.port_work_j += work
            # The law's own balance is dS + dW = -dissipated; what it does not explain (the
            # supervisor's change of the command, a faded or held force, the discretisation)
            # is paid by the tank, or credited to it.
            fed = self.law.fed_force
            supervised = not self.law.state_is_own() or (
                fed is not None and not np.array_equal(fed, self._last_measured)
            )
            residual = work + self.storage(error) - self._last_storage + dissipated
            self.tank.draw(residual, supervisor=supervised)
        else:
            self.storage0_j = self.storage(error)
        if primitive != self._primitive:
            if primitive == Primitive.STOP:
                self._stop_entered_s = time_s
            if p.reset_on == "primitive" or primitive is None or self._primitive is None:
                self.confidence[:] = 0.0  # a new guess: not trusted yet
            else:
                # Only the groups whose components the new guess changes (Walk -> Walk/Turn
                # keeps the walk's confidence).
                old, new = self._primitive.active_components, primitive.active_components
                if old[:2] != new[:2]:
                    self.confidence[0] = 0.0
                if old[2] != new[2]:
                    self.confidence[1] = 0.0
            self._primitive = primitive
            self._primitive_since_s = time_s
        target = self._target_confidence(primitive, template, float(position[3]), velocity)
        if time_s - self._primitive_since_s < p.confidence_delay_s:
            target[:] = 0.0
        self.confidence += self._rise * (target - self.confidence)
        k = self.nominal_k.copy()
        b = self.nominal_b.copy()
        share = self._axis_share(template, float(position[3]))
        for axes, conf in (((0, 1), self.confidence[0]), ((3,), self.confidence[1])):
            for i in axes:
                c_i = conf * share[i]
                # B from damping_uncertain (c = 0) to damping_confident (c = 1) of Table II's.
                b[i] *= p.damping_uncertain + (p.damping_confident - p.damping_uncertain) * c_i
                k[i] *= 1.0 - (1.0 - p.stiffness_confident) * c_i
        if primitive == Primitive.STOP and time_s - self._stop_entered_s < p.stopping_s:
            b[[0, 1, 3]] = self.nominal_b[[0, 1, 3]] * p.damping_stopping
        if primitive is None:
            k, b = self.nominal_k.copy(), self.nominal_b.copy()
        k = self.tank.limit_stiffness(self.law.stiffness, k, error, _SCHEDULED)
        if not (np.array_equal(k, self.law.stiffness) and np.array_equal(b, self.law.damping)):
            self.law.set_gains(k, b)
        self._last_error_rate = rate
        self._last_force = port_force
        self._have_last = True
        self._last_storage = self.storage(error)
        self._last_measured = np.array(force, dtype=float)
        self.trace.append(
            ImpedanceSample(
                time_s,
                float(self.confidence[0]),
                float(self.confidence[1]),
                k,
                b,
                self.tank.energy_j,
                self.storage(error),
                self.port_work_j,
                self.tank.reserve_j,
                self.tank.supervisor_unpaid_j,
            )
        )
