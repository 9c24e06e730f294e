"""Loading a population file: TOML, validated like a scenario (file, key, allowed range)."""

from __future__ import annotations

import tomllib
from importlib import resources
from pathlib import Path

from cocarry.errors import ScenarioError
from cocarry.evaluation.population import Population

DEFAULT_POPULATION = "default_population.toml"


def default_population_path() -> Path:
    """The population shipped with the package."""
    return Path(str(resources.files("cocarry.evaluation") / "data" / DEFAULT_POPULATION))


def load_population(path: str | Path | None = None) -> Population:
    """Read and validate a population (the shipped default when ``path`` is None).

    Raises:
        ScenarioError: The file is missing or not TOML.
        InvalidParameter: A key is unknown, of the wrong type or out of range.
    """
    source = Path(path) if path is not None else default_population_path()
    try:
        data = tomllib.loads(source.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{source}: not valid TOML: {exc}") from None
    except OSError as exc:
        raise ScenarioError(f"{source}: cannot be read: {exc}") from None
    return Population.from_dict(data, source=str(source))
