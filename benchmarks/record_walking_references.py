"""Record the walking generator's reference velocities of one dyad run, for an offline replay.

Run with::

    uv run python benchmarks/record_walking_references.py SCENARIO_OR_TOML OUT.npy \
        [--follower F] [--seed N] [--until-failure-s S]

On the dyad simulator the walking pattern generator is a pure function of the reference
velocities it is given, one per control tick (no measured feet): the (n, 3) array saved here
(vx [m/s], vy [m/s], wz [rad/s], in the robot frame, before the generator's saturation)
replays the run's walking exactly with ``WalkingPatternGenerator.step``. With
``--until-failure-s S`` the array ends S seconds after the generator's first failed sample
(a test then needs only that much). The replay test of the walking recovery
(``tests/walking/test_balance_recovery.py``) uses such a recording.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from cocarry.runner import simulate
from cocarry.scenario import Scenario
from cocarry.scenario.loader import load_scenario
from cocarry.walking.walking_pattern_generator import WalkingPatternGenerator


def record(
    scenario: Scenario, follower: str | None, seed: int | None
) -> tuple[np.ndarray, int | None, dict[str, object]]:
    """The references of one run, the tick of the first failed sample and the run's summary."""
    references: list[tuple[float, float, float]] = []
    first_failure: list[int] = []
    original = WalkingPatternGenerator.step

    def recording_step(self, reference, measured_feet=None):  # type: ignore[no-untyped-def]
        if measured_feet is not None:
            raise SystemExit("this host measures the feet: the references alone do not replay")
        references.append(tuple(float(v) for v in reference))  # type: ignore[arg-type]
        state = original(self, reference, measured_feet)
        if self.failures and not first_failure:
            first_failure.append(len(references) - 1)
        return state

    WalkingPatternGenerator.step = recording_step  # type: ignore[method-assign]
    try:
        result = simulate(scenario, seed=seed, follower=follower)
    finally:
        WalkingPatternGenerator.step = original  # type: ignore[method-assign]
    return np.array(references), (first_failure or [None])[0], result.summary


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="shipped scenario name or TOML file")
    parser.add_argument("out", type=Path, help="the .npy file to write")
    parser.add_argument("--follower", default=None)
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument("--until-failure-s", type=float, default=None)
    args = parser.parse_args(argv)
    scenario = load_scenario(args.scenario)
    period = scenario.control.period_s
    references, failure, summary = record(scenario, args.follower, args.seed)
    print(f"success: {summary['success']}, failure: {summary['failure']}")
    if failure is None:
        print("the walking generator never failed")
    else:
        print(f"first failed sample at tick {failure} (t = {failure * period:.3f} s)")
        if args.until_failure_s is not None:
            references = references[: failure + round(args.until_failure_s / period)]
    np.save(args.out, references)
    print(f"{len(references)} references written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
