"""The linear MPC of Herdt, Perrin and Wieber (IROS 2010): CoM jerks and footsteps in one QP."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from cocarry.walking.lipm import LinearInvertedPendulum
from cocarry.walking.qp_solver import INFINITY, QPSolver, make_qp_solver
from cocarry.walking.step_timing import TimingPhase
from cocarry.walking.support_phase import FootSide
from cocarry.walking.support_preview import SupportPreview
from cocarry.walking.walking_parameters import WalkingParameters

FloatArray = NDArray[np.float64]

_STANDING_PHASES = (TimingPhase.STANDING, TimingPhase.STARTING)
#: The balance slack of a hard solve (read-only, shared).
_NO_SLACK = np.zeros(2)
_NO_SLACK.flags.writeable = False


@dataclass(frozen=True)
class WalkingQP:
    """One QP: ``min 1/2 U' H U + g' U`` s.t. ``lower <= A U <= upper``.

    ``U = [jerk_x (N), jerk_y (N), foot_x (m), foot_y (m)]``. ``H`` and ``A`` are read-only:
    they are cached and may be shared with the QPs of other samples. ``clearance_rows`` is the
    range [start, stop) of the rows that keep a variable lift-off foot clear of its swing's
    support foot; the first ``zmp_rows`` rows bound the ZMP, the last two the capture point
    of t_N.
    """

    H: FloatArray
    g: FloatArray
    A: FloatArray
    lower: FloatArray
    upper: FloatArray
    n_footsteps: int
    clearance_rows: tuple[int, int] = (0, 0)
    zmp_rows: int = 0


#: Constraint matrices kept (one per support pattern and yaws; cleared when full).
_CACHE_SIZE = 64


@dataclass(frozen=True)
class _ZmpPattern:
    """The yaw-free part of the ZMP rows of one support pattern (see ``_zmp_pattern``).

    Attributes:
        M: (n_zmp + 1, 2, n) each instant's ZMP minus its centre (the last: the capture
            point of t_N), x then y, in the QP variables (read-only).
        rows: Instant of each row pair (N for the capture point), or None when the pairs
            are the N instants in order.
        n_zmp: Number of ZMP row pairs.
    """

    M: FloatArray
    rows: NDArray[np.int64] | None
    n_zmp: int


@dataclass(frozen=True)
class _ConstraintMatrix:
    """The cached, state-independent part of the constraints of one support geometry.

    Attributes:
        A: The constraint matrix (read-only).
        R: (n_zmp + 1, 2, 2) rotation into each ZMP row pair's frame (the last: the
            capture point's).
        extra_rows: Instant of each ZMP row pair (N for the capture point), or None when the
            pairs are the N instants in order.
        n_zmp: Number of ZMP row pairs.
        kinematic: (landing variable, parent foothold, cos and sin of the parent's yaw, the
            no-overlap lateral distance for the pair's relative yaw) per free landing.
        kinematic_rows: Rows per free landing (2 for the box, 4 with the cut corners).
        liftoff: (lift-off foothold, parent foothold, lateral sign, cos and sin of the
            parent's yaw, no-overlap distance) of each swing whose lift-off foot is a variable.
    """

    A: FloatArray
    R: FloatArray
    extra_rows: NDArray[np.int64] | None
    n_zmp: int
    kinematic: tuple[tuple[int, int, float, float, float], ...]
    kinematic_rows: int
    liftoff: tuple[tuple[int, int, float, float, float, float], ...]


@dataclass(frozen=True)
class MPCSolution:
    """Result of one MPC sample.

    Attributes:
        success: True if the QP returned an optimal, finite solution.
        status: Solver status in words.
        iterations: Solver iterations.
        jerk: (N, 2) CoM jerk over the horizon [m/s^3].
        landing_xy: (L, 2) position of every previewed landing [m], world frame.
        zmp: (N, 2) predicted ZMP at t_1..t_N [m].
        com_velocity: (N, 2) predicted CoM velocity [m/s].
        build_time_s: Time spent building the QP [s].
        solve_time_s: Time spent in the solver [s].
        clearance_relaxed: The QP was infeasible with the lift-off clearance rows and was
            solved without them.
        balance_slack_m: (2,) how far the planned ZMP may lie beyond its margin-reduced
            polygons and the capture point of t_N beyond its bound [m], when the sample was
            solved with those bounds soft (``solve(soft_balance=True)``); zeros otherwise.
    """

    success: bool
    status: str
    iterations: int
    jerk: FloatArray
    landing_xy: FloatArray
    zmp: FloatArray
    com_velocity: FloatArray
    build_time_s: float
    solve_time_s: float
    clearance_relaxed: bool = False
    balance_slack_m: FloatArray = field(default_factory=lambda: _NO_SLACK)


def _soft_balance(qp: WalkingQP, weight: float, zmp_slack_max: float) -> WalkingQP:
    """``qp`` with its balance rows made soft: the recovery QP of an infeasible sample.

    Two slack variables [m] are appended: ``s_z`` widens every ZMP polygon by the same
    distance, up to ``zmp_slack_max`` (the security margin: the ZMP may use it but never
    leaves the feet), and ``s_c`` widens the bound on the capture point of t_N. The cost
    gains ``weight/2 (s_z^2 + s_c^2)``, so the solution is the hard one whenever that exists,
    and otherwise the plan that stays nearest to the bounds that the step constraints allow.
    A two-sided row ``lower <= a U <= upper`` becomes ``a U - s <= upper`` and, appended,
    ``a U + s >= lower``; the row indices of ``qp`` keep their meaning.
    """
    n, rows, z = qp.g.shape[0], qp.A.shape[0], qp.zmp_rows
    soft = np.concatenate([np.arange(z), [rows - 2, rows - 1]])
    column = np.where(soft < z, n, n + 1)
    k = soft.shape[0]
    A = np.zeros((rows + k + 2, n + 2))
    A[:rows, :n] = qp.A
    A[soft, column] = -1.0
    A[rows : rows + k, :n] = qp.A[soft]
    A[rows + np.arange(k), column] = 1.0
    A[rows + k, n] = A[rows + k + 1, n + 1] = 1.0
    lower = np.concatenate([qp.lower, qp.lower[soft], [0.0, 0.0]])
    upper = np.concatenate([qp.upper, np.full(k, INFINITY), [zmp_slack_max, INFINITY]])
    lower[soft] = -INFINITY
    H = np.zeros((n + 2, n + 2))
    H[:n, :n] = qp.H
    H[n, n] = H[n + 1, n + 1] = weight
    g = np.concatenate([qp.g, np.zeros(2)])
    return WalkingQP(H, g, A, lower, upper, qp.n_footsteps, qp.clearance_rows, z)


class WalkingMPC:
    """Builds and solves the walking QP every sampling period.

    Everything constant (prediction matrices, the jerk block of the Hessian) is computed in the
    constructor; Hessians are cached by the pattern of support feet over the horizon, which
    repeats every step.

    Args:
        params: Walking parameters.
        solver: QP backend; by default the one named in ``params``.
    """

    def __init__(self, params: WalkingParameters, solver: QPSolver | None = None) -> None:
        self.params = params
        self.solver = solver or make_qp_solver(params.qp_solver, params.qp_iteration_limit)
        self.lipm = LinearInvertedPendulum(params.com_height_m, params.gravity_m_s2)
        N = self.N = params.horizon_samples
        P = self.lipm.prediction_matrices(params.sampling_period_s, N)
        self.Pps, self.Ppu = P["position"]
        self.Pvs, self.Pvu = P["velocity"]
        self.Pzs, self.Pzu = P["zmp"]
        a, b, c = params.velocity_weight, params.jerk_weight, params.zmp_centring_weight
        # Herdt 2010, Sec. III (cost): a/2 |V - Vref|^2 + b/2 |jerk|^2 + c/2 |Z - Zcentre|^2,
        # the same for x and y.
        self._Qjj = a * self.Pvu.T @ self.Pvu + b * np.eye(N) + c * self.Pzu.T @ self.Pzu
        # Not in Herdt 2010: am/2 |(c_N - c_0) / (N T) - mean(Vref)|^2. The horizon spans a
        # stride, so this term lets the CoM sway within a stride while its mean velocity
        # tracks the reference; without it, lateral walking stalls well below the reference
        # because every sway costs as much as a lag.
        span = N * params.sampling_period_s
        self._mean_row = self.Ppu[-1] / span
        self._mean_state = (self.Pps[-1] - np.array([1.0, 0.0, 0.0])) / span
        # The weight is high in steady walking only: in a start or a stop the horizon is not
        # a stride of the new gait, and a strong pull on the mean makes starts so brisk that
        # an early stop can no longer be caught.
        mean_outer = np.outer(self._mean_row, self._mean_row)
        self._mean_weight = {
            True: params.mean_velocity_weight,
            False: params.transient_mean_velocity_weight,
        }
        self._Qmean = {k: w * mean_outer for k, w in self._mean_weight.items()}
        self._Gv = a * self.Pvu.T
        self._Gz = c * self.Pzu.T
        # Capture point of the last instant, xi = c + c_d / omega (Englsberger's DCM).
        omega = self.lipm.omega_rad_s
        self._xi_s = self.Pps[-1] + self.Pvs[-1] / omega
        self._xi_u = self.Ppu[-1] + self.Pvu[-1] / omega
        # Not in Herdt 2010: in steady walking the horizon ends one stride later in the same
        # phase of the gait, so the CoM velocity and acceleration at t_N should be those of
        # now (rotated by the previewed turn). Without this term, the MPC promises motion at
        # the end of the horizon that it never carries out (sideways walking lagged by 30 %).
        self._Pas, self._Pau = P["acceleration"]
        ap = params.periodicity_weight
        w2 = 1.0 / self.lipm.omega_rad_s**2
        self._Qper = ap * (
            np.outer(self.Pvu[-1], self.Pvu[-1]) + w2 * np.outer(self._Pau[-1], self._Pau[-1])
        )
        # The gradient of the jerks and the ZMP offsets E = Pzs x0 - centre in one product,
        # G_all @ S, S = [x0 (3); Vref (N); centre (N); R c_d0; R c_dd0] with the two axes as
        # columns (the last two rows only in steady walking). Rows 0..N-1 give the jerk
        # gradient, rows N..2N-1 give E, row 2N the capture point of t_N, xi_s x0.
        self._n_stack = 3 + 2 * N + 2
        self._gradient_maps = {periodic: self._gradient_map(periodic) for periodic in (False, True)}
        # The ZMP rows' jerk matrix with the capture point's as a last row (instant N).
        self._Pz_xi = np.vstack([self.Pzu, self._xi_u])
        self._Pz_xi.setflags(write=False)
        self._all_instants = np.arange(N + 1)
        self._P_state = np.vstack([self.Pzs, self.Pvs])
        self._P_jerk = np.vstack([self.Pzu, self.Pvu])
        self._hessians: dict[tuple[object, ...], tuple[FloatArray, FloatArray, FloatArray]] = {}
        self._constraints: dict[tuple[object, ...], _ConstraintMatrix] = {}
        self._zmp_patterns: dict[tuple[object, ...], _ZmpPattern] = {}
        self._previous_jerk: FloatArray | None = None
        self._previous_steps: dict[int, tuple[float, float]] = {}
        #: The last solve's QP, its warm start and its solution (for inspection and the
        #: benchmark's solver comparison); None before the first solve.
        self.last_qp: WalkingQP | None = None
        self.last_warm_start: FloatArray | None = None
        self.last_solution: MPCSolution | None = None

    def _gradient_map(self, periodic: bool) -> FloatArray:
        """(2N + 1, K) map of the stacked inputs to [jerk gradient; ZMP offsets; xi_N]."""
        N, p = self.N, self.params
        K = self._n_stack
        G = np.zeros((2 * N + 1, K))
        Gm = self._mean_weight[periodic] * self._mean_row
        # a Pvu' (Pvs x0 - Vref) + c Pzu' (Pzs x0 - centre) + Gm (mean_state x0 - mean(Vref)).
        G[:N, :3] = self._Gv @ self.Pvs + self._Gz @ self.Pzs + np.outer(Gm, self._mean_state)
        G[:N, 3 : 3 + N] = -self._Gv - np.outer(Gm, np.full(N, 1.0 / N))
        G[:N, 3 + N : 3 + 2 * N] = -self._Gz
        if periodic:
            ap = p.periodicity_weight
            w2 = 1.0 / self.lipm.omega_rad_s**2
            # ap Pvu[-1] (Pvs[-1] x0 - R c_d0) + ap w2 Pau[-1] (Pas[-1] x0 - R c_dd0).
            G[:N, :3] += ap * np.outer(self.Pvu[-1], self.Pvs[-1])
            G[:N, :3] += ap * w2 * np.outer(self._Pau[-1], self._Pas[-1])
            G[:N, K - 2] = -ap * self.Pvu[-1]
            G[:N, K - 1] = -ap * w2 * self._Pau[-1]
        G[N : 2 * N, :3] = self.Pzs
        G[N : 2 * N, 3 + N : 3 + 2 * N] = -np.eye(N)
        G[2 * N, :3] = self._xi_s  # the capture point of t_N (its offset is subtracted later)
        G.setflags(write=False)
        return G

    def reset_warm_start(self) -> None:
        """Forget the previous solution."""
        self._previous_jerk = None
        self._previous_steps = {}

    def is_periodic(self, preview: SupportPreview) -> bool:
        """True if the horizon ends in the same gait phase as it starts (steady walking)."""
        first, last = preview.states[0], preview.states[-1]
        return (
            first.phase is last.phase
            and first.samples_left == last.samples_left
            and first.support_side is last.support_side
            and first.phase not in _STANDING_PHASES
            and self.params.periodicity_weight > 0
        )

    def _hessian(
        self, preview: SupportPreview, periodic: bool
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """H, the centre weights V and -c V (the map of the ZMP offsets to the footstep
        gradient), cached by the pattern of support feet."""
        key = (preview.n_footsteps, periodic, preview.centre_weight.tobytes())
        cached = self._hessians.get(key)
        if cached is not None:
            return cached
        N, m, c = self.N, preview.n_footsteps, self.params.zmp_centring_weight
        V = np.array(preview.centre_weight, dtype=float)
        n = 2 * N + 2 * m
        H = np.zeros((n, n))
        Qjf = -c * self.Pzu.T @ V
        Qff = c * V.T @ V
        Qjj = self._Qjj + self._Qmean[periodic]
        if periodic:
            Qjj = Qjj + self._Qper
        for axis in range(2):
            j = slice(axis * N, (axis + 1) * N)
            f = slice(2 * N + axis * m, 2 * N + (axis + 1) * m)
            H[j, j] = Qjj
            H[j, f] = Qjf
            H[f, j] = Qjf.T
            H[f, f] = Qff
        cV = -c * V
        for array in (H, V, cV):
            array.setflags(write=False)
        self._hessians[key] = (H, V, cV)
        return H, V, cV

    def _zmp_pattern(self, preview: SupportPreview) -> _ZmpPattern:
        """The yaw-free part of the ZMP and capture-point rows, cached by support pattern.

        Each ZMP row pair bounds the ZMP of one instant in one frame: every instant in its
        polygon's frame, then the sliding double-support boxes in the old foot's frame. The
        capture-point rows of t_N have the same structure (jerk row xi_u, footstep row the
        terminal weights, offset xi_N - centre): they are one more instant, the last one.
        """
        key = (
            preview.n_footsteps,
            preview.centre_weight.tobytes(),
            preview.extra_instant.tobytes(),
            preview.terminal_weight.tobytes(),
        )
        cached = self._zmp_patterns.get(key)
        if cached is not None:
            return cached
        N, m = self.N, preview.n_footsteps
        n = 2 * N + 2 * m
        V = preview.centre_weight
        extra = preview.extra_instant
        n_z = N + len(extra)
        if len(extra):
            rows = np.concatenate([self._all_instants[:N], extra, self._all_instants[N:]])
            rows.setflags(write=False)
            Pz = self._Pz_xi[rows]
        else:
            rows, Pz = None, self._Pz_xi
        Vz = np.vstack([V, V[extra], preview.terminal_weight[None, :]])
        # M[k] = [[Pz_k, 0, -V_k, 0], [0, Pz_k, 0, -V_k]]: the ZMP (or xi) of instant k
        # minus its polygon's centre, along x then y, in the variables [jerk x, jerk y, f x,
        # f y]. The rows in a frame of yaw theta are then R(theta)' M[k].
        M = np.zeros((n_z + 1, 2, n))
        M[:, 0, :N] = Pz
        M[:, 1, N : 2 * N] = Pz
        M[:, 0, 2 * N : 2 * N + m] = -Vz
        M[:, 1, 2 * N + m :] = -Vz
        M.setflags(write=False)
        entry = _ZmpPattern(M, rows, n_z)
        if len(self._zmp_patterns) >= _CACHE_SIZE:
            self._zmp_patterns.clear()
        self._zmp_patterns[key] = entry
        return entry

    def _constraint_matrix(self, preview: SupportPreview) -> _ConstraintMatrix:
        """The constraint matrix, cached: it depends on the yaws and the support pattern only
        (not on the CoM state, the reference or the feet positions), which repeat in straight
        walking and while standing."""
        key = (
            preview.n_footsteps,
            preview.centre_weight.tobytes(),
            preview.polygon_yaw.tobytes(),
            preview.extra_instant.tobytes(),
            preview.extra_yaw.tobytes(),
            preview.terminal_yaw,
            preview.terminal_weight.tobytes(),
            preview.kinematic_pairs,
            preview.foothold_yaw.tobytes(),
            preview.foothold_var.tobytes(),
            tuple(
                (preview.landings[j].side, preview.landings[j].liftoff)
                for j in preview.variable_landings
            ),
        )
        cached = self._constraints.get(key)
        if cached is not None:
            return cached
        N, m = self.N, preview.n_footsteps
        n = 2 * N + 2 * m
        pattern = self._zmp_pattern(preview)
        n_z = pattern.n_zmp
        yaws = np.empty(n_z + 1)
        yaws[:N] = preview.polygon_yaw
        yaws[N:n_z] = preview.extra_yaw
        yaws[n_z] = preview.terminal_yaw
        n_kin = len(preview.kinematic_pairs)
        per_pair = 4 if self.params.step_corner_cut_m > 0 else 2
        # A swing whose lift-off foot is a variable also bounds that foot (see below).
        n_lift = sum(
            1
            for var, parent in preview.kinematic_pairs
            if preview.foothold_var[preview.landings[preview.variable_landings[var]].liftoff] >= 0
        )
        n_rows = 2 * n_z + per_pair * n_kin + n_lift + 2
        A = np.zeros((n_rows, n))
        # Herdt 2010, Sec. III (ZMP constraints): the ZMP, in the frame of its support
        # polygon, within the polygon's half extents, Z = Pzs x + Pzu jerk. R[k] rotates
        # world vectors into the frame of row pair k: rows u (along the frame's x) and v
        # (along its y) are R[k] M[k]; their offsets are R[k] E_k.
        R = np.empty((n_z + 1, 2, 2))
        np.cos(yaws, out=R[:, 0, 0])
        np.sin(yaws, out=R[:, 0, 1])
        np.negative(R[:, 0, 1], out=R[:, 1, 0])
        R[:, 1, 1] = R[:, 0, 0]
        Z = R @ pattern.M  # (n_z + 1, 2, n)
        A[: 2 * n_z].reshape(2, n_z, n)[...] = Z[:n_z].transpose(1, 0, 2)
        A[n_rows - 2 :] = Z[n_z]
        # Herdt 2010, Sec. III (footstep constraints): each landing inside the kinematic
        # polygon of the previous foot, in that foot's frame: rows u (along its x) and v
        # (along its y), then, with cut corners, u + sigma v and -u + sigma v (sigma the
        # landing's lateral sign).
        kinematic = []
        row = 2 * n_z
        for var, parent in preview.kinematic_pairs:
            yaw = float(preview.foothold_yaw[parent])
            cp, sp = math.cos(yaw), math.sin(yaw)
            pvar = int(preview.foothold_var[parent])
            A[row, 2 * N + var] = cp
            A[row, 2 * N + m + var] = sp
            A[row + 1, 2 * N + var] = -sp
            A[row + 1, 2 * N + m + var] = cp
            if pvar >= 0:
                A[row, 2 * N + pvar] -= cp
                A[row, 2 * N + m + pvar] -= sp
                A[row + 1, 2 * N + pvar] += sp
                A[row + 1, 2 * N + m + pvar] -= cp
            landing = preview.variable_landings[var]
            if per_pair == 4:
                sigma = preview.landings[landing].side.lateral_sign
                A[row + 2] = A[row] + sigma * A[row + 1]
                A[row + 3] = -A[row] + sigma * A[row + 1]
            # No overlap of the two soles (not in Herdt 2010), at any time: the swing foot
            # moves on a straight line from its lift-off to its landing while its yaw turns
            # with the same profile, so its lateral distance from the support foot (along
            # the support's y axis) is linear along the swing. Bounding it at both ends by
            # the soles' reach for the largest relative yaw of the swing (the reach grows
            # with |yaw| below atan(length / width)) keeps them apart all along. The yaws
            # are known (planned first), so the rows are linear.
            fh = preview.landings[landing]
            relative_land = float(preview.foothold_yaw[2 + landing]) - yaw
            relative_lift = float(preview.foothold_yaw[fh.liftoff]) - yaw
            separation = self.params.min_separation_m(max(abs(relative_land), abs(relative_lift)))
            kinematic.append((var, parent, cp, sp, separation))
            row += per_pair
        lift_rows = []
        for var, parent in preview.kinematic_pairs:
            fh = preview.landings[preview.variable_landings[var]]
            lvar = int(preview.foothold_var[fh.liftoff])
            pvar = int(preview.foothold_var[parent])
            if lvar < 0:
                continue  # on the ground now: not bounded in the support's frame (see docs)
            sigma = fh.side.lateral_sign
            _, _, cp, sp, separation = kinematic[var]
            # sigma * (lift-off - parent) along the parent's y axis >= separation.
            if lvar >= 0:
                A[row, 2 * N + lvar] += -sigma * sp
                A[row, 2 * N + m + lvar] += sigma * cp
            if pvar >= 0:
                A[row, 2 * N + pvar] += sigma * sp
                A[row, 2 * N + m + pvar] -= sigma * cp
            lift_rows.append((fh.liftoff, parent, sigma, cp, sp, separation))
            row += 1
        for array in (A, R):
            array.setflags(write=False)
        entry = _ConstraintMatrix(
            A, R, pattern.rows, n_z, tuple(kinematic), per_pair, tuple(lift_rows)
        )
        if len(self._constraints) >= _CACHE_SIZE:
            self._constraints.clear()
        self._constraints[key] = entry
        return entry

    def build(
        self,
        com_x: FloatArray,
        com_y: FloatArray,
        preview: SupportPreview,
        reference_velocity_world: FloatArray,
    ) -> WalkingQP:
        """The QP of this sample.

        The parts that do not depend on the CoM state and the reference are precomputed
        (the gradient's map of the state and references) or cached (the Hessian per support
        pattern, the constraint matrix per support pattern and yaws); each sample computes
        the gradient and the bounds, with no loop over the horizon. The returned ``H`` and
        ``A`` may be shared with later samples: they are read-only.
        ``tests/walking/reference_build.py`` keeps a plain assembly that this one is checked
        against.

        Args:
            com_x: CoM state along x (position [m], velocity [m/s], acceleration [m/s^2]).
            com_y: Same along y.
            preview: Support geometry over the horizon.
            reference_velocity_world: (N, 2) reference CoM velocity at t_1..t_N [m/s], already
                rotated with the previewed yaw.
        """
        p = self.params
        N = self.N
        periodic = self.is_periodic(preview)
        H, _, cV = self._hessian(preview, periodic)
        m = preview.n_footsteps
        n = 2 * N + 2 * m
        vref = reference_velocity_world

        # Herdt 2010, Sec. III (cost), gradient: the jerk part, the ZMP offsets
        # E = Pzs x0 - centre and the capture point xi_N in one product (see _gradient_map).
        K = self._n_stack
        stack = np.empty((K, 2))
        stack[0:3, 0] = com_x
        stack[0:3, 1] = com_y
        stack[3 : 3 + N] = vref
        stack[3 + N : 3 + 2 * N] = preview.centre_offset
        if periodic:
            # The CoM velocity and acceleration of now, turned by the previewed turn.
            turn = math.atan2(vref[-1, 1], vref[-1, 0]) - math.atan2(vref[0, 1], vref[0, 0])
            cr, sr = math.cos(turn), math.sin(turn)
            vx, vy, ax, ay = float(com_x[1]), float(com_y[1]), float(com_x[2]), float(com_y[2])
            stack[K - 2] = (cr * vx - sr * vy, sr * vx + cr * vy)
            stack[K - 1] = (cr * ax - sr * ay, sr * ax + cr * ay)
        else:
            stack[K - 2 :] = 0.0
        out = self._gradient_maps[periodic] @ stack
        out[2 * N] -= preview.terminal_offset  # xi_N minus the centre of its polygon
        g = np.empty(n)
        g[: 2 * N].reshape(2, N)[...] = out[:N].T
        if m:
            np.matmul(out[N : 2 * N].T, cV, out=g[2 * N :].reshape(2, m))

        cm = self._constraint_matrix(preview)
        A, R, n_z = cm.A, cm.R, cm.n_zmp
        n_rows = A.shape[0]
        lower = np.empty(n_rows)
        upper = np.empty(n_rows)
        # ZMP rows: -half <= R (Pzu jerk - V f) + R E <= half.
        if cm.extra_rows is None:
            Ez = out[N:]
            halfT = preview.half_extent.T
        else:
            Ez = out[N + cm.extra_rows]
            halfT = preview.half_extent[cm.extra_rows[:n_z]].T
        const = (R @ Ez[:, :, None])[:, :, 0].T  # (2, n_z + 1): R[k] E_k, u then v
        np.subtract(-halfT, const[:, :n_z], out=lower[: 2 * n_z].reshape(2, n_z))
        np.subtract(halfT, const[:, :n_z], out=upper[: 2 * n_z].reshape(2, n_z))

        # Footstep rows: the landing in the kinematic polygon of its previous foot (whose
        # constant position shifts the bounds); the inner bound is the wider of the
        # polygon's and the soles' no-overlap distance.
        row = 2 * n_z
        offsets = preview.foothold_offset
        landings, variable_landings = preview.landings, preview.variable_landings
        per_pair = cm.kinematic_rows
        forward, backward = p.step_forward_max_m, p.step_backward_max_m
        lateral_min, lateral_max = p.step_lateral_min_m, p.step_lateral_max_m
        cut = p.step_corner_cut_m
        for var, parent, cp, sp, separation in cm.kinematic:
            ox, oy = float(offsets[parent, 0]), float(offsets[parent, 1])
            shift_x = cp * ox + sp * oy
            shift_y = -sp * ox + cp * oy
            inner = max(lateral_min, separation)
            if landings[variable_landings[var]].side is FootSide.LEFT:
                sigma = 1.0
                y_lo, y_hi = inner, lateral_max
            else:
                sigma = -1.0
                y_lo, y_hi = -lateral_max, -inner
            lower[row] = -backward + shift_x
            upper[row] = forward + shift_x
            lower[row + 1] = y_lo + shift_y
            upper[row + 1] = y_hi + shift_y
            if per_pair == 4:
                # The cut corners: u + sigma v <= forward + lateral_max - cut and
                # -u + sigma v <= backward + lateral_max - cut.
                lower[row + 2] = lower[row + 3] = -INFINITY
                upper[row + 2] = forward + lateral_max - cut + shift_x + sigma * shift_y
                upper[row + 3] = backward + lateral_max - cut - shift_x + sigma * shift_y
            row += per_pair
        clearance_start = row
        for liftoff, parent, sigma, cp, sp, separation in cm.liftoff:
            dx = float(offsets[liftoff, 0] - offsets[parent, 0])
            dy = float(offsets[liftoff, 1] - offsets[parent, 1])
            lower[row] = separation - sigma * (-sp * dx + cp * dy)
            upper[row] = INFINITY
            row += 1

        # Not in Herdt 2010: bounds on the capture point xi = c + c_d / omega at t_N, in the
        # frame of the last polygon. When the plan ends standing, xi lies near the centre of
        # the final double support, so the robot comes to rest with a stability margin
        # (Herdt's cost alone may stop the CoM on an edge). Otherwise the next step must be
        # able to catch xi: it may not pass the outer edge of the support foot (the other
        # foot cannot land beyond it) and stays within the reach of a step.
        hxk, hyk = float(preview.terminal_half[0]), float(preview.terminal_half[1])
        if preview.terminal_capture:
            rx = min(hxk, p.stop_capture_half_extent_m)
            ry = min(hyk, p.stop_capture_half_extent_m)
            bx, by = (-rx, rx), (-ry, ry)
        else:
            bx = (-p.step_backward_max_m - hxk, p.step_forward_max_m + hxk)
            reach = p.step_lateral_max_m + hyk
            by = (-reach, hyk) if preview.terminal_side > 0 else (-hyk, reach)
        cu, cv = float(const[0, n_z]), float(const[1, n_z])
        lower[row], upper[row] = bx[0] - cu, bx[1] - cu
        lower[row + 1], upper[row + 1] = by[0] - cv, by[1] - cv
        return WalkingQP(
            H,
            g,
            A,
            lower,
            upper,
            m,
            (clearance_start, clearance_start + len(cm.liftoff)),
            2 * cm.n_zmp,
        )

    def _warm_start(self, preview: SupportPreview) -> FloatArray | None:
        if self._previous_jerk is None:
            return None
        N, m = self.N, preview.n_footsteps
        x0 = np.empty(2 * N + 2 * m)
        prev = self._previous_jerk
        jerks = x0[: 2 * N].reshape(2, N)
        jerks[:, :-1] = prev[1:].T
        jerks[:, -1] = prev[-1]
        first = preview.states[0].step_index + 1
        for var, j in enumerate(preview.variable_landings):
            guess = self._previous_steps.get(first + j)
            if guess is None:
                return None
            x0[2 * N + var], x0[2 * N + m + var] = guess
        return x0

    def solve(
        self,
        com_x: FloatArray,
        com_y: FloatArray,
        preview: SupportPreview,
        reference_velocity_world: FloatArray,
        soft_balance: bool = False,
    ) -> MPCSolution:
        """Build and solve this sample's QP, warm-started from the previous solution.

        Never raises on a numerical failure: ``success`` is False and the caller keeps its
        last feasible plan. With ``soft_balance`` the ZMP and capture-point bounds are soft
        (``_soft_balance``, weighted by ``recovery_slack_weight``, the ZMP's slack capped at
        the security margin): the caller's recovery when the hard QP is infeasible.
        """
        t0 = time.perf_counter()
        qp = self.build(com_x, com_y, preview, reference_velocity_world)
        warm = self._warm_start(preview)
        if soft_balance:
            p = self.params
            margin = min(p.zmp_margin_x_m, p.zmp_margin_y_m)
            qp = _soft_balance(qp, p.recovery_slack_weight, margin)
            if warm is not None:
                warm = np.concatenate([warm, np.zeros(2)])
        t1 = time.perf_counter()
        result = self.solver.solve(qp.H, qp.g, qp.A, qp.lower, qp.upper, warm)
        start, stop = qp.clearance_rows
        relaxed = False
        if not result.success and stop > start:
            # The lift-off clearance of a later swing may conflict with the balance of this
            # one (fast turns on the spot): solved again without it, the soles still never
            # overlap on the ground (the landing rows stay), only in the air.
            lower = qp.lower.copy()
            lower[start:stop] = -INFINITY
            qp = replace(qp, lower=lower, clearance_rows=(0, 0))
            result = self.solver.solve(qp.H, qp.g, qp.A, qp.lower, qp.upper, warm)
            relaxed = result.success
        t2 = time.perf_counter()
        N, m = self.N, qp.n_footsteps
        U = result.x
        slack = U[2 * N + 2 * m :].copy() if soft_balance else _NO_SLACK
        U = U[: 2 * N + 2 * m]
        jerk = U[: 2 * N].reshape(2, N).T
        f = U[2 * N :].reshape(2, m).T
        fh_var = preview.foothold_var[2:]
        landing_xy = preview.foothold_offset[2:].copy()
        has_var = fh_var >= 0
        landing_xy[has_var] += f[fh_var[has_var]]
        # The predicted ZMP and CoM velocity in one product: [Pzs; Pvs] x0 + [Pzu; Pvu] jerk.
        state = np.empty((3, 2))
        state[:, 0] = com_x
        state[:, 1] = com_y
        predicted = self._P_state @ state + self._P_jerk @ jerk
        zmp, com_velocity = predicted[:N], predicted[N:]
        if result.success:
            self._previous_jerk = jerk
            first = preview.states[0].step_index + 1
            self._previous_steps = {
                first + j: (float(landing_xy[j, 0]), float(landing_xy[j, 1]))
                for j in range(len(preview.landings))
            }
        solution = MPCSolution(
            success=result.success,
            status=result.status,
            iterations=result.iterations,
            jerk=jerk,
            landing_xy=landing_xy,
            zmp=zmp,
            com_velocity=com_velocity,
            build_time_s=t1 - t0,
            solve_time_s=t2 - t1,
            clearance_relaxed=relaxed,
            balance_slack_m=slack,
        )
        self.last_qp, self.last_warm_start, self.last_solution = qp, warm, solution
        return solution
