"""The feet's yaw, planned before the main MPC so that its constraints stay linear."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import SolverFailure
from cocarry.walking.qp_solver import QPSolver, make_qp_solver
from cocarry.walking.support_preview import PreviewedLanding
from cocarry.walking.walking_parameters import WalkingParameters

FloatArray = NDArray[np.float64]


class FootstepOrientationQP:
    """Yaw of the previewed landings (Herdt 2010, Sec. IV: orientations planned first).

    The variables are the yaws of the free landings; each tracks the previewed body yaw at the
    middle of its support. A support foot does not rotate. The yaw between a landing and the
    support foot of its swing is bounded, and so is the mean yaw rate of the swing foot from
    its lift-off to its landing. The hip-yaw joint of a landed foot stays within its range
    (jrl-walkgen's ``OrientationsPreview``: the foot's yaw relative to the trunk's, here the
    previewed body yaw) from its landing to its next lift-off; the body yaw is linear in time
    over the horizon, so the two ends suffice. A frozen landing keeps its yaw; a closing step
    takes its parent's.

    Args:
        params: Walking parameters.
        solver: QP backend; by default the one named in ``params``.
    """

    def __init__(self, params: WalkingParameters, solver: QPSolver | None = None) -> None:
        self.params = params
        self.solver = solver or make_qp_solver(params.qp_solver, params.qp_iteration_limit)
        #: Solves in which the hip-yaw rows were dropped (infeasible with them).
        self.hip_range_relaxations = 0

    def solve(
        self,
        landings: Sequence[PreviewedLanding],
        feet_yaw: tuple[float, float],
        reference_yaws: Sequence[float],
        frozen_yaw: float | None = None,
        stance_body_yaws: Sequence[tuple[float, float]] | None = None,
    ) -> FloatArray:
        """Yaw of each landing in [rad].

        Args:
            landings: Previewed landings.
            feet_yaw: (left, right) yaw of the feet in [rad] (lift-off yaw for a foot in the air).
            reference_yaws: Desired yaw of each landing in [rad].
            frozen_yaw: Yaw of the first landing if it is frozen.
            stance_body_yaws: Previewed body yaw [rad] at each landing and at that foot's next
                lift-off, for the hip-yaw range (None: no hip-yaw rows).

        Raises:
            SolverFailure: The QP failed (it cannot be infeasible when the feet are
                within the bounds).
        """
        p = self.params
        n_land = len(landings)
        # Each foothold's yaw as (variable index or -1, constant).
        expr: list[tuple[int, float]] = [(-1, feet_yaw[0]), (-1, feet_yaw[1])]
        n_var = 0
        refs: list[float] = []
        for j, landing in enumerate(landings):
            if landing.frozen:
                if frozen_yaw is None:
                    raise SolverFailure("a frozen landing needs its yaw")
                expr.append((-1, frozen_yaw))
            elif landing.closing:
                expr.append(expr[landing.parent])
            else:
                expr.append((n_var, 0.0))
                refs.append(float(reference_yaws[j]))
                n_var += 1
        if n_var == 0:
            return np.array([c for _, c in expr[2:]], dtype=float)
        rows: list[FloatArray] = []
        lower: list[float] = []
        upper: list[float] = []
        for j, landing in enumerate(landings):
            me = expr[2 + j]
            swing_time = landing.swing_samples * p.sampling_period_s
            for other, bound in (
                (expr[landing.parent], p.max_relative_yaw_rad),
                (expr[landing.liftoff], p.max_foot_yaw_rate_rad_s * swing_time),
            ):
                row = np.zeros(n_var)
                if me[0] >= 0:
                    row[me[0]] += 1.0
                if other[0] >= 0:
                    row[other[0]] -= 1.0
                if not row.any():
                    continue
                const = me[1] - other[1]
                rows.append(row)
                lower.append(-bound - const)
                upper.append(bound - const)
        n_core = len(rows)
        if stance_body_yaws is not None:
            # The hip-yaw joint, foot yaw minus body yaw, within its range: for the left leg
            # [-inward, outward], mirrored for the right one.
            inward, outward = p.hip_yaw_inward_max_rad, p.hip_yaw_outward_max_rad
            for j, landing in enumerate(landings):
                var, _ = expr[2 + j]
                if var < 0:
                    continue
                if landing.side.lateral_sign > 0:
                    lo, hi = -inward, outward
                else:
                    lo, hi = -outward, inward
                for body_yaw in stance_body_yaws[j]:
                    row = np.zeros(n_var)
                    row[var] = 1.0
                    rows.append(row)
                    lower.append(body_yaw + lo)
                    upper.append(body_yaw + hi)
        ref = np.asarray(refs)
        A = np.array(rows) if rows else np.zeros((0, n_var))
        lower_bound, upper_bound = np.array(lower), np.array(upper)
        row_values = A @ ref
        if np.all(row_values >= lower_bound) and np.all(row_values <= upper_bound):
            # The cost 1/2 |yaw - ref|^2 is least at ref: if ref is feasible, it is the
            # solution (straight walking, steady turns within the bounds), no solver needed.
            yaws = ref
        else:
            result = self.solver.solve(np.eye(n_var), -ref, A, lower_bound, upper_bound)
            if not result.success and len(rows) > n_core:
                # The body yaw is the integral of the reference, not bound to the feet: when
                # the feet lag it (footstep feedback, a robot with a narrow hip range), the
                # hip rows may have no solution with the others. Solved again without them,
                # counted; the relative yaw and the swing's yaw rate still hold.
                result = self.solver.solve(
                    np.eye(n_var), -ref, A[:n_core], lower_bound[:n_core], upper_bound[:n_core]
                )
                self.hip_range_relaxations += int(result.success)
            if not result.success:
                raise SolverFailure(f"footstep orientation QP: {result.status}")
            yaws = result.x
        return np.array([c if v < 0 else float(yaws[v]) for v, c in expr[2:]], dtype=float)[:n_land]
