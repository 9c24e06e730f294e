import numpy as np
import pytest

from cocarry.devices import Button, JoystickState
from cocarry.errors import CocarryError
from cocarry.web.dyad_session import DyadSession

UP = JoystickState(frozenset({Button.UP}))
LEAD = JoystickState(frozenset({Button.LEADERSHIP}))


def run(session: DyadSession, state: JoystickState, seconds: float) -> None:
    for _ in range(round(seconds / session.period_s)):
        session.step(state)


def test_pilot_mode_leads_with_the_dpad():
    session = DyadSession()
    assert session.robot_leads
    run(session, JoystickState(), 3.0)
    run(session, UP, 4.0)
    frame = session.frame()
    assert frame["primitive"] == "walk"
    assert frame["role"] == "leader"
    assert frame["velocity_frontal"] > 0.2
    assert frame["footsteps"]
    row = session.telemetry()
    assert row["planner"] == "joystick"
    assert row["X_x"] > 0.5


def test_pilot_input_lost_means_stop():
    session = DyadSession()
    run(session, UP, 6.0)
    run(session, JoystickState(connected=False), 4.0)
    frame = session.frame()
    assert frame["primitive"] == "stop"
    assert abs(frame["velocity_frontal"]) < 0.05


def test_leadership_key_hands_the_lead_to_the_partner():
    session = DyadSession()
    run(session, JoystickState(), 3.0)
    run(session, LEAD, 0.1)
    assert not session.robot_leads
    assert session.frame()["leader"] == "human"


def test_partner_mode_robot_follows_the_persons_intention():
    session = DyadSession()
    session.load("two_doors", "partner")
    assert not session.robot_leads
    run(session, JoystickState(), 3.0)
    run(session, UP, 8.0)
    frame = session.frame()
    assert frame["human_intent"] == "walk"
    assert frame["role"] == "follower"
    assert frame["velocity_frontal"] > 0.15  # the robot follows the person's intention
    assert frame["intention"].startswith("walk")  # what the robot believes
    assert np.isfinite(frame["force_human_frontal"])
    with pytest.raises(CocarryError, match="partner mode"):
        session.set_robot_leads(True)


def test_scene_and_unknown_scenario():
    session = DyadSession()
    scene = session.scene()
    assert scene["walls"]
    assert {d["name"] for d in scene["doors"]} == {"door 1", "door 2"}
    with pytest.raises(CocarryError):
        session.load("moon", "pilot")
    with pytest.raises(CocarryError):
        session.load("two_doors", "god")


def test_a_long_live_run_keeps_a_bounded_log_in_memory():
    # The live run's log is the session log's; the simulator's own keeps its latest rows only
    # (a whole run in memory grew without bound, and freeing it stalled a Reset).
    session = DyadSession()
    run(session, UP, 6.0)
    recorder = session.sim.recorder
    assert recorder.rows == round(6.0 / session.period_s)
    assert recorder.rows - recorder.first_row < 2 * recorder.window_rows < recorder.rows
    assert session.telemetry()["t"] == pytest.approx(recorder.row(-1)[0][0])
    assert session.frame()["primitive"] == "walk"
