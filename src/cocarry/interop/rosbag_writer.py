"""A run's log as a ROS 2 bag (MCAP storage) of standard messages, for ros2 bag, Foxglove,
PlotJuggler: ``cocarry export RUN --format rosbag2``.

The bag is written with ``rosbags`` (a pure-Python rosbag2 library, no ROS installation
needed); the topics are listed in :mod:`cocarry.interop.bag_topics` and docs/ros.md.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

from cocarry.analysis.atomic_write import replace_folder_atomically
from cocarry.analysis.landed_footsteps import landed_footsteps
from cocarry.devices.joystick_text import parse_joystick_text
from cocarry.interop.bag_topics import (
    FOOTSTEPS_TOPIC,
    FRAME_ID,
    JOY,
    JOY_BUTTONS,
    JOYSTICK_TOPIC,
    PATH,
    POSE,
    RUN_TOPIC,
    STRING,
    TEXT_TOPICS,
    TWIST,
    VECTOR_TOPICS,
    WRENCH,
    VectorTopic,
    x_y_z_yaw,
)

# The message definitions of ROS 2 Humble (the same for every type used here in later ones).
TYPESTORE = get_typestore(Stores.ROS2_HUMBLE)
_T = TYPESTORE.types


def stamp_ns(time_s: float) -> int:
    """A log time [s] as a bag timestamp [ns] (the run starts at 0)."""
    return round(time_s * 1e9)


def _header(ns: int) -> Any:
    return _T["std_msgs/msg/Header"](
        stamp=_T["builtin_interfaces/msg/Time"](
            sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000
        ),
        frame_id=FRAME_ID,
    )


def _vector(x: float, y: float, z: float) -> Any:
    return _T["geometry_msgs/msg/Vector3"](x=x, y=y, z=z)


def _pose(x: float, y: float, z: float, yaw: float) -> Any:
    # A yaw about z as a unit quaternion.
    q = _T["geometry_msgs/msg/Quaternion"](
        x=0.0, y=0.0, z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw)
    )
    return _T["geometry_msgs/msg/Pose"](
        position=_T["geometry_msgs/msg/Point"](x=x, y=y, z=z), orientation=q
    )


def _message(topic: VectorTopic, ns: int, x: float, y: float, z: float, yaw: float) -> Any:
    header = _header(ns)
    if topic.msgtype == WRENCH:
        wrench = _T["geometry_msgs/msg/Wrench"](
            force=_vector(x, y, z), torque=_vector(0.0, 0.0, yaw)
        )
        return _T[WRENCH](header=header, wrench=wrench)
    if topic.msgtype == POSE:
        return _T[POSE](header=header, pose=_pose(x, y, z, yaw))
    twist = _T["geometry_msgs/msg/Twist"](linear=_vector(x, y, z), angular=_vector(0.0, 0.0, yaw))
    return _T[TWIST](header=header, twist=twist)


def _columns(frame: pd.DataFrame, topic: VectorTopic) -> np.ndarray:
    """(rows, 4) array of a topic's x, y, z, yaw (0 where the topic has no such column)."""
    out = np.zeros((len(frame), 4))
    for i, name in enumerate(x_y_z_yaw(topic)):
        if name is not None:
            out[:, i] = frame[name].to_numpy(dtype=float)
    return out


def write_rosbag(frame: pd.DataFrame, metadata: Mapping[str, Any], path: Path) -> dict[str, int]:
    """Write the log ``frame`` as a ROS 2 bag folder ``path`` (MCAP storage).

    Rows whose values are NaN for a topic (no partner, no legs, a sensor fault) publish no
    message on it. An earlier bag at ``path`` is replaced once the new one is complete.

    Args:
        frame: A log in the schema of :mod:`cocarry.analysis.log_schema`.
        metadata: The log's metadata (published once on ``/cocarry/run`` as JSON).
        path: The bag's folder.

    Returns:
        Messages written per topic.

    Raises:
        OutputError: The folder cannot be written.
    """
    counts: dict[str, int] = {}

    path = Path(path)

    def fill(tmp: Path) -> None:
        # The writer makes the folder itself and names its file after it (<name>.mcap): it
        # writes into tmp/<name>/, whose files then move up into tmp/, which takes path's place.
        inner = tmp / path.name
        with Writer(inner, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
            _write(writer, frame, metadata, counts)
        for item in inner.iterdir():
            item.rename(tmp / item.name)
        inner.rmdir()

    replace_folder_atomically(path, fill)
    return counts


def _write(
    writer: Writer, frame: pd.DataFrame, metadata: Mapping[str, Any], counts: dict[str, int]
) -> None:
    serialize = TYPESTORE.serialize_cdr
    stamps = [stamp_ns(t) for t in frame["t"].to_numpy(dtype=float)]

    def connection(name: str, msgtype: str) -> Any:
        counts[name] = 0
        return writer.add_connection(name, msgtype, typestore=TYPESTORE)

    def put(conn: Any, name: str, ns: int, msg: Any, msgtype: str) -> None:
        writer.write(conn, ns, serialize(msg, msgtype))
        counts[name] += 1

    run = connection(RUN_TOPIC, STRING)
    first = stamps[0] if stamps else 0
    put(run, RUN_TOPIC, first, _T[STRING](data=json.dumps(dict(metadata), default=str)), STRING)
    for topic in VECTOR_TOPICS:
        values = _columns(frame, topic)
        finite = np.isfinite(values).all(axis=1)
        if topic.optional and not finite.any():
            continue
        conn = connection(topic.name, topic.msgtype)
        for ns, row, ok in zip(stamps, values.tolist(), finite.tolist(), strict=True):
            if ok:
                put(conn, topic.name, ns, _message(topic, ns, *row), topic.msgtype)
    for name, column in TEXT_TOPICS.items():
        conn = connection(name, STRING)
        words = frame[column].astype(str).to_numpy()
        changes = np.flatnonzero(np.concatenate(([True], words[1:] != words[:-1])))
        for i in changes.tolist():
            put(conn, name, stamps[i], _T[STRING](data=str(words[i])), STRING)
    joystick = frame["joystick"].astype(str).to_numpy()
    if (joystick != "none").any():
        conn = connection(JOYSTICK_TOPIC, JOY)
        cache: dict[str, np.ndarray] = {}
        for ns, text in zip(stamps, joystick.tolist(), strict=True):
            if text == "none":
                continue
            buttons = cache.get(text)
            if buttons is None:
                state = parse_joystick_text(text)
                pressed = {b.value for b in state.pressed}
                flags = [int(b in pressed) for b in JOY_BUTTONS] + [int(not state.connected)]
                buttons = cache[text] = np.array(flags, dtype=np.int32)
            msg = _T[JOY](header=_header(ns), axes=np.zeros(0, dtype=np.float32), buttons=buttons)
            put(conn, JOYSTICK_TOPIC, ns, msg, JOY)
    _write_footsteps(frame, stamps, connection, put)


def _write_footsteps(frame: pd.DataFrame, stamps: list[int], connection: Any, put: Any) -> None:
    if "left_foot_x" not in frame or not np.isfinite(frame["left_foot_x"]).any():
        return
    steps = sorted(landed_footsteps(frame, "left") + landed_footsteps(frame, "right"))
    conn = connection(FOOTSTEPS_TOPIC, PATH)
    poses: list[Any] = []
    for i, x, y, yaw in steps:
        ns = stamps[i]
        poses.append(_T[POSE](header=_header(ns), pose=_pose(x, y, 0.0, yaw)))
        put(conn, FOOTSTEPS_TOPIC, ns, _T[PATH](header=_header(ns), poses=list(poses)), PATH)
