"""Drawing a partner's intention script: random moves, each one or a few segments, labelled."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from cocarry.evaluation.population import IntentionRanges, Range
from cocarry.evaluation.segment_label import SegmentLabel, dominant_primitive
from cocarry.scene.intention_segment import IntentionSegment

#: Every kind of move, in the order of :class:`~cocarry.evaluation.population.MoveWeights`.
MOVE_KINDS = (
    "walk",
    "walk_back",
    "speed_change",
    "side",
    "turn",
    "curve",
    "diagonal",
    "hesitation",
    "stop_and_go",
)
#: Moves that keep the table on a line along the start heading (a corridor's moves).
STRAIGHT_KINDS = (
    "walk",
    "walk_back",
    "speed_change",
    "side",
    "diagonal",
    "hesitation",
    "stop_and_go",
)
#: A drawn curve lasts at most this long (its angle is cut to fit) [s].
LONGEST_CURVE_S = 15.0
Velocity = tuple[float, float, float]


#: Drawn values are rounded to this many decimals, so a written scenario reads back exactly
#: and stays readable (0.1 mm, 0.1 ms, 1e-4 of a unit).
DECIMALS = 4


def uniform(rng: np.random.Generator, bounds: Range) -> float:
    """A uniform draw in [low, high] (exactly low when they are equal), rounded to
    ``DECIMALS``, inside the bounds."""
    low, high = bounds
    if high <= low:
        return float(low)
    return min(max(round(float(rng.uniform(low, high)), DECIMALS), float(low)), float(high))


class ScriptBuilder:
    """Accumulates segments and their labels, keeping the current target velocity.

    ``table_length_m`` places the pivots of turns and curves (the table's middle, the
    partner's grasp) when the ranges draw them (``ranges.pivot``); None: about X always.
    """

    def __init__(
        self,
        ranges: IntentionRanges,
        rng: np.random.Generator,
        table_length_m: float | None = None,
    ) -> None:
        self.ranges = ranges
        self.rng = rng
        self.table_length_m = table_length_m
        self.segments: list[IntentionSegment] = []
        self.labels: list[SegmentLabel] = []
        self.velocity: Velocity = (0.0, 0.0, 0.0)
        self.time_s = 0.0

    def add(
        self,
        kind: str,
        velocity: Velocity,
        duration_s: float,
        ramp_s: float | None = None,
        pivot_m: float = 0.0,
    ) -> None:
        """Append a segment; its ramp is drawn (at most its duration) unless given.
        ``velocity`` is that of the pivot ``pivot_m`` ahead of X (X itself when 0)."""
        velocity = (
            round(velocity[0], DECIMALS),
            round(velocity[1], DECIMALS),
            round(velocity[2], DECIMALS),
        )
        duration_s = round(duration_s, DECIMALS)
        label, is_primitive = dominant_primitive(velocity)
        drawn = uniform(self.rng, self.ranges.ramp_s) if ramp_s is None else ramp_s
        ramp = min(round(drawn, DECIMALS), duration_s)
        self.segments.append(
            IntentionSegment(
                label=label.value,
                duration_s=duration_s,
                velocity=velocity,
                ramp_s=ramp,
                pivot_m=round(pivot_m, DECIMALS),
            )
        )
        self.labels.append(SegmentLabel(kind, label.value, is_primitive, self.time_s, duration_s))
        self.velocity = velocity
        self.time_s += duration_s

    @property
    def moving(self) -> bool:
        return any(abs(v) > 0.0 for v in self.velocity)

    @property
    def walking(self) -> bool:
        f, lat, w = self.velocity
        return f != 0.0 and lat == 0.0 and w == 0.0

    def pivot(self) -> float:
        """The pivot of a turn or a curve [m ahead of X]: drawn among X, the table's middle
        and the partner's grasp by ``ranges.pivot``'s weights; X (0, nothing drawn) when
        no other point is weighted or the table's length is not known."""
        weights = self.ranges.pivot
        if not weights.drawn or self.table_length_m is None:
            return 0.0
        w = np.array([weights.hands, weights.middle, weights.grasp])
        where = int(self.rng.choice(3, p=w / w.sum()))
        return (0.0, 0.5, 1.0)[where] * self.table_length_m

    def pivot_rate(self, rate: float, pivot_m: float) -> float:
        """The turn rate about a pivot ``pivot_m`` ahead of X: X then moves sideways at
        ``rate x pivot_m``, kept within the side-step range's top (a partner pivoting about
        their grasp turns no faster than the robot can side-step around them)."""
        if pivot_m == 0.0:
            return rate
        return min(rate, round(self.ranges.side_speed_m_s[1] / abs(pivot_m), DECIMALS))

    def stop(self, bounds: Range | None = None) -> None:
        self.add("stop", (0.0, 0.0, 0.0), uniform(self.rng, bounds or self.ranges.stop_s))

    def from_rest(self) -> None:
        """Side steps, turns on the spot and diagonals start from a stop."""
        if self.moving:
            self.stop()


def _sign(rng: np.random.Generator) -> float:
    return 1.0 if rng.random() < 0.5 else -1.0


def draw_move(b: ScriptBuilder, kind: str) -> None:
    """Append one move of ``kind`` to the script."""
    r, rng = b.ranges, b.rng
    if kind == "speed_change" and not b.walking:
        kind = "walk"
    if kind == "walk":
        if b.velocity[0] < 0.0:
            b.stop()
        b.add(kind, (uniform(rng, r.walk_speed_m_s), 0.0, 0.0), uniform(rng, r.walk_s))
    elif kind == "walk_back":
        if b.velocity[0] > 0.0:
            b.stop()
        b.add(kind, (-uniform(rng, r.walk_back_speed_m_s), 0.0, 0.0), uniform(rng, r.walk_s))
    elif kind == "speed_change":
        bounds = r.walk_speed_m_s if b.velocity[0] > 0.0 else r.walk_back_speed_m_s
        speed = math.copysign(uniform(rng, bounds), b.velocity[0])
        b.add(kind, (speed, 0.0, 0.0), uniform(rng, r.walk_s))
    elif kind == "side":
        b.from_rest()
        b.add(kind, (0.0, _sign(rng) * uniform(rng, r.side_speed_m_s), 0.0), uniform(rng, r.side_s))
    elif kind == "turn":
        b.from_rest()
        rate = uniform(rng, r.turn_rate_rad_s)
        angle = math.radians(uniform(rng, r.turn_angle_deg))
        sign = _sign(rng)
        pivot = b.pivot()
        rate = b.pivot_rate(rate, pivot)
        b.add(kind, (0.0, 0.0, sign * rate), angle / rate, pivot_m=pivot)
    elif kind == "curve":
        draw_curve(b, uniform(rng, r.curve_radius_m), math.radians(uniform(rng, r.curve_angle_deg)))
    elif kind == "diagonal":
        b.from_rest()
        frontal = uniform(rng, r.walk_back_speed_m_s)
        frontal = frontal if rng.random() < 0.5 else -frontal
        lateral = _sign(rng) * uniform(rng, r.side_speed_m_s)
        b.add(kind, (frontal, lateral, 0.0), uniform(rng, r.side_s))
    elif kind == "hesitation":
        if not b.walking:
            draw_move(b, "walk")
        speed = b.velocity[0]
        b.add(
            kind,
            (speed * uniform(rng, r.hesitation_fraction), 0.0, 0.0),
            uniform(rng, r.hesitation_s),
        )
        b.add(kind, (speed, 0.0, 0.0), uniform(rng, r.walk_s))
    elif kind == "stop_and_go":
        if b.velocity[0] < 0.0 or (b.moving and not b.walking):
            b.stop()
        speed = uniform(rng, r.walk_speed_m_s)
        for _ in range(2):
            b.add(kind, (speed, 0.0, 0.0), uniform(rng, r.stop_and_go_walk_s))
            b.add(kind, (0.0, 0.0, 0.0), uniform(rng, r.stop_and_go_stop_s))
    else:
        raise ValueError(f"unknown move kind {kind!r}: one of {', '.join(MOVE_KINDS)}")


def draw_curve(
    b: ScriptBuilder, radius_m: float, angle_rad: float, sign: float | None = None
) -> None:
    """A forward curve of X of ``radius_m`` turning ``angle_rad``: speed and rate such that the
    speed is in the walk range and the rate in the turn range, as far as the radius allows."""
    r, rng = b.ranges, b.rng
    rate = uniform(rng, r.turn_rate_rad_s)
    low, high = r.walk_speed_m_s
    speed = min(max(rate * radius_m, low), high)
    rate = speed / radius_m
    turn_sign = _sign(rng) if sign is None else sign
    pivot = b.pivot()
    if pivot != 0.0 and b.pivot_rate(rate, pivot) < rate:
        # About a pivot, X side-steps at rate x pivot: no faster than a side step.
        rate = b.pivot_rate(rate, pivot)
        speed = rate * radius_m
    duration = min(angle_rad / rate, LONGEST_CURVE_S)
    b.add("curve", (speed, 0.0, turn_sign * rate), duration, pivot_m=pivot)


def draw_script(
    ranges: IntentionRanges,
    rng: np.random.Generator,
    kinds: Sequence[str] = MOVE_KINDS,
    table_length_m: float | None = None,
) -> tuple[tuple[IntentionSegment, ...], tuple[SegmentLabel, ...]]:
    """A start-up stop, a number of moves drawn among ``kinds`` by their weights (a stop after
    a moving move with ``stop_probability``), and a final stop. Turns and curves pivot as
    ``ranges.pivot`` draws them (``table_length_m`` places the table's points)."""
    b = ScriptBuilder(ranges, rng, table_length_m)
    b.stop(ranges.start_stop_s)
    weights = np.array([getattr(ranges.weights, k) if k in kinds else 0.0 for k in MOVE_KINDS])
    if weights.sum() <= 0.0:
        weights = np.array([1.0 if k in kinds else 0.0 for k in MOVE_KINDS])
    count = int(rng.integers(ranges.moves[0], ranges.moves[1] + 1))
    for _ in range(count):
        kind = MOVE_KINDS[int(rng.choice(len(MOVE_KINDS), p=weights / weights.sum()))]
        draw_move(b, kind)
        if b.moving and rng.random() < ranges.stop_probability:
            b.stop()
    b.add("stop", (0.0, 0.0, 0.0), ranges.final_stop_s)
    return tuple(b.segments), tuple(b.labels)


def script_statistics(
    labels: Sequence[SegmentLabel], segments: Sequence[IntentionSegment], pivots: bool = False
) -> dict[str, float]:
    """Numbers that characterise a drawn script, recorded with each episode; with ``pivots``
    (a population that draws them) also the ground truth of the turns' centres."""
    speeds = [math.hypot(s.velocity[0], s.velocity[1]) for s in segments]
    rates = [abs(s.velocity[2]) for s in segments]
    moving = [lab for lab in labels if lab.label != "stop"]
    # Seconds of each kind of move (its stops included), to see which moves a follower fails.
    per_kind = {
        f"intention.{kind}_s": float(sum(lab.duration_s for lab in labels if lab.kind == kind))
        for kind in MOVE_KINDS
    }
    pivot_stats: dict[str, float] = {}
    if pivots:
        turning = [
            seg for seg, lab in zip(segments, labels, strict=True) if lab.kind in ("turn", "curve")
        ]
        offsets = [seg.pivot_m for seg in turning]
        pivot_stats = {
            # The true centre of each turn and curve is its segment's pivot_m.
            "intention.pivot_turns": float(sum(d != 0.0 for d in offsets)),
            "intention.pivot_max_m": float(max((abs(d) for d in offsets), default=0.0)),
            "intention.pivot_mean_m": float(np.mean(offsets)) if offsets else 0.0,
        }
    return {
        **per_kind,
        **pivot_stats,
        "intention.duration_s": float(sum(s.duration_s for s in segments)),
        "intention.segments": float(len(segments)),
        "intention.max_speed_m_s": float(max(speeds)),
        "intention.max_turn_rate_rad_s": float(max(rates)),
        "intention.non_primitive_fraction": float(
            sum(not lab.is_primitive for lab in labels) / len(labels)
        ),
        "intention.moving_fraction": float(
            sum(lab.duration_s for lab in moving) / sum(lab.duration_s for lab in labels)
        ),
    }


__all__ = [
    "DECIMALS",
    "MOVE_KINDS",
    "STRAIGHT_KINDS",
    "ScriptBuilder",
    "draw_curve",
    "draw_move",
    "draw_script",
    "script_statistics",
    "uniform",
]
