"""The QP assembly of the walking MPC as it was before the build was optimised (commit 5dbb1e5),
with the kinematic polygon's cut corners and the soles' no-overlap bound added since.

A straightforward reference: loops, fresh arrays, every block rebuilt each sample. The tests
compare :meth:`WalkingMPC.build` against it on random states, so the optimised assembly must
describe the same QP.
"""

from __future__ import annotations

import math

import numpy as np

from cocarry.walking import SupportPreview, WalkingMPC, WalkingQP
from cocarry.walking.qp_solver import INFINITY
from cocarry.walking.support_phase import FootSide
from cocarry.walking.walking_mpc import FloatArray


class _Constants:
    """The constant matrices of the previous constructor, from the public parameters only."""

    def __init__(self, mpc: WalkingMPC) -> None:
        params = mpc.params
        self.params = params
        self.lipm = mpc.lipm
        N = self.N = params.horizon_samples
        P = self.lipm.prediction_matrices(params.sampling_period_s, N)
        self.Pps, self.Ppu = P["position"]
        self.Pvs, self.Pvu = P["velocity"]
        self.Pzs, self.Pzu = P["zmp"]
        a, b, c = params.velocity_weight, params.jerk_weight, params.zmp_centring_weight
        self._Qjj = a * self.Pvu.T @ self.Pvu + b * np.eye(N) + c * self.Pzu.T @ self.Pzu
        span = N * params.sampling_period_s
        self._mean_row = self.Ppu[-1] / span
        self._mean_state = (self.Pps[-1] - np.array([1.0, 0.0, 0.0])) / span
        mean_outer = np.outer(self._mean_row, self._mean_row)
        self._mean_weight = {
            True: params.mean_velocity_weight,
            False: params.transient_mean_velocity_weight,
        }
        self._Qmean = {k: w * mean_outer for k, w in self._mean_weight.items()}
        self._Gv = a * self.Pvu.T
        self._Gz = c * self.Pzu.T
        omega = self.lipm.omega_rad_s
        self._xi_s = self.Pps[-1] + self.Pvs[-1] / omega
        self._xi_u = self.Ppu[-1] + self.Pvu[-1] / omega
        self._Pas, self._Pau = P["acceleration"]
        ap = params.periodicity_weight
        w2 = 1.0 / self.lipm.omega_rad_s**2
        self._Qper = ap * (
            np.outer(self.Pvu[-1], self.Pvu[-1]) + w2 * np.outer(self._Pau[-1], self._Pau[-1])
        )
        self.is_periodic = mpc.is_periodic


def reference_hessian(self: _Constants, preview: SupportPreview) -> tuple[FloatArray, FloatArray]:
    periodic = self.is_periodic(preview)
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
    return H, V


