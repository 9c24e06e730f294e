"""The simulation backends a run can use, by name.

A backend is a callable ``(scenario, seed, follower) -> Simulator``; every simulator records
the same log schema (cocarry.analysis.log_schema), so metrics, figures and the CLI do not
know which one ran.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

import pandas as pd

from cocarry.errors import CocarryError
from cocarry.scenario.scenario import Scenario


class Simulator(Protocol):
    """What the runner needs from a simulator."""

    scenario: Scenario
    seed: int
    follower: str

    @property
    def collisions(self) -> int:
        """Collision onsets so far."""
        ...

    @property
    def goal_time_s(self) -> float | None:
        """Time of the table's last entry into the goal region, if it is in it."""
        ...

    def run(self, progress: Callable[[float], Any] | None = None) -> None: ...

    def frame(self) -> pd.DataFrame:
        """The run's log, in the log schema."""
        ...


BackendFactory = Callable[[Scenario, int | None, str | None], Simulator]


def _dyad(scenario: Scenario, seed: int | None, follower: str | None) -> Simulator:
    from cocarry.simulation.dyad.dyad_simulator import DyadSimulator

    return DyadSimulator(scenario, seed=seed, follower=follower)


BACKENDS: dict[str, BackendFactory] = {"dyad": _dyad}


def register_backend(name: str, factory: BackendFactory) -> None:
    BACKENDS[name] = factory


def make_simulator(
    backend: str, scenario: Scenario, seed: int | None = None, follower: str | None = None
) -> Simulator:
    """Build the simulator ``backend`` for a scenario.

    Raises:
        CocarryError: Unknown backend.
    """
    if backend.startswith("mujoco") and backend not in BACKENDS:
        try:
            import cocarry.simulation.mujoco.mujoco_backend  # noqa: F401  (registers itself)
        except ImportError as exc:
            raise CocarryError(f"the mujoco backend cannot be loaded: {exc}") from exc
    factory = BACKENDS.get(backend)
    if factory is None:
        raise CocarryError(f"unknown backend {backend!r}: one of {', '.join(sorted(BACKENDS))}")
    return factory(scenario, seed, follower)
