"""Tables of parameter defaults for the docs, generated from the code so they never drift.

A doc holds a table between ``<!-- defaults: NAME -->`` and ``<!-- end defaults -->``; NAME is
a dotted path into the default :class:`~cocarry.scenario.scenario.Scenario` (``human``,
``control``, ``planner.proactive``) or ``population`` (the
:class:`~cocarry.simulation.human.partner_population.PartnerPopulation` ranges).
``python tools/doc_tables.py`` rewrites the tables; a test checks that they are current.
"""

from __future__ import annotations

import dataclasses
import re
from typing import Any

from cocarry.errors import CocarryError
from cocarry.parameters import Parameters

MARKER = re.compile(r"<!-- defaults: ([a-z_.]+) -->\n.*?<!-- end defaults -->", re.DOTALL)


def _root(name: str) -> tuple[Any, str]:
    if name == "population":
        from cocarry.simulation.human.partner_population import PartnerPopulation

        return PartnerPopulation(), "population"
    from cocarry.scenario.scenario import Scenario

    obj: Any = Scenario()
    for part in name.split("."):
        if not hasattr(obj, part):
            raise CocarryError(f"no parameter set {name!r} in the scenario")
        obj = getattr(obj, part)
    return obj, name


def _text(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, tuple):
        return "(" + ", ".join(_text(v) for v in value) + ")"
    return str(value)


def _rows(obj: Parameters, prefix: str) -> list[str]:
    rows = []
    for f in dataclasses.fields(obj):  # type: ignore[arg-type]
        value = getattr(obj, f.name)
        key = f"{prefix}.{f.name}"
        if isinstance(value, Parameters):
            rows.extend(_rows(value, key))
            continue
        unit = f.metadata.get("unit", "")
        doc = f.metadata.get("doc", "")
        rows.append(f"| `{key}` | {_text(value)} | {unit} | {doc} |")
    return rows


def defaults_table(name: str) -> str:
    """The Markdown table of the defaults of parameter set ``name`` (see the module doc)."""
    obj, prefix = _root(name)
    head = ["| parameter | default | unit | meaning |", "| --- | --- | --- | --- |"]
    return "\n".join(head + _rows(obj, prefix))


def refresh_tables(text: str) -> str:
    """``text`` with every defaults table regenerated from the code."""

    def table(match: re.Match[str]) -> str:
        name = match.group(1)
        return f"<!-- defaults: {name} -->\n{defaults_table(name)}\n<!-- end defaults -->"

    return MARKER.sub(table, text)
