"""The carried table: its size and mass."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class TableParameters(Parameters):
    """Size and mass of the table; the yaw inertia is that of a uniform plate of that size."""

    length_m: float = param(1.2, "m", "distance between the two partners' grasps", gt=0.2, le=5.0)
    width_m: float = param(0.6, "m", "width across the partners' axis", gt=0.1, le=3.0)
    mass_kg: float = param(10.0, "kg", "mass", gt=0.1, le=200.0)
    height_m: float = param(0.75, "m", "height at which it is carried", gt=0.2, le=2.0)

    @property
    def yaw_inertia_center(self) -> float:
        """Inertia about the vertical axis through the centre [kg.m^2]."""
        return self.mass_kg * (self.length_m**2 + self.width_m**2) / 12.0
