"""The aiohttp server of ``cocarry serve``: the page, the websocket, the real-time loop."""

from __future__ import annotations

import asyncio
import contextlib
import ipaddress
import json
import logging
import time
from dataclasses import dataclass, field
from importlib import resources
from typing import Any

from aiohttp import WSCloseCode, WSMsgType, web

from cocarry.web.client_message import (
    CommandMessage,
    HelloMessage,
    InputMessage,
    parse_client_message,
)
from cocarry.web.invalid_message import InvalidMessage
from cocarry.web.live_run import LiveRun
from cocarry.web.realtime_loop import RealtimeLoop
from cocarry.web.session_token import SessionToken
from cocarry.web.web_parameters import WebParameters

logger = logging.getLogger(__name__)

_STATIC = {
    "index.html": "text/html",
    "app.js": "text/javascript",
    "style.css": "text/css",
}
#: Close codes a page sends when it is closed or navigates away (anything else: a drop).
_CLEAN_CLOSE = {WSCloseCode.OK, WSCloseCode.GOING_AWAY}


@dataclass(eq=False)
class _Client:
    ws: web.WebSocketResponse
    controller: bool = False
    frames: asyncio.Queue[str] = field(default_factory=lambda: asyncio.Queue(maxsize=1))
    window_start: float = 0.0
    window_count: int = 0
    rate_warned: bool = False
    lock: asyncio.Lock = field(default_factory=asyncio.Lock)


