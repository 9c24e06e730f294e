"""The evidence gate: hysteresis, evidence over time, and the reversal rule (A11)."""

import pytest

from cocarry.planning.component_gate import ComponentGate

DT = 0.005


def _start_time(gate: ComponentGate, profile, duration_s: float = 4.0) -> list[float]:
    """Times [s] at which the frontal component turns on, for ``profile(t)`` [m/s]."""
    starts, was = [], False
    for k in range(round(duration_s / DT)):
        on = gate.step((profile(k * DT), 0.0, 0.0))[0]
        if on and not was:
            starts.append(k * DT)
        was = on
    return starts


def _forward_then_back(pause_s: float):
    """+0.2 m/s for 1 s, rest for ``pause_s``, then -0.2 m/s."""

    def profile(t: float) -> float:
        if t < 1.0:
            return 0.2
        if t < 1.0 + pause_s:
            return 0.0
        return -0.2

    return profile


def _gate(factor: float = 1.0, window_s: float = 0.0) -> ComponentGate:
    return ComponentGate((0.06, 0.06, 0.05), (0.035, 0.035, 0.03), 0.12, 0.05, DT, factor, window_s)


def test_evidence_of_a_step_and_no_start_below_the_threshold():
    # 0.2 m/s is (0.2 / 0.06 - 1) = 2.33 threshold-units past it: 0.12 s / 2.33 = 0.051 s.
    assert _start_time(_gate(), lambda t: 0.2)[0] == pytest.approx(0.12 / (0.2 / 0.06 - 1), abs=DT)
    assert _start_time(_gate(), lambda t: 0.059) == []


def test_a_swing_back_through_rest_needs_more_evidence_only_within_the_window():
    plain, reversal = _gate(), _gate(5.0, 1.5)
    fresh = 0.12 / (0.2 / 0.06 - 1)
    # Back after 0.3 s at rest (0.05 s of it ends the motion): five times the evidence.
    first, back = _start_time(reversal, _forward_then_back(0.3))
    assert first == pytest.approx(fresh, abs=DT)
    assert back - 1.3 == pytest.approx(5.0 * fresh, abs=2 * DT)
    # Without the rule, the same reversal starts as a fresh motion.
    _, back_plain = _start_time(plain, _forward_then_back(0.3))
    assert back_plain - 1.3 == pytest.approx(fresh, abs=2 * DT)
    # After the window (2 s at rest), a reversal is a fresh motion again.
    _, late = _start_time(_gate(5.0, 1.5), _forward_then_back(2.0))
    assert late - 3.0 == pytest.approx(fresh, abs=2 * DT)


def test_the_same_direction_again_is_not_slowed():
    def again(t: float) -> float:
        return 0.2 if t < 1.0 or t >= 1.3 else 0.0

    _, second = _start_time(_gate(5.0, 1.5), again)
    assert second - 1.3 == pytest.approx(0.12 / (0.2 / 0.06 - 1), abs=2 * DT)
