"""The ``force_drift`` fault kind: validated like the others, and what it injects."""

from __future__ import annotations

import math

import pytest

from cocarry.cli import main
from cocarry.scenario import load_scenario, scenario_path
from cocarry.scenario.fault import Fault
from cocarry.simulation.fault_injector import FaultInjector

STRAIGHT = scenario_path("straight_walk").read_text()

BAD = [
    ("drift without value", '[[faults]]\nkind = "force_drift"\n', "faults[0].value"),
    (
        "drift beyond 1000 N",
        '[[faults]]\nkind = "force_drift"\nvalue = 5000.0\n',
        "faults[0].value",
    ),
    (
        "drift of a text value",
        '[[faults]]\nkind = "force_drift"\nvalue = "slow"\n',
        "faults[0].value",
    ),
    (
        "drift on an unknown axis",
        '[[faults]]\nkind = "force_drift"\nvalue = 30.0\naxis = "w"\n',
        "faults[0].axis",
    ),
    (
        "drift of zero duration",
        '[[faults]]\nkind = "force_drift"\nvalue = 30.0\nduration_s = 0.0\n',
        "faults[0].duration_s",
    ),
    (
        "drift after the end",
        '[[faults]]\nkind = "force_drift"\nvalue = 30.0\nstart_s = 40.0\n',
        "faults[0].start_s",
    ),
]


@pytest.mark.parametrize(("case", "fault", "key"), BAD, ids=[b[0] for b in BAD])
def test_a_bad_drift_is_one_line_naming_the_key(tmp_path, capsys, case, fault, key):
    path = tmp_path / "bad.toml"
    path.write_text(STRAIGHT + fault)
    status = main(["run", str(path), "-q", "--no-figures", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert status == 2, err
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert key in lines[0], err
    assert "bad.toml" in lines[0], err


def test_a_drift_file_loads(tmp_path):
    path = tmp_path / "drift.toml"
    path.write_text(
        STRAIGHT + '[[faults]]\nkind = "force_drift"\nstart_s = 6.0\nduration_s = 20.0\n'
        'value = -30.0\naxis = "y"\n'
    )
    (fault,) = load_scenario(path).faults
    assert (fault.kind, fault.start_s, fault.duration_s, fault.value, fault.axis) == (
        "force_drift",
        6.0,
        20.0,
        -30.0,
        "y",
    )


def test_the_drift_ramps_then_stays():
    fault = Fault("force_drift", 6.0, 20.0, 30.0, "y")
    injector = FaultInjector([fault])
    wrench = [1.0, 2.0, 98.0, 0.5]
    assert injector.raw_wrench(5.99, wrench) == wrench
    assert injector.raw_wrench(16.0, wrench)[1] == pytest.approx(2.0 + 15.0)
    # the offset stays once the drift has stopped growing (no step back)
    for t in (26.0, 30.0, 300.0):
        out = injector.raw_wrench(t, wrench)
        assert out[1] == pytest.approx(32.0)
        assert out[0] == 1.0 and out[2] == 98.0 and out[3] == 0.5
    assert math.isclose(fault.drift_n(11.0), 7.5)


def test_the_shipped_drift_scenario_loads():
    scenario = load_scenario("sensor_drift")
    kinds = [f.kind for f in scenario.faults]
    assert kinds == ["force_drift"]
    (fault,) = scenario.faults
    assert fault.value is not None and abs(fault.value) / fault.duration_s <= 2.0  # slow
