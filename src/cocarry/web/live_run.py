"""The state of a live run: the session, the person's input, run controls and logging."""

from __future__ import annotations

import asyncio
import logging
import queue
import threading
import time
from collections.abc import Callable
from typing import Any

from cocarry.devices.joystick_state import Button, JoystickState
from cocarry.devices.keyboard_device import KeyboardDevice
from cocarry.devices.timeout_watchdog import TimeoutWatchdog, TimeoutWatchdogParameters
from cocarry.errors import CocarryError
from cocarry.web.client_message import CommandMessage, InputMessage
from cocarry.web.invalid_message import InvalidMessage
from cocarry.web.live_session import LiveSession
from cocarry.web.session_log import NullSessionLog, SessionLog
from cocarry.web.web_parameters import WebParameters

logger = logging.getLogger(__name__)


class LiveRun:
    """Glue between the server and a :class:`LiveSession`, free of any network code.

    The person's input goes through a :class:`KeyboardDevice` (keys of the page, buttons of
    the browser gamepad) wrapped in a :class:`TimeoutWatchdog`. Losing it (the controlling
    page closed or its connection dropped, no message within ``input_timeout_s``, the
    browser gamepad in use unplugged) gives the session a disconnected state: the leader
    planner goes to Stop and stays compliant. Each loss and recovery is logged once, to the
    Python log and to the run log as an event.

    The run starts paused; :meth:`tick` is called every control period and steps the
    session only while running.

    Args:
        session: The simulation.
        parameters: Rates, timeouts, limits.
        log_factory: Makes the run log for a scenario and mode (a new one at each reset).
        clock: Monotonic wall time in [s], for the input timeout.
    """

    def __init__(
        self,
        session: LiveSession,
        parameters: WebParameters | None = None,
        log_factory: Callable[[str, str], SessionLog] | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.session = session
        self.parameters = parameters if parameters is not None else WebParameters()
        self._log_factory = log_factory if log_factory is not None else _null_log
        self.keyboard = KeyboardDevice(connected=False)  # nobody controls yet (not a loss)
        self.watchdog = TimeoutWatchdog(
            self.keyboard, TimeoutWatchdogParameters(self.parameters.input_timeout_s), clock
        )
        self.running = False
        self.mode = "pilot"
        self.scenario = session.scenarios()[0]
        self._loss_reason = "no controller"
        self._input_connected = False
        self._leadership_held = False
        self.last_state = JoystickState(connected=False)
        self.log = self._log_factory(self.scenario, self.mode)
        # Finished runs' logs are closed by one long-lived thread: starting a thread per Reset
        # waits for it to be scheduled, on the event loop.
        self._to_close: queue.Queue[SessionLog | None] = queue.Queue()
        self._closer = threading.Thread(target=self._close_logs, name="close-session-logs")
        self._closer.daemon = True
        self._closer.start()
        #: True while a reload builds the new simulation in a worker thread.
        self.loading = False
        self.session.load(self.scenario, self.mode)
        self._robot_leads = self.session.robot_leads

    # -- the controlling page ------------------------------------------------------------

    def controller_joined(self) -> None:
        """A page presenting the token took control."""
        self.watchdog.kick()
        self.keyboard.release_all()
        self.keyboard.set_connected(True)

    def controller_left(self, reason: str) -> None:
        """The controlling page closed or its connection dropped."""
        self._loss_reason = reason
        self.keyboard.set_connected(False)

    def on_input(self, message: InputMessage) -> None:
        """The controlling page's input state (also its heartbeat)."""
        self.watchdog.kick()
        if not message.connected:
            self._loss_reason = "gamepad unplugged"
        self.keyboard.set_connected(message.connected)
        self.keyboard.set_keys(message.keys)

    def on_command(self, message: CommandMessage) -> None:
        """A run control from the controlling page.

        Raises:
            InvalidMessage: An unknown scenario, or a control the mode does not allow.
        """
        self.watchdog.kick()
        action = message.action
        if action == "start":
            self.running = True
            self.log.event(self.session.time_s, "start")
        elif action == "pause":
            self.running = False
            self.log.event(self.session.time_s, "pause")
        elif action == "reset":
            self.reload(self.scenario, self.mode)
        elif action in ("take_lead", "give_lead"):
            self._set_robot_leads(action == "take_lead")
        elif action == "set_mode" and message.value is not None:
            self.reload(self.scenario, message.value)
        elif action == "set_scenario" and message.value is not None:
            if message.value not in self.session.scenarios():
                raise InvalidMessage(f"unknown scenario {message.value!r}")
            self.reload(message.value, self.mode)

    async def on_command_async(self, message: CommandMessage) -> None:
        """As :meth:`on_command`, but a reload (reset, mode, scenario) builds the new
        simulation in a worker thread, so the real-time loop keeps its ticks meanwhile.

        Raises:
            InvalidMessage: As :meth:`on_command`, or a reload already in progress.
        """
        action, value = message.action, message.value
        target = None
        if action == "reset":
            target = (self.scenario, self.mode)
        elif action == "set_mode" and value is not None:
            target = (self.scenario, value)
        elif action == "set_scenario" and value is not None:
            if value not in self.session.scenarios():
                raise InvalidMessage(f"unknown scenario {value!r}")
            target = (value, self.mode)
        if target is None:
            self.on_command(message)
            return
        self.watchdog.kick()
        if self.loading:
            raise InvalidMessage("a reload is in progress: wait for it")
        self.running = False  # no step, no log row while the session is rebuilt
        self.loading = True
        try:
            # The new run's log is made there too: its folder and files are disk work.
            log = await asyncio.to_thread(self._prepare_run, *target)
        finally:
            self.loading = False
        self._start_new_run(*target, log)

    def reload(self, scenario: str, mode: str) -> None:
        """Reset the simulation (paused) with a scenario and mode; a new run log starts."""
        self._load_session(scenario, mode)
        self._start_new_run(scenario, mode)

    def _load_session(self, scenario: str, mode: str) -> None:
        try:
            self.session.load(scenario, mode)
        except CocarryError as exc:
            raise InvalidMessage(str(exc)) from None

    def _prepare_run(self, scenario: str, mode: str) -> SessionLog:
        """The new simulation and the new run's log (both built off the event loop)."""
        self._load_session(scenario, mode)
        return self._log_factory(scenario, mode)

    def _start_new_run(self, scenario: str, mode: str, log: SessionLog | None = None) -> None:
        self._close_in_background(self.log)
        self.scenario, self.mode = scenario, mode
        self.running = False
        self.keyboard.reset()
        self.log = log if log is not None else self._log_factory(scenario, mode)
        self._robot_leads = self.session.robot_leads
        logger.info("loaded scenario %r in %s mode", scenario, mode)

    # -- the control loop ----------------------------------------------------------------

    def tick(self) -> None:
        """One control period: read the input, step the session if running, log."""
        if not self.keyboard.connected:
            # No controlling page: nothing can time out (no "input lost" before one came).
            self.watchdog.kick()
        state = self.watchdog.read(self.session.time_s, {})
        if self.watchdog.timed_out and self.keyboard.connected:
            self._loss_reason = "no message within the timeout"
        self._track_connection(state)
        self.last_state = state
        leadership = Button.LEADERSHIP in state
        pressed = leadership and not self._leadership_held and self.running
        if pressed and not self.session.handles_leadership_key:
            self._set_robot_leads(not self.session.robot_leads)
        self._leadership_held = leadership
        if self.running:
            self.session.step(state)
            self.log.append(self.session.telemetry())
            self._track_role()

    def frame(self) -> dict[str, Any]:
        """What the pages see: the session's frame plus the run's status."""
        out = self.session.frame()
        out.update(
            running=self.running,
            mode=self.mode,
            scenario=self.scenario,
            input_connected=self._input_connected,
            input_loss_reason="" if self._input_connected else self._loss_reason,
            pressed=sorted(str(b) for b in self.last_state.pressed),
            # Why the run is not logged (a write failed), shown on the pages; "" if it is.
            log_error=getattr(self.log, "error", None) or "",
        )
        return out

    def close(self) -> None:
        """Close the run log and the session; wait for the logs closing in the background."""
        self.log.close()
        if self._closer.is_alive():
            self._to_close.put(None)
            self._closer.join()
        self.session.close()

    def _close_in_background(self, log: SessionLog) -> None:
        """Close a finished run's log off the event loop: joining its parts can take seconds,
        and the real-time loop must not miss a tick for it."""
        self._to_close.put(log)

    def _close_logs(self) -> None:
        while True:
            log = self._to_close.get()
            if log is None:
                return
            try:
                log.close()
            except Exception:  # a log that cannot be closed must not stop the next ones
                logger.exception("closing a finished run's log failed")

    def _set_robot_leads(self, robot_leads: bool) -> None:
        if robot_leads == self.session.robot_leads:
            return
        try:
            self.session.set_robot_leads(robot_leads)
        except CocarryError as exc:
            raise InvalidMessage(str(exc)) from None
        self._track_role()

    def _track_role(self) -> None:
        leads = self.session.robot_leads
        if leads == self._robot_leads:
            return
        self._robot_leads = leads
        role = "leader" if leads else "follower"
        logger.info("t=%.3f s: robot is now %s", self.session.time_s, role)
        self.log.event(self.session.time_s, "role", role)

    def _track_connection(self, state: JoystickState) -> None:
        if state.connected == self._input_connected:
            return
        self._input_connected = state.connected
        t = self.session.time_s
        if state.connected:
            logger.info("t=%.3f s: input recovered", t)
            self.log.event(t, "input_recovered")
        else:
            logger.warning("t=%.3f s: input lost (%s): Stop, compliant", t, self._loss_reason)
            self.log.event(t, "input_lost", self._loss_reason)


def _null_log(scenario: str, mode: str) -> SessionLog:
    return NullSessionLog()
