"""A live run logged in the run-log format of ``cocarry run``, safe against abrupt stops."""

from __future__ import annotations

import json
import logging
import multiprocessing
import os
import queue
import threading
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from cocarry.analysis.log_parts import LOG_NAME, PARTS, join_parts
from cocarry.web.run_log_files import RunLogFiles, make_run_folder
from cocarry.web.session_log import SessionLog

#: How much lower than the server the child joining a closed log runs (POSIX niceness).
_JOIN_NICENESS = 10

logger = logging.getLogger(__name__)

__all__ = ["LOG_NAME", "PARTS", "ParquetSessionLog", "join_parts", "recover_logs"]


class ParquetSessionLog(SessionLog):
    """Rows go to ``<run>/parts/part-NNNNNN.parquet`` every ``chunk_rows``; the end joins them.

    Each part is a complete log in the schema of :mod:`cocarry.analysis.log_schema` (written to
    a temporary name, then renamed), written by a background thread so the real-time loop never
    waits on the disk. Events go to ``events.jsonl`` through the same thread, flushed to disk
    as they come (within milliseconds, never on the caller's thread). :meth:`close` writes rows
    still buffered, joins the parts into ``<run>/log.parquet`` (what ``cocarry plot`` reads)
    and removes them. If the server is killed, the parts stay; :func:`recover_logs` (run by
    ``cocarry serve`` at start, or by hand) joins them: at most the last chunk (1 s) is lost.

    Args:
        folder: The run's folder (created).
        metadata: Stored in the Parquet metadata (scenario, seed, mode, ...).
        chunk_rows: Rows per part (200: one second at 200 Hz).
        join_in_subprocess: Join the parts in a child process at close: the join of a long
            run is seconds of pandas work that would otherwise take the live loop's
            interpreter lock. The child runs at a lower CPU priority (niceness +10), so it
            does not take a core from the live loop either.
        resume: Go on with a log whose parts and events are already in ``folder`` (written
            by the log writer process before it died): the next part is numbered after
            the last one on disk.

    The live server logs through :class:`~cocarry.web.process_session_log.ProcessSessionLog`
    (the same files, written by a child process); this in-process writer is what it falls
    back to when that child dies, and what tests and scripts can use alone.
    """

    def __init__(
        self,
        folder: Path,
        metadata: Mapping[str, Any],
        chunk_rows: int = 200,
        join_in_subprocess: bool = False,
        resume: bool = False,
    ) -> None:
        self.join_in_subprocess = join_in_subprocess
        self.folder = Path(folder)
        self.metadata = dict(metadata)
        make_run_folder(self.folder, self.metadata)
        self.chunk_rows = chunk_rows
        self._rows: list[Mapping[str, float | str]] = []
        self._closed = False
        self._files = RunLogFiles(self.folder, self.metadata, resume)
        # Rows (a list: one part), event lines (a str) or None (the end), in order.
        self._queue: queue.Queue[list[Mapping[str, float | str]] | str | None] = queue.Queue()
        self._writer = threading.Thread(target=self._write_parts, daemon=True)
        self._writer.start()

    @classmethod
    def create(
        cls,
        root: Path,
        scenario: str,
        mode: str,
        seed: int = 0,
        join_in_subprocess: bool = False,
    ) -> ParquetSessionLog:
        """A new run folder ``root/live-<date>-<scenario>-<mode>``."""
        folder = new_run_folder(root, scenario, mode)
        logger.info("logging the live run to %s", folder)
        return cls(
            folder, live_metadata(scenario, mode, seed), join_in_subprocess=join_in_subprocess
        )

    def append(self, row: Mapping[str, float | str]) -> None:
        if self._closed or not row:
            return
        self._rows.append(row)
        if len(self._rows) >= self.chunk_rows:
            self._queue.put(self._rows)
            self._rows = []

    def event(self, time_s: float, kind: str, detail: str = "") -> None:
        if self._closed:
            return
        record = {"t": time_s, "event": kind, "detail": detail, "wall_time": time.time()}
        # Written and flushed to disk by the writer thread: an fsync on a busy disk takes
        # milliseconds, which the live loop (the caller) cannot spare.
        self._queue.put(json.dumps(record) + "\n")

    def drain(self) -> None:
        """Block until every chunk and event handed to the writer so far is on disk (the
        rows of a chunk not yet full stay buffered)."""
        self._queue.join()

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self._rows:
            self._queue.put(self._rows)
            self._rows = []
        self._queue.put(None)
        self._writer.join()
        self._files.finish(self._join_in_child if self.join_in_subprocess else None)

    def _join_in_child(self, folder: Path) -> bool:
        child = multiprocessing.get_context("spawn").Process(
            target=_join_at_low_priority, args=(folder,), name="join-session-log"
        )
        child.start()
        child.join()
        if child.exitcode == 0:
            return (folder / LOG_NAME).exists()
        logger.warning("joining %s in a child process failed: joining here", folder)
        return join_parts(folder) is not None

    def _write_parts(self) -> None:
        while True:
            item = self._queue.get()
            try:
                if item is None:
                    return
                if isinstance(item, str):
                    self._files.write_event(item)
                    continue
                self._files.write_rows(item)
            finally:
                self._queue.task_done()


def new_run_folder(root: Path, scenario: str, mode: str) -> Path:
    """A folder name ``root/live-<date>-<scenario>-<mode>[-n]`` not taken yet (not made)."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    folder = Path(root) / f"live-{stamp}-{scenario}-{mode}"
    n = 1
    while folder.exists():
        n += 1
        folder = Path(root) / f"live-{stamp}-{scenario}-{mode}-{n}"
    return folder


def live_metadata(scenario: str, mode: str, seed: int) -> dict[str, Any]:
    """A live run's metadata (``metadata.json`` and the Parquet metadata)."""
    return {
        "scenario": scenario,
        "seed": seed,
        "follower": "proactive",
        "backend": "live",
        "mode": mode,
    }


def _join_at_low_priority(folder: Path) -> None:
    """The child process's work: join the parts, at a low CPU priority. Its start (importing
    pandas and pyarrow) and the join are a second of CPU that would otherwise compete with the
    live loop for the machine's cores."""
    if hasattr(os, "nice"):
        os.nice(_JOIN_NICENESS)
    join_parts(folder)


def recover_logs(root: Path) -> list[Path]:
    """Join the parts left by killed servers under ``root``; returns the logs written."""
    out: list[Path] = []
    root = Path(root)
    if not root.is_dir():
        return out
    for parts in sorted(root.glob(f"live-*/{PARTS}")):
        path = join_parts(parts.parent)
        if path is not None:
            logger.warning(
                "recovered the live run log %s (the server had been stopped abruptly)", path
            )
            out.append(path)
    return out
