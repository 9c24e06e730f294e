"""The low-pass on a few channels: known gains at known frequencies."""

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.sensing.low_pass_filter import LowPassFilter

DT = 0.005


def _gain(frequency_hz, cutoff_hz=1.0, seconds=20.0):
    lp = LowPassFilter(cutoff_hz, DT, 1)
    t = np.arange(0.0, seconds, DT)
    out = np.array([lp.step((np.sin(2.0 * np.pi * frequency_hz * x),))[0] for x in t])
    late = t > seconds / 2
    return np.ptp(out[late]) / 2.0


def test_a_constant_passes_unchanged_from_the_first_sample():
    lp = LowPassFilter(1.0, DT, 2)
    for _ in range(50):
        assert lp.step((3.0, -2.0)) == pytest.approx((3.0, -2.0), abs=1e-12)


def test_slow_signals_pass_and_hand_jitter_is_removed():
    assert _gain(0.1) > 0.98
    assert _gain(1.0) == pytest.approx(1.0 / np.sqrt(2.0), abs=0.02)  # -3 dB at the cutoff
    assert _gain(5.0) < 0.05


def test_bad_cutoff_is_a_clear_error():
    with pytest.raises(InvalidParameter, match="cutoff_hz"):
        LowPassFilter(0.0, DT, 1)
    with pytest.raises(InvalidParameter, match="cutoff_hz"):
        LowPassFilter(150.0, DT, 1)
