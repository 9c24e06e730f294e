"""Reading a ROS 2 bag (cocarry's or a robot's) into arrays, with ``rosbags``."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
from rosbags.rosbag2 import Reader, ReaderError
from rosbags.typesys import Stores, get_typestore

from cocarry.errors import CocarryError
from cocarry.interop.bag_topics import JOY, POSE, RUN_TOPIC, STRING, TWIST, WRENCH

TYPESTORE = get_typestore(Stores.ROS2_HUMBLE)


class BagError(CocarryError):
    """A bag cannot be read, or lacks the topic asked for."""


def _yaw(q: Any) -> float:
    # Yaw of a unit quaternion (the full formula: a robot's orientation need not be planar).
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def vector_of(msg: Any, msgtype: str) -> tuple[float, float, float, float]:
    """(x, y, z, yaw) of a wrench (force, torque z), pose (position, yaw) or twist message."""
    if msgtype == WRENCH:
        f, tau = msg.wrench.force, msg.wrench.torque
        return (f.x, f.y, f.z, tau.z)
    if msgtype == POSE:
        p = msg.pose.position
        return (p.x, p.y, p.z, _yaw(msg.pose.orientation))
    if msgtype == TWIST:
        v, w = msg.twist.linear, msg.twist.angular
        return (v.x, v.y, v.z, w.z)
    raise BagError(f"{msgtype}: not a wrench, pose or twist message")


class RosbagReader:
    """A bag folder (or its ``.mcap``/``.db3`` file's folder), opened for reading.

    Args:
        path: The bag's folder.

    Raises:
        BagError: Not a readable rosbag2 bag.
    """

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        if self.path.is_file():
            self.path = self.path.parent
        try:
            with Reader(self.path) as reader:
                self.topics = {c.topic: c.msgtype for c in reader.connections}
        except (ReaderError, OSError, KeyError, ValueError) as exc:
            raise BagError(f"{path}: not a readable ROS 2 bag: {exc}") from None

    def messages(self, topic: str) -> list[tuple[int, Any]]:
        """(timestamp [ns], message) of ``topic``, in time order.

        Raises:
            BagError: The bag has no such topic.
        """
        if topic not in self.topics:
            have = ", ".join(sorted(self.topics)) or "none"
            raise BagError(f"{self.path}: no topic {topic!r} (topics: {have})")
        out = []
        with Reader(self.path) as reader:
            conns = [c for c in reader.connections if c.topic == topic]
            for conn, ns, raw in reader.messages(connections=conns):
                out.append((ns, TYPESTORE.deserialize_cdr(raw, conn.msgtype)))
        out.sort(key=lambda item: item[0])
        return out

    def vectors(self, topic: str) -> tuple[np.ndarray, np.ndarray]:
        """Timestamps [ns] and (n, 4) x, y, z, yaw of a wrench, pose or twist topic."""
        msgtype = self.topics.get(topic, "")
        items = self.messages(topic)
        stamps = np.array([ns for ns, _ in items], dtype=np.int64)
        values = np.array([vector_of(m, msgtype) for _, m in items], dtype=float).reshape(-1, 4)
        return stamps, values

    def texts(self, topic: str) -> list[tuple[int, str]]:
        """(timestamp [ns], text) of a std_msgs/String topic."""
        if self.topics.get(topic, STRING) != STRING:
            raise BagError(f"{self.path}: {topic} is {self.topics[topic]}, not {STRING}")
        return [(ns, m.data) for ns, m in self.messages(topic)]

    def joy_buttons(self, topic: str) -> tuple[np.ndarray, np.ndarray]:
        """Timestamps [ns] and the buttons (n, k) of a sensor_msgs/Joy topic."""
        if self.topics.get(topic, JOY) != JOY:
            raise BagError(f"{self.path}: {topic} is {self.topics[topic]}, not {JOY}")
        items = self.messages(topic)
        stamps = np.array([ns for ns, _ in items], dtype=np.int64)
        return stamps, np.array([np.asarray(m.buttons) for _, m in items], dtype=np.int32)

    def run_metadata(self) -> dict[str, Any] | None:
        """The cocarry metadata a cocarry bag carries (None for another robot's bag)."""
        if RUN_TOPIC not in self.topics:
            return None
        items = self.texts(RUN_TOPIC)
        try:
            data = json.loads(items[0][1])
        except (IndexError, json.JSONDecodeError) as exc:
            raise BagError(f"{self.path}: {RUN_TOPIC} is not cocarry's metadata: {exc}") from None
        if not isinstance(data, dict):
            raise BagError(f"{self.path}: {RUN_TOPIC} is not a JSON object")
        return data
