"""Recording a run at control rate, and saving and loading it in the log schema."""

from __future__ import annotations

import json
import math
from array import array
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from cocarry.analysis.log_schema import (
    LATER_TEXT_NAMES,
    NUMERIC_NAMES,
    SCHEMA_VERSION,
    TEXT_NAMES,
)
from cocarry.errors import InvalidParameter, LogFormatError

_META_KEY = b"cocarry"


class RunRecorder:
    """Columns filled one row per tick into flat typed buffers (no per-tick numpy array).

    The numbers go into an ``array('d')`` and the texts' codes into an ``array('h')``: one
    ``extend`` per row, and one view as a numpy array when the frame is built.

    Args:
        numeric: Names of the numeric columns, in the order rows give them.
        text: Names of the text columns.
        window_rows: Keep only about the last ``window_rows`` rows (between that and twice
            that): for a host that reads only the latest rows and logs elsewhere (the live
            app, whose runs last as long as the experimenter wants: the whole run kept in
            memory grew by 10 MB a minute, and freeing it at a Reset held the interpreter
            for milliseconds). None: every row (an offline run, whose log is this).
    """

    def __init__(
        self,
        numeric: Sequence[str] = NUMERIC_NAMES,
        text: Sequence[str] = TEXT_NAMES,
        window_rows: int | None = None,
    ) -> None:
        if window_rows is not None and window_rows < 1:
            raise InvalidParameter("window_rows", window_rows, "an integer >= 1, or None")
        self.numeric = tuple(numeric)
        self.text = tuple(text)
        self.window_rows = window_rows
        #: Index of the oldest row still held (0 unless ``window_rows`` dropped older ones).
        self.first_row = 0
        self._width = len(self.numeric)
        self._values = array("d")
        self._codes = array("h")
        self._vocab: list[dict[str, int]] = [{} for _ in self.text]
        self._codes_of: dict[tuple[str, ...], list[int]] = {}
        self._padding: dict[int, list[float]] = {}
        self.rows = 0
        self._listener: Callable[[], None] | None = None
        self._listen_every = 0
        self._next_call = -1

    def listen(self, listener: Callable[[], None] | None, every_rows: int = 20) -> None:
        """Call ``listener()`` after every ``every_rows`` rows (a log streamed to disk).

        Args:
            listener: Called with no argument; None stops the calls.
            every_rows: Rows between calls (20: every 0.1 s of a run at 200 Hz).
        """
        if every_rows < 1:
            raise InvalidParameter("every_rows", every_rows, "an integer >= 1")
        self._listener = listener
        self._listen_every = every_rows
        self._next_call = self.rows + every_rows if listener is not None else -1

    def append(self, values: Sequence[float] | np.ndarray, texts: Sequence[str]) -> None:
        """Add one row (the values are copied).

        A host whose robot has no legs may give only the columns before the walking ones
        (and the texts before ``support_phase``): the rest is NaN / 'none'.
        """
        key = tuple(texts)
        codes = self._codes_of.get(key)
        if codes is None:
            codes = self._encode(key)
        missing = self._width - len(values)
        if missing < 0:
            raise InvalidParameter(
                "log row", f"{len(values)} numbers", f"at most {self._width} (the log's columns)"
            )
        # ``fromlist`` reads a list twice as fast as ``extend`` reads any iterable.
        if isinstance(values, list):
            self._values.fromlist(values)
        elif isinstance(values, np.ndarray):
            self._values.fromlist(values.tolist())
        else:
            self._values.extend(values)
        if missing:
            padding = self._padding.get(missing)
            if padding is None:
                padding = self._padding[missing] = [math.nan] * missing
            self._values.extend(padding)
        self._codes.fromlist(codes)
        self.rows += 1
        if self.window_rows is not None and self.rows - self.first_row >= 2 * self.window_rows:
            self._drop_oldest(self.rows - self.first_row - self.window_rows)
        if self.rows == self._next_call and self._listener is not None:
            self._next_call += self._listen_every
            self._listener()

    def _drop_oldest(self, count: int) -> None:
        """Forget the ``count`` oldest rows held (a windowed recorder)."""
        del self._values[: count * self._width]
        del self._codes[: count * len(self.text)]
        self.first_row += count

    def _encode(self, texts: tuple[str, ...]) -> list[int]:
        """The codes of one row's texts (missing trailing texts are 'none'), remembered."""
        padded = (*texts, *("none",) * (len(self.text) - len(texts)))
        codes = []
        for vocab, word in zip(self._vocab, padded, strict=True):
            code = vocab.get(word)
            if code is None:
                code = vocab[word] = len(vocab)
            codes.append(code)
        # A run has a few dozen distinct combinations: one lookup per row afterwards.
        self._codes_of[texts] = codes
        return codes

    # Only the first ``rows`` rows: ``rows`` grows last in ``append``, so a signal that stops
    # the run in the middle of an append (Ctrl-C, SIGTERM) leaves no half row in the log.
    def _numbers(self) -> np.ndarray:
        count = (self.rows - self.first_row) * self._width
        return np.frombuffer(self._values, dtype=np.float64, count=count).reshape(-1, self._width)

    def _text_codes(self) -> np.ndarray:
        count = (self.rows - self.first_row) * len(self.text)
        return np.frombuffer(self._codes, dtype=np.int16, count=count).reshape(-1, len(self.text))

    def _held(self, index: int, what: str) -> int:
        """The position in the buffers of absolute row ``index`` (0 <= index <= rows)."""
        if index < self.first_row:
            raise IndexError(
                f"{what} {index}: this recorder keeps the last {self.window_rows} rows, "
                f"rows before {self.first_row} were dropped"
            )
        return index - self.first_row

    def row(self, index: int) -> tuple[np.ndarray, tuple[str, ...]]:
        """Row ``index`` (negative from the end): a copy of its numbers and its texts."""
        i = index if index >= 0 else self.rows + index
        if not 0 <= i < self.rows:
            raise IndexError(f"row {index} of {self.rows}")
        i = self._held(i, "row")
        w = self._width
        numbers = np.array(self._values[i * w : (i + 1) * w])
        k = len(self.text)
        texts = []
        for vocab, code in zip(self._vocab, self._codes[i * k : (i + 1) * k], strict=True):
            texts.append(next(word for word, c in vocab.items() if c == code))
        return numbers, tuple(texts)

    def frame(self, start: int | None = None, stop: int | None = None) -> pd.DataFrame:
        """Rows ``start`` to ``stop`` (default: all held) as a frame in the log schema (a copy).

        ``start`` and ``stop`` count from the run's first row; with ``window_rows``, asking
        for a row already dropped is an ``IndexError`` (never a silently shorter frame), and
        the default ``start`` is the oldest row held.
        """
        begin, end = start, stop
        if self.first_row:
            begin = self._held(self.first_row if start is None else start, "row")
            end = None if stop is None else self._held(stop, "row")
        # Copies: the buffers keep growing if the run goes on.
        values = self._numbers()[begin:end].copy()
        codes = self._text_codes()[begin:end]
        data: dict[str, Any] = {name: values[:, i] for i, name in enumerate(self.numeric)}
        for i, name in enumerate(self.text):
            words = np.array(list(self._vocab[i]) or [""], dtype=object)
            data[name] = pd.Categorical(words[codes[:, i]])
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
        LogFormatError: Not a Parquet file, not a cocarry log (no or malformed metadata),
            columns missing or of the wrong type.
    """
    path = Path(path)
    try:
        table = pq.read_table(path)
    except (OSError, pa.ArrowException) as exc:
        raise LogFormatError(f"{path}: not a readable Parquet log: {exc}") from None
    raw = (table.schema.metadata or {}).get(_META_KEY)
    if raw is None:
        raise LogFormatError(f"{path}: no cocarry metadata; not a cocarry log")
    try:
        metadata = json.loads(raw)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise LogFormatError(f"{path}: the cocarry metadata is not valid JSON ({exc})") from None
    if not isinstance(metadata, dict):
        raise LogFormatError(
            f"{path}: the cocarry metadata is a {type(metadata).__name__}, not a JSON object"
        )
    frame = table.to_pandas()
    for name in LATER_TEXT_NAMES:
        if name not in frame.columns:
            frame[name] = pd.Categorical(["none"] * len(frame))
    missing = [c for c in (*NUMERIC_NAMES, *TEXT_NAMES) if c not in frame.columns]
    if missing:
        raise LogFormatError(f"{path}: columns missing from the log schema: {', '.join(missing)}")
    wrong = [
        f"{c} ({frame[c].dtype})"
        for c in NUMERIC_NAMES
        if not pd.api.types.is_numeric_dtype(frame[c]) or pd.api.types.is_bool_dtype(frame[c])
    ]
    if wrong:
        raise LogFormatError(
            f"{path}: columns that must hold numbers hold something else: {', '.join(wrong)}"
        )
    return frame, metadata
