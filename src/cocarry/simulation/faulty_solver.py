"""A walking QP solver that fails on demand: the ``walking_solver_failure`` fault."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from cocarry.walking.qp_solver import FloatArray, QPResult, QPSolver


class FaultySolver(QPSolver):
    """Delegates to the real solver, except while ``failing()`` says the solve fails.

    A failed solve is reported the way a real one is (no solution, a status in words), so
    the walking generator's own fault handling runs, as it would on the robot.

    Args:
        inner: The real solver.
        failing: True while the fault is active.
    """

    name = "faulty"

    def __init__(self, inner: QPSolver, failing: Callable[[], bool]) -> None:
        super().__init__(inner.iteration_limit)
        self.inner = inner
        self.failing = failing

    def solve(
        self,
        H: FloatArray,
        g: FloatArray,
        A: FloatArray,
        lower: FloatArray,
        upper: FloatArray,
        warm_start: FloatArray | None = None,
    ) -> QPResult:
        if self.failing():
            return QPResult(np.full(len(g), np.nan), False, "injected fault: infeasible", 0)
        return self.inner.solve(H, g, A, lower, upper, warm_start)
