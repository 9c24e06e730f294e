"""The footsteps of a run: where each foot stood flat on the ground, read from its log."""

from __future__ import annotations

import numpy as np
import pandas as pd


def landed_footsteps(frame: pd.DataFrame, side: str) -> list[tuple[int, float, float, float]]:
    """The distinct poses where the ``side`` ('left', 'right') foot stood flat on the ground.

    Returns:
        (row index where it landed, x [m], y [m], yaw [rad]) per footstep, in time order;
        empty for a robot without legs.
    """
    x = frame[f"{side}_foot_x"].to_numpy()
    y = frame[f"{side}_foot_y"].to_numpy()
    z = frame[f"{side}_foot_z"].to_numpy()
    yaw = frame[f"{side}_foot_yaw"].to_numpy()
    steps: list[tuple[int, float, float, float]] = []
    for i in np.flatnonzero(np.isfinite(x) & (np.abs(z) < 1e-6)):
        pose = (int(i), float(x[i]), float(y[i]), float(yaw[i]))
        if (
            not steps
            or np.hypot(pose[1] - steps[-1][1], pose[2] - steps[-1][2]) > 0.01
            or abs(pose[3] - steps[-1][3]) > 0.02
        ):
            steps.append(pose)
    return steps
