"""Drawing the episodes of a population, reproducibly, one independent stream per episode.

Episode ``i`` of split ``s`` with seed ``S`` draws from
``numpy.random.SeedSequence(S, spawn_key=(SPLIT_KEY[s], i))``: the same episode whatever
the order, the engine or the number of workers that draw or run it, and the two splits'
streams never overlap.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from cocarry.errors import CocarryError, ScenarioError
from cocarry.evaluation.episode import SPLITS, Episode
from cocarry.evaluation.intention_drawer import (
    MOVE_KINDS,
    STRAIGHT_KINDS,
    draw_script,
    script_statistics,
    uniform,
)
from cocarry.evaluation.population import Population
from cocarry.evaluation.room_drawer import (
    ROOM_KINDS,
    Footprint,
    Room,
    clear_of_walls,
    corridor_room,
    intended_poses,
    open_room,
    two_door_room,
    two_door_script,
)
from cocarry.scenario.loader import check_consistency
from cocarry.scenario.scenario import Scenario
from cocarry.scene.human_parameters import HumanParameters
from cocarry.scene.table_parameters import TableParameters

#: The spawn key of each split's stream.
SPLIT_KEY = {"train": 0, "test": 1}
#: Draws of a room (and its script) before the population is declared unable to fit one.
MAX_ROOM_ATTEMPTS = 50


def episode_seed_sequence(seed: int, split: str, index: int) -> np.random.SeedSequence:
    """The stream of episode ``index`` of ``split``."""
    if split not in SPLIT_KEY:
        raise CocarryError(f"unknown split {split!r}: one of {', '.join(SPLITS)}")
    if seed < 0 or index < 0:
        raise CocarryError(f"seed ({seed}) and episode index ({index}) must be >= 0")
    return np.random.SeedSequence(seed, spawn_key=(SPLIT_KEY[split], index))


def draw_episode(population: Population, split: str, index: int, seed: int) -> Episode:
    """Episode ``index`` of ``split`` (see the module docstring for the seeding)."""
    draw_stream, run_stream = episode_seed_sequence(seed, split, index).spawn(2)
    rng = np.random.default_rng(draw_stream)
    run_seed = int(run_stream.generate_state(1, np.uint64)[0] >> np.uint64(1))
    base = Scenario()
    parameters: dict[str, float | str] = {}
    human_values = {
        f.name: uniform(rng, getattr(population.partner, f.name))
        for f in dataclasses.fields(population.partner)
    }
    human = dataclasses.replace(HumanParameters(), **human_values)
    parameters.update({f"partner.{k}": v for k, v in human_values.items()})
    obj = population.object
    table = dataclasses.replace(
        TableParameters(),
        mass_kg=uniform(rng, obj.mass_kg),
        length_m=uniform(rng, obj.length_m),
        width_m=uniform(rng, obj.width_m),
    )
    parameters.update(
        {
            "object.mass_kg": table.mass_kg,
            "object.length_m": table.length_m,
            "object.width_m": table.width_m,
        }
    )
    rooms = population.room
    weights = np.array([rooms.open_weight, rooms.corridor_weight, rooms.two_doors_weight])
    kind = ROOM_KINDS[int(rng.choice(len(ROOM_KINDS), p=weights / weights.sum()))]
    footprint = Footprint(
        table.length_m,
        table.width_m,
        base.robot.footprint_radius_m,
        base.robot.footprint_offset_m,
        human.footprint_radius_m,
        human.footprint_offset_m,
    )
    period = base.control.period_s
    attempts = 0
    for _ in range(MAX_ROOM_ATTEMPTS):
        attempts += 1
        room: Room
        if kind == "two_doors":
            builder, layout = two_door_script(population.intention, rooms, footprint, rng)
            segments, labels = tuple(builder.segments), tuple(builder.labels)
            times, poses = intended_poses(segments, period)
            room = two_door_room(poses, times, footprint, rooms, layout, rng)
        else:
            kinds = STRAIGHT_KINDS if kind == "corridor" else MOVE_KINDS
            segments, labels = draw_script(population.intention, rng, kinds, table.length_m)
            times, poses = intended_poses(segments, period)
            if kind == "corridor":
                room = corridor_room(poses, footprint, rooms, rng)
            else:
                room = open_room(poses, footprint, rooms)
        if clear_of_walls(poses, footprint, room.walls, rooms.clearance_m):
            break
    else:
        raise ScenarioError(
            f"population {population.name!r}: no {kind} room fits the drawn motion in "
            f"{MAX_ROOM_ATTEMPTS} draws (episode {split}/{index}); widen the room's ranges"
        )
    parameters["room.kind"] = kind
    parameters["room.attempts"] = float(attempts)
    parameters.update(room.parameters)
    parameters.update(script_statistics(labels, segments, population.intention.pivot.drawn))
    final = poses[-1]
    parameters["intention.final_distance_m"] = float(math.hypot(final[0], final[1]))
    parameters["intention.final_yaw_deg"] = float(math.degrees(final[2]))
    name = f"{population.name}_{split}_{index:05d}"
    moves = sorted({lab.kind for lab in labels} - {"stop"})
    scenario = dataclasses.replace(
        base,
        name=name,
        description=(
            f"Drawn from population {population.name!r} (split {split}, episode {index}, "
            f"seed {seed}): {kind} room; moves: {', '.join(moves) or 'none'}."
        ),
        duration_s=float(sum(s.duration_s for s in segments) + population.duration_margin_s),
        seed=run_seed,
        table=table,
        human=human,
        intention=segments,
        walls=room.walls,
        doors=room.doors,
        goal=room.goal,
    )
    check_consistency(scenario, f"episode {name}")
    return Episode(index, split, run_seed, scenario, parameters, labels)


def draw_episodes(
    population: Population, split: str, count: int, seed: int = 0, start: int = 0
) -> list[Episode]:
    """Episodes ``start`` .. ``start + count - 1`` of ``split``."""
    if count < 0:
        raise CocarryError(f"episode count must be >= 0, got {count}")
    return [draw_episode(population, split, i, seed) for i in range(start, start + count)]
