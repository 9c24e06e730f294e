"""The package's exception hierarchy: every error cocarry raises derives from CocarryError."""

from __future__ import annotations


class CocarryError(Exception):
    """Base class of every error raised by cocarry."""


class InvalidParameter(CocarryError, ValueError):
    """A parameter is out of its allowed range or of the wrong type.

    Attributes:
        key: Dotted name of the offending parameter, e.g. ``control.gains.stiffness_xy``.
        value: The offending value.
        allowed: Human-readable description of what is allowed.
        source: File the value came from, if any.
    """

    def __init__(self, key: str, value: object, allowed: str, source: str | None = None) -> None:
        self.key = key
        self.value = value
        self.allowed = allowed
        self.source = source
        where = f"{source}: " if source else ""
        super().__init__(f"{where}{key} = {value!r} is invalid: allowed {allowed}")


class ScenarioError(CocarryError):
    """A scenario file cannot be read, parsed or is inconsistent."""


class ForbiddenTransition(CocarryError):
    """A planner asked the primitive FSM for a transition its graph does not allow."""


class SensorFault(CocarryError):
    """A sensor delivered an unusable value (NaN, inf) and no safe fallback applies."""


class SolverFailure(CocarryError):
    """A numerical solver did not return a usable solution."""


class LogFormatError(CocarryError):
    """A log file does not follow the documented log schema."""


class OutputError(CocarryError):
    """A run's outputs cannot be written: folder missing, not writable, taken, or disk full."""
