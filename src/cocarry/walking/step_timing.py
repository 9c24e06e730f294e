"""The step timing state machine: which feet support the robot over each MPC sample.

Time advances in MPC samples of T. A state describes the current sample interval. The graph is
data (:data:`TRANSITIONS`, rows ``(from, event, to)``); the event is ``"walk"`` when a non-zero
reference is given and ``"stop"`` otherwise:

- standing (double support, indefinitely) -> starting (a short double support that shifts the
  ZMP onto the first support foot) -> swing (single support) -> transfer (the double support
  that ends each step) -> swing ...
- on ``"stop"``, the swing in progress ends freely, then a closing swing puts the last foot
  beside the other one, and the robot stands. A closing swing always ends standing: if the
  reference came back meanwhile, walking restarts from there with a starting double support,
  long enough to bring the CoM over the first support foot.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from enum import StrEnum

from cocarry.walking.support_phase import FootSide, SupportPhase
from cocarry.walking.walking_parameters import WalkingParameters


class TimingPhase(StrEnum):
    """States of the step timing machine."""

    STANDING = "standing"
    STARTING = "starting"
    SWING = "swing"
    CLOSING_SWING = "closing_swing"
    TRANSFER = "transfer"


#: (from, event, to, immediate). Immediate rows apply to the current sample as soon as the
#: event is seen; the others apply when the phase has elapsed. ``stop_ready`` is ``stop`` once
#: the last swing's landing was still free while the stop was requested: only then is the
#: next swing the closing one (its place is fixed, so the previous landing must have been
#: chosen knowing it); otherwise one more free step is taken first.
TRANSITIONS: tuple[tuple[TimingPhase, str, TimingPhase, bool], ...] = (
    (TimingPhase.STANDING, "walk", TimingPhase.STARTING, True),
    (TimingPhase.STANDING, "stop", TimingPhase.STANDING, False),
    (TimingPhase.STANDING, "stop_ready", TimingPhase.STANDING, False),
    (TimingPhase.STARTING, "walk", TimingPhase.SWING, False),
    (TimingPhase.STARTING, "stop", TimingPhase.STANDING, True),
    (TimingPhase.STARTING, "stop_ready", TimingPhase.STANDING, True),
    (TimingPhase.STARTING, "stop_deferred", TimingPhase.SWING, False),
    (TimingPhase.SWING, "walk", TimingPhase.TRANSFER, False),
    (TimingPhase.SWING, "stop", TimingPhase.TRANSFER, False),
    (TimingPhase.SWING, "stop_ready", TimingPhase.TRANSFER, False),
    (TimingPhase.CLOSING_SWING, "walk", TimingPhase.STANDING, False),
    (TimingPhase.CLOSING_SWING, "stop", TimingPhase.STANDING, False),
    (TimingPhase.CLOSING_SWING, "stop_ready", TimingPhase.STANDING, False),
    (TimingPhase.TRANSFER, "walk", TimingPhase.SWING, False),
    (TimingPhase.TRANSFER, "stop", TimingPhase.SWING, False),
    (TimingPhase.TRANSFER, "stop_ready", TimingPhase.CLOSING_SWING, False),
)

_ELAPSED = {(a, e): b for a, e, b, immediate in TRANSITIONS if not immediate}
_IMMEDIATE = {(a, e): b for a, e, b, immediate in TRANSITIONS if immediate}
_SWINGS = (TimingPhase.SWING, TimingPhase.CLOSING_SWING)
_SINGLE_SUPPORT = {FootSide.LEFT: SupportPhase.LEFT, FootSide.RIGHT: SupportPhase.RIGHT}


@dataclass(frozen=True)
class TimingState:
    """The current sample interval of the step timing.

    Attributes:
        phase: The state of the machine.
        samples_left: Sample intervals left in this phase, the current one included.
        support_side: Support foot in a swing; the newly landed foot in a transfer; the first
            support foot while starting; unused while standing.
        step_index: Number of landings since the start.
        stop_ready: A stop was requested while the last swing's landing was still free.
        closing_step_min: The closing swing of a stop may not begin before this step index
            (0: as soon as possible; a start is aborted only at 0). The generator raises it
            when the earliest stop is infeasible, so that the robot takes more free steps.
    """

    phase: TimingPhase = TimingPhase.STANDING
    samples_left: int = 1
    support_side: FootSide = FootSide.RIGHT
    step_index: int = 0
    stop_ready: bool = False
    closing_step_min: int = 0

    @property
    def closing_index(self) -> int:
        """Step index of the closing swing if a stop were requested now."""
        if self.phase is TimingPhase.SWING:
            return self.step_index + 1
        return self.step_index

    @property
    def may_close(self) -> bool:
        """A stop requested now may close at the earliest step."""
        return self.closing_index >= self.closing_step_min

    @property
    def is_swing(self) -> bool:
        """True in single support."""
        return self.phase in _SWINGS

    @property
    def support_phase(self) -> SupportPhase:
        """The support phase of this interval."""
        if self.phase in _SWINGS:
            return _SINGLE_SUPPORT[self.support_side]
        return SupportPhase.DOUBLE


class StepTiming:
    """Pure transition functions of the step timing machine.

    Args:
        params: Walking parameters (durations in multiples of the sampling period).
    """

    def __init__(self, params: WalkingParameters) -> None:
        self.params = params
        self._durations = {
            TimingPhase.STANDING: 1,
            TimingPhase.STARTING: params.start_samples,
            TimingPhase.SWING: params.single_support_samples,
            TimingPhase.CLOSING_SWING: params.single_support_samples,
            TimingPhase.TRANSFER: params.double_support_samples,
        }

    @staticmethod
    def event(walking_requested: bool, state: TimingState | None = None) -> str:
        """The machine's event for a request in ``state``."""
        if walking_requested:
            return "walk"
        if state is None:
            return "stop"
        if state.phase is TimingPhase.STARTING and not state.may_close:
            return "stop_deferred"
        return "stop_ready" if state.stop_ready and state.may_close else "stop"

    def on_request(
        self, state: TimingState, walking_requested: bool, first_support: FootSide
    ) -> TimingState:
        """Apply the immediate transitions to the current interval.

        Args:
            state: Current interval.
            walking_requested: True for a non-zero reference.
            first_support: Support foot of the first swing if walking starts now.
        """
        target = _IMMEDIATE.get((state.phase, self.event(walking_requested, state)))
        if target is not None:
            side = first_support if target is TimingPhase.STARTING else state.support_side
            state = TimingState(
                target,
                self._durations[target],
                side,
                state.step_index,
                closing_step_min=state.closing_step_min,
            )
        if walking_requested:
            ready = False
        elif state.phase is TimingPhase.SWING:
            ready = state.stop_ready or state.samples_left > self.params.freeze_samples
        else:
            ready = state.stop_ready
        ready = ready and state.may_close
        return state if ready == state.stop_ready else replace(state, stop_ready=ready)

    def following(self, state: TimingState, walking_requested: bool) -> TimingState:
        """The next interval, the event being the request at the boundary."""
        if state.samples_left > 1 and state.phase is not TimingPhase.STANDING:
            # replace(state, samples_left=...) spelt out: this runs N times per MPC sample.
            return TimingState(
                state.phase,
                state.samples_left - 1,
                state.support_side,
                state.step_index,
                state.stop_ready,
                state.closing_step_min,
            )
        target = _ELAPSED.get((state.phase, self.event(walking_requested, state)))
        if target is None:
            # Only an immediate transition leaves this state: see on_request.
            return replace(state, samples_left=1)
        side, index = state.support_side, state.step_index
        if state.is_swing:
            # Touchdown of the swing foot: it becomes the new support.
            side, index = side.other, index + 1
        ready = state.stop_ready and target is TimingPhase.TRANSFER
        return TimingState(
            target, self._durations[target], side, index, ready, state.closing_step_min
        )

    def preview(
        self,
        state: TimingState,
        walking_requested: bool,
        count: int,
        first_support: FootSide = FootSide.RIGHT,
    ) -> list[TimingState]:
        """``count`` intervals from ``state`` (included), the request held constant."""
        out = [state]
        for _ in range(count - 1):
            state = self.following(state, walking_requested)
            state = self.on_request(state, walking_requested, first_support)
            out.append(state)
        return out
