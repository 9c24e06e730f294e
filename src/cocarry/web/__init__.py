"""The live web app of ``cocarry serve``: pilot the robot or play the human partner."""

from cocarry.web.client_message import (
    ClientMessage,
    CommandMessage,
    HelloMessage,
    InputMessage,
    parse_client_message,
)
from cocarry.web.invalid_message import InvalidMessage
from cocarry.web.kinematic_session import KinematicSession
from cocarry.web.live_run import LiveRun
from cocarry.web.live_session import LiveSession
from cocarry.web.loop_statistics import LoopStatistics
from cocarry.web.realtime_loop import RealtimeLoop
from cocarry.web.session_log import NullSessionLog, SessionLog
from cocarry.web.session_token import SessionToken
from cocarry.web.web_parameters import WebParameters
from cocarry.web.web_server import WebServer, is_loopback

__all__ = [
    "ClientMessage",
    "CommandMessage",
    "HelloMessage",
    "InputMessage",
    "InvalidMessage",
    "KinematicSession",
    "LiveRun",
    "LiveSession",
    "LoopStatistics",
    "NullSessionLog",
    "RealtimeLoop",
    "SessionLog",
    "SessionToken",
    "WebParameters",
    "WebServer",
    "is_loopback",
    "parse_client_message",
]
