"""`cocarry serve` at start: a busy port is one clear line; nothing is reported lost before a
page connected."""

from __future__ import annotations

import logging
import socket

from cocarry.cli import main
from cocarry.web import LiveRun, NullSessionLog, WebParameters


def test_a_busy_port_is_one_line_and_leaves_no_run_folder(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        runs = tmp_path / "runs"
        assert main(["serve", "--port", str(port), "--runs", str(runs)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"cocarry: error: cannot serve on 127.0.0.1:{port}")
    assert "--port 0" in err and "Traceback" not in err
    assert not list(runs.glob("live-*"))


def test_nothing_is_lost_before_a_page_connected(session, caplog) -> None:  # type: ignore[no-untyped-def]
    now = [0.0]
    caplog.set_level(logging.INFO, logger="cocarry")
    run = LiveRun(
        session, WebParameters(input_timeout_s=0.3), lambda s, m: NullSessionLog(), lambda: now[0]
    )
    for _ in range(200):  # 2 s of wall time with no page
        now[0] += 0.01
        run.tick()
    assert not [r for r in caplog.records if "lost" in r.getMessage()]
    run.controller_joined()
    for _ in range(100):  # the page then goes silent: that is a loss
        now[0] += 0.01
        run.tick()
    assert [r for r in caplog.records if "input lost" in r.getMessage()]
