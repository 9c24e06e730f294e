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


def shipped_population_path(name: str) -> Path:
    """The shipped population ``name`` (``default``, ``pivots``): ``data/NAME_population.toml``."""
    return Path(str(resources.files("cocarry.evaluation") / "data" / f"{name}_population.toml"))


def population_source(path_or_name: str | Path | None) -> Path:
    """A population file's path: the shipped default for None, a shipped population for a
    bare name that is not a file (``pivots``), else the path itself."""
    if path_or_name is None:
        return default_population_path()
    path = Path(path_or_name)
    if not path.exists() and path.suffix == "" and len(path.parts) == 1:
        shipped = shipped_population_path(str(path))
        if shipped.exists():
            return shipped
    return path


def load_population(path: str | Path | None = None) -> Population:
    """Read and validate a population (the shipped default when ``path`` is None; a bare
    name that is not a file, e.g. ``pivots``, is a shipped population).

    Raises:
        ScenarioError: The file is missing or not TOML.
        InvalidParameter: A key is unknown, of the wrong type or out of range.
    """
    source = population_source(path)
    try:
        data = tomllib.loads(source.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{source}: not valid TOML: {exc}") from None
    except OSError as exc:
        raise ScenarioError(f"{source}: cannot be read: {exc}") from None
    return Population.from_dict(data, source=str(source))
