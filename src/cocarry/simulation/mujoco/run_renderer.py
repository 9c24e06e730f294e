"""Offscreen rendering of a MuJoCo run: ``run.mp4`` and ``poster.png``.

Needs an OpenGL backend without a display: set ``MUJOCO_GL=egl`` (Debian: ``libegl1``,
``libgl1``) or ``MUJOCO_GL=osmesa`` (``libosmesa6``) before MuJoCo is imported.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from cocarry.simulation.mujoco.mujoco_simulator import MujocoSimulator

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RenderedRun:
    """What :func:`render_run` wrote."""

    video_path: Path | None
    poster_path: Path
    frames: int


def overview_camera(simulator: MujocoSimulator) -> mujoco.MjvCamera:
    """A free camera above and behind the scene, framing the walls and both partners."""
    scenario = simulator.scenario
    points = [np.asarray(w.start) for w in scenario.walls] + [
        np.asarray(w.end) for w in scenario.walls
    ]
    x0 = simulator.hands_pose()[:2]
    points += [x0, x0 + np.array([scenario.table.length_m + 0.6, 0.0])]
    xy = np.array(points)
    low, high = xy.min(axis=0), xy.max(axis=0)
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = [*(0.5 * (low + high)), 0.5]
    camera.distance = max(3.0, float(np.linalg.norm(high - low)))
    camera.azimuth = 90.0
    camera.elevation = -50.0
    return camera


def render_run(
    simulator: MujocoSimulator,
    out_dir: str | Path,
    fps: float = 25.0,
    width: int = 960,
    height: int = 540,
    max_frames: int | None = None,
    poster_fraction: float = 0.5,
    video: bool = True,
    progress: Callable[[float], Any] | None = None,
) -> RenderedRun:
    """Run ``simulator`` to its end, rendering it offscreen.

    Args:
        simulator: A fresh simulator (it is run here).
        out_dir: Folder receiving ``run.mp4`` and ``poster.png``.
        fps: Video frame rate [1/s] (one frame every ``1/fps`` simulated seconds).
        width: Frame width [px] (at most the model's ``offwidth``).
        height: Frame height [px].
        max_frames: Stop the run after this many frames (short renders in tests).
        poster_fraction: The poster is the frame at this fraction of the run.
        video: Write the MP4 (``imageio`` with ``imageio-ffmpeg``); else only the poster.
        progress: Called with the fraction of the run done now and then.
    """
    import imageio.v2 as imageio

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    host = simulator.host
    renderer = mujoco.Renderer(host.model, height, width)
    camera = overview_camera(simulator)
    options = mujoco.MjvOption()
    ticks_per_frame = max(1, round(1.0 / (fps * simulator.period_s)))
    frames: list[np.ndarray] = []
    video_path = out / "run.mp4"
    writer = imageio.get_writer(video_path, fps=fps, macro_block_size=8) if video else None
    try:
        while not simulator.done:
            if simulator.step_index % ticks_per_frame == 0:
                renderer.update_scene(host.data, camera, options)
                frame = renderer.render()
                frames.append(frame)
                if writer is not None:
                    writer.append_data(frame)
                if max_frames is not None and len(frames) >= max_frames:
                    break
            simulator.step()
            if progress is not None and simulator.step_index % 200 == 0:
                progress(min(simulator.time_s / simulator.scenario.duration_s, 1.0))
    finally:
        if writer is not None:
            writer.close()
        renderer.close()
    poster_path = out / "poster.png"
    index = min(len(frames) - 1, int(poster_fraction * len(frames)))
    imageio.imwrite(poster_path, frames[index])
    log.info("rendered %d frames to %s", len(frames), out)
    return RenderedRun(video_path if video else None, poster_path, len(frames))
