"""The ground truth of one drawn intention segment, and the rule that labels any velocity."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.planning.primitive import Primitive

#: Below this a velocity component counts as zero [m/s or rad/s].
ZERO_SPEED = 1e-9


def dominant_primitive(velocity: tuple[float, float, float]) -> tuple[Primitive, bool]:
    """The primitive a target velocity (frontal, lateral, angular) of X is labelled with, and
    whether the velocity is one of the robot's primitives at all.

    The dominant-component rule: a lateral speed larger than the frontal one makes it a Side
    (any angular part is dropped); otherwise a frontal speed makes it a Walk, or a Walk/Turn
    when it also turns; with no translation, a Turn if it turns, else a Stop. The velocity is
    a primitive when the label's template uses every non-zero component
    (:attr:`Primitive.active_components`): a diagonal walk (frontal and lateral together) is
    not, and is labelled by its larger component.
    """
    frontal, lateral, angular = (abs(v) > ZERO_SPEED for v in velocity)
    if lateral and abs(velocity[1]) > abs(velocity[0]):
        label = Primitive.SIDE
    elif frontal:
        label = Primitive.WALK_TURN if angular else Primitive.WALK
    elif angular:
        label = Primitive.TURN
    else:
        label = Primitive.STOP
    active = label.active_components
    used = (frontal, lateral, angular)
    return label, all(a or not u for a, u in zip(active, used, strict=True))


@dataclass(frozen=True)
class SegmentLabel:
    """What one segment of a drawn script is.

    Attributes:
        kind: The move it belongs to (``stop``, ``walk``, ``walk_back``, ``speed_change``,
            ``side``, ``turn``, ``curve``, ``diagonal``, ``hesitation``, ``stop_and_go``).
        label: The ground-truth primitive (the segment's ``label`` in the scenario).
        is_primitive: False when the motion is none of the robot's primitives (then
            ``label`` is its dominant component, see :func:`dominant_primitive`).
        start_s: When the segment starts [s].
        duration_s: How long it lasts [s].
    """

    kind: str
    label: str
    is_primitive: bool
    start_s: float
    duration_s: float

    def to_dict(self) -> dict[str, object]:
        return {
            "kind": self.kind,
            "label": self.label,
            "is_primitive": self.is_primitive,
            "start_s": self.start_s,
            "duration_s": self.duration_s,
        }
