"""The optimised QP assembly describes the same QP as the plain reference assembly."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.walking import WalkingMPC, WalkingParameters, WalkingPatternGenerator
from walking.reference_build import reference_build
from walking.walking_helpers import random_references

PARAMS = WalkingParameters()


def _recorded_cases(seed: int, duration_s: float):  # type: ignore[no-untyped-def]
    """(mpc, com_x, com_y, preview, vref) of every MPC build along a random run."""
    gen = WalkingPatternGenerator(PARAMS)
    mpc = gen.mpc
    cases = []
    original = mpc.build

    def recording_build(com_x, com_y, preview, vref):  # type: ignore[no-untyped-def]
        cases.append((com_x.copy(), com_y.copy(), preview, vref.copy()))
        return original(com_x, com_y, preview, vref)

    mpc.build = recording_build  # type: ignore[method-assign]
    for ref in random_references(np.random.default_rng(seed), duration_s):
        gen.step(ref)
    mpc.build = original  # type: ignore[method-assign]
    return mpc, cases


def _assert_same_qp(mpc: WalkingMPC, com_x, com_y, preview, vref) -> None:  # type: ignore[no-untyped-def]
    ref = reference_build(mpc, com_x, com_y, preview, vref)
    # The generator's MPC (its caches filled along the run: mostly cache hits) and a new one
    # (every cached block built for this preview).
    for builder in (mpc, WalkingMPC(PARAMS)):
        new = builder.build(com_x, com_y, preview, vref)
        assert new.n_footsteps == ref.n_footsteps
        for name in ("H", "g", "A", "lower", "upper"):
            a, b = getattr(new, name), getattr(ref, name)
            assert a.shape == b.shape, name
            np.testing.assert_allclose(a, b, rtol=0.0, atol=1e-9, err_msg=name)


@pytest.mark.parametrize("seed", [0, 1])
def test_build_matches_reference_along_random_runs(seed: int) -> None:
    mpc, cases = _recorded_cases(seed, 30.0)
    kinds = set()
    for com_x, com_y, preview, vref in cases:
        _assert_same_qp(mpc, com_x, com_y, preview, vref)
        kinds.add((preview.n_footsteps, mpc.is_periodic(preview), len(preview.extra_instant) > 0))
    # The runs cover standing, steps with one and two free landings, steady walking and the
    # extra rows of sliding boxes between feet of different yaws.
    assert {0, 1, 2} <= {k[0] for k in kinds}
    assert any(k[1] for k in kinds) and any(k[2] for k in kinds)


def test_build_matches_reference_on_random_states() -> None:
    # Random CoM states and references on the recorded support previews: every block of the
    # QP depends on them (gradient, ZMP and capture-point bounds, periodic targets).
    mpc, cases = _recorded_cases(2, 20.0)
    rng = np.random.default_rng(7)
    N = PARAMS.horizon_samples
    for _, _, preview, _ in cases[::3]:
        com_x = rng.normal(0.0, [0.5, 0.3, 1.0])
        com_y = rng.normal(0.0, [0.5, 0.3, 1.0])
        v = rng.uniform(-0.5, 0.5, 2)
        turn = rng.uniform(-0.08, 0.08) * np.arange(N)
        vref = np.stack(
            [np.cos(turn) * v[0] - np.sin(turn) * v[1], np.sin(turn) * v[0] + np.cos(turn) * v[1]],
            axis=1,
        )
        _assert_same_qp(mpc, com_x, com_y, preview, vref)


def test_last_solve_is_public_and_the_hessian_is_not_copied_per_sample() -> None:
    gen = WalkingPatternGenerator(PARAMS)
    for _ in range(200):
        state = gen.step((0.3, 0.0, 0.2))
    mpc = gen.mpc
    assert mpc.last_qp is not None and mpc.last_solution is not None
    assert state.mpc_build_time_s == mpc.last_solution.build_time_s > 0
    assert state.mpc_solve_time_s == mpc.last_solution.solve_time_s > 0
    assert not mpc.last_qp.H.flags.writeable  # cached per support pattern
