"""The learned baseline's estimator: the intended velocity regressed from a window of F and dX.

The model is trained off-line (``python -m cocarry.evaluation.train_learned``) with
scikit-learn and stored as plain arrays in JSON (no pickle): a feature window, its
standardisation, and either a linear map or a small multi-layer perceptron (ReLU hidden
layers, linear output). At run time only numpy is needed.

Features, every control tick: the last ``window`` samples, one every ``stride`` ticks, of
the local velocity dX (frontal, lateral, angular) and of the partner's pull ``-F`` (frontal,
lateral, torque), oldest first; the regressor outputs the intended local velocity of X.
"""

from __future__ import annotations

import json
from collections import deque
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from cocarry.errors import CocarryError
from cocarry.planning.intention_velocity_estimator import IntentionEstimate

Vector = NDArray[np.float64]
SHIPPED_MODEL = "learned_intention.json"
FORMAT = "cocarry-intention-regressor/1"


@dataclass(frozen=True)
class RegressorModel:
    """The stored model: window, standardisation and layers."""

    window: int
    stride: int
    mean: Vector
    scale: Vector
    weights: tuple[Vector, ...]
    biases: tuple[Vector, ...]
    metadata: dict

    @classmethod
    def load(cls, path: str | Path | None = None) -> RegressorModel:
        """Read a model file; ``None`` or ``""``: the shipped one.

        Raises:
            CocarryError: The file is missing or not a model of this format.
        """
        if not path:
            text = resources.files("cocarry.planning.models").joinpath(SHIPPED_MODEL).read_text()
            source = f"cocarry/planning/models/{SHIPPED_MODEL}"
        else:
            try:
                text = Path(path).read_text()
            except OSError as exc:
                raise CocarryError(f"planner.learned.model: cannot read {path}: {exc}") from None
            source = str(path)
        try:
            data = json.loads(text)
            if data.get("format") != FORMAT:
                raise ValueError(f"format is {data.get('format')!r}, expected {FORMAT!r}")
            model = cls(
                window=int(data["window"]),
                stride=int(data["stride"]),
                mean=np.array(data["mean"], dtype=float),
                scale=np.array(data["scale"], dtype=float),
                weights=tuple(np.array(w, dtype=float) for w in data["weights"]),
                biases=tuple(np.array(b, dtype=float) for b in data["biases"]),
                metadata=dict(data.get("metadata", {})),
            )
        except (ValueError, KeyError, TypeError) as exc:
            raise CocarryError(f"{source}: not an intention regressor: {exc}") from None
        n = 6 * model.window
        if model.mean.shape != (n,) or model.scale.shape != (n,) or not model.weights:
            raise CocarryError(f"{source}: feature size is not 6 x window = {n}")
        if model.weights[-1].shape[1] != 3:
            raise CocarryError(f"{source}: the output must be 3 velocities")
        return model

    def predict(self, features: Vector) -> Vector:
        """Intended local velocity for one or many feature rows."""
        h = (features - self.mean) / self.scale
        last = len(self.weights) - 1
        for i, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            h = h @ w + b
            if i < last:
                h = np.maximum(h, 0.0)
        return h


def window_features(
    velocity_local: NDArray[np.float64], force_local: NDArray[np.float64], window: int, stride: int
) -> NDArray[np.float64]:
    """Feature rows for a whole run (training), one per tick, the same as at run time.

    Args:
        velocity_local: (n, 3) the dX the planner saw at each tick.
        force_local: (n, 3) the F it saw.
        window: Samples per window.
        stride: Ticks between samples.

    Returns:
        (n, 6 window); ticks before the first full window repeat the first sample.
    """
    signal = np.hstack([velocity_local, -force_local])
    n = len(signal)
    rows = []
    for j in range(window):
        lag = (window - 1 - j) * stride
        index = np.clip(np.arange(n) - lag, 0, n - 1)
        rows.append(signal[index])
    return np.hstack(rows)


class IntentionRegressor:
    """Runs a :class:`RegressorModel` on the observation stream, as an estimator.

    It has the interface of :class:`IntentionVelocityEstimator`: ``reset``, ``step`` and
    ``estimate``; the pose error is not estimated (zero) and neither is the uncertainty.
    """

    def __init__(self, model: RegressorModel) -> None:
        self.model = model
        self._span = (model.window - 1) * model.stride + 1
        self._history: deque[tuple[float, ...]] = deque(maxlen=self._span)
        self.estimate = IntentionEstimate((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))

    def reset(self) -> None:
        self._history.clear()
        self.estimate = IntentionEstimate((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))

    def step(
        self,
        velocity_local: tuple[float, float, float],
        force_local: tuple[float, float, float],
    ) -> IntentionEstimate:
        sample = (*velocity_local, -force_local[0], -force_local[1], -force_local[2])
        if not self._history:
            for _ in range(self._span):
                self._history.append(sample)
        self._history.append(sample)
        stride = self.model.stride
        rows = [self._history[j * stride] for j in range(self.model.window)]
        v = self.model.predict(np.array(rows, dtype=float).reshape(-1))
        self.estimate = IntentionEstimate(
            (float(v[0]), float(v[1]), float(v[2])), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
        )
        return self.estimate


__all__ = ["SHIPPED_MODEL", "IntentionRegressor", "RegressorModel", "window_features"]
