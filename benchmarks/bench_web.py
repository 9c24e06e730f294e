"""Does `cocarry serve` hold real time while streaming? Loop budget used and frames received.

Runs the web server in-process on loopback with the dyad simulator (two_doors, pilot mode),
one controlling client (a Python websocket client sending the d-pad state every 0.1 s, as
the page does) and spectators, for a few seconds of wall time, then prints:
- the control loop's time budget used per tick (work / 5 ms period): mean, p99, max;
- ticks that overran the period, ticks that started more than a period late;
- simulated time over wall time (1.0 = real time);
- frames per second received by each client.

Usage: uv run python benchmarks/bench_web.py [--seconds 10] [--spectators 2]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import multiprocessing
import time

import aiohttp

from cocarry.web import (
    DyadSession,
    LiveRun,
    LoopStatistics,
    SessionToken,
    WebParameters,
    WebServer,
)
from machine_load import print_machine_load


async def _client(url: str, token: str | None, seconds: float, counts: list[int]) -> None:
    async with aiohttp.ClientSession() as http, http.ws_connect(url) as ws:
        if token is not None:
            await ws.send_json({"type": "hello", "token": token})
            await ws.send_json({"type": "command", "action": "start"})
        index = len(counts)
        counts.append(0)
        start = time.monotonic()
        next_input = start
        while time.monotonic() - start < seconds:
            if token is not None and time.monotonic() >= next_input:
                await ws.send_json({"type": "input", "keys": ["ArrowUp"], "connected": True})
                next_input += 0.1
            try:
                msg = await ws.receive(timeout=0.05)
            except TimeoutError:
                continue
            if msg.type == aiohttp.WSMsgType.TEXT and json.loads(msg.data)["type"] == "frame":
                counts[index] += 1


def _clients_process(url: str, token: str, seconds: float, spectators: int, results) -> None:
    async def both() -> list[int]:
        counts: list[int] = []
        await asyncio.gather(
            _client(url, token, seconds, counts),
            *(_client(url, None, seconds, counts) for _ in range(spectators)),
        )
        return counts

    results.put(asyncio.run(both()))


async def _bench(seconds: float, spectators: int) -> dict[str, float]:
    parameters = WebParameters(port=0)
    run = LiveRun(DyadSession(), parameters)
    token = SessionToken()
    server = WebServer(run, parameters, token)
    await server.start()
    url = f"{server.url}ws"
    # The clients run in another process, as a browser would: they do not share the loop.
    context = multiprocessing.get_context("spawn")
    results = context.Queue()
    process = context.Process(
        target=_clients_process, args=(url, token.value, seconds, spectators, results)
    )
    process.start()
    while not run.running:  # the client process starts and says start
        await asyncio.sleep(0.01)
    await asyncio.sleep(1.0)  # warm-up: the first ticks of a run are not the steady state
    server.loop.statistics = LoopStatistics(run.session.period_s, window=100_000)
    sim0, wall0 = run.session.time_s, time.perf_counter()
    while process.is_alive() and results.empty():
        await asyncio.sleep(0.05)
    wall = time.perf_counter() - wall0
    sim_time = run.session.time_s - sim0
    counts: list[int] = results.get(timeout=5.0)
    process.join(5.0)
    summary = server.loop.statistics.summary()
    await server.stop()
    out = dict(summary)
    out["realtime_factor"] = sim_time / wall
    out["fps_controller"] = counts[0] / seconds
    out["fps_spectator_min"] = min(counts[1:], default=counts[0]) / seconds
    return out


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--spectators", type=int, default=2)
    parser.add_argument("--quick", action="store_true", help="3 s")
    args = parser.parse_args(argv)
    if args.quick:
        args.seconds = 3.0
    print_machine_load()
    result = asyncio.run(_bench(args.seconds, args.spectators))
    print(f"bench_web: {args.seconds:.0f} s, 1 controller + {args.spectators} spectators, 200 Hz")
    print(
        f"  loop budget used per tick: mean {100 * result['budget_mean']:.1f} %, "
        f"p99 {100 * result['budget_p99']:.1f} %, max {100 * result['budget_max']:.1f} % "
        "(of the 5 ms period, after 1 s of warm-up)"
    )
    print(
        f"  overruns {result['overruns']:.0f}, late ticks {result['late_ticks']:.0f} "
        f"of {result['ticks']:.0f}; lateness p99 {1e3 * result['lateness_p99_s']:.2f} ms"
    )
    print(f"  simulated / wall time: {result['realtime_factor']:.3f}")
    print(
        f"  frames received: controller {result['fps_controller']:.1f} /s, "
        f"slowest spectator {result['fps_spectator_min']:.1f} /s"
    )
    print_machine_load()
    return result


if __name__ == "__main__":
    main()
