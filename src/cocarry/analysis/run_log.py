"""Recording a run at control rate, and saving and loading it in the log schema."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from cocarry.analysis.log_schema import NUMERIC_NAMES, SCHEMA_VERSION, TEXT_NAMES
from cocarry.errors import LogFormatError

_META_KEY = b"cocarry"
_CHUNK = 256


class RunRecorder:
    """Preallocated columns, filled one row per tick (no per-tick allocation of a frame).

    Args:
        capacity: Expected number of rows; grows by doubling if exceeded.
        numeric: Names of the numeric columns, in the order rows give them.
        text: Names of the text columns.
    """

    def __init__(
        self,
        capacity: int,
        numeric: Sequence[str] = NUMERIC_NAMES,
        text: Sequence[str] = TEXT_NAMES,
    ) -> None:
        self.numeric = tuple(numeric)
        self.text = tuple(text)
        self._values = np.full((max(capacity, 16), len(self.numeric)), np.nan)
        self._codes = np.zeros((max(capacity, 16), len(self.text)), dtype=np.int16)
        self._vocab: list[dict[str, int]] = [{} for _ in self.text]
        self._pending: list[tuple[Sequence[float] | np.ndarray, list[int]]] = []
        self.rows = 0

    def append(self, values: Sequence[float] | np.ndarray, texts: Sequence[str]) -> None:
        """Add one row. A host whose robot has no legs may give only the columns before the
        walking ones (and the texts before ``support_phase``): the rest is NaN / 'none'.

        Rows are buffered as lists and written into the arrays a chunk at a time: one row of
        ~100 numbers per control tick costs less that way.
        """
        if len(texts) < len(self.text):
            texts = (*texts, *("none",) * (len(self.text) - len(texts)))
        codes = []
        for vocab, word in zip(self._vocab, texts, strict=True):
            code = vocab.get(word)
            if code is None:
                code = vocab[word] = len(vocab)
            codes.append(code)
        # A copy: the caller may reuse its buffer before the chunk is written.
        self._pending.append(
            (values.tolist() if isinstance(values, np.ndarray) else list(values), codes)
        )
        self.rows += 1
        if len(self._pending) >= _CHUNK:
            self._flush()

    def _flush(self) -> None:
        if not self._pending:
            return
        start = self.rows - len(self._pending)
        needed = self.rows
        while needed > len(self._values):
            self._values = np.concatenate([self._values, np.full_like(self._values, np.nan)])
            self._codes = np.concatenate([self._codes, np.zeros_like(self._codes)])
        width = len(self.numeric)
        full = [v for v, _ in self._pending if len(v) == width]
        if len(full) == len(self._pending):
            self._values[start:needed] = full
        else:
            for k, (v, _) in enumerate(self._pending):
                self._values[start + k, : len(v)] = v  # a short row leaves the rest NaN
        self._codes[start:needed] = [c for _, c in self._pending]
        self._pending.clear()

    def row(self, index: int) -> tuple[np.ndarray, tuple[str, ...]]:
        """Row ``index`` (negative from the end): a copy of its numbers and its texts."""
        self._flush()
        i = index if index >= 0 else self.rows + index
        if not 0 <= i < self.rows:
            raise IndexError(f"row {index} of {self.rows}")
        texts = []
        for k, vocab in enumerate(self._vocab):
            code = int(self._codes[i, k])
            texts.append(next(w for w, c in vocab.items() if c == code))
        return self._values[i].copy(), tuple(texts)

    def frame(self) -> pd.DataFrame:
        self._flush()
        data: dict[str, Any] = {
            name: self._values[: self.rows, i] for i, name in enumerate(self.numeric)
        }
        for i, name in enumerate(self.text):
            words = np.array(list(self._vocab[i]) or [""], dtype=object)
            data[name] = pd.Categorical(words[self._codes[: self.rows, i]])
        return pd.DataFrame(data)


def save_log(frame: pd.DataFrame, path: Path, metadata: Mapping[str, Any]) -> None:
    """Write ``frame`` as Parquet with the cocarry metadata."""
    table = pa.Table.from_pandas(frame, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[_META_KEY] = json.dumps({"cocarry_schema": SCHEMA_VERSION, **metadata}).encode()
    pq.write_table(table.replace_schema_metadata(meta), path)


def load_log(path: str | Path) -> tuple[pd.DataFrame, dict[str, Any]]:
    """Read a log and its metadata, checking the schema.

    Raises:
        LogFormatError: Not a Parquet file, not a cocarry log, or columns missing.
    """
    path = Path(path)
    try:
        table = pq.read_table(path)
    except (OSError, pa.ArrowException) as exc:
        raise LogFormatError(f"{path}: not a readable Parquet log: {exc}") from None
    raw = (table.schema.metadata or {}).get(_META_KEY)
    if raw is None:
        raise LogFormatError(f"{path}: no cocarry metadata; not a cocarry log")
    metadata = json.loads(raw)
    frame = table.to_pandas()
    missing = [c for c in (*NUMERIC_NAMES, *TEXT_NAMES) if c not in frame.columns]
    if missing:
        raise LogFormatError(f"{path}: columns missing from the log schema: {', '.join(missing)}")
    return frame, metadata
