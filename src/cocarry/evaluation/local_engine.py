"""The local engine: tasks in this process, or in a pool of worker processes."""

from __future__ import annotations

import multiprocessing
from collections.abc import Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any

from cocarry.evaluation.engine import RowCallback
from cocarry.evaluation.episode_task import EpisodeTask, run_task


class LocalEngine:
    """One worker: a plain loop in this process. More: a process pool of that size (spawned
    processes, so nothing of this process's state leaks into a run).

    Args:
        workers: Number of processes running tasks.
    """

    name = "local"

    def __init__(self, workers: int = 1) -> None:
        self.workers = workers
        self._pool: ProcessPoolExecutor | None = None

    def run(self, tasks: Sequence[EpisodeTask], on_row: RowCallback) -> None:
        if self.workers == 1:
            for task in tasks:
                on_row(run_task(task))
            return
        if self._pool is None:
            self._pool = ProcessPoolExecutor(
                self.workers, mp_context=multiprocessing.get_context("spawn")
            )
        # A bounded window of submitted tasks, so an interruption leaves little in flight.
        queue = list(reversed(tasks))
        pending: set[Future[dict[str, Any]]] = set()
        try:
            while queue or pending:
                while queue and len(pending) < 2 * self.workers:
                    pending.add(self._pool.submit(run_task, queue.pop()))
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in finished:
                    on_row(future.result())
        except BaseException:
            for future in pending:
                future.cancel()
            raise

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
