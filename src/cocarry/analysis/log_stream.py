"""A run's log streamed to disk while the run goes on, so an abrupt stop loses at most 1 s."""

from __future__ import annotations

import shutil
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from cocarry.analysis.atomic_write import describe_os_error, replace_atomically
from cocarry.analysis.log_parts import LOG_NAME, PARTS, part_path, write_part
from cocarry.analysis.run_log import RunRecorder, save_log
from cocarry.errors import InvalidParameter, OutputError


class LogStream:
    """Writes a :class:`RunRecorder`'s new rows as a log part every ``interval_s`` of wall time.

    The recorder calls :meth:`poll` every few rows; a part is written (atomically, see
    :mod:`cocarry.analysis.log_parts`) when ``interval_s`` has passed since the last one, so the
    cost is one small Parquet file per second whatever the simulation's speed. :meth:`finish`
    writes the whole log as ``log.parquet`` (the same file an unstreamed run writes) and
    removes the parts. A process killed before that leaves the parts, which
    :func:`cocarry.analysis.log_parts.join_parts` joins (``cocarry plot`` does it by itself).

    Args:
        recorder: The run's recorder (rows are read from it, never changed).
        folder: The run's folder (exists).
        metadata: The log's metadata (scenario, seed, follower, backend, ...).
        interval_s: Wall time between parts [s].
    """

    def __init__(
        self,
        recorder: RunRecorder,
        folder: Path,
        metadata: Mapping[str, Any],
        interval_s: float = 1.0,
    ) -> None:
        if not interval_s > 0.0:
            raise InvalidParameter("interval_s", interval_s, "a duration > 0 s")
        self.recorder = recorder
        self.folder = Path(folder)
        self.metadata = dict(metadata)
        self.interval_s = interval_s
        self.written = 0
        self.parts = 0
        self._last = time.monotonic()
        recorder.listen(self.poll)

    def poll(self) -> None:
        """Write a part if ``interval_s`` has passed since the last one."""
        now = time.monotonic()
        if now - self._last >= self.interval_s:
            self._last = now
            self.flush()

    def flush(self) -> None:
        """Write the rows recorded since the last part as a new part."""
        rows = self.recorder.rows
        if rows == self.written:
            return
        frame = self.recorder.frame(self.written, rows)
        try:
            write_part(self.folder, self.parts, frame, {**self.metadata, "complete": False})
        except OSError as exc:  # a full disk, a folder removed under the run: one clear line
            raise OutputError(describe_os_error(part_path(self.folder, self.parts), exc)) from None
        self.parts += 1
        self.written = rows

    def finish(self, extra: Mapping[str, Any] | None = None) -> Path:
        """Write the whole log as ``log.parquet`` (atomically), remove the parts, stop polling.

        Args:
            extra: Added to the metadata (``{"complete": False}`` for an interrupted run).
        """
        self.recorder.listen(None)
        target = self.folder / LOG_NAME
        metadata = {"complete": True, **self.metadata, **(extra or {})}
        frame = self.recorder.frame()
        replace_atomically(target, lambda tmp: save_log(frame, tmp, metadata))
        shutil.rmtree(self.folder / PARTS, ignore_errors=True)
        return target
