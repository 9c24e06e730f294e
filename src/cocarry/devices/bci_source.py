"""A BCI-like source after the paper's Section VI: commands that set the template V directly.

The paper's preliminary experiment replaces the joystick with an EEG brain-computer interface,
"a poor joystick": it chooses the direction directly (forward/backward, rotate left/right)
with a fixed amplitude, i.e. the velocity template V, bypassing the primitive FSM, and it
lags and produces false positives. The paper gives no figures for either; this model's
defaults are the project's choice (documented in docs/devices.md).
"""

from __future__ import annotations

import logging
import math
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from cocarry.devices.bci_command import BciCommand
from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import Button, JoystickState
from cocarry.parameters import Parameters, param

logger = logging.getLogger(__name__)

#: The d-pad button each command corresponds to, for the JoystickState view.
_BUTTON_OF = {
    BciCommand.STOP: None,
    BciCommand.FORWARD: Button.UP,
    BciCommand.BACKWARD: Button.DOWN,
    BciCommand.ROTATE_LEFT: Button.LEFT,
    BciCommand.ROTATE_RIGHT: Button.RIGHT,
}


@dataclass(frozen=True)
class BciParameters(Parameters):
    """Parameters of :class:`BciSource`."""

    walk_speed: float = param(0.3, "m/s", "frontal template of forward/backward", gt=0.0, le=1.0)
    turn_rate: float = param(0.3, "rad/s", "angular template of the rotations", gt=0.0, le=1.5)
    lag_s: float = param(1.0, "s", "delay between an intent and its decoding", ge=0.0, le=10.0)
    lag_jitter_s: float = param(
        0.5, "s", "extra delay drawn uniformly in [0, lag_jitter_s] per intent", ge=0.0, le=10.0
    )
    false_positive_rate_hz: float = param(
        0.05, "1/s", "rate of spurious commands (a Poisson process)", ge=0.0, le=10.0
    )
    false_positive_hold_s: float = param(
        1.0,
        "s",
        "how long a spurious command lasts before the intent is decoded again",
        gt=0.0,
        le=10.0,
    )


class BciSource(InputDevice):
    """Decoded commands from a person's intents, late and sometimes wrong.

    The person's intent is set with :meth:`set_intent` (from the web page or a keyboard) or
    given as a timeline. Each change of intent is decoded ``lag_s + U(0, lag_jitter_s)`` later
    (decodings keep their order). Independently, spurious commands arrive as a Poisson process
    of rate ``false_positive_rate_hz``: each outputs a command drawn uniformly among the four
    other than the current decoded one, for ``false_positive_hold_s``, after which the decoded
    intent applies again.

    Two outputs per tick: :meth:`template` ``(v_frontal [m/s], v_lateral [m/s], omega
    [rad/s])``, the template V to set directly (a BCI leader planner bypassing the FSM), and
    :meth:`read`, the same command as a d-pad :class:`JoystickState` (FORWARD -> UP, ...), so
    the joystick leader planner can consume it too. Call :meth:`update` (or either output)
    with non-decreasing times.

    Args:
        parameters: Amplitudes, lag and false-positive rate.
        rng: Seeded generator; the same seed and intents give the same output.
        timeline: Optional ``(t [s], command)`` intents, applied when their time comes.
    """

    def __init__(
        self,
        parameters: BciParameters | None,
        rng: np.random.Generator,
        timeline: tuple[tuple[float, BciCommand], ...] = (),
    ) -> None:
        self.parameters = parameters if parameters is not None else BciParameters()
        self._rng = rng
        self._timeline = tuple(sorted(timeline, key=lambda item: item[0]))
        self.reset()

    def reset(self) -> None:
        self._pending: deque[tuple[float, BciCommand]] = deque()
        self._timeline_index = 0
        self._intent = BciCommand.STOP
        self._decoded = BciCommand.STOP
        self._spurious: BciCommand | None = None
        self._spurious_until = -math.inf
        self._last_t = -math.inf
        self._next_false_positive = self._draw_false_positive(0.0)
        self.false_positives = 0  # count so far, for telemetry and tests

    @property
    def intent(self) -> BciCommand:
        """What the person means right now."""
        return self._intent

    def set_intent(self, command: BciCommand, t: float) -> None:
        """The person starts meaning ``command`` at time ``t`` [s]."""
        if command == self._intent:
            return
        self._intent = command
        lag = self.parameters.lag_s + self.parameters.lag_jitter_s * float(self._rng.random())
        decode_at = t + lag
        if self._pending:
            decode_at = max(decode_at, self._pending[-1][0])
        self._pending.append((decode_at, command))

    def update(self, t: float) -> BciCommand:
        """Advance to time ``t`` [s] and return the command output at ``t``."""
        if t < self._last_t:
            t = self._last_t  # time never runs back; a late caller sees the latest output
        self._last_t = t
        while (
            self._timeline_index < len(self._timeline)
            and self._timeline[self._timeline_index][0] <= t
        ):
            when, command = self._timeline[self._timeline_index]
            self.set_intent(command, when)
            self._timeline_index += 1
        while self._pending and self._pending[0][0] <= t:
            self._decoded = self._pending.popleft()[1]
        while self._next_false_positive <= t:
            others = [c for c in BciCommand if c != self._decoded]
            self._spurious = others[int(self._rng.integers(len(others)))]
            self._spurious_until = self._next_false_positive + self.parameters.false_positive_hold_s
            self.false_positives += 1
            logger.debug(
                "BCI false positive at %.2f s: %s", self._next_false_positive, self._spurious
            )
            self._next_false_positive = self._draw_false_positive(self._next_false_positive)
        if self._spurious is not None and t >= self._spurious_until:
            self._spurious = None
        return self._spurious if self._spurious is not None else self._decoded

    def template(self, t: float) -> tuple[float, float, float]:
        """The velocity template V at ``t`` [s]: (frontal [m/s], lateral [m/s], yaw [rad/s])."""
        command = self.update(t)
        speed, rate = self.parameters.walk_speed, self.parameters.turn_rate
        return {
            BciCommand.STOP: (0.0, 0.0, 0.0),
            BciCommand.FORWARD: (speed, 0.0, 0.0),
            BciCommand.BACKWARD: (-speed, 0.0, 0.0),
            BciCommand.ROTATE_LEFT: (0.0, 0.0, rate),
            BciCommand.ROTATE_RIGHT: (0.0, 0.0, -rate),
        }[command]

    def read(self, t: float, observation: Mapping[str, Any] | None = None) -> JoystickState:
        """The command at ``t`` [s] as a d-pad state; ``observation`` is ignored."""
        button = _BUTTON_OF[self.update(t)]
        return JoystickState(pressed=frozenset() if button is None else frozenset({button}))

    def _draw_false_positive(self, after: float) -> float:
        rate = self.parameters.false_positive_rate_hz
        if rate <= 0.0:
            return math.inf
        return after + float(self._rng.exponential(1.0 / rate))
