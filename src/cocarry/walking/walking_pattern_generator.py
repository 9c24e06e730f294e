"""The online walking pattern generator at control rate: timing, orientations, MPC, swing."""

from __future__ import annotations

import logging
import math
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from cocarry.angles import wrap_angle
from cocarry.errors import CocarryError, InvalidParameter
from cocarry.walking.footstep import Footstep
from cocarry.walking.footstep_orientation_qp import FootstepOrientationQP
from cocarry.walking.lipm import LinearInvertedPendulum
from cocarry.walking.qp_solver import QPSolver
from cocarry.walking.reference_saturation import ReferenceSaturation
from cocarry.walking.step_timing import StepTiming, TimingPhase, TimingState
from cocarry.walking.support_phase import FootSide
from cocarry.walking.support_preview import ContactTopology, SupportPreview, previewed_landings
from cocarry.walking.swing_trajectory import SwingTrajectory
from cocarry.walking.walking_mpc import MPCSolution, WalkingMPC
from cocarry.walking.walking_parameters import WalkingParameters
from cocarry.walking.walking_state import WalkingState

logger = logging.getLogger("cocarry.walking.walking_pattern_generator")

FloatArray = NDArray[np.float64]

#: Triple pole [1/s] of the emergency CoM regulator used once a stored plan is exhausted.
_EMERGENCY_POLE = 3.0
#: How many steps a stop may be deferred when the earliest one is infeasible.
_STOP_DEFERRALS = 2


def _read_only(array: FloatArray) -> FloatArray:
    array.flags.writeable = False
    return array


def _rotate(yaw: float, x: float, y: float) -> tuple[float, float]:
    c, s = math.cos(yaw), math.sin(yaw)
    return c * x - s * y, s * x + c * y


