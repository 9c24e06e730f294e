"""The files of one live run's log on disk, whichever process writes them.

A run folder holds ``metadata.json``, ``events.jsonl`` (one JSON line per event, fsync'ed as it
comes) and ``parts/part-NNNNNN.parquet`` (complete logs, written then renamed), joined into
``log.parquet`` at the end. :class:`~cocarry.web.parquet_session_log.ParquetSessionLog`
(a thread of the server) and the log writer process's child both write through this class,
so the two produce the same files.
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from cocarry.analysis.log_parts import PARTS, join_parts, rows_to_frame, write_part

EVENTS = "events.jsonl"


def make_run_folder(folder: Path, metadata: Mapping[str, Any]) -> None:
    """Create ``folder/parts`` and write ``folder/metadata.json``."""
    (folder / PARTS).mkdir(parents=True, exist_ok=True)
    (folder / "metadata.json").write_text(json.dumps(dict(metadata)))


def next_part_index(folder: Path) -> int:
    """The index after the last part in ``folder/parts`` (0: none)."""
    indices = [int(p.stem.split("-")[1]) for p in (Path(folder) / PARTS).glob("part-*.parquet")]
    return max(indices, default=-1) + 1


class RunLogFiles:
    """Appends parts and events to a run folder (made already), and joins them at the end.

    Args:
        folder: The run's folder.
        metadata: Stored in each part's Parquet metadata.
        resume: Go on after the parts and events already there (numbering, "something
            happened").
    """

    def __init__(self, folder: Path, metadata: Mapping[str, Any], resume: bool = False) -> None:
        self.folder = Path(folder)
        self.metadata = dict(metadata)
        self.parts = next_part_index(self.folder) if resume else 0
        events = self.folder / EVENTS
        self.events_written = int(resume and events.exists() and events.stat().st_size > 0)
        self._events = events.open("a", encoding="utf-8")

    def write_rows(self, rows: list[Mapping[str, float | str]]) -> None:
        """One part of the log."""
        write_part(self.folder, self.parts, rows_to_frame(rows), self.metadata)
        self.parts += 1

    def write_event(self, line: str) -> None:
        """One event line, on disk when this returns."""
        self._events.write(line)
        self._events.flush()
        os.fsync(self._events.fileno())
        self.events_written += 1

    def close_events(self) -> None:
        self._events.close()

    def finish(self, join: Callable[[Path], bool] | None = None) -> bool:
        """Close the events, join the parts into ``log.parquet`` (``join``: another way to,
        returning whether it did); an empty run (no row, no event) leaves no folder.
        Returns whether a log was joined."""
        self.close_events()
        joined = join(self.folder) if join is not None else join_parts(self.folder) is not None
        if not joined and self.events_written == 0:
            # Nothing happened (e.g. the server could not bind its port): no empty run folder.
            shutil.rmtree(self.folder, ignore_errors=True)
        return joined
