"""The walking generator's recovery from an infeasible sample, on references from a real run.

``data/infeasible_references.npy`` holds the generator's reference velocities, one per 5 ms
tick, of episode 10 of the default population's train split with the adaptive follower
(``data/default_train_00010_no_recovery.toml``, recorded with
``benchmarks/record_walking_references.py ... --until-failure-s 2``): a side-step, a stop, then
a brisk walk that the hands' regulator drives at the speed limit. At t = 15 s the hard QP has no
solution (all three backends agree): the ZMP rows of the first instants and the capture-point
bound cannot all hold. On the dyad host the generator is a pure function of these references,
so the replay is exact.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pytest

from cocarry.walking import WalkingParameters
from walking.walking_helpers import Run, run, signed_distance_inside, support_hull

DATA = Path(__file__).parent / "data" / "infeasible_references.npy"
INFEASIBLE_TICK = 3000  # t = 15.000 s


def _replay(params: WalkingParameters) -> Run:
    references = [tuple(float(v) for v in row) for row in np.load(DATA)]
    return run(references, params)  # type: ignore[arg-type]


def _zmp_inside_feet(r: Run, params: WalkingParameters, margin: bool) -> float:
    """The smallest distance of the ZMP inside its support [m] (negative: outside)."""
    return min(signed_distance_inside(s.zmp, support_hull(s, params, margin)) for s in r.states)


@pytest.fixture(scope="module")
def without_recovery() -> tuple[Run, WalkingParameters]:
    params = WalkingParameters(recovery_slack_weight=0.0)
    return _replay(params), params


@pytest.fixture(scope="module")
def with_recovery() -> tuple[Run, WalkingParameters]:
    params = WalkingParameters()
    return _replay(params), params


def test_without_the_recovery_the_sample_fails_and_the_legs_stop(without_recovery) -> None:  # type: ignore[no-untyped-def]
    # The case the recovery is for: if this stops failing, the data no longer tests it.
    r, params = without_recovery
    assert r.generator.failures > 0
    assert r.states[INFEASIBLE_TICK].safe_stop
    assert not any(s.safe_stop for s in r.states[:INFEASIBLE_TICK])
    # The stale plan's ZMP leaves the feet (measured: 0.47 m outside).
    assert _zmp_inside_feet(r, params, margin=False) < -0.1


def test_with_the_recovery_the_robot_walks_on_with_the_zmp_in_its_feet(  # type: ignore[no-untyped-def]
    with_recovery, without_recovery
) -> None:
    r, params = with_recovery
    assert r.generator.failures == 0
    assert not any(s.safe_stop for s in r.states)
    assert r.generator.balance_softenings > 0  # measured: 5 samples
    # The ZMP uses at most its security margin (0.02 m): it never leaves the feet. Measured:
    # 3 mm into the margin, 17 mm inside the feet at the closest.
    assert _zmp_inside_feet(r, params, margin=False) > 0.0
    assert _zmp_inside_feet(r, params, margin=True) > -min(
        params.zmp_margin_x_m, params.zmp_margin_y_m
    )
    # The samples that were feasible are solved as before: identical up to the first softening.
    hard, _ = without_recovery
    for a, b in zip(r.states[:INFEASIBLE_TICK], hard.states[:INFEASIBLE_TICK], strict=True):
        assert np.array_equal(a.com_position, b.com_position)


def test_the_recovery_is_logged_with_its_slack(caplog) -> None:  # type: ignore[no-untyped-def]
    caplog.set_level(logging.WARNING, logger="cocarry.walking")
    _replay(WalkingParameters())
    messages = [rec.getMessage() for rec in caplog.records]
    soft = [m for m in messages if "balance bounds soft" in m]
    assert soft and all("into its margin" in m for m in soft)
    assert not any("walking MPC failed" in m for m in messages)
