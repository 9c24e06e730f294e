"""Standing at rest: how the robot ends the run's final rest of X (issue 11, item 4).

"When the hands rest, the robot stops stepping within two steps and stands in double
support." Judged on the log: the final rest is the last stretch, to the end of the run,
where X is still (its speed, averaged over ``REST_WINDOW_S``, below ``REST_SPEED_M_S`` and
its yaw rate below ``REST_YAW_RATE_RAD_S``). The robot stands at rest when at most two steps
(single-support phases, the one under way when the rest begins included) take place in it
and the robot then stands in double support to the end, for at least one step duration (not
a double-support phase between two steps). A final rest shorter than ``REST_JUDGED_STEPS``
step durations (two steps and a step standing) cannot show it: not judged.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

#: X is at rest below this speed [m/s] and this yaw rate [rad/s], averaged over the window [s]
#: (one noisy tick does not end a rest).
REST_SPEED_M_S = 0.02
REST_YAW_RATE_RAD_S = 0.05
REST_WINDOW_S = 0.1
#: A final rest shorter than this many step durations is not judged.
REST_JUDGED_STEPS = 3.0
#: The log's support phases of a step (``double`` between steps, ``none`` without legs).
_SINGLE = ("left", "right")


def final_rest(frame: pd.DataFrame, step_duration_s: float) -> dict[str, object]:
    """How the robot ends the run's final rest of X (the module's rule).

    Args:
        frame: The run's log (``t``, ``dX_x``, ``dX_y``, ``dX_yaw``, ``support_phase``).
        step_duration_s: The walking generator's step duration [s].

    Returns:
        ``rest_onset_s`` (None if X does not rest at the end), ``rest_length_s`` [s],
        ``steps_after_rest`` (single-support phases in the rest, the one under way at its
        onset included), ``standing_s`` [s] (the final double support's length),
        ``rest_judged`` and ``stands_at_rest`` (None when not judged).
    """
    t = frame["t"].to_numpy()
    period = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    ticks = max(1, round(REST_WINDOW_S / period))
    # the mean of each tick's last ``ticks`` values (fewer at the start)
    speed = pd.Series(np.hypot(frame["dX_x"], frame["dX_y"])).rolling(ticks, min_periods=1).mean()
    yaw_rate = frame["dX_yaw"].abs().rolling(ticks, min_periods=1).mean()
    still = ((speed < REST_SPEED_M_S) & (yaw_rate < REST_YAW_RATE_RAD_S)).to_numpy()
    moving = np.flatnonzero(~still)
    start = 0 if len(moving) == 0 else int(moving[-1]) + 1
    if start >= len(t):
        return {
            "rest_onset_s": None,
            "rest_length_s": 0.0,
            "steps_after_rest": 0,
            "standing_s": 0.0,
            "rest_judged": False,
            "stands_at_rest": None,
        }
    single = np.isin(frame["support_phase"].to_numpy()[start:], _SINGLE)
    starts = int(np.count_nonzero(single[1:] & ~single[:-1])) + int(bool(single[0]))
    length = float(t[-1] - t[start])
    judged = length >= REST_JUDGED_STEPS * step_duration_s - 1e-9
    last_single = np.flatnonzero(single)
    tail_start = t[start] if len(last_single) == 0 else t[start + int(last_single[-1])]
    ends_double = float(t[-1] - tail_start) >= step_duration_s
    return {
        "rest_onset_s": round(float(t[start]), 3),
        "rest_length_s": round(length, 3),
        "steps_after_rest": starts,
        "standing_s": round(float(t[-1] - tail_start), 3),
        "rest_judged": judged,
        "stands_at_rest": (starts <= 2 and ends_double) if judged else None,
    }
