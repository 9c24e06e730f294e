import logging

import pytest

from cocarry.devices import Button
from cocarry.web import (
    CommandMessage,
    InputMessage,
    InvalidMessage,
    LiveRun,
    NullSessionLog,
    WebParameters,
)
from cocarry.web.unlogged_run import UnloggedRun


class FakeClock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


@pytest.fixture
def logs() -> list[NullSessionLog]:
    return []


@pytest.fixture
def clock() -> FakeClock:
    return FakeClock()


@pytest.fixture
def run(session, logs, clock) -> LiveRun:
    def factory(scenario: str, mode: str) -> NullSessionLog:
        logs.append(NullSessionLog())
        return logs[-1]

    return LiveRun(session, WebParameters(input_timeout_s=0.3), factory, clock)


def tick(run: LiveRun, clock: FakeClock, n: int = 1) -> None:
    for _ in range(n):
        run.tick()
        clock.now += run.session.period_s


def test_starts_paused_and_steps_only_when_running(run, session, clock):
    tick(run, clock, 10)
    assert session.steps == 0
    run.controller_joined()
    run.on_command(CommandMessage("start", None))
    tick(run, clock, 10)
    assert session.steps == 10
    run.on_command(CommandMessage("pause", None))
    tick(run, clock, 10)
    assert session.steps == 10


def test_input_reaches_the_session(run, session, clock):
    run.controller_joined()
    run.on_command(CommandMessage("start", None))
    run.on_input(InputMessage(("ArrowUp",), True))
    tick(run, clock)
    assert session.states[-1].pressed == {Button.UP}
    assert session.states[-1].connected


def test_no_controller_means_disconnected(run, session, clock):
    run.on_command(CommandMessage("start", None))
    tick(run, clock)
    assert not session.states[-1].connected


@pytest.mark.parametrize(
    ("lose", "reason"),
    [
        (lambda run: run.controller_left("page closed"), "page closed"),
        (lambda run: run.controller_left("connection dropped (code 1006)"), "connection dropped"),
        (lambda run: run.on_input(InputMessage((), False)), "gamepad unplugged"),
        (None, "no message within the timeout"),
    ],
)
def test_input_loss_stops_and_is_logged_once(run, session, clock, logs, caplog, lose, reason):
    caplog.set_level(logging.INFO, logger="cocarry.web.live_run")
    run.controller_joined()
    run.on_command(CommandMessage("start", None))
    for _ in range(10):  # heartbeats every 0.1 s keep it alive
        run.on_input(InputMessage(("ArrowUp",), True))
        tick(run, clock, 20)
    assert all(s.connected for s in session.states)
    if lose is not None:
        lose(run)
    tick(run, clock, 200)  # 1 s without messages
    assert not session.states[-1].connected
    assert session.states[-1].pressed == frozenset()
    lost = [e for e in logs[-1].events if e[1] == "input_lost"]
    assert len(lost) == 1
    assert lost[0][2].startswith(reason)
    assert run.frame()["input_connected"] is False
    assert (
        len(
            [
                r
                for r in caplog.records
                if r.name == "cocarry.web.live_run" and "lost" in r.getMessage()
            ]
        )
        == 1
    )


def test_recovery_after_timeout(run, session, clock, logs):
    run.controller_joined()
    run.on_command(CommandMessage("start", None))
    tick(run, clock, 100)
    assert not session.states[-1].connected
    run.on_input(InputMessage(("ArrowUp",), True))
    tick(run, clock)
    assert session.states[-1].pressed == {Button.UP}
    kinds = [e[1] for e in logs[-1].events]
    assert kinds == ["start", "input_recovered", "input_lost", "input_recovered"]


def test_leadership_key_toggles_on_press_edge(run, session, clock):
    run.controller_joined()
    run.on_command(CommandMessage("start", None))
    assert session.robot_leads
    run.on_input(InputMessage(("l",), True))
    tick(run, clock, 5)  # held: toggles once
    assert not session.robot_leads
    run.on_input(InputMessage((), True))
    tick(run, clock)
    run.on_input(InputMessage(("L",), True))
    run.on_input(InputMessage((), True))  # a tap inside one tick still counts
    tick(run, clock)
    assert session.robot_leads


def test_lead_commands_and_role_events(run, session, logs):
    run.on_command(CommandMessage("give_lead", None))
    run.on_command(CommandMessage("give_lead", None))
    assert not session.robot_leads
    run.on_command(CommandMessage("take_lead", None))
    assert session.robot_leads
    assert [e[1:] for e in logs[-1].events] == [("role", "follower"), ("role", "leader")]


def test_reset_mode_and_scenario_reload_with_a_new_log(run, session, logs, clock):
    run.controller_joined()
    run.on_command(CommandMessage("start", None))
    tick(run, clock, 10)
    run.on_command(CommandMessage("set_mode", "partner"))
    assert (run.mode, run.running, session.steps) == ("partner", False, 0)
    run.on_command(CommandMessage("set_scenario", "two_doors"))
    run.on_command(CommandMessage("reset", None))
    assert session.loads[-1] == ("two_doors", "partner")
    assert len(logs) == 4
    with pytest.raises(InvalidMessage, match="unknown scenario"):
        run.on_command(CommandMessage("set_scenario", "moon"))
    assert run.scenario == "two_doors"


def test_a_run_that_cannot_be_logged_says_why_on_the_pages(session, clock):
    run = LiveRun(session, WebParameters(), lambda s, m: UnloggedRun("disk full"), clock)
    run.on_command(CommandMessage("start", None))
    tick(run, clock, 5)
    assert session.steps == 5  # the run goes on
    assert run.frame()["log_error"] == "disk full"


def test_a_logged_run_has_no_log_error(run):
    assert run.frame()["log_error"] == ""
