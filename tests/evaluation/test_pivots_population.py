"""Partners who pivot about other points than X: the segment's pivot, the population's
weights, the shipped ``pivots`` population; the default population's draws untouched."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.evaluation import draw_episodes, load_population, write_scenario
from cocarry.evaluation.population import PivotWeights, Population
from cocarry.evaluation.population_loader import shipped_population_path
from cocarry.scenario import load_scenario, shipped_scenarios
from cocarry.scene.intention_script import IntentionScript
from cocarry.scene.intention_segment import IntentionSegment

TURNING = ("turn", "curve")


def _turning(episode):
    return [
        (seg, lab)
        for seg, lab in zip(episode.scenario.intention, episode.labels, strict=True)
        if lab.kind in TURNING
    ]


@pytest.mark.parametrize("pivot", [0.0, 0.6, 1.2])
def test_a_turn_about_a_pivot_keeps_that_point_of_the_table_still(pivot: float) -> None:
    segments = (
        IntentionSegment("stop", 2.0),
        IntentionSegment("turn", 4.0, (0.0, 0.0, 0.3), 1.0, pivot),
        IntentionSegment("stop", 2.0),
    )
    script = IntentionScript(segments, np.array([1.0, -0.5, 0.75, 0.3]), 0.005)
    x, y, yaw = script.poses[:, 0], script.poses[:, 1], script.poses[:, 3]
    px, py = x + pivot * np.cos(yaw), y + pivot * np.sin(yaw)
    assert yaw[-1] - yaw[0] > 0.9  # it did turn
    # The pivot stays where it was (the trapezoid integration's error only).
    assert np.max(np.hypot(px - px[0], py - py[0])) < 2e-3
    # X itself moves sideways at -w d.
    # X itself swings about the pivot: the chord of the angle turned.
    chord = 2.0 * pivot * math.sin(0.5 * (yaw[-1] - yaw[0]))
    assert math.hypot(x[-1] - x[0], y[-1] - y[0]) == pytest.approx(chord, abs=2e-3)


def test_a_curve_about_a_pivot_moves_x_on_its_own_circle() -> None:
    """The velocity is the pivot's: X gains the lateral -w d of a rigid turn."""
    seg = IntentionSegment("walk_turn", 5.0, (0.2, 0.0, 0.25), 0.8, 1.0)
    assert seg.x_velocity == (0.2, -0.25, 0.25)
    assert IntentionSegment("walk_turn", 5.0, (0.2, 0.0, 0.25)).x_velocity == (0.2, 0.0, 0.25)


def test_a_segment_without_a_pivot_is_written_as_before() -> None:
    assert "pivot_m" not in IntentionSegment("turn", 3.0, (0.0, 0.0, 0.2)).to_dict()
    assert IntentionSegment("turn", 3.0, (0.0, 0.0, 0.2), 0.8, 0.5).to_dict()["pivot_m"] == 0.5


def test_the_default_population_draws_no_pivot_and_writes_none(tmp_path: Path) -> None:
    population = load_population()
    assert population.intention.pivot == PivotWeights() and not population.intention.pivot.drawn
    for split in ("train", "test"):
        for episode in draw_episodes(population, split, 12, seed=0):
            assert all(seg.pivot_m == 0.0 for seg in episode.scenario.intention)
            assert not any(k.startswith("intention.pivot") for k in episode.parameters)
            path = write_scenario(episode.scenario, tmp_path / f"{episode.scenario.name}.toml")
            assert "pivot_m" not in Path(path).read_text(encoding="utf-8")


def test_the_shipped_scenarios_load_unchanged_without_a_pivot() -> None:
    for name in shipped_scenarios():
        assert all(seg.pivot_m == 0.0 for seg in load_scenario(name).intention)


def test_the_pivots_population_is_the_default_one_plus_pivots() -> None:
    pivots = load_population("pivots")
    assert pivots == load_population(shipped_population_path("pivots"))
    default = load_population()
    assert pivots.name == "pivots" and pivots.intention.pivot == PivotWeights(1.0, 1.0, 1.0)
    same = dataclasses.replace(pivots.intention, pivot=default.intention.pivot)
    assert same == default.intention
    assert (pivots.partner, pivots.object, pivots.room) == (
        default.partner,
        default.object,
        default.room,
    )


def test_pivots_are_drawn_at_x_the_tables_middle_and_the_partners_grasp() -> None:
    seen = set()
    for episode in draw_episodes(load_population("pivots"), "train", 40, seed=0):
        length = episode.scenario.table.length_m
        turning = _turning(episode)
        for seg, lab in turning:
            where = {0.0: "hands", round(0.5 * length, 4): "middle", round(length, 4): "grasp"}
            assert seg.pivot_m in where
            assert lab.label in ("turn", "walk_turn")  # the ground-truth primitive stays a turn
            # X side-steps at w d about a pivot: no faster than the side-step range's top.
            assert abs(seg.velocity[2]) * seg.pivot_m <= 0.2 + 1e-3
            if episode.parameters["room.kind"] == "open":
                seen.add(where[seg.pivot_m])
            else:
                assert seg.pivot_m == 0.0  # two-door curves are planned about X
        if turning:
            offsets = [seg.pivot_m for seg, _ in turning]
            assert episode.parameters["intention.pivot_max_m"] == max(offsets)
            assert episode.parameters["intention.pivot_turns"] == sum(d != 0 for d in offsets)
    assert seen == {"hands", "middle", "grasp"}


def test_a_pivot_episode_written_to_a_file_reads_back_the_same(tmp_path: Path) -> None:
    episodes = draw_episodes(load_population("pivots"), "train", 12, seed=0)
    episode = next(e for e in episodes if any(s.pivot_m for s in e.scenario.intention))
    path = write_scenario(episode.scenario, tmp_path / "pivot.toml")
    assert "pivot_m = " in Path(path).read_text(encoding="utf-8")
    assert load_scenario(path) == episode.scenario


def test_bad_pivot_weights_are_errors() -> None:
    with pytest.raises(InvalidParameter, match="at least one weight"):
        Population.from_dict({"intention": {"pivot": {"hands": 0.0}}})
    with pytest.raises(InvalidParameter, match=r"pivot\.grasp"):
        Population.from_dict({"intention": {"pivot": {"grasp": -1.0}}})
