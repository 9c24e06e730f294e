"""The notch filter at the step frequencies on the force the planners read."""

import math

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.scenario.builders import build_controller
from cocarry.scenario.scenario import Scenario
from cocarry.sensing import GaitForceFilter, GaitForceParameters

DT = 0.005
ON = GaitForceParameters(enabled=True, step_period_s=0.8)


def _gain(frequency_hz, channel=0, signal="force"):
    f = GaitForceFilter(ON, DT)
    t = np.arange(0.0, 30.0, DT)
    out = []
    for ti in t:
        x = np.zeros(4)
        x[channel] = math.sin(2 * math.pi * frequency_hz * ti)
        force, velocity = f.step(x, np.zeros(4)) if signal == "force" else f.step(np.zeros(4), x)
        out.append((force if signal == "force" else velocity)[channel])
    return np.abs(np.array(out)[-int(5.0 / DT) :]).max()


@pytest.mark.parametrize("frequency", [0.625, 1.25])
def test_the_gait_frequencies_are_removed(frequency):
    assert _gain(frequency) < 0.01
    assert _gain(frequency, channel=1) < 0.01
    assert _gain(frequency, channel=3) < 0.01
    assert _gain(frequency, channel=0, signal="velocity") < 0.01
    assert _gain(frequency, channel=3, signal="velocity") < 0.01


def test_slow_cues_and_constants_pass_and_fz_is_untouched():
    assert _gain(0.05) > 0.95
    assert _gain(0.625, channel=2) == pytest.approx(1.0, abs=1e-3)
    f = GaitForceFilter(ON, DT)
    for _ in range(100):
        out, velocity = f.step(np.array([5.0, -2.0, 98.0, 1.5]), np.array([0.3, 0.1, 0.0, 0.2]))
    assert out == pytest.approx([5.0, -2.0, 98.0, 1.5])
    assert velocity == pytest.approx([0.3, 0.1, 0.0, 0.2])


def test_off_by_default_and_switchable_from_the_scenario():
    assert build_controller(Scenario(), None, "passive").cue_filter is None
    scenario = Scenario.from_dict({"planner": {"gait_force": {"enabled": True}}})
    assert isinstance(build_controller(scenario, None, "passive").cue_filter, GaitForceFilter)


def test_a_frequency_above_nyquist_is_a_clear_error():
    with pytest.raises(InvalidParameter, match="harmonics"):
        GaitForceFilter(GaitForceParameters(enabled=True, harmonics=(500.0,)), DT)
