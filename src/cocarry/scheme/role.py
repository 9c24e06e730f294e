"""The robot's role in the dyad."""

from __future__ import annotations

from enum import StrEnum


class Role(StrEnum):
    FOLLOWER = "follower"
    LEADER = "leader"
    STANDALONE = "standalone"
