"""The population file: loading, validation of every kind of bad key, and the drawing."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from cocarry.errors import CocarryError, InvalidParameter, ScenarioError
from cocarry.evaluation import (
    default_population_path,
    dominant_primitive,
    draw_episode,
    draw_episodes,
    label_comments,
    load_population,
    write_scenario,
)
from cocarry.evaluation.population import Population
from cocarry.planning.primitive import Primitive
from cocarry.scenario.loader import load_scenario


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "population.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_the_shipped_population_is_the_declared_default() -> None:
    assert load_population() == load_population(default_population_path())
    shipped = load_population()
    assert shipped.intention == Population().intention
    assert shipped.partner == Population().partner
    assert shipped.object == Population().object


@pytest.mark.parametrize(
    ("text", "key", "allowed"),
    [
        ("[partner]\nforce_limit_n = [30.0, 2000.0]\n", "partner.force_limit_n[1]", "<= 1000.0"),
        ("[partner]\nforce_limit_n = [90.0, 30.0]\n", "partner.force_limit_n", "low <= high"),
        ("[object]\nmass_kg = [5.0]\n", "object.mass_kg", "of length 2"),
        ("[object]\nmass_kg = [-1.0, 5.0]\n", "object.mass_kg[0]", "> 0.1"),
        ("[intention]\nmoves = [3.5, 7]\n", "intention.moves[0]", "an integer"),
        ("[intention]\nmoves = [8, 3]\n", "intention.moves", "low <= high"),
        (
            "[intention]\nwalk_speed_m_s = [0.1, 'fast']\n",
            "intention.walk_speed_m_s[1]",
            "a number",
        ),
        ("[intention.weights]\nsideways = 1.0\n", "intention.weights.sideways", "keys:"),
        ("[room]\ndoor_angle_deg = [60.0, 200.0]\n", "room.door_angle_deg[1]", "<= 180.0"),
        (
            "[room]\nopen_weight = 0.0\ncorridor_weight = 0.0\ntwo_doors_weight = 0.0\n",
            "room.open_weight",
            "at least one weight",
        ),
        ("colour = 'red'\n", "colour", "keys:"),
    ],
)
def test_a_bad_key_is_an_error_naming_file_key_and_range(
    tmp_path: Path, text: str, key: str, allowed: str
) -> None:
    path = _write(tmp_path, text)
    with pytest.raises(InvalidParameter) as info:
        load_population(path)
    assert info.value.key == key
    assert info.value.source == str(path)
    assert allowed in info.value.allowed
    assert str(path) in str(info.value)


def test_a_missing_or_broken_file_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="cannot be read"):
        load_population(tmp_path / "missing.toml")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        load_population(_write(tmp_path, "[partner\n"))


def test_episodes_depend_only_on_seed_split_and_index() -> None:
    population = load_population()
    batch = draw_episodes(population, "test", 4, seed=7)
    alone = draw_episode(population, "test", 3, seed=7)
    assert alone == batch[3]
    assert draw_episodes(population, "test", 2, seed=7, start=2) == batch[2:]
    train = draw_episodes(population, "train", 4, seed=7)
    assert {e.seed for e in train}.isdisjoint({e.seed for e in batch})
    assert draw_episode(population, "test", 3, seed=8).seed != alone.seed
    with pytest.raises(CocarryError, match="unknown split"):
        draw_episode(population, "validation", 0, seed=0)


def test_drawn_values_lie_in_the_population_ranges() -> None:
    population = load_population()
    for episode in draw_episodes(population, "train", 25, seed=1):
        p = episode.parameters
        for name in ("force_limit_n", "reaction_delay_s", "stiffness_xy", "load_share"):
            low, high = getattr(population.partner, name)
            assert low <= p[f"partner.{name}"] <= high
        assert 5.0 <= episode.scenario.table.mass_kg <= 30.0
        assert 0.9 <= episode.scenario.table.length_m <= 1.6
        for door in episode.scenario.doors:
            assert door.width >= episode.scenario.table.width_m + 0.15 - 1e-4
        if p["room.kind"] == "two_doors":
            assert 60.0 - 3.0 <= p["room.door_angle_deg"] <= 120.0 + 3.0
        labels = episode.labels
        assert len(labels) == len(episode.scenario.intention)
        for label, segment in zip(labels, episode.scenario.intention, strict=True):
            assert label.label == segment.label
            assert label.is_primitive == (label.kind != "diagonal")


def test_the_dominant_component_rule() -> None:
    assert dominant_primitive((0.3, 0.1, 0.0)) == (Primitive.WALK, False)
    assert dominant_primitive((0.1, -0.2, 0.0)) == (Primitive.SIDE, False)
    assert dominant_primitive((0.3, 0.0, 0.2)) == (Primitive.WALK_TURN, True)
    assert dominant_primitive((0.0, 0.0, -0.2)) == (Primitive.TURN, True)
    assert dominant_primitive((0.0, 0.15, 0.0)) == (Primitive.SIDE, True)
    assert dominant_primitive((0.0, 0.0, 0.0)) == (Primitive.STOP, True)


def test_a_written_episode_loads_back_to_the_same_scenario(tmp_path: Path) -> None:
    for episode in draw_episodes(load_population(), "test", 6, seed=0):
        path = write_scenario(
            episode.scenario, tmp_path / f"{episode.name}.toml", label_comments(episode.labels)
        )
        tomllib.loads(path.read_text(encoding="utf-8"))
        assert load_scenario(path) == episode.scenario
