"""A population of simulated partners, for evaluating the robot on partners it was not tuned on."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from cocarry.parameters import Parameters, param
from cocarry.scene.human_parameters import HumanParameters


@dataclass(frozen=True)
class PartnerPopulation(Parameters):
    """Uniform ranges of the partner's parameters; each partner draws every one of them."""

    stiffness_xy: tuple[float, float] = param(
        (80.0, 300.0), "N/m", "leading arm stiffness", gt=0.0, length=2
    )
    damping_xy: tuple[float, float] = param(
        (30.0, 120.0), "N.s/m", "leading arm damping", gt=0.0, length=2
    )
    stiffness_yaw: tuple[float, float] = param(
        (20.0, 60.0), "N.m/rad", "grip stiffness", gt=0.0, length=2
    )
    reaction_delay_s: tuple[float, float] = param(
        (0.08, 0.25), "s", "reaction delay", ge=0.0, length=2
    )
    force_noise_std_n: tuple[float, float] = param((0.5, 2.0), "N", "force noise", ge=0.0, length=2)
    load_share: tuple[float, float] = param(
        (0.4, 0.6), "-", "share of the load", ge=0.0, le=1.0, length=2
    )

    def sample(self, base: HumanParameters, count: int, seed: int) -> Iterator[HumanParameters]:
        """``count`` partners drawn with ``seed``, the other parameters taken from ``base``."""
        rng = np.random.default_rng(seed)
        for _ in range(count):
            drawn = {
                f.name: float(rng.uniform(*getattr(self, f.name))) for f in dataclasses.fields(self)
            }
            yield dataclasses.replace(base, **drawn)
