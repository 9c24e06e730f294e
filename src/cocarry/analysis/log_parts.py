"""A log kept on disk while it grows: numbered Parquet parts, joined into one log at the end.

Each part is a complete log in the schema of :mod:`cocarry.analysis.log_schema` (written to a
temporary name, then renamed), so a process that dies leaves only whole parts. The live web
app and ``cocarry run`` both stream their logs this way; :func:`join_parts` turns the parts of
a run that was killed into the ``log.parquet`` every reader expects.
"""

from __future__ import annotations

import shutil
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from cocarry.analysis.atomic_write import replace_atomically
from cocarry.analysis.log_schema import NUMERIC_NAMES, TEXT_NAMES
from cocarry.analysis.run_log import load_log, save_log
from cocarry.errors import LogFormatError

LOG_NAME = "log.parquet"
PARTS = "parts"


def part_path(folder: Path, index: int) -> Path:
    """``folder/parts/part-NNNNNN.parquet``."""
    return Path(folder) / PARTS / f"part-{index:06d}.parquet"


def write_part(folder: Path, index: int, frame: pd.DataFrame, metadata: Mapping[str, Any]) -> Path:
    """Write one part atomically (a temporary name in the same folder, then a rename)."""
    path = part_path(folder, index)
    path.parent.mkdir(parents=True, exist_ok=True)
    return replace_atomically(path, lambda tmp: save_log(frame, tmp, metadata))


def has_parts(folder: Path) -> bool:
    """Whether ``folder`` holds parts not yet joined (a run that was stopped abruptly)."""
    return any((Path(folder) / PARTS).glob("part-*.parquet"))


def rows_to_frame(rows: list[Mapping[str, float | str]]) -> pd.DataFrame:
    """Rows of telemetry -> a frame with exactly the schema's columns (missing: NaN, "none")."""
    data: dict[str, Any] = {}
    for name in NUMERIC_NAMES:
        data[name] = np.array([float(r.get(name, np.nan)) for r in rows], dtype=float)
    for name in TEXT_NAMES:
        data[name] = pd.Categorical([str(r.get(name, "none")) for r in rows])
    return pd.DataFrame(data)


def join_parts(folder: Path, extra: Mapping[str, Any] | None = None) -> Path | None:
    """Join ``folder/parts/*.parquet`` into ``folder/log.parquet``; returns it (None: no rows).

    Args:
        folder: The run's folder.
        extra: Added to the log's metadata (e.g. ``{"complete": False}``).
    """
    folder = Path(folder)
    parts = sorted((folder / PARTS).glob("part-*.parquet"))
    target = folder / LOG_NAME
    if not parts:
        shutil.rmtree(folder / PARTS, ignore_errors=True)
        return target if target.exists() else None
    frames: list[pd.DataFrame] = []
    metadata: dict[str, Any] = {}
    for part in parts:
        frame, metadata = load_log(part)
        frames.append(frame)
    joined = pd.concat(frames, ignore_index=True)
    for name in TEXT_NAMES:
        joined[name] = pd.Categorical(joined[name].astype(str))
    metadata.pop("cocarry_schema", None)
    metadata.update(extra or {})
    replace_atomically(target, lambda tmp: save_log(joined, tmp, metadata))
    shutil.rmtree(folder / PARTS, ignore_errors=True)
    return target


def resolve_log(path: Path) -> Path:
    """The log a user means by ``path``: a ``log.parquet``, or a run folder holding one.

    A folder whose run was stopped abruptly (parts, no ``log.parquet``) gets its parts joined
    first, its metadata marked ``complete: false``.

    Raises:
        LogFormatError: Nothing there is a log.
    """
    path = Path(path)
    if path.is_dir():
        if not (path / LOG_NAME).is_file() and has_parts(path):
            join_parts(path, {"complete": False})
        if not (path / LOG_NAME).is_file():
            raise LogFormatError(f"{path}: a folder without {LOG_NAME}: not a run folder")
        return path / LOG_NAME
    if not path.exists():
        raise LogFormatError(f"{path}: no such file or folder")
    return path
