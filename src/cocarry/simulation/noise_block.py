"""Gaussian noise drawn from a seeded generator in blocks, handed out a few values per tick."""

from __future__ import annotations

import numpy as np


class NoiseBlock:
    """Standard normal samples of a fixed width, drawn ``block`` rows at a time.

    Drawing one row per control tick from numpy costs more than the rest of a small model;
    drawing a block and handing out rows keeps the stream deterministic for a seed.

    Args:
        rng: The generator (explicit, for determinism).
        width: Values per row.
        block: Rows per draw.
    """

    def __init__(self, rng: np.random.Generator, width: int, block: int = 1024) -> None:
        self._rng = rng
        self._width = width
        self._block = block
        self._rows: list[list[float]] = []
        self._next = 0

    def row(self) -> list[float]:
        if self._next >= len(self._rows):
            self._rows = self._rng.standard_normal((self._block, self._width)).tolist()
            self._next = 0
        row = self._rows[self._next]
        self._next += 1
        return row
