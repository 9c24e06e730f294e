"""The server over real sockets (loopback only): binding, token, malformed messages, frames."""

from __future__ import annotations

import asyncio
import json
import socket
import time
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from typing import Any

import aiohttp
import pytest

from cocarry.web import LiveRun, NullSessionLog, SessionToken, WebParameters, WebServer, is_loopback

TOKEN = "test-token-0123456789"


@asynccontextmanager
async def serving(session, **overrides: Any) -> AsyncIterator[tuple[WebServer, list]]:
    logs: list[NullSessionLog] = []

    def factory(scenario: str, mode: str) -> NullSessionLog:
        logs.append(NullSessionLog())
        return logs[-1]

    parameters = WebParameters(port=0, **overrides)
    server = WebServer(LiveRun(session, parameters, factory), parameters, SessionToken(TOKEN))
    await server.start()
    try:
        yield server, logs
    finally:
        await server.stop()


async def receive(ws: aiohttp.ClientWebSocketResponse, kind: str, timeout: float = 2.0) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        msg = await ws.receive(timeout=max(deadline - time.monotonic(), 0.01))
        if msg.type != aiohttp.WSMsgType.TEXT:
            raise AssertionError(f"connection ended: {msg.type}")
        data = json.loads(msg.data)
        if data["type"] == kind:
            return data