class WalkingPatternGenerator:
    """Online walking pattern generator (Herdt, Perrin, Wieber, IROS 2010).

    Call :meth:`step` every control tick with the reference velocity in the robot frame. The
    MPC is re-solved every sampling period T; in between the CoM is integrated exactly under
    the constant planned jerk and the swing foot follows its re-planned trajectory.

    Footstep feedback (optional, off unless ``measured_feet`` is passed to :meth:`step`): on a
    physical robot the feet do not land exactly on their targets (servo lag, slip). At each
    touchdown the generator then re-anchors the feet on the ground on their measured poses,
    so that the next steps, the ZMP constraints and the swing start from where the feet
    really are; by default the planned CoM is left as planned (the robot's CoM task tracks
    it). With ``feedback_moves_com`` the planned CoM state is moved with the landed foot's
    correction, the rigid drift of the whole robot, so that the CoM keeps its place relative to
    the re-anchored support; the body yaw (the integrated reference heading) is kept. Without
    feedback the feet land exactly on their targets, as in the dyad simulator.

    Fault behaviour: a reference beyond the limits is saturated; a non-finite one is replaced
    by zero. A failed solve (solver status not optimal, iteration limit, NaN) keeps the last
    feasible plan, latches a safe stop (zero reference until the robot stands again) and is
    logged. None of these raises.

    Args:
        params: Walking parameters.
        control_period_s: Control tick [s]; T must be a multiple of it.
        initial_pose: (x [m], y [m], yaw [rad]) of the robot, standing, feet side by side.
        solver: Optional QP backend shared by the two QPs (default from ``params``).
        feedback_moves_com: With footstep feedback, move the planned CoM state with the
            landed foot's correction (off: the CoM is kept as planned).
    """

    def __init__(
        self,
        params: WalkingParameters | None = None,
        control_period_s: float = 0.005,
        initial_pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
        solver: QPSolver | None = None,
        feedback_moves_com: bool = False,
    ) -> None:
        self.params = p = params or WalkingParameters()
        if not control_period_s > 0:
            raise InvalidParameter("control_period_s", control_period_s, "> 0")
        ratio = p.sampling_period_s / control_period_s
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise InvalidParameter(
                "control_period_s",
                control_period_s,
                f"a divisor of sampling_period_s = {p.sampling_period_s}",
            )
        if len(initial_pose) != 3 or not all(math.isfinite(v) for v in initial_pose):
            raise InvalidParameter("initial_pose", initial_pose, "three finite numbers")
        self.control_period_s = float(control_period_s)
        self.ticks_per_sample = round(ratio)
        self.lipm = LinearInvertedPendulum(p.com_height_m, p.gravity_m_s2)
        self._A_tick, self._B_tick = self.lipm.transition(control_period_s)
        # The same transition on floats, for the per-tick integration.
        self._tick_a = (float(self._A_tick[0, 1]), float(self._A_tick[0, 2]))
        self._tick_b = tuple(self._B_tick.tolist())
        self._zmp_gain = float(self.lipm.zmp_row[2])
        self._com_height = float(p.com_height_m)
        self.timing = StepTiming(p)
        self.mpc = WalkingMPC(p, solver)
        self.orientation_qp = FootstepOrientationQP(p, self.mpc.solver)
        self.saturation = ReferenceSaturation(p, period_s=control_period_s)
        self.swing = SwingTrajectory(p.swing_height_m)

        x, y, yaw = (float(v) for v in initial_pose)
        self.time_s = 0.0
        self.body_yaw = yaw
        self.com = np.array([[x, 0.0, 0.0], [y, 0.0, 0.0]])  # rows: x, y axes
        half = p.feet_spacing_m / 2
        lx, ly = _rotate(yaw, 0.0, half)
        self.feet: dict[FootSide, FloatArray] = {
            FootSide.LEFT: _read_only(np.array([x + lx, y + ly, 0.0, yaw])),
            FootSide.RIGHT: _read_only(np.array([x - lx, y - ly, 0.0, yaw])),
        }
        self.liftoff: dict[FootSide, FloatArray] = {s: f.copy() for s, f in self.feet.items()}
        self.timing_state = TimingState()
        self.swing_target = np.zeros(3)
        self.jerk = np.zeros(2)
        self.safe_stop = False
        self.reference = (0.0, 0.0, 0.0)
        self._tick = 0
        self._started = False
        self._plan_jerk: FloatArray | None = None
        self._plan_index = 0
        self._plan_steps: dict[int, FloatArray] = {}
        self._plan_states: tuple[TimingState, ...] = ()
        self._footsteps: tuple[Footstep, ...] = ()
        self._last: MPCSolution | None = None
        #: The reference of the last QP, rotated into the world frame: (N, 2).
        self._reference_world = np.zeros((p.horizon_samples, 2))
        self._topologies: dict[tuple[object, ...], ContactTopology] = {}
        #: Support geometry of the last solve (for inspection and tests).
        self.last_preview: SupportPreview | None = None
        self._last_status = "not solved"
        self.failures = 0
        #: Samples solved without the lift-off clearance rows (infeasible with them).
        self.clearance_relaxations = 0
        #: Samples solved with the balance bounds soft (infeasible hard).
        self.balance_softenings = 0
        self._softening = False
        #: Touchdowns so far (a host re-synchronises its own frames on them).
        self.touchdowns = 0
        #: The foot of the last touchdown.
        self.last_touchdown_side: FootSide | None = None
        #: Landing error (measured - target) of the last touchdown: (x [m], y [m], yaw [rad]).
        self.last_landing_error = np.zeros(3)
        self._measured_feet: dict[FootSide, tuple[float, float, float]] | None = None
        self.feedback_moves_com = bool(feedback_moves_com)

    # ------------------------------------------------------------------ control tick
    def step(
        self,
        reference_velocity_local: tuple[float, float, float],
        measured_feet: dict[FootSide, tuple[float, float, float]] | None = None,
    ) -> WalkingState:
        """Advance one control tick.

        Args:
            reference_velocity_local: (vx [m/s], vy [m/s], wz [rad/s]) in the robot frame.
            measured_feet: Optional measured (x [m], y [m], yaw [rad]) of each foot, world
                frame (footstep feedback): used at touchdowns only, see the class docstring.

        Returns:
            The walking state at the end of the tick.
        """
        if measured_feet is not None:
            for side in (FootSide.LEFT, FootSide.RIGHT):
                pose = measured_feet[side]
                if len(pose) != 3 or not all(math.isfinite(float(v)) for v in pose):
                    raise InvalidParameter("measured_feet", measured_feet, "finite (x, y, yaw)")
        self._measured_feet = measured_feet
        reference = self.saturation.step(reference_velocity_local)
        if self.safe_stop:
            reference = (0.0, 0.0, 0.0)
        self.reference = reference
        if self._tick == 0:
            self._sample(reference)
        dt = self.control_period_s
        # Exact integration over the tick under the held jerk: c+ = A c + B j, per axis.
        a01, a02 = self._tick_a
        b0, b1, b2 = self._tick_b
        jx, jy = self.jerk.tolist()
        (cx, vx, ax), (cy, vy, ay) = self.com.tolist()
        cx, vx, ax = cx + a01 * vx + a02 * ax + b0 * jx, vx + a01 * ax + b1 * jx, ax + b2 * jx
        cy, vy, ay = cy + a01 * vy + a02 * ay + b0 * jy, vy + a01 * ay + b1 * jy, ay + b2 * jy
        self.com = np.array([[cx, vx, ax], [cy, vy, ay]])
        self.body_yaw += reference[2] * dt
        timing = self.timing_state
        if timing.is_swing:
            side = timing.support_side.other
            self.feet[side] = _read_only(self.swing.step(self.swing_target, dt))
        self._tick = (self._tick + 1) % self.ticks_per_sample
        self.time_s += dt
        return self._state(cx, vx, ax, cy, vy, ay)

    def state(self) -> WalkingState:
        """The current walking state."""
        (cx, vx, ax), (cy, vy, ay) = self.com.tolist()
        return self._state(cx, vx, ax, cy, vy, ay)

    def _state(
        self, cx: float, vx: float, ax: float, cy: float, vy: float, ay: float
    ) -> WalkingState:
        """The walking state with the CoM state (position, velocity, acceleration) per axis."""
        h = self._com_height
        last = self._last
        k = self._zmp_gain
        timing = self.timing_state
        feet = self.feet
        # Positional: the 17 fields in their order (keywords cost more at control rate). The
        # feet's arrays are read-only and replaced, never changed: the state shares them.
        return WalkingState(
            self.time_s,
            np.array([cx, cy, h]),
            np.array([vx, vy, 0.0]),
            np.array([ax, ay, 0.0]),
            np.array([cx + k * ax, cy + k * ay]),  # z = c - (h / g) c''
            feet[FootSide.LEFT],
            feet[FootSide.RIGHT],
            timing.support_phase,
            timing.phase.value,
            self.body_yaw,
            self.reference,
            self._footsteps,
            self.safe_stop,
            self._last_status,
            last.build_time_s if last else 0.0,
            last.solve_time_s if last else 0.0,
            last.iterations if last else 0,
        )

    # ------------------------------------------------------------------ MPC sample
    def _walking_requested(self, reference: tuple[float, float, float]) -> bool:
        return max(abs(v) for v in reference) > self.params.standing_threshold

    def _first_support(self, reference: tuple[float, float, float]) -> FootSide:
        chosen = self.params.first_swing_foot
        if chosen != "auto":
            # The support foot is the other one.
            return FootSide.RIGHT if chosen == "left" else FootSide.LEFT
        # The foot on the side of the motion (or of the turn) swings first.
        thr = self.params.standing_threshold
        lateral = reference[1] if abs(reference[1]) > thr else reference[2]
        return FootSide.LEFT if lateral < -thr else FootSide.RIGHT

    def _following(self, walking: bool) -> TimingState:
        """The next interval before the request's immediate transitions; applies touchdowns."""
        old = self.timing_state
        new = self.timing.following(old, walking) if self._started else old
        self._started = True
        if new.step_index != old.step_index:
            # Touchdown: the swing foot lands exactly on its target, or where it was measured.
            side = old.support_side.other
            tx, ty, tyaw = self.swing_target
            self.feet[side] = _read_only(np.array([tx, ty, 0.0, tyaw]))
            self.touchdowns += 1
            self.last_touchdown_side = side
            measured = self._measured_feet
            if measured is not None:
                mx, my, myaw = (float(v) for v in measured[side])
                self.last_landing_error = np.array([mx - tx, my - ty, wrap_angle(myaw - tyaw)])
                if self.feedback_moves_com:
                    self._move_com_rigidly((tx, ty), (mx, my), float(self.last_landing_error[2]))
                for foot in (FootSide.LEFT, FootSide.RIGHT):
                    fx, fy, fyaw = (float(v) for v in measured[foot])
                    yaw = float(self.feet[foot][3])  # kept continuous (not wrapped)
                    self.feet[foot] = _read_only(
                        np.array([fx, fy, 0.0, yaw + wrap_angle(fyaw - yaw)])
                    )
        return new

    def _move_com_rigidly(
        self, pivot: tuple[float, float], moved: tuple[float, float], yaw: float
    ) -> None:
        """Move the CoM state as the landed foot moved: turned by ``yaw`` about ``pivot``."""
        # c' = moved + R(yaw) (c - pivot); velocity and acceleration turned by R(yaw)
        c, s = math.cos(yaw), math.sin(yaw)
        rotation = np.array([[c, -s], [s, c]])
        com = rotation @ self.com
        com[:, 0] = np.asarray(moved) + rotation @ (self.com[:, 0] - np.asarray(pivot))
        self.com = com
        self.jerk = rotation @ self.jerk

    def _enter(
        self,
        old: TimingState,
        new: TimingState,
        walking: bool,
        reference: tuple[float, float, float],
    ) -> None:
        """Apply the request to ``new`` and make it the current interval (lift-off included)."""
        new = self.timing.on_request(new, walking, self._first_support(reference))
        if new.is_swing and (not old.is_swing or new.step_index != old.step_index):
            side = new.support_side.other
            self.liftoff[side] = self.feet[side].copy()
            self.swing.start(
                self.feet[side][[0, 1, 3]],
                self.timing.params.single_support_samples * self.params.sampling_period_s,
            )
            self.swing_target = self._stored_target(new.step_index + 1, new)
        self.timing_state = new

    def _stored_target(self, step_number: int, state: TimingState) -> FloatArray:
        stored = self._plan_steps.get(step_number)
        if stored is not None:
            return stored.copy()
        # Nominal: beside the support foot.
        support = self.feet[state.support_side]
        side = state.support_side.other
        dx, dy = _rotate(float(support[3]), 0.0, side.lateral_sign * self.params.feet_spacing_m)
        return np.array([support[0] + dx, support[1] + dy, support[3]])

    def _sample(self, reference: tuple[float, float, float]) -> None:
        walking = self._walking_requested(reference)
        old = self.timing_state
        self._enter(old, self._following(walking), walking, reference)
        for attempt in range(1 + _STOP_DEFERRALS):
            try:
                solution, preview = self._solve(walking, reference)
            except CocarryError as exc:
                status, preview_or_none = str(exc), None
            else:
                status, preview_or_none = solution.status, preview
                if solution.success:
                    if attempt:
                        logger.info("stop deferred by %d step(s): earlier was infeasible", attempt)
                    self._accept(solution, preview)
                    self._softening = False
                    if self.safe_stop and self.timing_state.phase is TimingPhase.STANDING:
                        self.safe_stop = False
                        logger.warning("walking MPC recovered: standing, references accepted again")
                    return
            # A stop that cannot be made at the earliest step may be made one step later.
            closing = None if walking else self._closing_index(old, preview_or_none)
            if closing is None or attempt == _STOP_DEFERRALS:
                break
            deferred = replace(old, closing_step_min=closing + 1)
            self.timing_state = deferred
            self._enter(deferred, self.timing.following(deferred, walking), walking, reference)
        if self._soft_balance_recovery(preview_or_none):
            return
        self.failures += 1
        self._last_status = f"failed: {status}"
        if not self.safe_stop:
            logger.error("walking MPC failed (%s): keeping the last plan, stopping", status)
        self.safe_stop = True
        self._plan_index += 1
        plan = self._plan_jerk
        if plan is not None and self._plan_matches_timing():
            self.jerk = plan[self._plan_index].copy()
        else:
            # The stored plan was made for other contacts (or is used up): replaying it would
            # carry the CoM away from the feet.
            self.jerk = self._emergency_jerk()

    def _soft_balance_recovery(self, preview: SupportPreview | None) -> bool:
        """Solve the last attempt's QP again with the balance bounds soft (``WalkingMPC.solve``).

        A sample can be infeasible when the state is already at the edge of what the bounds
        allow (a fast motion stopped late, a stop deferred to its limit, a state left by the
        hands' regulator at its speed limit): the ZMP rows of the first instants and the
        capture point's bound at t_N cannot all hold. Rather than keep a stale plan and stop
        the legs, the sample takes the plan nearest to those bounds, the ZMP using at most
        its security margin (never leaving the feet); the receding horizon brings it back
        within on later samples. The last attempt's preview and reference are reused (its
        footstep yaws are not solved again). Counted in ``balance_softenings``, logged once
        per run of softened samples.

        Args:
            preview: The last attempt's support preview; None if that attempt raised before
                its QP (nothing to soften).
        """
        if self.params.recovery_slack_weight <= 0 or preview is None:
            return False
        solution = self.mpc.solve(
            self.com[0], self.com[1], preview, self._reference_world, soft_balance=True
        )
        self._last = solution
        if not solution.success:
            return False
        if not self._softening:
            z, c = (float(v) for v in solution.balance_slack_m)
            logger.warning(
                "walking MPC: infeasible, solved with its balance bounds soft (ZMP %.3f m into "
                "its margin, capture point %.3f m beyond its bound)",
                z,
                c,
            )
        self._softening = True
        self.balance_softenings += 1
        self._accept(solution, preview)
        return True

    def _closing_index(self, old: TimingState, preview: SupportPreview | None) -> int | None:
        """Step index at which a failed stop preview closes, None if it is not a stop."""
        if old.phase is TimingPhase.STARTING and self.timing_state.phase is TimingPhase.STANDING:
            return old.step_index  # an aborted start
        states = preview.states if preview is not None else (self.timing_state,)
        for state in states:
            if state.phase is TimingPhase.CLOSING_SWING:
                return state.step_index
        return None

    def _plan_matches_timing(self) -> bool:
        """The stored plan is still valid: some left, made for the current contacts."""
        if self._plan_jerk is None or self._plan_index >= len(self._plan_jerk):
            return False
        if self._plan_index >= len(self._plan_states):
            return False
        planned, now = self._plan_states[self._plan_index], self.timing_state
        return (
            planned.phase is now.phase
            and planned.samples_left == now.samples_left
            and planned.support_side is now.support_side
            and planned.step_index == now.step_index
        )

    def _solve(
        self, walking: bool, reference: tuple[float, float, float]
    ) -> tuple[MPCSolution, SupportPreview]:
        p = self.params
        N, T = p.horizon_samples, p.sampling_period_s
        states = self.timing.preview(
            self.timing_state, walking, N + 1, self._first_support(reference)
        )
        landings = previewed_landings(states, p)
        wz = reference[2]
        ref_yaws = [
            self.body_yaw + wz * (landing.boundary * T + p.step_duration_s / 2)
            for landing in landings
        ]
        feet_world = {
            side: (
                float(self._ground_pose(side)[0]),
                float(self._ground_pose(side)[1]),
                float(self._ground_pose(side)[3]),
            )
            for side in (FootSide.LEFT, FootSide.RIGHT)
        }
        # The body yaw at each landing and at that foot's next lift-off (a step and a double
        # support later), for the hip-yaw range.
        stance = (p.step_samples + p.double_support_samples) * T
        stance_body_yaws = [
            (
                self.body_yaw + wz * landing.boundary * T,
                self.body_yaw + wz * (landing.boundary * T + stance),
            )
            for landing in landings
        ]
        frozen = bool(landings) and landings[0].frozen
        yaws = self.orientation_qp.solve(
            landings,
            (feet_world[FootSide.LEFT][2], feet_world[FootSide.RIGHT][2]),
            ref_yaws,
            float(self.swing_target[2]) if frozen else None,
            stance_body_yaws,
        )
        preview = SupportPreview.build(
            p,
            states,
            landings,
            feet_world,
            yaws.tolist(),
            (float(self.swing_target[0]), float(self.swing_target[1])) if frozen else None,
            self._topologies,
        )
        # Reference rotated into the world frame with the previewed yaw.
        yaw_k = self.body_yaw + wz * T * np.arange(1, N + 1)
        c, s = np.cos(yaw_k), np.sin(yaw_k)
        vref = np.stack(
            [c * reference[0] - s * reference[1], s * reference[0] + c * reference[1]], 1
        )
        self._reference_world = vref  # for a soft retry of this QP (_soft_balance_recovery)
        solution = self.mpc.solve(self.com[0], self.com[1], preview, vref)
        self._last = solution
        self.last_preview = preview
        return solution, preview

    def _ground_pose(self, side: FootSide) -> FloatArray:
        """The foot's pose on the ground: its lift-off pose while it swings."""
        if self.timing_state.is_swing and self.timing_state.support_side is not side:
            return self.liftoff[side]
        return self.feet[side]

    def _accept(self, solution: MPCSolution, preview: SupportPreview) -> None:
        p = self.params
        self._last_status = solution.status
        if solution.clearance_relaxed:
            self.clearance_relaxations += 1
        self._plan_jerk = solution.jerk.copy()
        self._plan_states = preview.states
        self._plan_index = 0
        self.jerk = solution.jerk[0].copy()
        first = preview.states[0].step_index + 1
        t0 = self.time_s
        steps = []
        plan: dict[int, FloatArray] = {}
        for j, landing in enumerate(preview.landings):
            x, y = solution.landing_xy[j]
            yaw = float(preview.foothold_yaw[2 + j])
            plan[first + j] = np.array([x, y, yaw])
            steps.append(
                Footstep(
                    side=landing.side,
                    x=float(x),
                    y=float(y),
                    yaw=yaw,
                    landing_time_s=t0 + landing.boundary * p.sampling_period_s,
                    frozen=landing.frozen,
                    closing=landing.closing,
                )
            )
        self._plan_steps = plan
        self._footsteps = tuple(steps)
        state = self.timing_state
        if state.is_swing and first in plan:
            self.swing_target = plan[first].copy()

    def _emergency_jerk(self) -> FloatArray:
        # Critically damped CoM regulation to the middle of the feet on the ground.
        lam = _EMERGENCY_POLE
        centre = 0.5 * (self.feet[FootSide.LEFT][:2] + self.feet[FootSide.RIGHT][:2])
        if self.timing_state.is_swing:
            centre = self.feet[self.timing_state.support_side][:2]
        x, v, a = self.com[:, 0], self.com[:, 1], self.com[:, 2]
        return np.asarray(-3 * lam * a - 3 * lam**2 * v - lam**3 * (x - centre), dtype=float)
