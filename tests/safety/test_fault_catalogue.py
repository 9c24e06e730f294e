"""The fault catalogue of issue 12, one row per case.

Bad input (files, keys, arguments): the CLI prints one line naming the file, key or argument
and what is allowed, exits with status 2, and shows no traceback. Faults at run time (the
``[[faults]]`` kinds, on the dyad): the run ends cleanly, the hands stay within the safety
supervisor's limits, and the intervention is in the log.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from cocarry.cli import main
from cocarry.runner import simulate
from cocarry.scenario import load_scenario, scenario_path
from cocarry.scenario.fault import Fault
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.faulty_solver import FaultySolver

TWO_DOORS = scenario_path("two_doors").read_text()
STRAIGHT = scenario_path("straight_walk").read_text()

# An enclosed room around the start: no door out.
BOX = """
[[walls]]
start = [-1.5, -1.5]
end = [3.0, -1.5]
[[walls]]
start = [3.0, -1.5]
end = [3.0, 1.5]
[[walls]]
start = [3.0, 1.5]
end = [-1.5, 1.5]
[[walls]]
start = [-1.5, 1.5]
end = [-1.5, -1.5]
"""

#: (case, file text or None, CLI arguments ({file} is the file), words the error must hold)
ERRORS = [
    ("non-UTF-8 file", b"\xff\xfe name = 1", ["run", "{file}"], "not a text file"),
    ("binary file", b"\x00\x01\x02\x03", ["run", "{file}"], "not valid TOML"),
    ("missing file", None, ["run", "{dir}/nothing.toml"], "no such scenario file"),
    ("unknown scenario", None, ["run", "no_such_scenario"], "unknown scenario"),
    ("negative seed", None, ["run", "two_doors", "--seed", "-1"], "--seed"),
    ("seed not a number", None, ["run", "two_doors", "--seed", "x"], "--seed"),
    ("zero partners", None, ["evaluate", "two_doors", "--partners", "0"], "--partners"),
    (
        "unknown key",
        TWO_DOORS.replace("duration_s = 50.0", "duration_s = 50.0\nspeed = 3"),
        ["run", "{file}"],
        "speed",
    ),
    (
        "intention at 1e9 m/s",
        STRAIGHT.replace("velocity = [0.3, 0.0, 0.0]", "velocity = [1e9, 0.0, 0.0]"),
        ["run", "{file}"],
        "intention[1].velocity",
    ),
    (
        "goal straddling a wall",
        TWO_DOORS.replace("min_corner = [2.0, 2.3]", "min_corner = [2.0, 1.0]"),
        ["run", "{file}"],
        "no wall crosses",
    ),
    (
        "goal no table can reach",
        STRAIGHT + BOX,
        ["run", "{file}"],
        "can reach",
    ),
    (
        "infinite until",
        TWO_DOORS.replace('until = "t >= 20.0"', 'until = "t >= 1e999"'),
        ["run", "{file}"],
        "finite",
    ),
    (
        "until beyond the run",
        TWO_DOORS.replace('until = "t >= 20.0"', 'until = "t >= 1000"'),
        ["run", "{file}"],
        "roles.operator[0].until",
    ),
    (
        "missing until",
        TWO_DOORS.replace('until = "t >= 20.0"\n', "", 1),
        ["run", "{file}"],
        "roles.operator[0].until",
    ),
    (
        "run shorter than the start-up",
        STRAIGHT.replace("duration_s = 30.0", "duration_s = 1.0"),
        ["run", "{file}"],
        "duration_s",
    ),
    (
        "unknown fault kind",
        STRAIGHT + '[[faults]]\nkind = "meteor"\n',
        ["run", "{file}"],
        "faults[0].kind",
    ),
    (
        "spike without value",
        STRAIGHT + '[[faults]]\nkind = "force_spike"\n',
        ["run", "{file}"],
        "faults[0].value",
    ),
    (
        "value for a fault that takes none",
        STRAIGHT + '[[faults]]\nkind = "force_nan"\nvalue = 3.0\n',
        ["run", "{file}"],
        "no value",
    ),
    (
        "fault after the end",
        STRAIGHT + '[[faults]]\nkind = "force_nan"\nstart_s = 99.0\n',
        ["run", "{file}"],
        "faults[0].start_s",
    ),
    (
        "fault of negative duration",
        STRAIGHT + '[[faults]]\nkind = "force_nan"\nduration_s = -1.0\n',
        ["run", "{file}"],
        "faults[0].duration_s",
    ),
    (
        "reach limits crossed",
        STRAIGHT + "[safety]\nreach_max_m = 0.3\n",
        ["run", "{file}"],
        "reach_max_m",
    ),
    (
        "robot sequence beyond its legs",
        'name = "s"\nduration_s = 10.0\n[roles]\ninitial = "standalone"\n'
        '[[roles.sequence]]\nprimitive = "walk"\ntemplate = [5.0, 0.0, 0.0]\n',
        ["run", "{file}"],
        "roles.sequence[0].template",
    ),
    ("plot of a text file", b"hello", ["plot", "{file}"], "not a readable"),
]


@pytest.mark.parametrize(("case", "text", "argv", "expected"), ERRORS, ids=[e[0] for e in ERRORS])
def test_bad_input_is_one_clear_line_with_status_2(tmp_path, capsys, case, text, argv, expected):
    path = tmp_path / ("bad.parquet" if argv[0] == "plot" else "bad.toml")
    if text is not None:
        path.write_bytes(text if isinstance(text, bytes) else text.encode())
    args = [a.format(file=path, dir=tmp_path) for a in argv]
    out_dir = tmp_path / "out"
    if args[0] in ("run", "evaluate"):
        args += ["-q", "--no-figures", "--out", str(out_dir)]
    try:
        status = main(args)
    except SystemExit as exc:  # argparse's own errors
        status = exc.code
    err = capsys.readouterr().err
    assert status == 2, err
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip() and not line.startswith("usage")]
    lines = [line for line in lines if not line.startswith(" ")]
    assert len(lines) == 1, err
    assert expected in lines[0], err
    assert not out_dir.exists() or not any(out_dir.iterdir())


def test_debug_shows_the_traceback(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_bytes(b"\xff\xfe")
    from cocarry.errors import ScenarioError

    with pytest.raises(ScenarioError):
        main(["--debug", "run", str(path), "-q"])


# ---------------------------------------------------------------------------- run-time faults
BASE = load_scenario("straight_walk")
#: (kind, value, flag column that must show the intervention, partner pulls on a held robot)
FAULTS = [
    ("force_nan", None, "sensor_nan", True),
    ("force_dropout", None, "sensor_dropout", True),
    ("force_spike", 500.0, "sensor_spike", False),
    ("force_bias", 30.0, "sensor_bias", False),
    ("force_stuck", None, "sensor_stuck", True),
    ("walking_solver_failure", None, "walking_failure", True),
    ("partner_freeze", None, None, True),
    ("partner_release", None, "partner_released", True),
]


def _run(faults, scenario=BASE, duration=12.0):
    s = dataclasses.replace(scenario, faults=tuple(faults), duration_s=duration)
    return simulate(s)


def _check_limits(frame, scenario):
    p = scenario.safety
    speed = np.hypot(frame.dX_x, frame.dX_y)
    assert speed.max() <= p.max_speed_m_s + 1e-9
    accel = np.hypot(np.diff(frame.dX_x), np.diff(frame.dX_y)) / scenario.control.period_s
    assert accel.max() <= p.max_acceleration_m_s2 * 1.001
    assert np.abs(frame.dX_yaw).max() <= p.max_yaw_rate_rad_s + 1e-9
    assert frame.reach.max() <= p.reach_max_m + 0.01
    assert np.isfinite(frame[["X_x", "X_y", "X_z", "X_yaw"]].to_numpy()).all()
    hands = np.hypot(np.diff(frame.hands_x), np.diff(frame.hands_y)) / scenario.control.period_s
    assert hands.max() <= p.max_speed_m_s + 1e-6


@pytest.mark.parametrize(("kind", "value", "flag", "held"), FAULTS, ids=[f[0] for f in FAULTS])
def test_every_fault_kind_is_detected_and_the_hands_stay_within_limits(kind, value, flag, held):
    duration = {"force_bias": 60.0, "force_spike": 0.1, "partner_freeze": 2.0}.get(kind, 0.5)
    result = _run([Fault(kind=kind, start_s=5.0, duration_s=duration, value=value)])
    frame = result.frame
    _check_limits(frame, BASE)
    if flag is not None:
        assert frame[flag].max() > 0, f"{flag} never set"
    else:  # the partner froze: the robot slows down with them
        late = frame[(frame.t > 6.5) & (frame.t < 7.0)]
        assert np.hypot(late.dX_x, late.dX_y).max() < 0.3  # 0.34 m/s before
    if kind == "walking_solver_failure":
        assert frame.safety_mode.max() == 3  # a safe stop
    force = np.hypot(frame.Ftrue_x, frame.Ftrue_y)
    if held:
        # The robot adds no push: what it feels is the partner's own pull (at most its limit).
        assert force.max() <= BASE.human.force_limit_n + 15.0
    else:
        assert force.max() <= BASE.safety.force_limit_n
    if kind == "walking_solver_failure":
        assert frame.t.iloc[-1] >= 11.9 or "safe stop" in result.summary["failure"]
    else:
        assert result.summary["failure"] is None and frame.t.iloc[-1] >= 11.9


def test_without_the_supervisor_a_spike_throws_the_hands():
    # The paper's scheme (safety off) is unchanged: the spike goes straight into the hands.
    off = dataclasses.replace(BASE, safety=dataclasses.replace(BASE.safety, enabled=False))
    result = _run([Fault(kind="force_spike", start_s=5.0, duration_s=0.1, value=500.0)], off)
    assert np.hypot(result.frame.dX_x, result.frame.dX_y).max() > 1.0


def test_a_lasting_walking_failure_ends_in_a_logged_safe_stop():
    fault = Fault(kind="walking_solver_failure", start_s=5.0, duration_s=100.0)
    result = _run([fault], duration=20.0)
    frame = result.frame
    assert result.summary["success"] is False
    assert "safe stop" in result.summary["failure"]
    # Ends once the failure has lasted safe_stop_end_s.
    assert frame.t.iloc[-1] < 5.0 + BASE.safety.safe_stop_end_s + 1.0
    _check_limits(frame, BASE)


def test_input_loss_while_leading_is_logged_and_the_robot_stops():
    scenario = load_scenario("two_doors")
    fault = Fault(kind="input_loss", start_s=25.0, duration_s=2.0)
    s = dataclasses.replace(scenario, faults=(fault,), duration_s=28.0)
    frame = simulate(s).frame
    lost = frame[frame.input_lost > 0]
    assert len(lost) > 0
    late = frame[(frame.t > 26.0) & (frame.t < 27.0)]
    assert np.hypot(late.dXd_x, late.dXd_y).max() < 0.05  # Stop: Xd at rest
    _check_limits(frame, scenario)


@pytest.mark.parametrize(
    "fault",
    [
        Fault(kind="force_spike", start_s=8.0, duration_s=0.1, value=500.0, axis="x"),
        Fault(kind="force_bias", start_s=8.0, duration_s=100.0, value=30.0, axis="y"),
    ],
    ids=["spike 500 N", "bias 30 N"],
)
def test_spike_and_bias_on_the_two_door_run_hit_no_wall(fault):
    scenario = load_scenario("two_doors")
    result = simulate(dataclasses.replace(scenario, faults=(fault,)))
    assert result.summary["collisions"] == 0
    assert result.summary["success"]
    _check_limits(result.frame, scenario)
    force = np.hypot(result.frame.Ftrue_x, result.frame.Ftrue_y)
    assert force.max() <= scenario.safety.force_limit_n


def test_the_shipped_fault_scenario_exercises_every_kind_within_the_limits(tmp_path: Path):
    from cocarry.scenario.fault import FAULT_KINDS

    scenario = load_scenario("faults")
    # A slow drift has its own scenario (it lasts to the end of a run: sensor_drift).
    drift = load_scenario("sensor_drift")
    assert {f.kind for f in scenario.faults} | {f.kind for f in drift.faults} == set(FAULT_KINDS)
    result = simulate(scenario)
    frame = result.frame
    _check_limits(frame, scenario)
    for flag in ("sensor_nan", "sensor_dropout", "sensor_stuck", "sensor_spike", "sensor_bias"):
        assert frame[flag].max() > 0, flag
    for flag in ("partner_released", "walking_failure", "input_lost"):
        assert frame[flag].max() > 0, flag
    assert result.summary["failure"] is None and frame.t.iloc[-1] > 45.0


class RaisingSolver(FaultySolver):
    """A solver that raises a foreign error (not the project's own) from 5 s on."""

    def solve(self, *args, **kwargs):  # type: ignore[override]
        if self.failing():
            raise RuntimeError("segmentation of the solver's workspace")
        return self.inner.solve(*args, **kwargs)


def test_a_solver_raising_a_foreign_error_ends_in_a_logged_safe_stop():
    scenario = dataclasses.replace(BASE, duration_s=12.0)
    sim = DyadSimulator(scenario)
    assert sim.walker is not None
    sim.walker.mpc.solver = RaisingSolver(sim.walker.mpc.solver, lambda: sim.time_s >= 5.0)
    sim.run()
    frame = sim.frame()
    assert sim.failure is not None and "safe stop" in sim.failure
    assert frame.walking_failure.max() == 1
    _check_limits(frame, scenario)
