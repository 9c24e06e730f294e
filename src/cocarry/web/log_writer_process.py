"""A child process that writes the live runs' logs, so their pandas work leaves the loop's process.

Turning a second of rows into a Parquet part (a DataFrame, then pyarrow) is 25-100 ms of
Python on a loaded machine, and joining a long run's parts at its end is seconds: done by a
thread of the server, that work holds the interpreter lock the 200 Hz loop needs (1-2 late
ticks a second, and more at a Reset when the old log's last chunk and its join come on top of
the new run's build). :class:`LogWriterProcess` starts one long-lived child process (once,
when ``cocarry serve`` starts, not at each Reset: a spawn holds the lock for 10-50 ms) at a
low CPU priority; the server hands it plain data through a pipe.

The messages (tuples, in order, parent to child): ``("open", folder, metadata)``,
``("rows", folder, [pickled row, ...])``, ``("event", folder, line)``, ``("close", folder)``,
``("sync", token)``, ``("stop",)``. Child to parent: ``("synced", token)``,
``("closed", folder, joined)``, ``("error", folder, reason)``.

Faults:

* A write that fails (full disk, a folder that became unwritable) stops that run's log (what
  is on disk stays, and is joined at its close); the run goes on. The child reports it once;
  the server logs one line naming the folder and the cause and shows it on the pages
  (``log_error`` in the frame); the child tries to add a ``log_failed`` event.
* The child dying (killed, out of memory) is logged once with its exit code; the open logs
  then go on in the server's process (:class:`~cocarry.web.parquet_session_log.ParquetSessionLog`
  resumed on the same folder: the old behaviour), losing what was in the pipe.
* The server dying (``kill -9``) closes the pipe: the child writes everything it received,
  leaves the parts (``recover_logs`` joins them at the next start) and exits.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import logging
import multiprocessing
import os
import pickle
import queue
import signal
import threading
import time
from collections.abc import Mapping
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

from cocarry.analysis.log_parts import PARTS
from cocarry.web.run_log_files import EVENTS, RunLogFiles

logger = logging.getLogger(__name__)

#: The log writer's niceness (at least: the server's own if higher).
WRITER_NICENESS = 10

Message = tuple[Any, ...]


class LogWriterProcess:
    """The server's handle on the log-writing child process (started at construction).

    Sending is done by a thread of the server (a full pipe, when the child lags, must not
    block the loop); what the loop thread itself pays per row is one ``pickle.dumps`` of the
    row (~10 us), per chunk a ``queue.put``.

    Args:
        niceness: The child's niceness, at least (it also drops any real-time scheduling it
            inherited, e.g. from ``chrt -f``: POSIX only).
    """

    def __init__(self, niceness: int = WRITER_NICENESS) -> None:
        context = multiprocessing.get_context("spawn")
        child_commands, self._commands = context.Pipe(duplex=False)
        self._replies, child_replies = context.Pipe(duplex=False)
        self._process = context.Process(
            target=run_log_writer,
            args=(child_commands, child_replies, niceness),
            name="cocarry-log-writer",
            daemon=True,
        )
        self._process.start()
        # The child's ends closed here, so its death is an end of file on our side.
        child_commands.close()
        child_replies.close()
        self._lock = threading.Lock()
        self._waiting: dict[Any, tuple[threading.Event, list[Any]]] = {}
        self._errors: dict[str, str] = {}
        self._tokens = itertools.count()
        self._stopping = False
        #: Why the child is gone (None while it runs).
        self.lost: str | None = None
        self._outbox: queue.Queue[Message | None] = queue.Queue()
        self._sender = threading.Thread(target=self._send, name="log-writer-send", daemon=True)
        self._receiver = threading.Thread(
            target=self._receive, name="log-writer-receive", daemon=True
        )
        self._sender.start()
        self._receiver.start()

    @property
    def pid(self) -> int | None:
        """The child's process id."""
        return self._process.pid

    def submit(self, message: Message) -> bool:
        """Queue a message for the child; False if the child is gone."""
        if self.lost is not None:
            return False
        self._outbox.put(message)
        return True

    def error(self, folder: Path) -> str | None:
        """Why the log in ``folder`` could not be written (None: no failure)."""
        return self._errors.get(str(folder))

    def sync(self) -> bool:
        """Block until the child has handled every message sent so far; False if it is gone."""
        token = next(self._tokens)
        return self._request(("synced", token), ("sync", token)) is not None

    def close_log(self, folder: Path) -> bool | None:
        """Close a log (its last rows sent before): the child joins its parts into
        ``log.parquet``. Blocks until done; returns whether a log was written, None if the
        child is gone."""
        reply = self._request(("closed", str(folder)), ("close", str(folder)))
        return None if reply is None else bool(reply[2])

    def stop(self, timeout_s: float = 60.0) -> None:
        """Let the child finish what it was sent, then stop it (killed after ``timeout_s``)."""
        with self._lock:
            self._stopping = True
        self._outbox.put(("stop",))
        self._outbox.put(None)
        self._sender.join(timeout_s)
        # The receiver sees the child's end of file and reaps it (one thread waits on it at
        # a time: two would race for its exit status).
        self._receiver.join(timeout_s)
        self._process.join(timeout_s)
        if self._process.is_alive():
            logger.error("the log writer did not stop within %.0f s: killed", timeout_s)
            self._process.kill()
            self._process.join()
        self._commands.close()
        self._replies.close()

    def _request(self, key: Any, message: Message) -> Message | None:
        done = threading.Event()
        slot: list[Any] = []
        with self._lock:
            if self.lost is not None:
                return None
            self._waiting[key] = (done, slot)
        self._outbox.put(message)
        done.wait()
        return slot[0] if slot else None

    def _send(self) -> None:
        while True:
            message = self._outbox.get()
            if message is None:
                return
            try:
                self._commands.send(message)
            except (OSError, ValueError) as exc:  # the child is gone (a broken pipe)
                self._lose(f"cannot send to it: {exc}")
                return

    def _receive(self) -> None:
        while True:
            try:
                reply = self._replies.recv()
            except (EOFError, OSError):
                self._process.join(5.0)
                code = self._process.exitcode
                with self._lock:
                    stopping = self._stopping
                if not stopping or code != 0:
                    self._lose(f"exit code {code}")
                return
            kind = reply[0]
            if kind == "error":
                folder, reason = reply[1], reply[2]
                if folder not in self._errors:
                    self._errors[folder] = reason
                    logger.error(
                        "the live run log %s cannot be written (%s): the run goes on, "
                        "no longer logged",
                        folder,
                        reason,
                    )
                continue
            key = (kind, reply[1])
            with self._lock:
                waiting = self._waiting.pop(key, None)
            if waiting is not None:
                waiting[1].append(reply)
                waiting[0].set()

    def _lose(self, reason: str) -> None:
        with self._lock:
            if self.lost is not None:
                return
            self.lost = reason
            waiting = list(self._waiting.values())
            self._waiting.clear()
            stopping = self._stopping
        if not stopping:
            logger.error(
                "the log writer process (pid %s) is gone (%s): the live runs are logged in "
                "the server's process from now on; rows and events it had not written yet "
                "are lost",
                self._process.pid,
                reason,
            )
        for done, _ in waiting:
            done.set()


