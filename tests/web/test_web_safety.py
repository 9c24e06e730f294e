"""The live server's guards (issue 12): Origin and Host, the controller's kept slot, and the
run log closed off the event loop."""

from __future__ import annotations

import threading

import aiohttp
import pytest

from cocarry.web import LiveRun, NullSessionLog, WebParameters
from cocarry.web.client_message import CommandMessage

from .test_web_server import TOKEN, receive, run_async, serving


@pytest.mark.parametrize(
    "headers",
    [
        {"Origin": "http://evil.example"},
        {"Origin": "http://127.0.0.1:1"},
        {"Host": "evil.example"},
    ],
    ids=["foreign origin", "other port", "foreign host"],
)
def test_a_websocket_from_another_site_or_for_another_host_is_refused(session, headers):
    async def main() -> None:
        async with serving(session) as (server, _), aiohttp.ClientSession() as http:
            sent = {
                k: v.replace("evil.example", f"evil.example:{server.port}") if k == "Host" else v
                for k, v in headers.items()
            }
            with pytest.raises(aiohttp.WSServerHandshakeError) as refused:
                await http.ws_connect(f"{server.url}ws", headers=sent)
            assert refused.value.status == 403
            # The page's own origin is accepted.
            ws = await http.ws_connect(
                f"{server.url}ws", headers={"Origin": f"http://127.0.0.1:{server.port}"}
            )
            assert (await receive(ws, "welcome"))["role"] == "spectator"

    run_async(main)


def test_spectators_cannot_take_the_controllers_slot(session):
    async def main() -> None:
        async with (
            serving(session, max_clients=3) as (server, _),
            aiohttp.ClientSession() as http,
        ):
            spectators = [await http.ws_connect(f"{server.url}ws") for _ in range(2)]
            for ws in spectators:
                await receive(ws, "welcome")
            with pytest.raises(aiohttp.WSServerHandshakeError) as refused:
                await http.ws_connect(f"{server.url}ws")
            assert refused.value.status == 503
            controller = await http.ws_connect(f"{server.url}ws?token={TOKEN}")
            await receive(controller, "welcome")
            await controller.send_json({"type": "hello", "token": TOKEN})
            assert (await receive(controller, "welcome"))["role"] == "controller"

    run_async(main)


class SlowLog(NullSessionLog):
    """A run log whose close takes a while (joining its parts), and says where it ran."""

    def __init__(self) -> None:
        super().__init__()
        self.closed_in: str | None = None
        self.release = threading.Event()

    def close(self) -> None:
        self.release.wait(5.0)
        self.closed_in = threading.current_thread().name


def test_reset_closes_the_old_log_off_the_event_loop_and_close_waits_for_it(session):
    logs: list[SlowLog] = []

    def factory(scenario: str, mode: str) -> SlowLog:
        logs.append(SlowLog())
        return logs[-1]

    run = LiveRun(session, WebParameters(port=0), factory)
    run.on_command(CommandMessage("reset", None))
    # The reset returned while the old log is still closing, in the closer thread.
    assert len(logs) == 2 and logs[0].closed_in is None
    run.tick()
    logs[0].release.set()
    logs[1].release.set()
    run.close()
    assert logs[0].closed_in == "close-session-logs"
    assert logs[1].closed_in == threading.current_thread().name
