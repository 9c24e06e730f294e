"""Where the rows of an evaluation go: one small file per finished run, then one table.

Each finished (episode, follower) row is written at once to
``rows/<split>_<episode>_<follower>.json`` (to a temporary file, flushed to disk and renamed,
so a file is either whole or absent). An interrupted evaluation loses at most the runs in
flight; ``--resume`` reads the files back and runs only what is missing, and every row is
counted once because a row is a file named by its key. :meth:`ResultStore.consolidate`
gathers them into ``episodes.parquet``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from cocarry.analysis.atomic_write import replace_atomically, write_text_atomically
from cocarry.errors import CocarryError

MANIFEST = "evaluation.json"
#: Row columns that are drawn parameters of the episode.
PARAMETER_PREFIXES = ("partner.", "object.", "room.", "intention.")


def _clean(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


class ResultStore:
    """The rows of one evaluation folder.

    Args:
        folder: The evaluation's output folder (``--out``).
    """

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.rows_folder = folder / "rows"

    def path(self, split: str, episode: int, follower: str) -> Path:
        return self.rows_folder / f"{split}_{episode:05d}_{follower}.json"

    def write(self, row: dict[str, Any]) -> Path:
        """Store one finished row durably."""
        self.rows_folder.mkdir(parents=True, exist_ok=True)
        path = self.path(row["split"], int(row["episode"]), row["follower"])
        text = json.dumps({k: _clean(v) for k, v in row.items()})
        return write_text_atomically(path, text)

    def done(self) -> set[tuple[int, str]]:
        """(episode, follower) of every stored row."""
        return {(int(r["episode"]), str(r["follower"])) for r in self.rows()}

    def rows(self) -> list[dict[str, Any]]:
        if not self.rows_folder.is_dir():
            return []
        rows = []
        for path in sorted(self.rows_folder.glob("*.json")):
            try:
                rows.append(json.loads(path.read_text(encoding="utf-8")))
            except (OSError, json.JSONDecodeError) as exc:
                raise CocarryError(f"{path}: unreadable result row ({exc}); delete it") from None
        return rows

    def consolidate(
        self,
        episodes: Iterable[int],
        followers: Sequence[str],
        path: Path,
        parameters: Mapping[int, Mapping[str, Any]] | None = None,
    ) -> pd.DataFrame:
        """The rows of ``episodes`` x ``followers`` as one table, sorted by episode and the
        order of ``followers``, written to ``path`` (Parquet).

        ``parameters``: the drawn values of each episode, written into its rows in place of
        the stored ones (the same values, plus any the drawing records since the rows were
        written; the runs themselves do not depend on them)."""
        wanted = set(episodes)
        order = {name: i for i, name in enumerate(followers)}
        rows = [r for r in self.rows() if r["episode"] in wanted and r["follower"] in order]
        rows.sort(key=lambda r: (r["episode"], order[r["follower"]]))
        if parameters is not None:
            rows = [
                {
                    **{k: v for k, v in r.items() if not k.startswith(PARAMETER_PREFIXES)},
                    **parameters[r["episode"]],
                }
                for r in rows
            ]
        frame = pd.DataFrame(rows)
        replace_atomically(path, lambda tmp: frame.to_parquet(tmp, index=False))
        return frame

    def read_manifest(self) -> dict[str, Any] | None:
        path = self.folder / MANIFEST
        if not path.is_file():
            return None
        return json.loads(path.read_text(encoding="utf-8"))

    def write_manifest(self, manifest: dict[str, Any]) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        write_text_atomically(self.folder / MANIFEST, json.dumps(manifest, indent=2) + "\n")
