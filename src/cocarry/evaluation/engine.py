"""The interface every evaluation engine implements, and the engines by name."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Protocol

from cocarry.errors import CocarryError
from cocarry.evaluation.episode_task import EpisodeTask

ENGINES = ("local", "ray")
RowCallback = Callable[[dict[str, Any]], None]


class Engine(Protocol):
    """Runs tasks and hands each finished row to a callback, in whatever order they finish."""

    name: str
    workers: int

    def run(self, tasks: Sequence[EpisodeTask], on_row: RowCallback) -> None: ...

    def close(self) -> None: ...


def make_engine(name: str, workers: int | None = None, address: str | None = None) -> Engine:
    """The engine ``name``: ``local`` (this process, or a process pool for workers > 1) or
    ``ray`` (a local Ray with ``workers`` CPUs, or the cluster at ``address``)."""
    if workers is not None and workers < 1:
        raise CocarryError(f"--workers must be >= 1, got {workers}")
    if name == "local":
        if address is not None:
            raise CocarryError("--address is for --engine ray")
        from cocarry.evaluation.local_engine import LocalEngine

        return LocalEngine(workers or 1)
    if name == "ray":
        from cocarry.evaluation.ray_engine import RayEngine

        return RayEngine(workers, address)
    raise CocarryError(f"unknown engine {name!r}: one of {', '.join(ENGINES)}")
