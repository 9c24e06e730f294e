"""Bad input and solver faults are never a crash: saturation, NaN, failed solves."""

from __future__ import annotations

import logging
import math

import numpy as np
import pytest

from cocarry.walking import QPResult, QPSolver, WalkingParameters, WalkingPatternGenerator
from cocarry.walking.qp_solver import DaqpSolver
from walking.walking_helpers import run, signed_distance_inside, support_hull

PARAMS = WalkingParameters()
#: Without the soft balance recovery: a failed solve goes straight to the stored plan.
NO_RECOVERY = WalkingParameters(recovery_slack_weight=0.0)


class FlakySolver(QPSolver):
    """DAQP, except for the solves whose numbers are in ``fail_on`` (NaN or infeasible)."""

    name = "flaky"

    def __init__(self, fail_on: set[int], nan: bool = False) -> None:
        super().__init__()
        self.inner = DaqpSolver()
        self.fail_on = fail_on
        self.nan = nan
        self.calls = 0

    def solve(self, H, g, A, lower, upper, warm_start=None):  # type: ignore[no-untyped-def]
        self.calls += 1
        if self.calls in self.fail_on:
            if self.nan:
                return QPResult(np.full(g.shape, np.nan), False, "non-finite solution", 3)
            return QPResult(np.full(g.shape, np.nan), False, "infeasible", 7)
        return self.inner.solve(H, g, A, lower, upper, warm_start)


def test_saturation_logged_when_it_starts_and_stops(caplog) -> None:  # type: ignore[no-untyped-def]
    caplog.set_level(logging.DEBUG, logger="cocarry.walking")
    refs = [(2.0, 0.0, 0.0)] * 300 + [(0.2, 0.0, 0.0)] * 300
    r = run(refs, PARAMS)
    assert r.states[0].reference_velocity_local == (PARAMS.max_forward_velocity_m_s, 0.0, 0.0)
    assert r.states[-1].reference_velocity_local == (0.2, 0.0, 0.0)
    messages = [rec.getMessage() for rec in caplog.records]
    assert sum("saturated" in m for m in messages) == 1
    assert sum("back within limits" in m for m in messages) == 1


@pytest.mark.parametrize("bad", [(math.nan, 0.0, 0.0), (0.0, math.inf, 0.0), (1.0, 2.0)])
def test_non_finite_or_malformed_reference_stops_without_crash(bad, caplog) -> None:  # type: ignore[no-untyped-def]
    caplog.set_level(logging.WARNING, logger="cocarry.walking")
    r = run([(0.3, 0.0, 0.0)] * 400 + [bad] * 400 + [(0.3, 0.0, 0.0)] * 10, PARAMS)  # type: ignore[list-item]
    assert r.states[500].reference_velocity_local == (0.0, 0.0, 0.0)
    assert r.states[-1].reference_velocity_local == (0.3, 0.0, 0.0)
    errors = [rec for rec in caplog.records if rec.levelno == logging.ERROR]
    assert len(errors) == 1
    assert all(np.isfinite(s.com_position).all() for s in r.states)


@pytest.mark.parametrize("nan", [False, True])
def test_failed_solve_keeps_last_plan_stops_and_logs(nan, caplog) -> None:  # type: ignore[no-untyped-def]
    caplog.set_level(logging.WARNING, logger="cocarry.walking")
    # Solves come in pairs (orientation QP, then MPC) while walking; fail a few MPC solves.
    solver = FlakySolver(fail_on={61, 63, 65}, nan=nan)
    gen = WalkingPatternGenerator(NO_RECOVERY, solver=solver)
    r = run([(0.3, 0.0, 0.0)] * round(12.0 / 0.005), generator=gen)
    assert gen.failures >= 1
    assert any(s.safe_stop for s in r.states)
    assert any(s.mpc_status.startswith("failed") for s in r.states)
    # The robot stops although the reference never went to zero, then walks again.
    phases = [s.timing_phase for s in r.states]
    first_fault = next(i for i, s in enumerate(r.states) if s.safe_stop)
    assert "standing" in phases[first_fault:]
    assert not r.states[-1].safe_stop
    messages = [rec.getMessage() for rec in caplog.records]
    assert sum("walking MPC failed" in m for m in messages) == 1
    assert sum("recovered" in m for m in messages) == 1
    # Balance is kept through the fallback on the stored plan.
    for state in r.states:
        assert signed_distance_inside(state.zmp, support_hull(state, PARAMS, False)) > 0.0


