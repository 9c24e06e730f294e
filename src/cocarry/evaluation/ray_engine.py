"""The Ray engine: tasks as Ray remote functions, on a local Ray or an existing cluster."""

from __future__ import annotations

import logging
import os
from collections.abc import Sequence
from typing import Any

from cocarry.errors import CocarryError
from cocarry.evaluation.engine import RowCallback
from cocarry.evaluation.episode_task import EpisodeTask, run_task

#: Object store of a local Ray: rows and scenarios are small.
LOCAL_OBJECT_STORE_BYTES = 200 * 1024 * 1024


class RayEngine:
    """Each task a Ray task of one CPU.

    Without ``address`` it starts a Ray on this machine with ``workers`` CPUs (default: all
    of them) and stops it on :meth:`close`. With ``address`` (``ray://host:10001`` or
    ``host:6379``, or ``auto``) it joins that cluster; ``workers`` then caps how many tasks
    run at once (default: as many as the cluster takes). Every node must have the same
    cocarry installed (docs/evaluation.md).

    Args:
        workers: CPUs of the local Ray, or the most tasks in flight on a cluster.
        address: A running cluster to join.
    """

    name = "ray"

    def __init__(self, workers: int | None = None, address: str | None = None) -> None:
        # Under ``uv run`` Ray would otherwise ship the working directory to every worker and
        # rebuild an environment there with ``uv run``; the workers use this interpreter's
        # installed cocarry instead (read by Ray when it is imported).
        os.environ.setdefault("RAY_ENABLE_UV_RUN_RUNTIME_ENV", "0")
        try:
            import ray
        except ImportError as exc:  # pragma: no cover - ray is a dependency
            raise CocarryError(f"--engine ray needs the ray package: {exc}") from None
        self._ray = ray
        self.address = address
        self._started = False
        if not ray.is_initialized():
            options: dict[str, Any] = {
                "include_dashboard": False,
                "logging_level": logging.ERROR,
                "log_to_driver": False,
            }
            if address is None:
                # "local": a new Ray of its own, never one already running on this machine.
                options["address"] = "local"
                options["num_cpus"] = workers or os.cpu_count() or 1
                options["object_store_memory"] = LOCAL_OBJECT_STORE_BYTES
            else:
                options["address"] = address
            try:
                ray.init(**options)
            except (ConnectionError, ValueError, RuntimeError) as exc:
                raise CocarryError(
                    f"cannot start or join Ray (address {address!r}): {exc}"
                ) from None
            self._started = True
        cpus = int(ray.cluster_resources().get("CPU", 1))
        self.workers = workers or cpus
        # On a cluster ``workers`` is a cap on the tasks in flight; locally Ray's CPUs are.
        self._window = workers if (address is not None and workers) else 2 * self.workers
        self._remote = ray.remote(num_cpus=1)(run_task)

    def run(self, tasks: Sequence[EpisodeTask], on_row: RowCallback) -> None:
        ray = self._ray
        queue = list(reversed(tasks))
        pending: list[Any] = []
        window = self._window
        try:
            while queue or pending:
                while queue and len(pending) < window:
                    pending.append(self._remote.remote(queue.pop()))
                # A timeout, so that Ctrl-C is seen while every task is still running.
                finished, pending = ray.wait(pending, num_returns=1, timeout=1.0)
                for ref in finished:
                    on_row(ray.get(ref))
        except BaseException:
            for ref in pending:
                ray.cancel(ref, force=True)
            raise

    def close(self) -> None:
        if self._started:
            self._ray.shutdown()
            self._started = False
