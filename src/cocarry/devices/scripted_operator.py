"""A closed-loop scripted joystick operator: holds buttons until a condition on the scene holds."""

from __future__ import annotations

import logging
import math
import operator
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from cocarry.devices.input_device import InputDevice
from cocarry.devices.joystick_state import RELEASED, Button, JoystickState
from cocarry.devices.scripted_timeline import BUTTON_NAMES
from cocarry.errors import CocarryError, InvalidParameter
from cocarry.parameters import Parameters, param

log = logging.getLogger(__name__)

#: Signals an operator condition may use; hosts provide them in the observation.
OPERATOR_SIGNALS = ("t", "elapsed", "x", "y", "yaw_deg", "speed", "yaw_rate_deg")
_COMPARISONS: dict[str, Callable[[float, float], bool]] = {
    ">=": operator.ge,
    "<=": operator.le,
    ">": operator.gt,
    "<": operator.lt,
}
_CLAUSE = re.compile(r"^\s*([a-z_]+)\s*(>=|<=|>|<)\s*(-?\d+(?:\.\d*)?(?:[eE]-?\d+)?)\s*$")


def parse_condition(text: str) -> list[tuple[str, Callable[[float, float], bool], float]]:
    """Parse ``"signal op number [and signal op number ...]"``.

    Raises:
        InvalidParameter: Unknown signal, operator or number.
    """
    clauses = []
    for part in text.split(" and "):
        match = _CLAUSE.match(part)
        if not match or match.group(1) not in OPERATOR_SIGNALS:
            raise InvalidParameter(
                "until",
                text,
                "'SIGNAL OP NUMBER' joined by ' and ', SIGNAL in "
                + ", ".join(OPERATOR_SIGNALS)
                + ", OP in >=, <=, >, <",
            )
        number = float(match.group(3))
        if not math.isfinite(number):
            raise InvalidParameter("until", text, f"a finite number in {part.strip()!r}")
        clauses.append((match.group(1), _COMPARISONS[match.group(2)], number))
    return clauses


@dataclass(frozen=True)
class OperatorStep(Parameters):
    """Hold ``pressed`` until ``until`` holds (``elapsed`` is the time in this step)."""

    pressed: tuple[str, ...] = param((), "-", "held buttons: " + ", ".join(BUTTON_NAMES))
    until: str = param("elapsed >= 1.0", "-", "condition that ends the step")

    def validate(self) -> None:
        for name in self.pressed:
            if name not in BUTTON_NAMES:
                raise InvalidParameter("pressed", name, "one of " + ", ".join(BUTTON_NAMES))
        parse_condition(self.until)


class ScriptedOperator(InputDevice):
    """Plays :class:`OperatorStep` one after the other, watching the scene (closed loop)."""

    def __init__(self, steps: Sequence[OperatorStep]) -> None:
        self.steps = tuple(steps)
        self._conditions = [parse_condition(s.until) for s in steps]
        self._states = [JoystickState(frozenset(Button(n) for n in s.pressed)) for s in steps]
        self.reset()

    def reset(self) -> None:
        self.index = 0
        self._step_started: float | None = None

    @property
    def finished(self) -> bool:
        return self.index >= len(self.steps)

    def read(self, t: float, observation: Mapping[str, Any]) -> JoystickState:
        while not self.finished:
            if self._step_started is None:
                self._step_started = t
            if self._holds(self._conditions[self.index], t, t - self._step_started, observation):
                log.info(
                    "t=%.3f s: operator step %d done (%s)",
                    t,
                    self.index,
                    self.steps[self.index].until,
                )
                self.index += 1
                self._step_started = None
                continue
            return self._states[self.index]
        return RELEASED

    @staticmethod
    def _holds(
        clauses: Sequence[tuple[str, Callable[[float, float], bool], float]],
        t: float,
        elapsed: float,
        observation: Mapping[str, Any],
    ) -> bool:
        """All clauses of a step's condition hold for this observation."""
        for name, cmp, value in clauses:
            if name == "t":
                signal = t
            elif name == "elapsed":
                signal = elapsed
            else:
                try:
                    signal = float(observation[name])
                except KeyError:
                    raise CocarryError(
                        f"the host's observation has no signal {name!r} for the scripted "
                        f"operator (it gives: {', '.join(sorted(observation))})"
                    ) from None
            if not cmp(signal, value):
                return False
        return True