def test_a_failed_solve_is_retried_with_the_balance_bounds_soft(caplog) -> None:  # type: ignore[no-untyped-def]
    # With the recovery on (the default), the failed MPC solve is solved again with the
    # balance bounds soft; the retry succeeds, so the legs never stop.
    caplog.set_level(logging.WARNING, logger="cocarry.walking")
    solver = FlakySolver(fail_on={31})
    gen = WalkingPatternGenerator(PARAMS, solver=solver)
    r = run([(0.3, 0.0, 0.0)] * round(6.0 / 0.005), generator=gen)
    assert gen.failures == 0
    assert gen.balance_softenings == 1
    assert not any(s.safe_stop for s in r.states)
    messages = [rec.getMessage() for rec in caplog.records]
    assert sum("balance bounds soft" in m for m in messages) == 1
    for state in r.states:
        assert signed_distance_inside(state.zmp, support_hull(state, PARAMS, False)) > 0.0


def test_iteration_limit_is_a_failure_handled_as_a_safe_stop() -> None:
    params = WalkingParameters(qp_iteration_limit=1)
    r = run([(0.3, 0.0, 0.0)] * 400, params)
    assert r.generator.failures > 0
    assert any("iteration limit" in s.mpc_status for s in r.states)
    assert all(np.isfinite(s.com_position).all() for s in r.states)


def test_plan_exhausted_falls_back_to_emergency_regulation() -> None:
    solver = FlakySolver(fail_on=set(range(3, 10_000)))
    gen = WalkingPatternGenerator(PARAMS, solver=solver)
    r = run([(0.0, 0.0, 0.0)] * 1000, generator=gen)
    assert gen.safe_stop
    assert np.linalg.norm(r.states[-1].com_position[:2]) < 1e-6


@pytest.mark.parametrize("walk_s", [0.2, 0.6, 3.0])
def test_safe_stop_never_drives_the_com_away(walk_s) -> None:  # type: ignore[no-untyped-def]
    # Every solve fails once the reference stops (during the start-up, during the first step,
    # in steady walking): the fallback replays the stored plan only while the contacts are
    # those it was made for, then regulates the CoM over the feet.
    ref = (0.5, 0.0, 0.4)
    n = round(walk_s / 0.005)
    probe = WalkingPatternGenerator(PARAMS, solver=FlakySolver(set()))
    run([ref] * n, generator=probe)
    calls = probe.mpc.solver.calls  # type: ignore[attr-defined]
    solver = FlakySolver(set(range(calls + 1, 100_000)))
    gen = WalkingPatternGenerator(PARAMS, solver=solver)
    r = run([ref] * n + [(0.0, 0.0, 0.0)] * 1200, generator=gen)
    assert gen.safe_stop
    # Distance of the CoM outside the feet on the ground (0 inside).
    excursion = max(
        max(0.0, -signed_distance_inside(s.com_position[:2], support_hull(s, PARAMS, False)))
        for s in r.states[n:]
    )
    # Stated bound (docs/walking.md): 0.25 m outside the feet (measured 0.10 to 0.22 m, with
    # every later solve failing; 0.11 to 0.18 m before the yaw-acceleration limit changed the
    # start of this reference; the previous fallback left the feet by 0.3 to 0.8 m).
    assert excursion < 0.25
    final = r.states[-1]
    centre = 0.5 * (final.left_foot_pose[:2] + final.right_foot_pose[:2])
    assert np.linalg.norm(final.com_position[:2] - centre) < 0.12
