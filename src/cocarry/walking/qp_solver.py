"""Dense QP solvers behind one small interface, with their status checked on every solve.

The problem is ``min 1/2 x' H x + g' x`` subject to ``lower <= A x <= upper``. The default,
DAQP (a dual active-set solver), is a run-time dependency; ProxQP and quadprog are only used
for the benchmark's comparison and are imported lazily.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from mypy_extensions import mypyc_attr
from numpy.typing import NDArray

from cocarry.errors import InvalidParameter

FloatArray = NDArray[np.float64]

#: Bound magnitude treated as infinite.
INFINITY = 1e20


@dataclass(frozen=True)
class QPResult:
    """Outcome of one solve.

    Attributes:
        x: Primal solution (NaN when no solution).
        success: True only for an optimal, finite solution.
        status: The solver's status, in words.
        iterations: Solver iterations.
    """

    x: FloatArray
    success: bool
    status: str
    iterations: int


def _checked(x: Any, ok: bool, status: str, iterations: int, n: int) -> QPResult:
    x = np.asarray(x, dtype=float).reshape(-1)
    if ok and (x.shape != (n,) or not np.all(np.isfinite(x))):
        ok, status = False, "non-finite solution"
    if not ok:
        x = np.full(n, np.nan)
    return QPResult(x, ok, status, iterations)


# Compiled by mypyc (tools/build_compiled.py): subclasses elsewhere stay interpreted.
@mypyc_attr(allow_interpreted_subclasses=True)
class QPSolver:
    """Base class of the dense QP backends.

    Args:
        iteration_limit: Iteration limit; reaching it is a failure.
    """

    name = "abstract"

    def __init__(self, iteration_limit: int = 1000) -> None:
        self.iteration_limit = int(iteration_limit)

    def solve(
        self,
        H: FloatArray,
        g: FloatArray,
        A: FloatArray,
        lower: FloatArray,
        upper: FloatArray,
        warm_start: FloatArray | None = None,
    ) -> QPResult:
        """Solve the QP; never raises on a numerical failure, which ``success`` reports."""
        raise NotImplementedError


class DaqpSolver(QPSolver):
    """DAQP, warm-started from a primal guess (its nearly active constraints)."""

    name = "daqp"
    _STATUS: ClassVar[dict[int, str]] = {
        1: "optimal",
        2: "soft optimal",
        -1: "infeasible",
        -2: "cycling",
        -3: "unbounded",
        -4: "iteration limit",
        -5: "nonconvex",
        -6: "overdetermined initial active set",
    }

    def __init__(self, iteration_limit: int = 1000) -> None:
        super().__init__(iteration_limit)
        import daqp

        self._daqp = daqp

    def solve(
        self,
        H: FloatArray,
        g: FloatArray,
        A: FloatArray,
        lower: FloatArray,
        upper: FloatArray,
        warm_start: FloatArray | None = None,
    ) -> QPResult:
        n = g.shape[0]
        kwargs: dict[str, Any] = {"iter_limit": self.iteration_limit}
        if warm_start is not None and warm_start.shape == (n,) and np.all(np.isfinite(warm_start)):
            kwargs["primal_start"] = warm_start
        # DAQP wants writable buffers; it may work in place, so it never sees cached arrays.
        x, _, flag, info = self._daqp.solve(
            np.array(H), np.array(g), np.array(A), np.array(upper), np.array(lower), **kwargs
        )
        status = self._STATUS.get(int(flag), f"exit flag {flag}")
        return _checked(x, int(flag) == 1, status, int(info.get("iterations", 0)), n)


class ProxsuiteSolver(QPSolver):
    """ProxQP (dense backend), warm-started from a primal guess."""

    name = "proxsuite"

    def __init__(self, iteration_limit: int = 1000) -> None:
        super().__init__(iteration_limit)
        from proxsuite import proxqp

        self._proxqp = proxqp

    def solve(
        self,
        H: FloatArray,
        g: FloatArray,
        A: FloatArray,
        lower: FloatArray,
        upper: FloatArray,
        warm_start: FloatArray | None = None,
    ) -> QPResult:
        proxqp = self._proxqp
        n = g.shape[0]
        kwargs: dict[str, Any] = {
            "max_iter": self.iteration_limit,
            "eps_abs": 1e-9,
            "eps_rel": 0.0,
        }
        if warm_start is not None and warm_start.shape == (n,) and np.all(np.isfinite(warm_start)):
            kwargs["x"] = warm_start
            kwargs["initial_guess"] = proxqp.InitialGuess.WARM_START
        res = proxqp.dense.solve(H, g, None, None, A, lower, upper, **kwargs)
        ok = res.info.status == proxqp.PROXQP_SOLVED
        return _checked(res.x, ok, str(res.info.status), int(res.info.iter), n)


class QuadprogSolver(QPSolver):
    """quadprog (Goldfarb-Idnani dual active set); it has no warm start."""

    name = "quadprog"

    def __init__(self, iteration_limit: int = 1000) -> None:
        super().__init__(iteration_limit)
        import quadprog

        self._quadprog = quadprog

    def solve(
        self,
        H: FloatArray,
        g: FloatArray,
        A: FloatArray,
        lower: FloatArray,
        upper: FloatArray,
        warm_start: FloatArray | None = None,
    ) -> QPResult:
        n = g.shape[0]
        has_up = upper < INFINITY
        has_lo = lower > -INFINITY
        C = np.vstack([-A[has_up], A[has_lo]]).T
        b = np.concatenate([-upper[has_up], lower[has_lo]])
        try:
            out = self._quadprog.solve_qp(np.array(H), -g, np.ascontiguousarray(C), b, 0)
        except ValueError as exc:  # quadprog reports infeasibility by raising
            return _checked(np.full(n, np.nan), False, str(exc), 0, n)
        return _checked(out[0], True, "optimal", int(out[3][0]), n)


_SOLVERS: dict[str, type[QPSolver]] = {
    "daqp": DaqpSolver,
    "proxsuite": ProxsuiteSolver,
    "quadprog": QuadprogSolver,
}


def make_qp_solver(name: str, iteration_limit: int = 1000) -> QPSolver:
    """The backend called ``name`` (``daqp``, ``proxsuite`` or ``quadprog``)."""
    if name not in _SOLVERS:
        raise InvalidParameter("qp_solver", name, "one of " + ", ".join(sorted(_SOLVERS)))
    return _SOLVERS[name](iteration_limit)
