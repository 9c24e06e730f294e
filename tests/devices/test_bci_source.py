import numpy as np
import pytest

from cocarry.devices import BciCommand, BciParameters, BciSource, Button
from cocarry.errors import InvalidParameter

DT = 0.005  # 200 Hz


def run(source: BciSource, duration: float) -> list[BciCommand]:
    return [source.update(i * DT) for i in range(round(duration / DT))]


def test_fixed_lag_without_false_positives():
    params = BciParameters(lag_s=0.8, lag_jitter_s=0.0, false_positive_rate_hz=0.0)
    bci = BciSource(params, np.random.default_rng(0))
    bci.set_intent(BciCommand.FORWARD, 1.0)
    assert bci.update(1.79) is BciCommand.STOP
    assert bci.update(1.80) is BciCommand.FORWARD
    assert bci.template(2.0) == (0.3, 0.0, 0.0)
    bci.set_intent(BciCommand.ROTATE_LEFT, 3.0)
    assert bci.template(3.5) == (0.3, 0.0, 0.0)
    assert bci.template(3.8) == (0.0, 0.0, 0.3)
    assert bci.read(3.9).pressed == {Button.LEFT}


def test_timeline_and_templates():
    params = BciParameters(lag_s=0.5, lag_jitter_s=0.0, false_positive_rate_hz=0.0)
    timeline = ((0.0, BciCommand.BACKWARD), (2.0, BciCommand.ROTATE_RIGHT), (4.0, BciCommand.STOP))
    bci = BciSource(params, np.random.default_rng(0), timeline)
    assert bci.template(0.6) == (-0.3, 0.0, 0.0)
    assert bci.template(2.6) == (0.0, 0.0, -0.3)
    assert bci.template(4.6) == (0.0, 0.0, 0.0)
    assert bci.read(4.6).pressed == frozenset()


def test_lag_statistics_with_jitter():
    params = BciParameters(lag_s=1.0, lag_jitter_s=0.4, false_positive_rate_hz=0.0)
    bci = BciSource(params, np.random.default_rng(42))
    lags = []
    t = 0.0
    commands = [BciCommand.FORWARD, BciCommand.STOP] * 100
    for command in commands:
        bci.set_intent(command, t)
        start = t
        while bci.update(t) is not command:
            t += DT
        lags.append(t - start)
        t += 2.0  # let it settle before the next intent
    lags_arr = np.array(lags)
    assert lags_arr.min() >= 1.0 - 1e-9
    assert lags_arr.max() <= 1.4 + DT + 1e-9
    assert abs(lags_arr.mean() - 1.2) < 0.03  # uniform jitter: mean 0.2, std of mean ~0.008


def test_false_positive_rate_statistics():
    params = BciParameters(false_positive_rate_hz=0.2, false_positive_hold_s=0.5)
    bci = BciSource(params, np.random.default_rng(7))
    bci.set_intent(BciCommand.FORWARD, 0.0)
    duration = 2000.0
    outputs = run(bci, duration)
    expected = 0.2 * duration  # Poisson: 400 +- 20
    assert abs(bci.false_positives - expected) < 4 * np.sqrt(expected)
    wrong = sum(1 for c in outputs[1000:] if c is not BciCommand.FORWARD) * DT
    # fraction of time wrong ~ rate * hold = 10 % (overlaps make it a bit less)
    assert 0.07 < wrong / duration < 0.11


def test_false_positives_are_never_the_current_command():
    params = BciParameters(lag_s=0.0, lag_jitter_s=0.0, false_positive_rate_hz=2.0)
    bci = BciSource(params, np.random.default_rng(3))
    bci.set_intent(BciCommand.ROTATE_LEFT, 0.0)
    seen = set(run(bci, 100.0))
    assert seen == set(BciCommand)


def test_same_seed_same_output():
    params = BciParameters(false_positive_rate_hz=0.5)
    timeline = ((1.0, BciCommand.FORWARD), (5.0, BciCommand.ROTATE_LEFT))
    a = run(BciSource(params, np.random.default_rng(11), timeline), 20.0)
    b = run(BciSource(params, np.random.default_rng(11), timeline), 20.0)
    c = run(BciSource(params, np.random.default_rng(12), timeline), 20.0)
    assert a == b
    assert a != c


def test_reset_restarts():
    params = BciParameters(lag_s=0.1, lag_jitter_s=0.0, false_positive_rate_hz=0.0)
    bci = BciSource(params, np.random.default_rng(0))
    bci.set_intent(BciCommand.FORWARD, 0.0)
    assert bci.update(1.0) is BciCommand.FORWARD
    bci.reset()
    assert bci.update(0.0) is BciCommand.STOP


@pytest.mark.parametrize(
    ("key", "value"),
    [("lag_s", -0.1), ("false_positive_rate_hz", -1.0), ("walk_speed", 0.0), ("turn_rate", "x")],
)
def test_invalid_parameters(key, value):
    with pytest.raises(InvalidParameter, match=key):
        BciParameters.from_dict({key: value}, source="bci.toml")