def reference_build(
    mpc: WalkingMPC,
    com_x: FloatArray,
    com_y: FloatArray,
    preview: SupportPreview,
    reference_velocity_world: FloatArray,
) -> WalkingQP:
    """The QP of this sample, assembled as before (commit 5dbb1e5).

    Args:
        com_x: CoM state along x (position [m], velocity [m/s], acceleration [m/s^2]).
        com_y: Same along y.
        preview: Support geometry over the horizon.
        reference_velocity_world: (N, 2) reference CoM velocity at t_1..t_N [m/s], already
            rotated with the previewed yaw.
    """
    self = _Constants(mpc)
    p = self.params
    N = self.N
    H, V = reference_hessian(self, preview)
    m = preview.n_footsteps
    n = 2 * N + 2 * m
    Pzu = self.Pzu
    ex = self.Pzs @ com_x - preview.centre_offset[:, 0]
    ey = self.Pzs @ com_y - preview.centre_offset[:, 1]
    g = np.empty(n)
    periodic = self.is_periodic(preview)
    Gm = self._mean_weight[periodic] * self._mean_row
    mean_ref = reference_velocity_world.mean(axis=0)
    g[:N] = (
        self._Gv @ (self.Pvs @ com_x - reference_velocity_world[:, 0])
        + self._Gz @ ex
        + Gm * (self._mean_state @ com_x - mean_ref[0])
    )
    g[N : 2 * N] = (
        self._Gv @ (self.Pvs @ com_y - reference_velocity_world[:, 1])
        + self._Gz @ ey
        + Gm * (self._mean_state @ com_y - mean_ref[1])
    )
    if periodic:
        ap = p.periodicity_weight
        w2 = 1.0 / self.lipm.omega_rad_s**2
        turn = float(np.arctan2(reference_velocity_world[-1, 1], reference_velocity_world[-1, 0]))
        turn -= float(np.arctan2(reference_velocity_world[0, 1], reference_velocity_world[0, 0]))
        cr, sr = math.cos(turn), math.sin(turn)
        v0 = np.array([com_x[1], com_y[1]])
        a0 = np.array([com_x[2], com_y[2]])
        v_target = (cr * v0[0] - sr * v0[1], sr * v0[0] + cr * v0[1])
        a_target = (cr * a0[0] - sr * a0[1], sr * a0[0] + cr * a0[1])
        for axis, com in enumerate((com_x, com_y)):
            j = slice(axis * N, (axis + 1) * N)
            g[j] += ap * self.Pvu[-1] * (self.Pvs[-1] @ com - v_target[axis])
            g[j] += ap * w2 * self._Pau[-1] * (self._Pas[-1] @ com - a_target[axis])
    cV = -p.zmp_centring_weight * V.T
    g[2 * N : 2 * N + m] = cV @ ex
    g[2 * N + m :] = cV @ ey

    n_kin = len(preview.kinematic_pairs)
    n_cap = 2
    # Each ZMP row pair bounds the ZMP of one instant in one frame: every instant in its
    # polygon's frame, then the sliding double-support boxes in the old foot's frame.
    inst = np.concatenate([np.arange(N), preview.extra_instant])
    yaws = np.concatenate([preview.polygon_yaw, preview.extra_yaw])
    half = preview.half_extent[inst]
    n_z = len(inst)
    per_pair = 4 if p.step_corner_cut_m > 0 else 2
    lifts = [
        (var, parent)
        for var, parent in preview.kinematic_pairs
        if preview.foothold_var[preview.landings[preview.variable_landings[var]].liftoff] >= 0
    ]
    n_rows = 2 * n_z + per_pair * n_kin + len(lifts) + n_cap
    A = np.zeros((n_rows, n))
    lower = np.empty(n_rows)
    upper = np.empty(n_rows)
    C = np.cos(yaws)[:, None]
    S = np.sin(yaws)[:, None]
    # Herdt 2010, Sec. III (ZMP constraints): the ZMP, in the frame of its support
    # polygon, within the polygon's half extents, Z = Pzs x + Pzu jerk.
    Pz, Vz = Pzu[inst], V[inst]
    CP, SP, CV, SV = C * Pz, S * Pz, C * Vz, S * Vz
    fx, fy = slice(2 * N, 2 * N + m), slice(2 * N + m, n)
    u_rows, v_rows = slice(0, n_z), slice(n_z, 2 * n_z)
    A[u_rows, :N] = CP
    A[u_rows, N : 2 * N] = SP
    A[u_rows, fx] = -CV
    A[u_rows, fy] = -SV
    A[v_rows, :N] = -SP
    A[v_rows, N : 2 * N] = CP
    A[v_rows, fx] = SV
    A[v_rows, fy] = -CV
    c, s = C[:, 0], S[:, 0]
    exi, eyi = ex[inst], ey[inst]
    const_u = c * exi + s * eyi
    const_v = c * eyi - s * exi
    hx, hy = half[:, 0], half[:, 1]
    lower[u_rows] = -hx - const_u
    upper[u_rows] = hx - const_u
    lower[v_rows] = -hy - const_v
    upper[v_rows] = hy - const_v

    # Herdt 2010, Sec. III (footstep constraints): each landing inside the kinematic
    # polygon of the previous foot, in that foot's frame.
    row = 2 * n_z
    for var, parent in preview.kinematic_pairs:
        landing = preview.landings[preview.variable_landings[var]]
        yaw = preview.foothold_yaw[parent]
        cp, sp = np.cos(yaw), np.sin(yaw)
        pvar = int(preview.foothold_var[parent])
        ox, oy = preview.foothold_offset[parent]
        A[row, 2 * N + var] = cp
        A[row, 2 * N + m + var] = sp
        A[row + 1, 2 * N + var] = -sp
        A[row + 1, 2 * N + m + var] = cp
        if pvar >= 0:
            A[row, 2 * N + pvar] -= cp
            A[row, 2 * N + m + pvar] -= sp
            A[row + 1, 2 * N + pvar] += sp
            A[row + 1, 2 * N + m + pvar] -= cp
        shift_x = cp * ox + sp * oy
        shift_y = -sp * ox + cp * oy
        relative = max(
            abs(preview.foothold_yaw[2 + preview.variable_landings[var]] - yaw),
            abs(preview.foothold_yaw[landing.liftoff] - yaw),
        )
        half_l, half_w = p.foot_length_m / 2, p.foot_width_m / 2
        separation = half_w + half_l * abs(np.sin(relative)) + half_w * np.cos(relative)
        inner = max(p.step_lateral_min_m, separation)
        sigma = landing.side.lateral_sign
        if landing.side is FootSide.LEFT:
            y_lo, y_hi = inner, p.step_lateral_max_m
        else:
            y_lo, y_hi = -p.step_lateral_max_m, -inner
        lower[row] = -p.step_backward_max_m + shift_x
        upper[row] = p.step_forward_max_m + shift_x
        lower[row + 1] = y_lo + shift_y
        upper[row + 1] = y_hi + shift_y
        if per_pair == 4:
            cut = p.step_corner_cut_m
            A[row + 2] = A[row] + sigma * A[row + 1]
            A[row + 3] = -A[row] + sigma * A[row + 1]
            lower[row + 2] = lower[row + 3] = -INFINITY
            upper[row + 2] = p.step_forward_max_m + p.step_lateral_max_m - cut + shift_x
            upper[row + 2] += sigma * shift_y
            upper[row + 3] = p.step_backward_max_m + p.step_lateral_max_m - cut - shift_x
            upper[row + 3] += sigma * shift_y
        row += per_pair
    for var, parent in lifts:
        landing = preview.landings[preview.variable_landings[var]]
        yaw = preview.foothold_yaw[parent]
        cp, sp = np.cos(yaw), np.sin(yaw)
        relative = max(
            abs(preview.foothold_yaw[2 + preview.variable_landings[var]] - yaw),
            abs(preview.foothold_yaw[landing.liftoff] - yaw),
        )
        half_l, half_w = p.foot_length_m / 2, p.foot_width_m / 2
        separation = half_w + half_l * abs(np.sin(relative)) + half_w * np.cos(relative)
        sigma = landing.side.lateral_sign
        lvar = int(preview.foothold_var[landing.liftoff])
        pvar = int(preview.foothold_var[parent])
        if lvar >= 0:
            A[row, 2 * N + lvar] += -sigma * sp
            A[row, 2 * N + m + lvar] += sigma * cp
        if pvar >= 0:
            A[row, 2 * N + pvar] += sigma * sp
            A[row, 2 * N + m + pvar] -= sigma * cp
        d = preview.foothold_offset[landing.liftoff] - preview.foothold_offset[parent]
        lower[row] = separation - sigma * (-sp * d[0] + cp * d[1])
        upper[row] = INFINITY
        row += 1

    # Not in Herdt 2010: bounds on the capture point xi = c + c_d / omega at t_N, in the
    # frame of the last polygon. When the plan ends standing, xi lies near the centre of
    # the final double support, so the robot comes to rest with a stability margin
    # (Herdt's cost alone may stop the CoM on an edge). Otherwise the next step must be
    # able to catch xi: it may not pass the outer edge of the support foot (the other
    # foot cannot land beyond it) and stays within the reach of a step.
    hxk, hyk = (float(v) for v in preview.terminal_half)
    if preview.terminal_capture:
        rx = min(hxk, p.stop_capture_half_extent_m)
        ry = min(hyk, p.stop_capture_half_extent_m)
        bx, by = (-rx, rx), (-ry, ry)
    else:
        bx = (-p.step_backward_max_m - hxk, p.step_forward_max_m + hxk)
        reach = p.step_lateral_max_m + hyk
        by = (-reach, hyk) if preview.terminal_side > 0 else (-hyk, reach)
    cN, sN = math.cos(preview.terminal_yaw), math.sin(preview.terminal_yaw)
    ux = self._xi_s @ com_x - preview.terminal_offset[0]
    uy = self._xi_s @ com_y - preview.terminal_offset[1]
    A[row, :N] = cN * self._xi_u
    A[row, N : 2 * N] = sN * self._xi_u
    A[row + 1, :N] = -sN * self._xi_u
    A[row + 1, N : 2 * N] = cN * self._xi_u
    w = preview.terminal_weight
    A[row, fx] = -cN * w
    A[row, fy] = -sN * w
    A[row + 1, fx] = sN * w
    A[row + 1, fy] = -cN * w
    cu, cv = cN * ux + sN * uy, cN * uy - sN * ux
    lower[row], upper[row] = bx[0] - cu, bx[1] - cu
    lower[row + 1], upper[row + 1] = by[0] - cv, by[1] - cv
    return WalkingQP(H, g, A, lower, upper, m)