class _ChildLog(RunLogFiles):
    """One run's log, in the child."""

    def __init__(self, folder: Path, metadata: Mapping[str, Any]) -> None:
        super().__init__(folder, metadata)
        self.failed: str | None = None
        #: Simulation time of the last row received [s] (the time of a ``log_failed`` event).
        self.time_s = 0.0

    def rows(self, blobs: list[bytes]) -> None:
        if self.failed is None and blobs:
            rows = [pickle.loads(blob) for blob in blobs]
            self.time_s = float(rows[-1].get("t", self.time_s))
            self.write_rows(rows)


def run_log_writer(commands: Connection, replies: Connection, niceness: int) -> None:
    """The child process's main loop (see the module's docstring for the messages)."""
    # Ctrl-C in a terminal reaches the whole process group: the server closes the logs, then
    # stops this child; dying here first would lose the last chunks.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _lower_priority(niceness)
    logs: dict[str, _ChildLog] = {}
    while True:
        try:
            message = commands.recv()
        except (EOFError, OSError):
            break  # the server is gone: everything it sent is written; the parts stay
        kind = message[0]
        if kind == "stop":
            break
        if kind == "sync":
            replies.send(("synced", message[1]))
            continue
        folder = message[1]
        try:
            if kind == "open":
                logs[folder] = _ChildLog(Path(folder), message[2])
            elif kind == "rows":
                logs[folder].rows(message[2])
            elif kind == "event":
                logs[folder].write_event(message[2])
            elif kind == "close":
                log = logs.pop(folder)
                replies.send(("closed", folder, log.finish()))
        except Exception as exc:  # a write failed: that run's log stops, the others go on
            _report_failure(logs.get(folder), folder, exc, replies)
            if kind == "close":
                replies.send(("closed", folder, False))
    for log in logs.values():
        log.close_events()
    # Everything is on disk: the interpreter's teardown (freeing pandas' modules) is skipped,
    # a second of CPU at this priority on a loaded machine.
    os._exit(0)


def _report_failure(
    log: _ChildLog | None, folder: str, exc: Exception, replies: Connection
) -> None:
    reason = str(exc) or type(exc).__name__
    replies.send(("error", folder, reason))
    if log is None or log.failed is not None:
        return
    log.failed = reason
    record = {"t": log.time_s, "event": "log_failed", "detail": reason, "wall_time": time.time()}
    with contextlib.suppress(Exception):  # the events file may be what cannot be written
        log.write_event(json.dumps(record) + "\n")


def _lower_priority(niceness: int) -> None:
    if hasattr(os, "sched_setscheduler"):
        # A real-time policy inherited from the server (chrt -f) dropped.
        with contextlib.suppress(OSError):
            os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
    if hasattr(os, "getpriority"):
        # At least ``niceness`` (a server already started with `nice -n 10` is not lowered
        # further: at 19 the child's share of a loaded machine is too small to keep up).
        current = os.getpriority(os.PRIO_PROCESS, 0)
        os.setpriority(os.PRIO_PROCESS, 0, max(current, niceness))


__all__ = ["EVENTS", "PARTS", "WRITER_NICENESS", "LogWriterProcess", "run_log_writer"]
