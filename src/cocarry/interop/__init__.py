"""The robotics ecosystem's formats: a run as a ROS 2 bag, and a bag's wrench stream replayed
through the controller (``cocarry export``, ``cocarry replay``; docs/ros.md)."""

from cocarry.interop.bag_replay import ReplayResult, replay_bag, write_replay
from cocarry.interop.rosbag_reader import BagError, RosbagReader
from cocarry.interop.rosbag_writer import write_rosbag

__all__ = [
    "BagError",
    "ReplayResult",
    "RosbagReader",
    "replay_bag",
    "write_replay",
    "write_rosbag",
]
