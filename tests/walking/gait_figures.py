"""Gait figures of a walking trajectory, computed the same way for ours and for a reference.

The input is a trajectory sampled at a fixed rate: time, CoM, ZMP and both feet (x, y, z,
yaw). A foot is on the ground when its height is below ``GROUND_Z``; a landing is the tick at
which it comes down. Everything is in SI units (yaws in radians).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

#: A foot lower than this is on the ground [m] (the reference keeps a resting foot at 4e-5 m).
GROUND_Z = 2e-4


@dataclass(frozen=True)
class Trajectory:
    """A sampled walking trajectory.

    Attributes:
        time_s: (T,) time [s].
        com: (T, 2) CoM x, y [m].
        zmp: (T, 2) ZMP x, y [m].
        left: (T, 4) left foot x, y, z [m], yaw [rad].
        right: (T, 4) right foot, the same.
        foot_length_m: Sole length [m].
        foot_width_m: Sole width [m].
        body_yaw: (T,) the trunk's (body's) yaw [rad].
    """

    time_s: FloatArray
    com: FloatArray
    zmp: FloatArray
    left: FloatArray
    right: FloatArray
    foot_length_m: float
    foot_width_m: float
    body_yaw: FloatArray


def landings(traj: Trajectory) -> list[tuple[float, str, FloatArray, FloatArray]]:
    """(time [s], side, landed foot pose, other foot pose) at each touchdown."""
    out = []
    for name, foot, other in (("left", traj.left, traj.right), ("right", traj.right, traj.left)):
        down = foot[:, 2] < GROUND_Z
        for i in np.flatnonzero(down[1:] & ~down[:-1]) + 1:
            out.append((float(traj.time_s[i]), name, foot[i].copy(), other[i].copy()))
    out.sort(key=lambda item: item[0])
    return out


def _local(foot: FloatArray, support: FloatArray) -> tuple[float, float]:
    c, s = math.cos(support[3]), math.sin(support[3])
    dx, dy = foot[0] - support[0], foot[1] - support[1]
    return c * dx + s * dy, -s * dx + c * dy


def _corners(pose: FloatArray, half_l: float, half_w: float) -> FloatArray:
    c, s = math.cos(pose[3]), math.sin(pose[3])
    local = np.array([[half_l, half_w], [-half_l, half_w], [-half_l, -half_w], [half_l, -half_w]])
    return pose[:2] + local @ np.array([[c, s], [-s, c]])


#: Overlaps shallower than this are touching soles (the QP's tolerance) [m].
OVERLAP_TOLERANCE_M = 1e-6


def soles_overlap(a: FloatArray, b: FloatArray, length: float, width: float) -> bool:
    """True if the two soles (rectangles at poses x, y, _, yaw) overlap by more than
    ``OVERLAP_TOLERANCE_M`` (separating axes)."""
    ca, cb = _corners(a, length / 2, width / 2), _corners(b, length / 2, width / 2)
    for yaw in (a[3], b[3]):
        for axis in ((math.cos(yaw), math.sin(yaw)), (-math.sin(yaw), math.cos(yaw))):
            pa, pb = ca @ axis, cb @ axis
            tol = OVERLAP_TOLERANCE_M
            if pa.max() <= pb.min() + tol or pb.max() <= pa.min() + tol:
                return False
    return True


def _zmp_margin(zmp: FloatArray, foot: FloatArray, length: float, width: float) -> float:
    """Distance of the ZMP inside the sole's rectangle (negative outside) [m]."""
    x, y = _local(np.array([zmp[0], zmp[1], 0.0, 0.0]), foot)
    return min(length / 2 - abs(x), width / 2 - abs(y))


def straight_figures(traj: Trajectory, t0: float, t1: float) -> dict[str, float]:
    """Step length, width, ZMP margin in single support and lateral sway over [t0, t1] s."""
    steps = [item for item in landings(traj) if t0 <= item[0] <= t1]
    local = [_local(foot, support) for _, _, foot, support in steps]
    inside = (traj.time_s >= t0) & (traj.time_s <= t1)
    margins = []
    for i in np.flatnonzero(inside):
        left_down = traj.left[i, 2] < GROUND_Z
        right_down = traj.right[i, 2] < GROUND_Z
        if left_down != right_down:
            foot = traj.left[i] if left_down else traj.right[i]
            margins.append(_zmp_margin(traj.zmp[i], foot, traj.foot_length_m, traj.foot_width_m))
    sway = traj.com[inside, 1]
    return {
        "steps": float(len(steps)),
        "step_length_m": float(np.mean([x for x, _ in local])),
        "step_width_m": float(np.mean([abs(y) for _, y in local])),
        "zmp_margin_m": float(min(margins)),
        "lateral_sway_m": float(sway.max() - sway.min()),
    }


def turn_figures(traj: Trajectory, t0: float, t1: float) -> dict[str, float]:
    """Foot yaw per swing, relative feet yaw, feet yaw rate and overlaps over [t0, t1] s."""
    inside = (traj.time_s >= t0) & (traj.time_s <= t1)
    per_swing = []
    for foot in (traj.left, traj.right):
        down = foot[:, 2] < GROUND_Z
        lift = np.flatnonzero(~down[1:] & down[:-1])
        land = np.flatnonzero(down[1:] & ~down[:-1]) + 1
        for i in lift:
            after = land[land > i]
            if len(after) and t0 <= traj.time_s[i] <= t1:
                per_swing.append(abs(foot[after[0], 3] - foot[i, 3]))
    relative = np.abs(traj.left[inside, 3] - traj.right[inside, 3])
    feet_yaw = 0.5 * (traj.left[:, 3] + traj.right[:, 3])
    i0, i1 = np.flatnonzero(inside)[[0, -1]]
    overlap = [
        soles_overlap(traj.left[i], traj.right[i], traj.foot_length_m, traj.foot_width_m)
        for i in np.flatnonzero(inside)
    ]
    widths = [
        abs(_local(foot, support)[1]) for t, _, foot, support in landings(traj) if t0 <= t <= t1
    ]
    # The body's yaw rate over 0.1 s windows.
    t, yaw = traj.time_s[inside], traj.body_yaw[inside]
    stride = max(1, round(0.1 / float(np.median(np.diff(traj.time_s)))))
    rate = np.abs(yaw[stride:] - yaw[:-stride]) / (t[stride:] - t[:-stride])
    return {
        "body_yaw_rate_peak_rad_s": float(rate.max()),
        "body_yaw_rate_mean_rad_s": float((yaw[-1] - yaw[0]) / (t[-1] - t[0])),
        "yaw_per_swing_max_rad": float(max(per_swing)),
        "relative_yaw_max_rad": float(relative.max()),
        "feet_yaw_rate_mean_rad_s": float(
            (feet_yaw[i1] - feet_yaw[i0]) / (traj.time_s[i1] - traj.time_s[i0])
        ),
        "step_width_min_m": float(min(widths)),
        "overlap_ticks": float(sum(overlap)),
    }
