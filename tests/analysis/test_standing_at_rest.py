"""The final-rest judgement of the audit (issue 11: stop stepping within two steps at rest)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from cocarry.analysis.standing_at_rest import final_rest

PERIOD = 0.005
STEP = 0.8


def _frame(duration_s: float, rest_from_s: float, steps: list[tuple[float, float]]) -> pd.DataFrame:
    """X moving at 0.2 m/s until ``rest_from_s``, then still; single support over ``steps``."""
    t = np.arange(0.0, duration_s, PERIOD)
    speed = np.where(t < rest_from_s, 0.2, 0.0)
    support = np.full(len(t), "double", dtype=object)
    for a, b in steps:
        support[(t >= a) & (t < b)] = "left"
    return pd.DataFrame(
        {"t": t, "dX_x": speed, "dX_y": 0.0, "dX_yaw": 0.0, "support_phase": support}
    )


def _walking(until_s: float) -> list[tuple[float, float]]:
    return [(a, a + 0.7) for a in np.arange(0.1, until_s, STEP)]


def test_a_robot_that_stops_within_two_steps_stands_at_rest() -> None:
    out = final_rest(_frame(10.0, 6.0, _walking(7.0)), STEP)
    assert 6.0 <= out["rest_onset_s"] <= 6.0 + 0.1  # within the averaging window
    assert out["steps_after_rest"] == 2  # the step under way at 6 s (5.7-6.4 s) and 6.5 s
    assert out["rest_judged"] and out["stands_at_rest"]


def test_a_robot_still_stepping_at_rest_does_not_stand() -> None:
    out = final_rest(_frame(10.0, 6.0, _walking(10.0)), STEP)
    assert out["steps_after_rest"] >= 3
    assert out["rest_judged"] and out["stands_at_rest"] is False


def test_a_third_step_in_the_rest_is_not_standing() -> None:
    # three steps after the rest began, then standing to the end: more than two
    out = final_rest(_frame(11.0, 6.0, [(6.2, 6.9), (7.0, 7.7), (7.8, 8.5)]), STEP)
    assert out["steps_after_rest"] == 3
    assert out["rest_judged"] and out["stands_at_rest"] is False


def test_two_steps_then_too_little_standing_is_not_judged() -> None:
    # the rule's two steps and a step standing do not fit in 1.9 s: no verdict either way
    out = final_rest(_frame(7.9, 6.0, [(6.0, 6.7), (6.8, 7.5)]), STEP)
    assert out["rest_judged"] is False and out["stands_at_rest"] is None


def test_one_noisy_tick_does_not_end_the_rest() -> None:
    frame = _frame(10.0, 6.0, [])
    frame.loc[frame.index[-300], "dX_x"] = 0.05  # 1.5 s before the end
    out = final_rest(frame, STEP)
    assert out["rest_onset_s"] <= 6.1 and out["stands_at_rest"]


def test_a_log_without_legs_has_no_steps() -> None:
    frame = _frame(10.0, 6.0, [])
    frame["support_phase"] = "none"
    out = final_rest(frame, STEP)
    assert out["steps_after_rest"] == 0 and out["stands_at_rest"]


def test_a_rest_too_short_to_show_two_steps_is_not_judged() -> None:
    out = final_rest(_frame(10.0, 9.0, _walking(9.0)), STEP)
    assert not out["rest_judged"] and out["stands_at_rest"] is None


def test_no_rest_at_the_end() -> None:
    out = final_rest(_frame(5.0, 10.0, []), STEP)
    assert out["rest_onset_s"] is None and out["stands_at_rest"] is None
