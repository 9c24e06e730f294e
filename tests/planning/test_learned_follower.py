"""The learned baseline: its shipped model, its features, and a run."""

import json

import numpy as np
import pytest

from cocarry.analysis import summarize
from cocarry.errors import CocarryError
from cocarry.planning.intention_regressor import (
    IntentionRegressor,
    RegressorModel,
    window_features,
)
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from planning.failure_cases import FAILURE_CASES


def test_the_shipped_model_is_small_portable_and_trained_on_the_train_split():
    model = RegressorModel.load()
    assert model.window >= 1 and model.stride >= 1
    assert "train split" in model.metadata["trained_on"]
    assert "test" not in model.metadata["trained_on"]
    from importlib import resources

    text = resources.files("cocarry.planning.models").joinpath("learned_intention.json")
    assert len(text.read_bytes()) < 1_000_000


def test_run_time_features_are_the_training_features():
    model = RegressorModel.load()
    rng = np.random.default_rng(1)
    n = 300
    v = np.cumsum(rng.normal(0.0, 0.01, (n, 3)), axis=0)
    f = rng.normal(0.0, 5.0, (n, 3))
    offline = model.predict(window_features(v, f, model.window, model.stride))
    online = IntentionRegressor(model)
    for k in range(n):
        estimate = online.step(tuple(v[k]), tuple(f[k]))
        assert estimate.velocity == pytest.approx(tuple(offline[k]), abs=1e-9)


def test_a_bad_model_file_is_a_clear_error(tmp_path):
    with pytest.raises(CocarryError, match="cannot read"):
        RegressorModel.load(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"format": "something else"}))
    with pytest.raises(CocarryError, match="not an intention regressor"):
        RegressorModel.load(bad)


def test_learned_follows_a_slow_partner_with_less_force_than_passive():
    scenario = FAILURE_CASES["slow_hesitant"]()
    out = {}
    for follower in ("learned", "passive"):
        sim = DyadSimulator(scenario, follower=follower)
        sim.run()
        out[follower] = summarize(sim.frame(), scenario.control.period_s)
    assert out["learned"]["success"]
    assert out["learned"]["robot_force_frontal_rms_N"] < out["passive"]["robot_force_frontal_rms_N"]
