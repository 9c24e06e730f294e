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
        self.rows = 0

    def append(self, values: Sequence[float] | np.ndarray, texts: Sequence[str]) -> None:
        """Add one row. A host whose robot has no legs may give only the columns before the
        walking ones (and the texts before ``support_phase``): the rest is NaN / 'none'."""
        if self.rows == len(self._values):
            self._values = np.concatenate([self._values, np.full_like(self._values, np.nan)])
            self._codes = np.concatenate([self._codes, np.zeros_like(self._codes)])
        if len(values) == len(self.numeric):
            self._values[self.rows] = values
        else:
            self._values[self.rows, : len(values)] = values  # the rest stays NaN
        codes = self._codes[self.rows]
        if len(texts) < len(self.text):
            texts = (*texts, *("none",) * (len(self.text) - len(texts)))
        for i, word in enumerate(texts):
            vocab = self._vocab[i]
            code = vocab.get(word)
            if code is None:
                code = vocab[word] = len(vocab)
            codes[i] = code
        self.rows += 1

    def row(self, index: int) -> tuple[np.ndarray, tuple[str, ...]]:
        """Row ``index`` (negative from the end): a copy of its numbers and its texts."""
        i = index if index >= 0 else self.rows + index
        if not 0 <= i < self.rows:
            raise IndexError(f"row {index} of {self.rows}")
        texts = []
        for k, vocab in enumerate(self._vocab):
            code = int(self._codes[i, k])
            texts.append(next(w for w, c in vocab.items() if c == code))
        return self._values[i].copy(), tuple(texts)

    def last(self, name: str) -> float:
        return float(self._values[self.rows - 1, self.numeric.index(name)])

    def frame(self) -> pd.DataFrame:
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
