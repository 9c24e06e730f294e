"""A live run's log written by the log writer process: the same files as ParquetSessionLog."""

from __future__ import annotations

import json
import logging
import pickle
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from cocarry.web.log_writer_process import LogWriterProcess
from cocarry.web.parquet_session_log import ParquetSessionLog, live_metadata, new_run_folder
from cocarry.web.run_log_files import make_run_folder
from cocarry.web.session_log import SessionLog

logger = logging.getLogger(__name__)


class ProcessSessionLog(SessionLog):
    """Rows and events handed to a :class:`LogWriterProcess`, which writes them as
    :class:`ParquetSessionLog` does (``parts/part-NNNNNN.parquet`` every ``chunk_rows``,
    ``events.jsonl`` fsync'ed as they come, ``log.parquet`` joined at :meth:`close`; a killed
    server leaves parts that ``recover_logs`` joins).

    The caller's thread (the live loop) pickles each row (~10 us) and queues a chunk every
    ``chunk_rows``; making frames and Parquet files, and joining, happen in the child, off
    the loop's interpreter lock. The folder and ``metadata.json`` are made here (a Reset
    builds the log in a worker thread), so a folder that cannot be made is an error at once.

    If the child is gone (see :mod:`cocarry.web.log_writer_process`), the log goes on in
    this process: a :class:`ParquetSessionLog` resumed on the same folder, with a
    ``log_writer_lost`` event; rows not yet sent go to it, those in the pipe are lost.

    Args:
        writer: The child process writing the logs.
        folder: The run's folder (created).
        metadata: Stored in the Parquet metadata (scenario, seed, mode, ...).
        chunk_rows: Rows per part (200: one second at 200 Hz).
    """

    def __init__(
        self,
        writer: LogWriterProcess,
        folder: Path,
        metadata: Mapping[str, Any],
        chunk_rows: int = 200,
    ) -> None:
        self.writer = writer
        self.folder = Path(folder)
        self.metadata = dict(metadata)
        make_run_folder(self.folder, self.metadata)
        self.chunk_rows = chunk_rows
        self._rows: list[bytes] = []
        self._time_s = 0.0
        self._closed = False
        #: The in-process log it goes on with once the child is gone.
        self.fallback: ParquetSessionLog | None = None
        writer.submit(("open", str(self.folder), self.metadata))

    @classmethod
    def create(
        cls, writer: LogWriterProcess, root: Path, scenario: str, mode: str, seed: int = 0
    ) -> ProcessSessionLog:
        """A new run folder ``root/live-<date>-<scenario>-<mode>``."""
        folder = new_run_folder(root, scenario, mode)
        logger.info("logging the live run to %s", folder)
        return cls(writer, folder, live_metadata(scenario, mode, seed))

    @property
    def error(self) -> str | None:
        """Why this run is no longer logged (None: it is)."""
        return self.writer.error(self.folder)

    def append(self, row: Mapping[str, float | str]) -> None:
        if self._closed or not row:
            return
        if self.fallback is not None or self._fall_back():
            assert self.fallback is not None
            self.fallback.append(row)
            return
        self._rows.append(pickle.dumps(row, pickle.HIGHEST_PROTOCOL))
        if len(self._rows) >= self.chunk_rows:
            self.writer.submit(("rows", str(self.folder), self._rows))
            self._rows = []
            self._time_s = float(row.get("t", self._time_s))

    def event(self, time_s: float, kind: str, detail: str = "") -> None:
        if self._closed:
            return
        self._time_s = time_s
        if self.fallback is not None or self._fall_back():
            assert self.fallback is not None
            self.fallback.event(time_s, kind, detail)
            return
        record = {"t": time_s, "event": kind, "detail": detail, "wall_time": time.time()}
        self.writer.submit(("event", str(self.folder), json.dumps(record) + "\n"))

    def drain(self) -> None:
        """Block until every chunk and event handed over so far is on disk (the rows of a
        chunk not yet full stay buffered)."""
        if self.fallback is not None:
            self.fallback.drain()
        else:
            self.writer.sync()

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self.fallback is None:
            if self._rows:
                self.writer.submit(("rows", str(self.folder), self._rows))
                self._rows = []
            if self.writer.close_log(self.folder) is not None:
                return
            self._fall_back()  # the child died before it was done: joined here
        assert self.fallback is not None
        self.fallback.close()

    def _fall_back(self) -> bool:
        """Go on in this process if the child is gone; True if so."""
        reason = self.writer.lost
        if reason is None:
            return False
        self.fallback = ParquetSessionLog(
            self.folder, self.metadata, self.chunk_rows, join_in_subprocess=True, resume=True
        )
        self.fallback.event(self._time_s, "log_writer_lost", reason)
        for blob in self._rows:
            self.fallback.append(pickle.loads(blob))
        self._rows = []
        logger.warning("the live run log %s goes on in the server's process", self.folder)
        return True
