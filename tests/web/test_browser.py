"""End to end in headless Chromium (Debian's package, driven by Playwright): lead through a door.

Skipped, with the reason, only when /usr/bin/chromium is absent (CI installs it with
``apt-get install -y chromium``); ``playwright install`` is never used.
"""

from __future__ import annotations

import asyncio
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from cocarry.web import (
    LiveRun,
    NullSessionLog,
    SessionToken,
    WebParameters,
    WebServer,
)
from cocarry.web.dyad_session import DyadSession

CHROMIUM = Path("/usr/bin/chromium")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

pytestmark = pytest.mark.skipif(
    not CHROMIUM.exists(),
    reason="needs Debian's chromium at /usr/bin/chromium (apt-get install chromium)",
)


class ServerThread:
    """The server on its own event loop, so Playwright's sync API can drive the page."""

    def __init__(self, session) -> None:
        self.logs: list[NullSessionLog] = []
        parameters = WebParameters(port=0)

        def factory(scenario: str, mode: str) -> NullSessionLog:
            self.logs.append(NullSessionLog())
            return self.logs[-1]

        self.server = WebServer(LiveRun(session, parameters, factory), parameters, SessionToken())
        self.loop = asyncio.new_event_loop()
        self.ready = threading.Event()
        self.thread = threading.Thread(target=self._main, daemon=True)

    def _main(self) -> None:
        asyncio.set_event_loop(self.loop)
        self.loop.run_until_complete(self.server.start())
        self.ready.set()
        self.loop.run_forever()
        self.loop.run_until_complete(self.server.stop())

    def __enter__(self) -> ServerThread:
        self.thread.start()
        assert self.ready.wait(10)
        return self

    def __exit__(self, *exc: object) -> None:
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)


@pytest.fixture
def page() -> Iterator[object]:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        # the page's CSP forbids eval; Playwright's wait_for_function needs it
        page = browser.new_page(viewport={"width": 1280, "height": 800}, bypass_csp=True)
        yield page
        browser.close()


def wait_until(predicate, timeout: float = 10.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("condition not met in time")
        time.sleep(0.02)


def test_lead_the_robot_through_the_door_with_key_presses(page, tmp_path):
    session = DyadSession()  # two_doors, pilot mode: door 1 is the gap at x = 2.4 m
    with ServerThread(session) as host:
        server = host.server
        page.goto(server.control_url)
        page.wait_for_function("window.cocarry.role === 'controller'", timeout=10000)
        page.wait_for_function("window.cocarry.frame !== null", timeout=10000)
        page.click("#start")
        wait_until(lambda: server.run.running)
        page.locator("body").click(position={"x": 5, "y": 5})
        page.keyboard.down("ArrowUp")
        # X, the robot's hands, starts at x = 0 with the table ahead of it (to x = 1.2 m):
        # past x = 2.5 m the whole table has gone through door 1
        wait_until(lambda: session.sim.servo.pose[0] > 2.5, timeout=30.0)
        page.keyboard.up("ArrowUp")
        wait_until(lambda: session.frame()["primitive"] == "stop")
        pose = session.sim.servo.pose
        assert abs(pose[1]) < 0.1  # straight through the 1.1 m door
        assert session.sim.collisions == 0
        assert session.robot_leads
        assert session.sim.controller.roles.planner.name == "joystick"
        page.wait_for_function("window.cocarry.frame.primitive === 'stop'", timeout=5000)
        assert page.inner_text("#role") == "leader"
        frames_per_s = page.evaluate("window.cocarry.fps")
        assert frames_per_s >= 30
        page.screenshot(path=str(tmp_path / "page.png"))
        # closing the page loses the input: the robot stops, the loss is logged
        page.keyboard.down("ArrowUp")
        wait_until(lambda: session.frame()["primitive"] == "walk")
        page.close()
        wait_until(lambda: session.frame()["primitive"] == "stop")
        assert not session.device.state.connected
        lost = [e for e in host.logs[-1].events if e[1] == "input_lost"]
        # On a loaded machine a starved browser may also time out before the start (t = 0);
        # the page's closing is logged once, as the last loss.
        assert [e[2] for e in lost].count("page closed") == 1, lost
        assert lost[-1][2] == "page closed"


def test_spectator_page_has_no_control(page):
    session = DyadSession(0)
    with ServerThread(session) as host:
        page.goto(host.server.url)
        page.wait_for_function("window.cocarry.frame !== null", timeout=10000)
        assert page.inner_text("#role-badge") == "spectator"
        assert page.is_disabled("#start")
        page.keyboard.down("ArrowUp")
        time.sleep(0.3)
        assert not host.server.run.running
        assert session.time_s == 0.0  # nothing was stepped


def test_the_page_shows_goal_start_up_legend_and_a_lost_server(page, tmp_path):
    session = DyadSession(0)  # two_doors: a goal region beyond door 2
    with ServerThread(session) as host:
        server = host.server
        page.goto(server.control_url)
        page.wait_for_function("window.cocarry.frame !== null", timeout=10000)
        legend = page.inner_text("#legend")
        for item in ("robot", "partner", "table", "walls", "doors", "goal region"):
            assert item in legend
        assert page.evaluate("window.cocarry.scene.goal") is not None
        assert page.evaluate("window.cocarry.frame.engaged") is False  # the start-up wait
        assert page.evaluate("window.cocarry.frame.startup_left_s") > 0.0
        assert page.inner_text("#collisions") == "0"
        page.screenshot(path=str(tmp_path / "start-up.png"))
        # The server goes away: the page says so (disconnected, then refused on retry).
        asyncio.run_coroutine_threadsafe(server.stop(), host.loop).result(10)
        page.wait_for_function(
            "['Disconnected', 'refused'].some("
            "(w) => document.getElementById('message').textContent.includes(w))",
            timeout=10000,
        )
        assert page.inner_text("#connection") in ("disconnected", "refused")
