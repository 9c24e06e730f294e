"""Evidence at scale: a population of episodes (partners, intentions, tables, rooms), drawn
from a seed, and their evaluation over followers on a local or a Ray engine.

Public API (stable):

- :func:`load_population` ``(path | None) -> Population``: read and validate a population
  TOML file (the shipped default when None); errors name the file, the key and the range.
- :func:`draw_episodes` ``(population, split, count, seed=0, start=0) -> list[Episode]`` and
  :func:`draw_episode` ``(population, split, index, seed) -> Episode``: episode ``i`` of a
  split depends only on ``(seed, split, i)`` (its own ``numpy.random.SeedSequence``); the
  ``train`` and ``test`` splits are disjoint streams.
- :class:`Episode`: ``.scenario`` (a complete, validated :class:`~cocarry.scenario.Scenario`,
  ``.scenario.seed`` the seed of its runs), ``.seed``, ``.index``, ``.split``,
  ``.parameters`` (drawn values by dotted name), ``.labels`` (a :class:`SegmentLabel` per
  intention segment: move kind, ground-truth label, ``is_primitive``).
- :func:`write_scenario` ``(scenario, path, header=())``: a TOML file ``cocarry run FILE``
  re-runs alone.
- :func:`dominant_primitive`: the labelling rule of any velocity (dominant component).
"""

from cocarry.evaluation.episode import SPLITS, Episode
from cocarry.evaluation.episode_drawer import draw_episode, draw_episodes, episode_seed_sequence
from cocarry.evaluation.population import Population
from cocarry.evaluation.population_loader import default_population_path, load_population
from cocarry.evaluation.scenario_writer import label_comments, scenario_toml, write_scenario
from cocarry.evaluation.segment_label import SegmentLabel, dominant_primitive

__all__ = [
    "SPLITS",
    "Episode",
    "Population",
    "SegmentLabel",
    "default_population_path",
    "dominant_primitive",
    "draw_episode",
    "draw_episodes",
    "episode_seed_sequence",
    "label_comments",
    "load_population",
    "scenario_toml",
    "write_scenario",
]
