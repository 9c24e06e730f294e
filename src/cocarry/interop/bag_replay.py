"""A recorded wrench stream through the controller, offline: ``cocarry replay BAG``.

For a researcher with data from their own robot: the force-torque topic of a bag (any
``geometry_msgs/WrenchStamped`` topic, world frame, the force the robot's hands apply on the
object) is fed to the same :class:`~cocarry.scheme.carry_controller.CarryController` every
host runs, tick by tick at the scenario's control rate, and what it would have commanded (X,
Xd, X0, the primitive, the role...) is written as a log.

The controller is deterministic given its inputs, which are: the scenario's parameters (gains,
rate, start-up window, planners, initial pose), the follower, the wrench at each tick (the
start-up mass estimate (7) is computed from it) and the leader's joystick (role switches and
the leader's commands). A cocarry bag carries all of them (``/cocarry/run``,
``/cocarry/joystick``), so replaying an exported run reproduces its X to numerical precision;
another robot's bag needs ``--scenario`` and is replayed with the joystick released unless a
``sensor_msgs/Joy`` topic in cocarry's layout is named.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from cocarry.analysis.atomic_write import replace_atomically, write_text_atomically
from cocarry.analysis.controller_row import CONTROLLER_COLUMNS, controller_values
from cocarry.analysis.log_parts import rows_to_frame
from cocarry.analysis.run_folder import RunFolder
from cocarry.analysis.run_log import save_log
from cocarry.devices.joystick_state import DISCONNECTED, RELEASED, Button, JoystickState
from cocarry.devices.joystick_text import joystick_text
from cocarry.errors import CocarryError
from cocarry.interop.bag_topics import DEFAULT_WRENCH_TOPIC, JOY_BUTTONS, JOYSTICK_TOPIC, WRENCH
from cocarry.interop.rosbag_reader import RosbagReader
from cocarry.scenario.builders import build_controller, build_intention
from cocarry.scenario.scenario import Scenario
from cocarry.scheme.carry_controller import ControllerOutput


@dataclass
class ReplayResult:
    """What the controller commanded for each tick of the bag, and how it compares."""

    frame: pd.DataFrame  # log schema: the controller's columns; NaN for the scene's
    scenario: Scenario
    follower: str
    ticks: int
    wrench_topic: str
    joystick_topic: str | None
    # max |X - X recorded| over the ticks [m] (None: the bag has no /cocarry/X)
    x_error_m: float | None


def _joystick_states(reader: RosbagReader, topic: str) -> tuple[np.ndarray, list[JoystickState]]:
    stamps, buttons = reader.joy_buttons(topic)
    order = [Button(name) for name in JOY_BUTTONS]
    states = []
    for row in buttons.tolist():
        if len(row) > len(order) and row[len(order)]:
            states.append(DISCONNECTED)
        else:
            states.append(
                JoystickState(frozenset(b for b, on in zip(order, row, strict=False) if on))
            )
    return stamps, states


def replay_bag(
    path: Path,
    wrench_topic: str = DEFAULT_WRENCH_TOPIC,
    scenario: Scenario | None = None,
    follower: str | None = None,
    joystick_topic: str | None = None,
) -> ReplayResult:
    """Feed the wrench topic of the bag at ``path`` through the controller.

    Each control tick k (time k * period from the first wrench message) uses the latest
    wrench message at or before it (a zero-order hold, so an F/T sensor at 1 kHz or at 200 Hz
    both work).

    Args:
        path: The bag's folder.
        wrench_topic: The geometry_msgs/WrenchStamped topic to feed.
        scenario: The controller's parameters (default: the ones the cocarry bag carries).
        follower: The follower (default: the bag's, else the scenario's).
        joystick_topic: A sensor_msgs/Joy topic for the leader (default: the cocarry bag's
            ``/cocarry/joystick`` if it has one, else the joystick stays released).

    Raises:
        CocarryError: The bag cannot be read, lacks the topics, or carries no scenario and
            none is given.
    """
    reader = RosbagReader(path)
    metadata = reader.run_metadata() or {}
    if scenario is None:
        params = metadata.get("scenario_parameters")
        if params is None:
            raise CocarryError(
                f"{path}: not a cocarry bag (no /cocarry/run): give the controller's parameters "
                "with --scenario NAME_OR_TOML"
            )
        scenario = Scenario.from_dict(params, source=f"{path} (/cocarry/run)")
    kind = follower or metadata.get("follower") or scenario.planner.follower
    msgtype = reader.topics.get(wrench_topic)
    if msgtype is not None and msgtype != WRENCH:
        raise CocarryError(f"{path}: --topic {wrench_topic} is a {msgtype}, not a {WRENCH}")
    stamps, forces = reader.vectors(wrench_topic)
    if len(stamps) == 0:
        raise CocarryError(f"{path}: {wrench_topic} has no message")
    if joystick_topic is None and JOYSTICK_TOPIC in reader.topics:
        joystick_topic = JOYSTICK_TOPIC
    joy_stamps, joy_states = (
        _joystick_states(reader, joystick_topic) if joystick_topic else (np.zeros(0, np.int64), [])
    )
    period = scenario.control.period_s
    start = int(stamps[0])
    ticks = int(np.floor((int(stamps[-1]) - start) * 1e-9 / period + 1e-6)) + 1
    intention = build_intention(scenario) if scenario.has_partner else None
    controller = build_controller(scenario, intention, kind)
    rows: list[Mapping[str, float | str]] = []
    for k in range(ticks):
        time_s = k * period
        now = start + round(time_s * 1e9)
        i = int(np.searchsorted(stamps, now, side="right")) - 1
        j = int(np.searchsorted(joy_stamps, now, side="right")) - 1
        joystick = joy_states[j] if j >= 0 else RELEASED
        out = controller.step(time_s, forces[i], joystick)
        rows.append(_row(time_s, out, controller.mass_estimate_kg, joystick))
    frame = rows_to_frame(rows)
    return ReplayResult(
        frame, scenario, kind, ticks, wrench_topic, joystick_topic, _x_error(reader, frame, start)
    )


def _row(
    time_s: float, out: ControllerOutput, mass: float, joystick: JoystickState
) -> dict[str, float | str]:
    row: dict[str, float | str] = {"t": time_s, "mass_estimate": mass}
    row.update(zip(CONTROLLER_COLUMNS, controller_values(out), strict=True))
    for name, value in zip(
        ("V_frontal", "V_lateral", "V_angular"), out.template.tolist(), strict=True
    ):
        row[name] = value
    row["running"] = float(out.running)
    row["sensor_fault"] = float(out.sensor_fault)
    row["primitive"] = str(out.primitive) if out.primitive else "none"
    row["planner"] = out.planner
    row["role"] = str(out.role)
    row["joystick"] = joystick_text(joystick)
    return row


def _x_error(reader: RosbagReader, frame: pd.DataFrame, start: int) -> float | None:
    if "/cocarry/X" not in reader.topics:
        return None
    stamps, recorded = reader.vectors("/cocarry/X")
    replayed = frame[["X_x", "X_y", "X_z"]].to_numpy()
    times = start + np.round(frame["t"].to_numpy() * 1e9).astype(np.int64)
    common, a, b = np.intersect1d(times, stamps, return_indices=True)
    if len(common) == 0:
        return None
    return float(np.abs(replayed[a] - recorded[b, :3]).max())


def write_replay(result: ReplayResult, bag: Path, folder: RunFolder) -> None:
    """``log.parquet`` (what the controller commanded) and ``summary.json`` into ``folder``
    (each written atomically; the caller commits the folder)."""
    metadata = {
        "scenario": result.scenario.name,
        "seed": 0,
        "follower": result.follower,
        "backend": "replay",
        "period_s": result.scenario.control.period_s,
        "scenario_parameters": result.scenario.to_dict(),
        "complete": True,
        "replayed_bag": str(bag),
        "wrench_topic": result.wrench_topic,
        "joystick_topic": result.joystick_topic,
    }
    replace_atomically(folder.path("log.parquet"), lambda t: save_log(result.frame, t, metadata))
    summary = {k: v for k, v in metadata.items() if k != "scenario_parameters"}
    summary |= {"ticks": result.ticks, "x_error_m": result.x_error_m}
    write_text_atomically(folder.path("summary.json"), json.dumps(summary, indent=2) + "\n")
