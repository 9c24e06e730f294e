"""Seeds and episode indices written as ranges on a benchmark's command line: ``0-7``, ``0,3,7``."""

from __future__ import annotations


def parse_indices(text: str) -> list[int]:
    """``"0-3,7,9-10"`` -> ``[0, 1, 2, 3, 7, 9, 10]`` (a range includes both ends)."""
    out: list[int] = []
    for part in text.split(","):
        first, _, last = part.partition("-")
        out.extend(range(int(first), int(last or first) + 1))
    return out
