"""The IK's CoM target: the pattern generator's CoM corrected for the load and the DCM error."""

from __future__ import annotations

import math

import numpy as np

from cocarry.simulation.mujoco.mujoco_parameters import BalanceParameters


def _rotate(yaw: float, vector: np.ndarray) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([c * vector[0] - s * vector[1], s * vector[0] + c * vector[1]])


class ComStabilizer:
    """Turns the planned CoM into the CoM target of the whole-body IK.

    The walking pattern generator plans the ZMP of the robot alone. With the table, the
    hands' wrench on the object F (so ``-F`` on the robot, at X) moves the ZMP; statically
    ``p = (M g c + F_z X - F_h X_z) / (M g + F_z)`` per horizontal axis (heights above the
    floor). The load compensation moves the CoM by ``-F_z (X - p) / (M g)``, low-passed, so
    that the vertical load does not move the real ZMP (the horizontal term ``F_h X_z`` is left
    out: it closes a positive loop through the compliant arms). The DCM feedback moves it further by
    ``-k (xi - xi_ref)``, ``xi = c + dc / omega``, which shifts the real ZMP against the
    divergence (the servos are stiff: a CoM target shift is a ZMP shift). The DCM offset is
    low-passed (``dcm_filter_cutoff_hz``).

    The DCM error is measured **relative to the support** (the stance foot, or the middle of
    the feet in double support), in the support's frame: the measured DCM relative to the
    measured support against the planned DCM relative to the planned support. The plan's
    world frame and the real one drift apart as the feet land short or slip (measured: 8 cm
    over 12 s of walking), and a world-frame error would feed that drift back as a CoM shift
    (with gain 0.5 the standing robot rocked); relative to the support only the robot's
    rocking on its feet is left, which is what the feedback must damp.

    Args:
        parameters: Gains, filter and bound.
        robot_mass_kg: Mass of the robot [kg].
        com_height_m: Height of the CoM above the floor [m] (the pendulum's).
        period_s: Control period [s].
        gravity_m_s2: Gravity [m/s^2].
    """

    def __init__(
        self,
        parameters: BalanceParameters,
        robot_mass_kg: float,
        com_height_m: float,
        period_s: float,
        gravity_m_s2: float = 9.81,
    ) -> None:
        self.parameters = parameters
        self._weight_n = robot_mass_kg * gravity_m_s2
        self._omega = math.sqrt(gravity_m_s2 / com_height_m)
        self._alpha = -math.expm1(-2.0 * math.pi * parameters.load_filter_cutoff_hz * period_s)
        cutoff = parameters.dcm_filter_cutoff_hz
        self._dcm_alpha = 1.0 if cutoff is None else -math.expm1(-2.0 * math.pi * cutoff * period_s)
        self.load_offset_m = np.zeros(2)
        self.dcm_offset_m = np.zeros(2)
        self.dcm_error_m = np.zeros(2)
        self._initialised = False

    def reset(self) -> None:
        self.load_offset_m = np.zeros(2)
        self.dcm_offset_m = np.zeros(2)
        self.dcm_error_m = np.zeros(2)
        self._initialised = False

    def step(
        self,
        com_planned_world: np.ndarray,
        com_velocity_planned_world: np.ndarray,
        com_measured_world: np.ndarray,
        com_velocity_measured_world: np.ndarray,
        force_on_object_world: np.ndarray,
        position_x_world: np.ndarray,
        support_planned_world: tuple[float, float, float] | None = None,
        support_measured_world: tuple[float, float, float] | None = None,
        feedback: bool = True,
    ) -> np.ndarray:
        """The horizontal CoM target (x, y) [m], world frame.

        Args:
            com_planned_world: Planned CoM (x, y, ...) [m].
            com_velocity_planned_world: Planned CoM velocity [m/s].
            com_measured_world: Measured CoM [m].
            com_velocity_measured_world: Measured CoM velocity [m/s].
            force_on_object_world: F, the hands' force on the object [N], world frame.
            position_x_world: X, where F is applied [m], world frame.
            support_planned_world: Planned support (x [m], y [m], yaw [rad]); with
                ``support_measured_world`` the DCM error is taken relative to the support.
            support_measured_world: Measured support (x [m], y [m], yaw [rad]).
            feedback: False to leave the DCM feedback out of this tick's target.
        """
        p = self.parameters
        c_ref = np.asarray(com_planned_world, dtype=float)[:2]
        if p.load_compensation:
            f = np.asarray(force_on_object_world, dtype=float)
            x = np.asarray(position_x_world, dtype=float)
            # the vertical load only: the horizontal term closes a positive loop through the
            # arms (moving the CoM accelerates the table, which changes F_h; checked)
            raw = -f[2] * (x[:2] - c_ref) / self._weight_n
            if not self._initialised:
                self.load_offset_m = raw
                self._initialised = True
            self.load_offset_m = self.load_offset_m + self._alpha * (raw - self.load_offset_m)
        xi = np.asarray(com_measured_world, dtype=float)[:2] + (
            np.asarray(com_velocity_measured_world, dtype=float)[:2] / self._omega
        )
        xi_ref = c_ref + np.asarray(com_velocity_planned_world, dtype=float)[:2] / self._omega
        if support_planned_world is not None and support_measured_world is not None:
            # (xi - s_measured) in the measured support frame against (xi_ref - s_planned) in
            # the planned one, back to the world by the planned support's yaw
            px, py, pyaw = support_planned_world
            mx, my, myaw = support_measured_world
            local_measured = _rotate(-myaw, xi - np.array([mx, my]))
            local_planned = _rotate(-pyaw, xi_ref - np.array([px, py]))
            error = _rotate(pyaw, local_measured - local_planned)
        else:
            error = xi - xi_ref
        self.dcm_error_m = error
        target = -p.dcm_feedback_gain * error if feedback else np.zeros(2)
        # low-passed: the measured CoM velocity answers a CoM target step within a tick, so
        # the unfiltered feedback closed a loop at the control rate (the joint targets and
        # the wrist force alternated tick to tick, +-16 N, measured)
        self.dcm_offset_m = self.dcm_offset_m + self._dcm_alpha * (target - self.dcm_offset_m)
        offset = self.load_offset_m + self.dcm_offset_m
        norm = float(np.linalg.norm(offset))
        if norm > p.max_com_offset_m:
            offset = offset * (p.max_com_offset_m / norm)
        return c_ref + offset

    def telemetry(self) -> dict[str, float]:
        return {
            "balance/load_offset_x_m": float(self.load_offset_m[0]),
            "balance/load_offset_y_m": float(self.load_offset_m[1]),
            "balance/dcm_offset_x_m": float(self.dcm_offset_m[0]),
            "balance/dcm_offset_y_m": float(self.dcm_offset_m[1]),
            "balance/dcm_error_x_m": float(self.dcm_error_m[0]),
            "balance/dcm_error_y_m": float(self.dcm_error_m[1]),
        }
