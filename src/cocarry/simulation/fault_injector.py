"""Plays a scenario's ``[[faults]]`` into a host: the sensor, the legs, the partner, the device.

Every host (the dyad simulator, the MuJoCo humanoid) calls the same few hooks at the same
places of its tick, so a fault means the same on both backends:

- :meth:`raw_wrench`: the wrench entering the force sensor (before its filter): NaN, spike,
  bias, drift;
- :meth:`reading`: what the sensor delivers to the controller: dropout (zeros), stuck;
- :meth:`walking_fails`: every walking solve fails now;
- :meth:`partner_state`: the partner freezes (holds the table where it is) or lets go;
- :meth:`joystick`: the leader's device is lost.

Each fault is logged when it starts and when it ends.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from cocarry.devices.joystick_state import DISCONNECTED, JoystickState
from cocarry.scenario.fault import FAULT_AXES, Fault

Vector = NDArray[np.float64]
log = logging.getLogger(__name__)


class FaultInjector:
    """The faults of one run.

    Args:
        faults: The scenario's fault list.
    """

    def __init__(self, faults: Sequence[Fault]) -> None:
        self.faults = tuple(faults)
        self._on = [False] * len(self.faults)
        self._stuck: list[float] | None = None
        self._kinds = {f.kind for f in self.faults}

    def __bool__(self) -> bool:
        return bool(self.faults)

    def has(self, kind: str) -> bool:
        return kind in self._kinds

    def update(self, time_s: float) -> None:
        """Log the faults that start or end at this tick (call once per tick)."""
        for i, fault in enumerate(self.faults):
            on = fault.active(time_s)
            if on != self._on[i]:
                self._on[i] = on
                if on:
                    value = "" if fault.value is None else f" {fault.value:g} on {fault.axis}"
                    log.warning(
                        "t=%.3f s: injected fault %s%s for %.3f s",
                        time_s,
                        fault.kind,
                        value,
                        fault.duration_s,
                    )
                elif fault.kind == "force_drift":
                    log.warning(
                        "t=%.3f s: injected fault force_drift stops growing; the offset stays "
                        "at %g N on %s",
                        time_s,
                        fault.value,
                        fault.axis,
                    )
                else:
                    log.warning("t=%.3f s: injected fault %s ends", time_s, fault.kind)

    def _active(self, kind: str, time_s: float) -> list[Fault]:
        return [f for f in self.faults if f.kind == kind and f.active(time_s)]

    def raw_wrench(self, time_s: float, wrench: Sequence[float] | Vector) -> list[float]:
        """The wrench (fx, fy, fz, tau_z) that enters the sensor, with NaN, spikes, bias, drift."""
        out = [float(v) for v in wrench]
        for fault in self.faults:
            if fault.kind == "force_drift":
                # A drifted offset stays once the drift is over (Fault.drift_n).
                out[FAULT_AXES.index(fault.axis)] += fault.drift_n(time_s)
                continue
            if not fault.active(time_s):
                continue
            if fault.kind == "force_nan":
                out = [math.nan] * 4
            elif fault.kind in ("force_spike", "force_bias") and fault.value is not None:
                out[FAULT_AXES.index(fault.axis)] += fault.value
        return out

    def reading(self, time_s: float, value: Vector) -> Vector:
        """What the sensor delivers: zeros during a dropout, frozen while stuck."""
        if self._active("force_dropout", time_s):
            return np.zeros(4)
        if self._active("force_stuck", time_s):
            if self._stuck is None:
                self._stuck = [float(v) for v in value]
            return np.array(self._stuck)
        self._stuck = None
        return value

    def walking_fails(self, time_s: float) -> bool:
        return bool(self._active("walking_solver_failure", time_s))

    def partner_state(self, time_s: float) -> str | None:
        """'release' while the partner has let go, 'freeze' while frozen, else None."""
        if self._active("partner_release", time_s):
            return "release"
        if self._active("partner_freeze", time_s):
            return "freeze"
        return None

    def joystick(self, time_s: float, state: JoystickState) -> JoystickState:
        return DISCONNECTED if self._active("input_loss", time_s) else state
