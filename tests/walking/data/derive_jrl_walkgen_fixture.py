"""Derive ``jrl_walkgen_herdt2010.json`` from jrl-walkgen's reference output.

Source: the reference output of jrl-walkgen's test ``TestHerdt2010OnLine``
(github.com/jrl-umi3218/jrl-walkgen, file ``tests/TestHerdt2010OnLineTestFGPI.datref.cmake``
at commit bebebee2, 2011-03-11), 26 space-separated columns at 200 Hz: 1 time; 2-4 CoM x, y,
z; 5 trunk yaw; 6-8 CoM velocity; 9-10 ZMP; 11-16 left foot x, y, z, theta [deg], omega,
omega2; 17-22 right foot, the same; 23-24 ZMP in the world frame; 25-26 waist x, y.

Run (from the repository root, the file gzipped or not):

    PYTHONPATH=tests uv run python tests/walking/data/derive_jrl_walkgen_fixture.py \\
        PATH/TestHerdt2010OnLineTestFGPI.datref.gz

It writes the gait figures (``walking.gait_figures``, the same functions the test applies to
our run) and the list of landings; the test never reads the original file.
"""

from __future__ import annotations

import gzip
import json
import math
import sys
from pathlib import Path

import numpy as np

from walking.gait_figures import Trajectory, landings, straight_figures, turn_figures

#: The run (from the test program): HRP-2 sample feet, ZMP margin, velocity sequence.
RUN = {
    "com_height_m": 0.814,
    "foot_length_m": 0.25,
    "foot_width_m": 0.14,
    "feet_spacing_m": 0.2,
    "zmp_margin_m": 0.04,
    "single_support_s": 0.7,
    "double_support_s": 0.1,
    # (from time [s], vx [m/s], vy [m/s], wz [rad/s]); the file ends at 28.135 s
    "references": [
        [0.0, 0.2, 0.0, 0.0],
        [5.0, 0.2, 0.0, 0.1],
        [10.0, 0.2, 0.0, -0.1],
        [15.0, 0.0, 0.0, 10.0],
        [25.0, 0.0, 0.0, 0.0],
    ],
    "end_s": 28.135,
}
#: Windows of the figures [s]: steady straight walking, the turns, the turn on the spot.
STRAIGHT = (2.0, 5.0)
TURNS = (5.0, 25.0)
ON_THE_SPOT = (15.0, 25.0)


def load(path: Path) -> Trajectory:
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt") as stream:
        data = np.loadtxt(stream)
    data = data[data[:, 3] > 0.75]  # the first lines are before the start-up (CoM z 0.71)
    left = data[:, [10, 11, 12, 13]].copy()
    right = data[:, [16, 17, 18, 19]].copy()
    left[:, 3] = np.radians(left[:, 3])
    right[:, 3] = np.radians(right[:, 3])
    return Trajectory(
        time_s=data[:, 0],
        com=data[:, 1:3],
        zmp=data[:, 22:24],
        left=left,
        right=right,
        foot_length_m=RUN["foot_length_m"],  # type: ignore[arg-type]
        foot_width_m=RUN["foot_width_m"],  # type: ignore[arg-type]
        body_yaw=data[:, 4],
    )


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else argv
    traj = load(Path(args[0]))
    out = {
        "source": "jrl-walkgen, tests/TestHerdt2010OnLineTestFGPI.datref.cmake at commit "
        "bebebee2 (2011-03-11), derived by tests/walking/data/derive_jrl_walkgen_fixture.py",
        "run": RUN,
        "windows_s": {"straight": STRAIGHT, "turns": TURNS, "on_the_spot": ON_THE_SPOT},
        "straight": straight_figures(traj, *STRAIGHT),
        "turns": turn_figures(traj, *TURNS),
        "on_the_spot": turn_figures(traj, *ON_THE_SPOT),
        "landings": [
            [
                round(t, 3),
                side,
                round(float(f[0]), 4),
                round(float(f[1]), 4),
                round(math.degrees(float(f[3])), 2),
            ]
            for t, side, f, _ in landings(traj)
        ],
    }
    target = Path(__file__).with_name("jrl_walkgen_herdt2010.json")
    target.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {target} ({target.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