def is_loopback(host: str) -> bool:
    """Whether binding ``host`` only exposes the server to this machine."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


class WebServer:
    """Serves the page and streams the live run to every connected page.

    Spectators connect without a token and only receive frames. A page that says ``hello``
    with the session token becomes the controller (a later one takes over; the previous one
    is told and demoted); only the controller's ``input`` and ``command`` messages act.
    Messages are validated (``client_message``): invalid ones get an ``error`` answer and
    are dropped, frames over ``max_frame_bytes`` close that connection, none of it touches
    the run. Frames go out latest-first: a slow page skips frames, it never slows the loop.

    Args:
        run: The live run to serve.
        parameters: Address, rates, limits.
        token: The session token; None makes a random one.
    """

    def __init__(
        self,
        run: LiveRun,
        parameters: WebParameters | None = None,
        token: SessionToken | None = None,
    ) -> None:
        self.run = run
        self.parameters = parameters if parameters is not None else run.parameters
        self.token = token if token is not None else SessionToken()
        self.loop = RealtimeLoop(run, self.parameters.frame_rate_hz, self._broadcast)
        self._clients: set[_Client] = set()
        self._controller: _Client | None = None
        self._runner: web.AppRunner | None = None
        self._loop_task: asyncio.Task[None] | None = None
        self._tasks: set[asyncio.Task[None]] = set()
        self.port = self.parameters.port
        self._loop_summary: dict[str, float] = {}
        self._stopped = False

    @property
    def url(self) -> str:
        """Address of the page, without the token."""
        host = self.parameters.host
        shown = f"[{host}]" if ":" in host else host
        return f"http://{shown}:{self.port}/"

    @property
    def control_url(self) -> str:
        """Address of the page with the token: opening it gives control."""
        return f"{self.url}?token={self.token.value}"

    def application(self) -> web.Application:
        """The aiohttp application (routes only)."""
        app = web.Application(client_max_size=self.parameters.max_message_bytes)
        app.router.add_get("/", self._index)
        app.router.add_get("/static/{name}", self._static)
        app.router.add_get("/ws", self._websocket)
        return app

    async def start(self) -> None:
        """Bind, and start the real-time loop."""
        if not is_loopback(self.parameters.host):
            logger.warning(
                "binding %s: the page is reachable from other machines (spectators need no token)",
                self.parameters.host,
            )
        self._runner = web.AppRunner(self.application(), access_log=None)
        await self._runner.setup()
        site = web.TCPSite(self._runner, self.parameters.host, self.parameters.port)
        await site.start()
        server = site._server
        sockets = getattr(server, "sockets", None) or []
        if sockets:
            self.port = sockets[0].getsockname()[1]
        self._loop_task = asyncio.create_task(self.loop.run_forever())

    async def stop(self) -> None:
        """Stop the loop, close every page, unbind and close the run log (once)."""
        if self._stopped:
            return
        self._stopped = True
        self.loop.stop()
        if self._loop_task is not None:
            with contextlib.suppress(asyncio.CancelledError):
                await self._loop_task
        for client in list(self._clients):
            await client.ws.close(code=WSCloseCode.GOING_AWAY, message=b"server stopping")
        if self._runner is not None:
            await self._runner.cleanup()
        self.run.close()

    # -- HTTP ----------------------------------------------------------------------------

    async def _index(self, request: web.Request) -> web.Response:
        return self._file("index.html")

    async def _static(self, request: web.Request) -> web.Response:
        name = request.match_info["name"]
        if name not in _STATIC:
            raise web.HTTPNotFound()
        return self._file(name)

    @staticmethod
    def _file(name: str) -> web.Response:
        body = resources.files("cocarry.web").joinpath("static", name).read_bytes()
        return web.Response(
            body=body,
            content_type=_STATIC[name],
            headers={
                "Cache-Control": "no-store",
                "X-Content-Type-Options": "nosniff",
                "Content-Security-Policy": "default-src 'self'; connect-src 'self'",
            },
        )

    # -- websocket -----------------------------------------------------------------------

    def _check_origin(self, request: web.Request) -> None:
        """Refuse a websocket from another site (cross-site hijacking) or for another host.

        The Host header must name the served address (any address when bound to all
        interfaces) and port; a browser's Origin, when sent, must be that same host.
        """
        host = request.headers.get("Host", "")
        name, _, port = host.rpartition(":")
        if not name or port != str(self.port):
            raise web.HTTPForbidden(text=f"unexpected Host {host!r}")
        name = name.strip("[]")
        bound = self.parameters.host
        if bound not in ("0.0.0.0", "::", ""):
            loopback = is_loopback(bound) and is_loopback(name)
            if name != bound and not loopback:
                raise web.HTTPForbidden(text=f"unexpected Host {host!r}")
        origin = request.headers.get("Origin")
        if origin is not None and origin not in (f"http://{host}", f"https://{host}"):
            logger.warning("refused a websocket from origin %r (served as %s)", origin, host)
            raise web.HTTPForbidden(text=f"cross-origin websocket refused: {origin!r}")

    async def _websocket(self, request: web.Request) -> web.StreamResponse:
        self._check_origin(request)
        token = request.query.get("token")
        wants_control = token is not None and self.token.matches(token)
        spectators = sum(1 for c in self._clients if not c.controller)
        # One slot is kept for the page with the token: spectators never take it.
        if len(self._clients) >= self.parameters.max_clients or (
            not wants_control and spectators >= self.parameters.max_clients - 1
        ):
            raise web.HTTPServiceUnavailable(text="too many pages")
        ws = web.WebSocketResponse(
            max_msg_size=self.parameters.max_frame_bytes, heartbeat=1.0, compress=False
        )
        await ws.prepare(request)
        client = _Client(ws)
        self._clients.add(client)
        sender = asyncio.create_task(self._send_frames(client))
        await self._send(client, self._welcome(client))
        try:
            async for msg in ws:
                if msg.type == WSMsgType.TEXT:
                    await self._receive(client, msg.data)
                elif msg.type == WSMsgType.BINARY:
                    await self._send(client, {"type": "error", "reason": "binary messages refused"})
                elif msg.type == WSMsgType.ERROR:
                    break
        finally:
            sender.cancel()
            self._clients.discard(client)
            if client is self._controller:
                self._controller = None
                clean = ws.close_code in _CLEAN_CLOSE
                reason = "page closed" if clean else f"connection dropped (code {ws.close_code})"
                self.run.controller_left(reason)
                logger.warning("controlling page left: %s", reason)
        return ws

    def _welcome(self, client: _Client) -> dict[str, Any]:
        return {
            "type": "welcome",
            "role": "controller" if client.controller else "spectator",
            "scene": self.run.session.scene(),
            "scenarios": list(self.run.session.scenarios()),
            "input_period_s": self.parameters.input_period_s,
            "max_message_bytes": self.parameters.max_message_bytes,
        }

    async def _receive(self, client: _Client, data: str) -> None:
        if not self._within_rate(client):
            return
        try:
            message = parse_client_message(data, self.parameters.max_message_bytes)
            if isinstance(message, HelloMessage):
                await self._hello(client, message)
                return
            if not client.controller:
                raise InvalidMessage("control needs the session token (say hello with it)")
            if isinstance(message, InputMessage):
                self.run.on_input(message)
            elif isinstance(message, CommandMessage):
                scene_before = (self.run.scenario, self.run.mode)
                await self.run.on_command_async(message)
                if message.action in ("reset", "set_scenario", "set_mode") or scene_before != (
                    self.run.scenario,
                    self.run.mode,
                ):
                    await self._broadcast_scene()
        except InvalidMessage as exc:
            await self._send(client, {"type": "error", "reason": str(exc)})

    async def _hello(self, client: _Client, message: HelloMessage) -> None:
        if message.token is None:
            client.controller = False
            if client is self._controller:
                self._controller = None
                self.run.controller_left("controller became a spectator")
            await self._send(client, self._welcome(client))
            return
        if not self.token.matches(message.token):
            logger.warning("a page presented a wrong token: it stays a spectator")
            raise InvalidMessage("wrong token: spectator only")
        previous = self._controller
        if previous is not None and previous is not client:
            previous.controller = False
            await self._send(previous, {"type": "demoted", "reason": "another page took control"})
        client.controller = True
        self._controller = client
        self.run.controller_joined()
        logger.info("a page took control")
        await self._send(client, self._welcome(client))

    def _within_rate(self, client: _Client) -> bool:
        now = time.monotonic()
        if now - client.window_start >= 1.0:
            client.window_start, client.window_count = now, 0
        client.window_count += 1
        if client.window_count <= self.parameters.max_messages_per_s:
            return True
        if not client.rate_warned:
            logger.warning("a page sends more than %d messages/s: dropping", client.window_count)
            client.rate_warned = True
        return False

    async def _send(self, client: _Client, payload: dict[str, Any]) -> None:
        if client.ws.closed:
            return
        with contextlib.suppress(ConnectionError, RuntimeError):
            async with client.lock:
                await client.ws.send_str(json.dumps(payload))

    async def _broadcast_scene(self) -> None:
        payload = {"type": "scene", "scene": self.run.session.scene()}
        for client in list(self._clients):
            await self._send(client, payload)

    def _broadcast(self, frame: dict[str, Any]) -> None:
        if not self._clients:
            return
        frame["type"] = "frame"
        if self.loop.statistics.frames % 20 == 0 or not self._loop_summary:
            self._loop_summary = self.loop.statistics.summary()
        frame["loop"] = self._loop_summary
        text = json.dumps(frame)
        for client in self._clients:
            queue = client.frames
            if queue.full():
                queue.get_nowait()  # the page is slow: it gets the newest frame only
            queue.put_nowait(text)

    async def _send_frames(self, client: _Client) -> None:
        while not client.ws.closed:
            text = await client.frames.get()
            try:
                async with client.lock:
                    await client.ws.send_str(text)
            except (ConnectionError, RuntimeError):
                return
