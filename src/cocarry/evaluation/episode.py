"""One drawn episode: a complete scenario, the numbers drawn for it, its ground truth."""

from __future__ import annotations

from dataclasses import dataclass, field

from cocarry.evaluation.segment_label import SegmentLabel
from cocarry.scenario.scenario import Scenario

SPLITS = ("train", "test")


@dataclass(frozen=True)
class Episode:
    """An episode of a population.

    Attributes:
        index: Its index in its split (0, 1, ...).
        split: ``train`` or ``test``.
        seed: The seed of its runs (the scenario's ``seed``); every follower runs with it.
        scenario: The complete, validated scenario.
        parameters: The drawn values, by dotted name (``partner.stiffness_xy``,
            ``object.mass_kg``, ``room.kind``, ``intention.duration_s``, ...).
        labels: The ground truth of each intention segment, in order.
    """

    index: int
    split: str
    seed: int
    scenario: Scenario
    parameters: dict[str, float | str] = field(default_factory=dict)
    labels: tuple[SegmentLabel, ...] = ()

    @property
    def name(self) -> str:
        return self.scenario.name
