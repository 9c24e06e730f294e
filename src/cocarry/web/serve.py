"""``cocarry serve``: start the live web app, print the control address, run until Ctrl-C."""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import logging
import os
import signal
import sys
from collections.abc import Callable
from pathlib import Path

from cocarry.errors import CocarryError
from cocarry.web.dyad_session import DyadSession
from cocarry.web.live_run import LiveRun
from cocarry.web.live_session import LiveSession
from cocarry.web.log_writer_process import LogWriterProcess
from cocarry.web.parquet_session_log import recover_logs
from cocarry.web.process_session_log import ProcessSessionLog
from cocarry.web.session_log import SessionLog
from cocarry.web.session_token import SessionToken
from cocarry.web.unlogged_run import UnloggedRun
from cocarry.web.web_parameters import WebParameters
from cocarry.web.web_server import WebServer

logger = logging.getLogger(__name__)


def add_serve_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``cocarry serve``."""
    defaults = WebParameters()
    parser.add_argument(
        "--host", default=defaults.host, help="address to bind (default: %(default)s)"
    )
    parser.add_argument(
        "--port",
        type=int,
        default=defaults.port,
        help="TCP port, 0: any free one (default: %(default)s)",
    )
    parser.add_argument(
        "--frame-rate", type=float, default=defaults.frame_rate_hz, help="frames/s to the pages"
    )
    parser.add_argument(
        "--input-timeout",
        type=float,
        default=defaults.input_timeout_s,
        help="seconds of silence after which the controlling page's input is lost",
    )
    parser.add_argument(
        "--runs", type=Path, default=Path("runs"), help="where live runs are logged"
    )
    parser.add_argument("--no-log", action="store_true", help="do not log the live runs")
    parser.add_argument("--seed", type=int, default=0, help="seed of the simulation's noise")


def serve_command(args: argparse.Namespace) -> int:
    """Run ``cocarry serve`` with parsed options; returns the exit code."""
    parameters = WebParameters(
        host=args.host,
        port=args.port,
        frame_rate_hz=args.frame_rate,
        input_timeout_s=args.input_timeout,
    )
    seed = args.seed
    writer = None
    log_factory = None
    if not args.no_log:
        check_log_root(args.runs)
        recover_logs(args.runs)
        # Started once, here: a process start holds the interpreter lock for 10-50 ms.
        writer = LogWriterProcess()
        log_factory = _log_factory(args.runs, seed, writer)
    try:
        asyncio.run(serve(parameters, lambda: DyadSession(seed), log_factory))
    finally:
        if writer is not None:
            writer.stop()
    return 0


async def serve(
    parameters: WebParameters,
    session_factory: Callable[[], LiveSession],
    log_factory: Callable[[str, str], SessionLog] | None,
    token: SessionToken | None = None,
    stop: asyncio.Event | None = None,
) -> None:
    """Serve until SIGINT/SIGTERM (or ``stop`` is set), then close the logs cleanly."""
    # The loop thread gets the interpreter back within 1 ms (default 5 ms) while a reload
    # builds the new run in a worker thread.
    sys.setswitchinterval(0.001)
    run = LiveRun(session_factory(), parameters, log_factory)
    server = WebServer(run, parameters, token)
    try:
        await server.start()
    except OSError as exc:
        await server.stop()
        where = f"{parameters.host}:{parameters.port}"
        raise CocarryError(
            f"cannot serve on {where}: {exc.strerror or exc} (another server on that port? "
            "--port 0 picks a free one)"
        ) from None
    print(f"cocarry live: watch at {server.url}", flush=True)
    print(f"cocarry live: control at {server.control_url}", flush=True)
    print("(the token is for this session only; spectators need none)", flush=True)
    stop = stop if stop is not None else asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        with contextlib.suppress(NotImplementedError, RuntimeError):
            loop.add_signal_handler(sig, stop.set)
    try:
        await stop.wait()
    finally:
        await server.stop()
        logger.info("server stopped; logs closed")


def check_log_root(root: Path) -> None:
    """Make ``root`` and check a file can be written there.

    Raises:
        CocarryError: It cannot (one line naming the folder and the cause).
    """
    root = Path(root)
    probe = root / f".cocarry-write-test-{os.getpid()}"
    try:
        root.mkdir(parents=True, exist_ok=True)
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise CocarryError(
            f"cannot log the live runs to {root}: {exc.strerror or exc} "
            "(--runs another folder, or --no-log)"
        ) from None


def _log_factory(
    root: Path, seed: int, writer: LogWriterProcess
) -> Callable[[str, str], SessionLog]:
    def make(scenario: str, mode: str) -> SessionLog:
        try:
            return ProcessSessionLog.create(writer, root, scenario, mode, seed)
        except OSError as exc:  # e.g. the folder became unwritable: the run goes on unlogged
            logger.error(
                "cannot make a live run log under %s (%s): the run goes on, not logged",
                root,
                exc.strerror or exc,
            )
            return UnloggedRun(f"cannot make a log under {root}: {exc.strerror or exc}")

    return make
