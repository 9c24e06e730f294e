"""The live web app of ``cocarry serve``: pilot the robot or play the human partner."""

from cocarry.web.client_message import (
    ClientMessage,
    CommandMessage,
    HelloMessage,
    InputMessage,
    parse_client_message,
)
from cocarry.web.dyad_session import DyadSession
from cocarry.web.footstep_trail import FootstepTrail
from cocarry.web.invalid_message import InvalidMessage
from cocarry.web.live_intention import LiveIntention
from cocarry.web.live_run import LiveRun
from cocarry.web.live_session import LiveSession
from cocarry.web.log_writer_process import LogWriterProcess
from cocarry.web.loop_statistics import LoopStatistics
from cocarry.web.parquet_session_log import ParquetSessionLog, recover_logs
from cocarry.web.process_session_log import ProcessSessionLog
from cocarry.web.realtime_loop import RealtimeLoop
from cocarry.web.run_log_files import RunLogFiles
from cocarry.web.serve import add_serve_arguments, serve, serve_command
from cocarry.web.session_log import NullSessionLog, SessionLog
from cocarry.web.session_token import SessionToken
from cocarry.web.unlogged_run import UnloggedRun
from cocarry.web.web_parameters import WebParameters
from cocarry.web.web_server import WebServer, is_loopback

__all__ = [
    "ClientMessage",
    "CommandMessage",
    "DyadSession",
    "FootstepTrail",
    "HelloMessage",
    "InputMessage",
    "InvalidMessage",
    "LiveIntention",
    "LiveRun",
    "LiveSession",
    "LogWriterProcess",
    "LoopStatistics",
    "NullSessionLog",
    "ParquetSessionLog",
    "ProcessSessionLog",
    "RealtimeLoop",
    "RunLogFiles",
    "SessionLog",
    "SessionToken",
    "UnloggedRun",
    "WebParameters",
    "WebServer",
    "add_serve_arguments",
    "is_loopback",
    "parse_client_message",
    "recover_logs",
    "serve",
    "serve_command",
]
