"""The planner's cues held over the robot's own footfalls."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.sensing.touchdown_cue_hold import TouchdownCueHold


def test_without_touchdown_the_cues_pass_unchanged() -> None:
    hold = TouchdownCueHold(0.25, 0.005)
    for i in range(10):
        wrench, velocity = np.array([i, 1.0, 50.0, 0.5]), np.array([0.1 * i, 0, 0, 0.0])
        out_w, out_v = hold.step(wrench, velocity)
        np.testing.assert_array_equal(out_w, wrench)
        np.testing.assert_array_equal(out_v, velocity)
    assert hold.held_ticks == 0


def test_after_a_touchdown_the_reading_from_before_is_held_for_hold_s() -> None:
    period = 0.005
    hold = TouchdownCueHold(0.25, period)
    before_w, before_v = np.array([-10.0, 0.0, 50.0, 0.0]), np.array([0.3, 0.0, 0.0, 0.0])
    hold.step(before_w, before_v)
    hold.touchdown()
    # the heel strike: a jerk of tens of newtons and a dip of dX
    outputs = [
        hold.step(np.array([-68.0 + 5 * k, 0.0, 50.0, 0.0]), np.array([0.1, 0.0, 0.0, 0.0]))
        for k in range(60)
    ]
    ticks = round(0.25 / period)
    for w, v in outputs[:ticks]:
        np.testing.assert_array_equal(w, before_w)
        np.testing.assert_array_equal(v, before_v)
    # then the live reading again
    assert outputs[ticks][0][0] == pytest.approx(-68.0 + 5 * ticks)
    assert hold.held_ticks == ticks


def test_the_inner_filter_runs_every_tick_and_its_output_is_held() -> None:
    calls = []

    class Doubler:
        def step(self, wrench, velocity):  # type: ignore[no-untyped-def]
            calls.append(1)
            return 2 * wrench, 2 * velocity

    hold = TouchdownCueHold(0.01, 0.005, Doubler())
    w, _ = hold.step(np.ones(4), np.ones(4))
    np.testing.assert_array_equal(w, 2 * np.ones(4))
    hold.touchdown()
    w, _ = hold.step(5 * np.ones(4), np.ones(4))
    np.testing.assert_array_equal(w, 2 * np.ones(4))
    assert len(calls) == 2


def test_invalid_hold_raises() -> None:
    with pytest.raises(InvalidParameter, match="hold_s"):
        TouchdownCueHold(0.0, 0.005)