async def wait_for(predicate: Callable[[], bool], timeout: float = 2.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("condition not met in time")
        await asyncio.sleep(0.01)


def run_async(main: Callable[[], Awaitable[None]]) -> None:
    asyncio.run(main())


def test_binds_localhost_by_default(session):
    assert WebParameters().host == "127.0.0.1"
    assert is_loopback("127.0.0.1")
    assert is_loopback("::1")
    assert is_loopback("localhost")
    assert not is_loopback("0.0.0.0")
    assert not is_loopback("192.168.1.2")

    async def main() -> None:
        async with serving(session) as (server, _):
            assert server.url.startswith("http://127.0.0.1:")
            assert TOKEN in server.control_url
            sockets = server._runner.addresses  # type: ignore[union-attr]
            assert sockets
            assert all(addr[0] == "127.0.0.1" for addr in sockets)
            hostname_ip = socket.gethostbyname(socket.gethostname())
            if not hostname_ip.startswith("127."):
                with pytest.raises(OSError, match=r"."):
                    socket.create_connection((hostname_ip, server.port), timeout=0.5).close()

    run_async(main)


def test_page_and_assets_are_served_locally(session):
    async def main() -> None:
        async with serving(session) as (server, _), aiohttp.ClientSession() as http:
            async with http.get(server.url) as response:
                html = await response.text()
                assert response.status == 200
                assert "default-src 'self'" in response.headers["Content-Security-Policy"]
            assert "/static/app.js" in html
            assert "http" not in html.replace("http-equiv", "")
            for name in ("app.js", "style.css"):
                async with http.get(f"{server.url}static/{name}") as response:
                    assert response.status == 200
            async with http.get(f"{server.url}static/..%2Fweb_server.py") as response:
                assert response.status == 404

    run_async(main)


def test_spectator_watches_but_cannot_control(session):
    async def main() -> None:
        async with serving(session) as (server, _), aiohttp.ClientSession() as http:
            ws = await http.ws_connect(f"{server.url}ws")
            welcome = await receive(ws, "welcome")
            assert welcome["role"] == "spectator"
            assert welcome["scenarios"] == ["corridor", "two_doors"]
            frame = await receive(ws, "frame")
            assert frame["running"] is False
            await ws.send_json({"type": "command", "action": "start"})
            error = await receive(ws, "error")
            assert "token" in error["reason"]
            await ws.send_json({"type": "input", "keys": ["ArrowUp"]})
            await receive(ws, "error")
            await ws.send_json({"type": "hello", "token": "wrong"})
            assert "wrong token" in (await receive(ws, "error"))["reason"]
            await ws.send_json({"type": "command", "action": "start"})
            await receive(ws, "error")
            await asyncio.sleep(0.1)
            assert not server.run.running
            assert session.steps == 0

    run_async(main)


def test_token_gives_control(session):
    async def main() -> None:
        async with serving(session) as (server, _), aiohttp.ClientSession() as http:
            ws = await http.ws_connect(f"{server.url}ws")
            await receive(ws, "welcome")
            await ws.send_json({"type": "hello", "token": TOKEN})
            assert (await receive(ws, "welcome"))["role"] == "controller"
            await ws.send_json({"type": "command", "action": "start"})
            await ws.send_json({"type": "input", "keys": ["ArrowUp"]})
            await wait_for(lambda: session.x > 0.05)
            frame = await receive(ws, "frame")
            assert frame["running"]
            assert frame["input_connected"]
            assert frame["pressed"] == ["up"]

    run_async(main)


def test_second_controller_takes_over_and_first_is_demoted(session):
    async def main() -> None:
        async with serving(session) as (server, _), aiohttp.ClientSession() as http:
            first = await http.ws_connect(f"{server.url}ws")
            await first.send_json({"type": "hello", "token": TOKEN})
            await receive(first, "welcome")
            await receive(first, "welcome")
            second = await http.ws_connect(f"{server.url}ws")
            await second.send_json({"type": "hello", "token": TOKEN})
            assert (await receive(first, "demoted"))["reason"]
            await first.send_json({"type": "command", "action": "start"})
            assert "token" in (await receive(first, "error"))["reason"]
            assert not server.run.running

    run_async(main)


MALFORMED = [
    "not json",
    "[]",
    '{"type": "input", "keys": "ArrowUp"}',
    '{"type": "command", "action": "rm -rf"}',
    '{"type": "input", "keys": ["ArrowUp"], "extra": 1}',
    json.dumps({"type": "input", "keys": ["x" * 10] * 500}),  # ~7 kB > 4096 B
]


def test_malformed_and_oversized_messages_do_not_affect_the_run(session):
    async def main() -> None:
        async with serving(session) as (server, logs), aiohttp.ClientSession() as http:
            ws = await http.ws_connect(f"{server.url}ws")
            await ws.send_json({"type": "hello", "token": TOKEN})
            await ws.send_json({"type": "command", "action": "start"})
            await ws.send_json({"type": "input", "keys": ["ArrowUp"]})
            await wait_for(lambda: session.steps > 20)
            for raw in MALFORMED:
                await ws.send_str(raw)
                assert (await receive(ws, "error"))["reason"]
            await ws.send_bytes(b"\x00\x01")
            assert "binary" in (await receive(ws, "error"))["reason"]
            steps = session.steps
            await wait_for(lambda: session.steps > steps + 40)
            assert server.run.running
            assert all(s.pressed == session.states[-1].pressed for s in session.states[20:])
            assert not [e for e in logs[-1].events if e[1] == "input_lost"]

    run_async(main)


def test_huge_frame_closes_only_that_connection(session):
    async def main() -> None:
        async with serving(session) as (server, _), aiohttp.ClientSession() as http:
            watcher = await http.ws_connect(f"{server.url}ws")
            attacker = await http.ws_connect(f"{server.url}ws")
            await attacker.send_str("x" * 100_000)
            msg = await attacker.receive(timeout=2.0)
            while msg.type == aiohttp.WSMsgType.TEXT:
                msg = await attacker.receive(timeout=2.0)
            assert msg.type in (aiohttp.WSMsgType.CLOSE, aiohttp.WSMsgType.CLOSED)
            await receive(watcher, "frame")
            await receive(watcher, "frame")

    run_async(main)


def test_closing_the_controlling_page_stops_the_robot(session):
    async def main() -> None:
        async with serving(session) as (server, logs), aiohttp.ClientSession() as http:
            ws = await http.ws_connect(f"{server.url}ws")
            await ws.send_json({"type": "hello", "token": TOKEN})
            await ws.send_json({"type": "command", "action": "start"})
            await ws.send_json({"type": "input", "keys": ["ArrowUp"]})
            await wait_for(lambda: session.x > 0.02)
            await ws.close()
            await wait_for(lambda: bool(session.states) and not session.states[-1].connected)
            x = session.x
            await asyncio.sleep(0.1)
            assert session.x == x
            lost = [e for e in logs[-1].events if e[1] == "input_lost"]
            assert len(lost) == 1
            assert lost[0][2] == "page closed"

    run_async(main)


def test_silent_controller_times_out(session):
    async def main() -> None:
        fast = {"input_timeout_s": 0.2, "input_period_s": 0.05}
        async with serving(session, **fast) as (server, logs), aiohttp.ClientSession() as http:
            ws = await http.ws_connect(f"{server.url}ws")
            await ws.send_json({"type": "hello", "token": TOKEN})
            await ws.send_json({"type": "command", "action": "start"})
            await ws.send_json({"type": "input", "keys": ["ArrowUp"]})
            await wait_for(lambda: any(e[1] == "input_lost" for e in logs[-1].events))
            lost = [e for e in logs[-1].events if e[1] == "input_lost"]
            assert lost[0][2] == "no message within the timeout"
            assert not session.states[-1].connected

    run_async(main)


def test_frames_stream_at_30_fps_or_more(session):
    async def main() -> None:
        async with serving(session) as (server, _), aiohttp.ClientSession() as http:
            ws = await http.ws_connect(f"{server.url}ws")
            await receive(ws, "frame")
            start = time.monotonic()
            count = 0
            while time.monotonic() - start < 1.0:
                await receive(ws, "frame")
                count += 1
            assert count >= 30

    run_async(main)
