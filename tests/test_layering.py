"""Imports run one way: the hosts (simulators, web app, CLI, evaluation) use the layers below
them, never the reverse, so that the control scheme never knows which host drives it."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).parents[1] / "src" / "cocarry"

# What sits below the hosts: the world's geometry, the scene's parameters, the scenario, the
# control scheme and its parts, and the analysis of logs.
LOWER = (
    "world",
    "scene",
    "scenario",
    "control",
    "planning",
    "walking",
    "scheme",
    "safety",
    "motion_planning",
    "analysis",
    "devices",
)
HOSTS = ("simulation", "web", "evaluation", "interop", "runner", "cli")


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


@pytest.mark.parametrize("layer", LOWER)
def test_a_lower_layer_never_imports_a_host(layer: str) -> None:
    offending = []
    for path in sorted((PACKAGE / layer).rglob("*.py")):
        for name in _imports(path):
            parts = name.split(".")
            if parts[0] == "cocarry" and len(parts) > 1 and parts[1] in HOSTS:
                offending.append(f"{path.relative_to(PACKAGE)} imports {name}")
    assert not offending, "\n".join(offending)
