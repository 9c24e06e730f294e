"""Regenerate the README's images from fresh runs: ``make figures``.

- ``docs/images/two_doors_trajectory.png``: the two-door scenario on the dyad simulator, seed
  of the scenario, the trajectory figure of ``cocarry run`` (a few seconds);
- ``docs/images/mujoco_poster.png``: with ``--mujoco`` (``make figures MUJOCO=1``), the same
  scenario on the MuJoCo humanoid, rendered offscreen (needs ``MUJOCO_GL=egl`` and a few
  minutes).

The runs go to a temporary folder; only the images are copied, each under a temporary name and
renamed, so an interrupted regeneration leaves the previous images whole.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from cocarry.analysis.atomic_write import copy_atomically
from cocarry.runner import run_scenario

IMAGES = Path(__file__).resolve().parents[1] / "docs" / "images"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mujoco", action="store_true", help="also the MuJoCo poster (slow)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as scratch:
        run = run_scenario("two_doors", out=Path(scratch) / "two_doors")
        assert run.folder is not None
        target = copy_atomically(
            run.folder / "figures" / "trajectory.png", IMAGES / "two_doors_trajectory.png"
        )
        print(f"{target} (two_doors, dyad, seed {run.summary['seed']})")
        if args.mujoco:
            if os.environ.get("MUJOCO_GL") not in ("egl", "osmesa"):
                print("--mujoco needs MUJOCO_GL=egl (or osmesa) for offscreen rendering")
                return 2
            from cocarry.scenario.loader import load_scenario
            from cocarry.simulation.mujoco import MujocoSimulator
            from cocarry.simulation.mujoco.run_renderer import render_run

            # The frame at 45 % of the run, 800 x 450, as docs/mujoco.md states; 2 frames per
            # simulated second are enough to pick it (software rendering is slow), no video.
            rendered = render_run(
                MujocoSimulator(load_scenario("two_doors")),
                scratch,
                fps=2.0,
                width=800,
                height=450,
                poster_fraction=0.45,
                video=False,
            )
            target = copy_atomically(rendered.poster_path, IMAGES / "mujoco_poster.png")
            print(f"{target} (two_doors, MuJoCo humanoid)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
