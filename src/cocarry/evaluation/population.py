"""The population of episodes: the ranges every drawn episode's parameters come from.

A :class:`Population` is a frozen :class:`~cocarry.parameters.Parameters` tree, loaded from a
TOML file (:func:`cocarry.evaluation.population_loader.load_population`) with the same
validation as a scenario: unknown keys, wrong types and out-of-range values are errors naming
the file, the dotted key and what is allowed. Every ``(low, high)`` pair is a uniform range;
``low == high`` fixes the value.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from cocarry.errors import InvalidParameter
from cocarry.parameters import Parameters, param

Range = tuple[float, float]


def _check_ranges(owner: Parameters) -> None:
    """Every range field must have low <= high."""
    for f in dataclasses.fields(owner):  # type: ignore[arg-type]
        value = getattr(owner, f.name)
        if f.metadata.get("length") == 2 and isinstance(value, tuple) and value[0] > value[1]:
            raise InvalidParameter(f.name, list(value), "a range [low, high] with low <= high")


@dataclass(frozen=True)
class MoveWeights(Parameters):
    """Relative frequency of each kind of move in a drawn intention script (0: never)."""

    walk: float = param(3.0, "-", "walk forward (the robot walks forward)", ge=0.0, le=100.0)
    walk_back: float = param(1.0, "-", "walk backward (the robot walks backward)", ge=0.0, le=100.0)
    speed_change: float = param(2.0, "-", "a new speed while walking", ge=0.0, le=100.0)
    side: float = param(1.0, "-", "side step, left or right", ge=0.0, le=100.0)
    turn: float = param(1.0, "-", "turn on the spot, left or right", ge=0.0, le=100.0)
    curve: float = param(1.5, "-", "curve while walking, left or right", ge=0.0, le=100.0)
    diagonal: float = param(
        1.0, "-", "walk and side step together (not a primitive)", ge=0.0, le=100.0
    )
    hesitation: float = param(1.0, "-", "a walk that slows down and resumes", ge=0.0, le=100.0)
    stop_and_go: float = param(1.0, "-", "short walks cut by short stops", ge=0.0, le=100.0)

    def validate(self) -> None:
        if sum(getattr(self, f.name) for f in dataclasses.fields(self)) <= 0.0:
            raise InvalidParameter("walk", self.walk, "at least one weight > 0")


@dataclass(frozen=True)
class PivotWeights(Parameters):
    """Where the partner pivots in each turn and curve of a drawn script, by relative weight
    (beyond the paper): about X itself (the paper's fixed centre), the table's middle, or the
    partner's own grasp (the table's length ahead of X). With only ``hands`` weighted (the
    default) nothing is drawn, so a population without pivots draws as it always did."""

    hands: float = param(1.0, "-", "about X, the middle of the robot's hands", ge=0.0, le=100.0)
    middle: float = param(0.0, "-", "about the table's middle", ge=0.0, le=100.0)
    grasp: float = param(0.0, "-", "about the partner's grasp", ge=0.0, le=100.0)

    @property
    def drawn(self) -> bool:
        """Whether a pivot is drawn at all (a point other than X has a weight)."""
        return self.middle > 0.0 or self.grasp > 0.0

    def validate(self) -> None:
        if self.hands + self.middle + self.grasp <= 0.0:
            raise InvalidParameter("hands", self.hands, "at least one weight > 0")


@dataclass(frozen=True)
class IntentionRanges(Parameters):
    """The partner's scripted intention: how many moves, and the range of each move's values.

    Velocities are those of X (the middle of the robot's hands) in the robot's frame: a
    positive frontal speed is the robot walking forward, i.e. the partner walking backward.
    """

    moves: tuple[int, int] = param(
        (3, 7), "-", "number of moves after the start", ge=1, le=50, length=2
    )
    start_stop_s: Range = param(
        (2.5, 3.5), "s", "stop at rest at start-up", gt=0.0, le=30.0, length=2
    )
    stop_s: Range = param((0.5, 4.0), "s", "stop between moves", gt=0.0, le=30.0, length=2)
    stop_probability: float = param(
        0.5, "-", "chance of a stop after a moving move", ge=0.0, le=1.0
    )
    final_stop_s: float = param(6.0, "s", "stop at the end, to settle in the goal", gt=0.0, le=60.0)
    walk_speed_m_s: Range = param(
        (0.05, 0.5), "m/s", "forward walk speed", gt=0.0, le=1.0, length=2
    )
    walk_back_speed_m_s: Range = param(
        (0.05, 0.3), "m/s", "backward walk speed", gt=0.0, le=1.0, length=2
    )
    walk_s: Range = param((1.5, 5.0), "s", "duration of a walk", gt=0.0, le=60.0, length=2)
    side_speed_m_s: Range = param((0.05, 0.2), "m/s", "side-step speed", gt=0.0, le=1.0, length=2)
    side_s: Range = param((1.5, 4.0), "s", "duration of a side step", gt=0.0, le=60.0, length=2)
    turn_rate_rad_s: Range = param(
        (0.05, 0.4), "rad/s", "turn-on-the-spot rate", gt=0.0, le=2.0, length=2
    )
    turn_angle_deg: Range = param(
        (20.0, 120.0), "deg", "angle turned on the spot", gt=0.0, le=360.0, length=2
    )
    curve_radius_m: Range = param(
        (0.3, 5.0), "m", "radius of a curve of X", gt=0.0, le=100.0, length=2
    )
    curve_angle_deg: Range = param(
        (20.0, 120.0), "deg", "angle turned along a curve", gt=0.0, le=360.0, length=2
    )
    hesitation_fraction: Range = param(
        (0.1, 0.4),
        "-",
        "speed during a hesitation, as a fraction of the walk's",
        ge=0.0,
        le=1.0,
        length=2,
    )
    hesitation_s: Range = param(
        (0.5, 1.5), "s", "duration of a hesitation", gt=0.0, le=10.0, length=2
    )
    stop_and_go_walk_s: Range = param(
        (0.8, 1.5), "s", "walk of a stop-and-go", gt=0.0, le=10.0, length=2
    )
    stop_and_go_stop_s: Range = param(
        (0.5, 1.0), "s", "stop of a stop-and-go", gt=0.0, le=10.0, length=2
    )
    ramp_s: Range = param(
        (0.6, 1.2), "s", "minimum-jerk ramp to each new velocity", gt=0.0, le=10.0, length=2
    )
    weights: MoveWeights = param(MoveWeights(), "-", "how often each move is drawn")
    pivot: PivotWeights = param(
        PivotWeights(), "-", "where the partner pivots in turns and curves (default: about X)"
    )

    def validate(self) -> None:
        _check_ranges(self)
        if self.moves[0] > self.moves[1]:
            raise InvalidParameter(
                "moves", list(self.moves), "a range [low, high] with low <= high"
            )


@dataclass(frozen=True)
class PartnerRanges(Parameters):
    """The simulated partner's body: its arm, grip, reaction, noise, share and strength."""

    stiffness_xy: Range = param(
        (80.0, 300.0), "N/m", "leading arm stiffness", ge=0.0, le=5e3, length=2
    )
    damping_xy: Range = param(
        (30.0, 120.0), "N.s/m", "leading arm damping", ge=0.0, le=5e3, length=2
    )
    stiffness_yaw: Range = param(
        (20.0, 60.0), "N.m/rad", "grip stiffness", ge=0.0, le=500.0, length=2
    )
    reaction_delay_s: Range = param((0.08, 0.35), "s", "reaction delay", ge=0.0, le=1.0, length=2)
    force_noise_std_n: Range = param((0.5, 2.0), "N", "force noise", ge=0.0, le=50.0, length=2)
    load_share: Range = param((0.4, 0.6), "-", "share of the load", ge=0.0, le=1.0, length=2)
    force_limit_n: Range = param(
        (30.0, 100.0), "N", "largest horizontal force", gt=0.0, le=1000.0, length=2
    )

    def validate(self) -> None:
        _check_ranges(self)


@dataclass(frozen=True)
class ObjectRanges(Parameters):
    """The carried table."""

    mass_kg: Range = param((5.0, 30.0), "kg", "mass", gt=0.1, le=200.0, length=2)
    length_m: Range = param(
        (0.9, 1.6), "m", "distance between the grasps", gt=0.2, le=5.0, length=2
    )
    width_m: Range = param(
        (0.6, 0.6), "m", "width across the partners' axis", gt=0.1, le=3.0, length=2
    )

    def validate(self) -> None:
        _check_ranges(self)


@dataclass(frozen=True)
class RoomRanges(Parameters):
    """The room: open floor, a corridor, or two doors at an angle; and the goal around the
    intended final pose of the table."""

    open_weight: float = param(1.0, "-", "how often the room is an open floor", ge=0.0, le=100.0)
    corridor_weight: float = param(1.0, "-", "how often the room is a corridor", ge=0.0, le=100.0)
    two_doors_weight: float = param(1.0, "-", "how often the room has two doors", ge=0.0, le=100.0)
    goal_margin_m: float = param(
        0.4, "m", "the goal: the intended final table's extent grown by this", gt=0.0, le=5.0
    )
    clearance_m: float = param(
        0.05,
        "m",
        "least distance from a wall to the intended table and bodies, checked on every drawn room",
        ge=0.0,
        le=2.0,
    )
    corridor_clearance_m: Range = param(
        (0.15, 0.5),
        "m",
        "corridor: free space each side of the intended motion",
        ge=0.0,
        le=5.0,
        length=2,
    )
    door_extra_width_m: Range = param(
        (0.15, 0.6), "m", "door width minus the table's width", gt=0.0, le=5.0, length=2
    )
    door_angle_deg: Range = param(
        (60.0, 120.0), "deg", "angle between the two doors' walls", ge=0.0, le=180.0, length=2
    )
    door_gap_m: Range = param(
        (0.2, 0.8),
        "m",
        "distance from the partner's body to the next door's wall when the path lines up with it",
        gt=0.0,
        le=10.0,
        length=2,
    )
    door_clear_m: Range = param(
        (0.3, 0.8),
        "m",
        "how far the robot's body gets past a door before the motion changes",
        gt=0.0,
        le=10.0,
        length=2,
    )
    wall_side_m: Range = param(
        (0.6, 2.0),
        "m",
        "length of wall each side of a door (unequal: the door's offset)",
        gt=0.0,
        le=20.0,
        length=2,
    )
    door_walk_speed_m_s: Range = param(
        (0.2, 0.4), "m/s", "walk speed through the doors", gt=0.0, le=1.0, length=2
    )
    door_curve_radius_m: Range = param(
        (0.3, 2.5), "m", "radius of the curve between the doors", gt=0.0, le=100.0, length=2
    )

    def validate(self) -> None:
        _check_ranges(self)
        if self.open_weight + self.corridor_weight + self.two_doors_weight <= 0.0:
            raise InvalidParameter("open_weight", self.open_weight, "at least one weight > 0")


@dataclass(frozen=True)
class Population(Parameters):
    """Every range an episode is drawn from (see docs/evaluation.md)."""

    name: str = param("default", "-", "population name, recorded with every result")
    description: str = param("", "-", "what the population covers")
    intention: IntentionRanges = param(IntentionRanges(), "-", "the partner's intention")
    partner: PartnerRanges = param(PartnerRanges(), "-", "the partner's body")
    object: ObjectRanges = param(ObjectRanges(), "-", "the carried table")
    room: RoomRanges = param(RoomRanges(), "-", "the room and the goal")
    duration_margin_s: float = param(
        5.0, "s", "simulated time after the end of the script", gt=0.0, le=600.0
    )
