"""A second estimate of the hands' horizontal force: Newton for the whole robot, from its soles.

The wrist sensors measure the force the hands apply on the object. A robot with force-torque
sensors at its soles measures it a second time, through its own dynamics. Newton for the
whole robot (mass ``m``, CoM ``c``), whose only contacts are the floor under its soles and
the object in its hands:

    m c_ddot = m g + sum_soles f_floor + f_object_on_hands

and the hands' force on the object is the opposite of the object's on the hands, so on the
horizontal axes (g has none):

    f_hands_xy = sum_soles f_floor_xy - m c_ddot_xy

``c_ddot`` is the tick's mean acceleration of the CoM, from the change of the CoM's
velocity over the tick: the velocity a robot knows from its joint encoders (the CoM's
motion relative to its base) and its IMU (the base's motion). Only its change over one tick
enters, the integral of the accelerometer over that tick, so no integration drifts.

Pure math, no simulator: the host that has soles gives the sums (see
``simulation/mujoco/mujoco_simulator.py``). The estimate is noisy from tick to tick (a
swinging foot's own inertia, which the soles' static compensation leaves in, the ripple of
the CoM's acceleration at footfalls); the cross-check low-passes it
(:class:`cocarry.safety.wrench_crosscheck.WrenchCrossCheck`).
"""

from __future__ import annotations

from cocarry.errors import InvalidParameter


class HandsForceFromSoles:
    """The hands' horizontal force on the object [N] from the soles and the CoM's motion.

    Args:
        robot_mass_kg: The whole robot's mass [kg], everything above the floor (the feet
            and the grippers beyond the wrist sensors included).
        period_s: Control period [s].
    """

    def __init__(self, robot_mass_kg: float, period_s: float) -> None:
        if not robot_mass_kg > 0.0:
            raise InvalidParameter("robot_mass_kg", robot_mass_kg, "> 0")
        if not period_s > 0.0:
            raise InvalidParameter("period_s", period_s, "> 0")
        self.robot_mass_kg = robot_mass_kg
        self.period_s = period_s
        self._velocity: tuple[float, float] | None = None
        #: The last estimate (fx, fy) [N], world frame; None before the second tick.
        self.force_xy: tuple[float, float] | None = None

    def reset(self) -> None:
        self._velocity = None
        self.force_xy = None

    def step(
        self, soles_force_xy: tuple[float, float], com_velocity_xy: tuple[float, float]
    ) -> tuple[float, float] | None:
        """This tick's estimate; None on the first tick (no acceleration yet).

        Args:
            soles_force_xy: The floor's horizontal force on both soles, summed [N], world
                frame (the tick's mean reading).
            com_velocity_xy: The robot's CoM velocity [m/s], world frame, at the end of the
                tick.
        """
        previous = self._velocity
        vx, vy = float(com_velocity_xy[0]), float(com_velocity_xy[1])
        self._velocity = (vx, vy)
        if previous is None:
            return None
        m_over_t = self.robot_mass_kg / self.period_s
        # f_hands_xy = sum f_floor_xy - m c_ddot_xy, c_ddot the tick's mean acceleration
        fx = float(soles_force_xy[0]) - m_over_t * (vx - previous[0])
        fy = float(soles_force_xy[1]) - m_over_t * (vy - previous[1])
        self.force_xy = (fx, fy)
        return self.force_xy
