"""Writing a scenario as a TOML file that ``cocarry run FILE`` loads back to the same scenario.

Only what differs from the defaults is written (a table of parameters is written in full
inside an array, e.g. each intention segment), so a drawn episode reads like a hand-written
scenario.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from cocarry.analysis.atomic_write import write_text_atomically
from cocarry.evaluation.segment_label import SegmentLabel
from cocarry.parameters import Parameters
from cocarry.scenario.scenario import Scenario


def _without_none(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _without_none(v) for k, v in value.items() if v is not None}
    if isinstance(value, list):
        return [_without_none(v) for v in value]
    return value


def _difference(value: Parameters, default: Parameters) -> dict[str, Any]:
    """The keys of ``value`` that differ from ``default``, recursively into nested tables."""
    out: dict[str, Any] = {}
    for key, item in value.to_dict().items():
        reference = getattr(default, key)
        current = getattr(value, key)
        if current == reference:
            continue
        if isinstance(current, Parameters) and isinstance(reference, Parameters):
            out[key] = _difference(current, reference)
        else:
            out[key] = item
    return out


def _scalar(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(_scalar(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} as a TOML value")


def _is_table_array(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)


def _emit(table: dict[str, Any], path: str, lines: list[str]) -> None:
    """Scalars (and arrays of scalars) of ``table`` first, then its tables, then its arrays of
    tables, as TOML requires."""
    for key, value in table.items():
        if not isinstance(value, dict) and not _is_table_array(value):
            lines.append(f"{key} = {_scalar(value)}")
    for key, value in table.items():
        if isinstance(value, dict):
            name = f"{path}.{key}" if path else key
            lines.extend(["", f"[{name}]"])
            _emit(value, name, lines)
    for key, value in table.items():
        if _is_table_array(value):
            name = f"{path}.{key}" if path else key
            for item in value:
                lines.extend(["", f"[[{name}]]"])
                _emit(item, name, lines)


def scenario_toml(scenario: Scenario, header: Sequence[str] = ()) -> str:
    """The scenario's TOML text, with ``header`` lines as comments on top."""
    body = _without_none(_difference(scenario, Scenario()))
    lines = [f"# {line}" for line in header]
    _emit(body, "", lines)
    return "\n".join(lines) + "\n"


def label_comments(labels: Sequence[SegmentLabel]) -> list[str]:
    """One comment line per intention segment: its move, label and whether it is a primitive."""
    lines = ["ground truth of the intention segments (move: label, primitive or not):"]
    for i, lab in enumerate(labels):
        primitive = "primitive" if lab.is_primitive else "NOT a primitive (dominant component)"
        lines.append(
            f"  intention[{i}] t = {lab.start_s:.2f} s, {lab.duration_s:.2f} s: "
            f"{lab.kind}: {lab.label}, {primitive}"
        )
    return lines


def write_scenario(scenario: Scenario, path: Path, header: Sequence[str] = ()) -> Path:
    """Write the scenario to ``path`` atomically (a reader never sees half a file)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_text_atomically(path, scenario_toml(scenario, header))
