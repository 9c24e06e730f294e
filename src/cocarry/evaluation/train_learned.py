"""Train the learned follower's regressor on the population's ``train`` split.

    uv run --extra learn python -m cocarry.evaluation.train_learned [--episodes 40] [--seed 0]
        [--model mlp|ridge] [--out src/cocarry/planning/models/learned_intention.json]

Data: episodes ``0 .. episodes-1`` of the ``train`` split of the default population (never
the ``test`` split), each run on the dyad simulator with the passive, proactive and adaptive
followers (so the regressor sees the force a robot that lags, one that follows and one that
leads produce). Per control tick, the input is what a follower observes (the velocity dX
of the previous tick and the measured F, in the robot's frame at the previous tick's
heading), the target the partner's ground-truth intended velocity of X in that frame. Ticks
of the follower phase only; one tick in ``subsample`` is kept.

Model: standardised window features (:func:`window_features`) into either a ridge
regression or a small multi-layer perceptron (scikit-learn), stored as plain arrays in JSON.
The run is deterministic for a seed.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from cocarry.errors import CocarryError
from cocarry.planning.intention_regressor import FORMAT, SHIPPED_MODEL, window_features

DEFAULT_OUT = Path(__file__).parent / "models" / SHIPPED_MODEL
COLLECT_FOLLOWERS = ("passive", "proactive", "adaptive")


def episode_samples(
    episode_index: int, follower: str, seed: int, window: int, stride: int, subsample: int
) -> tuple[np.ndarray, np.ndarray]:
    """Features and targets of one train episode run with ``follower``."""
    from cocarry.evaluation import draw_episode, load_population
    from cocarry.simulation.dyad.dyad_simulator import DyadSimulator

    episode = draw_episode(load_population(), "train", episode_index, seed)
    sim = DyadSimulator(episode.scenario, seed=episode.seed, follower=follower)
    sim.run()
    frame = sim.frame()
    # What the planner saw at tick k: dX and the heading of tick k - 1, F of tick k.
    yaw = np.roll(frame["X_yaw"].to_numpy(), 1)
    vx = np.roll(frame["dX_x"].to_numpy(), 1)
    vy = np.roll(frame["dX_y"].to_numpy(), 1)
    w = np.roll(frame["dX_yaw"].to_numpy(), 1)
    fx, fy, tau = (frame[c].to_numpy() for c in ("F_x", "F_y", "F_yaw"))
    c, s = np.cos(yaw), np.sin(yaw)
    v_local = np.column_stack([c * vx + s * vy, -s * vx + c * vy, w])
    f_local = np.column_stack([c * fx + s * fy, -s * fx + c * fy, tau])
    intention = sim.intention
    if intention is None:
        raise CocarryError(f"train episode {episode_index} has no partner to learn from")
    times = frame["t"].to_numpy()
    truth = np.array([intention.sample(float(t)).velocity for t in times])
    target = np.column_stack(
        [c * truth[:, 0] + s * truth[:, 1], -s * truth[:, 0] + c * truth[:, 1], truth[:, 3]]
    )
    keep = (frame["running"].to_numpy() > 0) & (frame["role"].astype(str).to_numpy() == "follower")
    # A window is only what the follower had since it started: drop the first ticks.
    first = int(np.argmax(keep)) if keep.any() else 0
    rows = np.flatnonzero(keep)
    features = window_features(v_local[first:], f_local[first:], window, stride)
    rows = rows - first
    rows = rows[(rows >= (window - 1) * stride) & (rows % subsample == 0)]
    return features[rows], target[first:][rows]


def fit(
    features: np.ndarray, targets: np.ndarray, kind: str, seed: int
) -> tuple[list[np.ndarray], list[np.ndarray], np.ndarray, np.ndarray]:
    """Fit the regressor; return (weights, biases, mean, scale)."""
    try:
        from sklearn.linear_model import Ridge
        from sklearn.neural_network import MLPRegressor
        from sklearn.preprocessing import StandardScaler
    except ImportError:
        sys.exit("train_learned needs scikit-learn: uv run --extra learn python -m ...")
    scaler = StandardScaler().fit(features)
    x = scaler.transform(features)
    if kind == "ridge":
        ridge = Ridge(alpha=1.0).fit(x, targets)
        weights = [np.asarray(ridge.coef_).T]
        biases = [np.asarray(ridge.intercept_)]
    else:
        mlp = MLPRegressor(
            hidden_layer_sizes=(32, 32),
            alpha=1e-4,
            max_iter=60,
            early_stopping=True,
            random_state=seed,
        ).fit(x, targets)
        weights = [np.asarray(w) for w in mlp.coefs_]
        biases = [np.asarray(b) for b in mlp.intercepts_]
    scale = np.where(scaler.scale_ > 0.0, scaler.scale_, 1.0)
    return weights, biases, np.asarray(scaler.mean_), scale


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m cocarry.evaluation.train_learned", description=__doc__.split("\n\n")[0]
    )
    parser.add_argument("--episodes", type=int, default=40, help="train episodes (default 40)")
    parser.add_argument("--seed", type=int, default=0, help="population seed (default 0)")
    parser.add_argument("--model", choices=("mlp", "ridge"), default="mlp")
    parser.add_argument("--window", type=int, default=10, help="samples per window")
    parser.add_argument("--stride", type=int, default=10, help="ticks between samples")
    parser.add_argument("--subsample", type=int, default=4, help="keep one tick in N")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.window < 1 or args.stride < 1 or args.subsample < 1:
        parser.error("--episodes, --window, --stride and --subsample must be >= 1")
    clock = time.process_time()
    xs, ys = [], []
    for i in range(args.episodes):
        for follower in COLLECT_FOLLOWERS:
            x, y = episode_samples(i, follower, args.seed, args.window, args.stride, args.subsample)
            xs.append(x)
            ys.append(y)
        print(f"episode {i + 1}/{args.episodes}", file=sys.stderr)
    features, targets = np.vstack(xs), np.vstack(ys)
    # Hold the last tenth of the episodes out to report a validation error (still train).
    split = int(len(features) * 0.9)
    weights, biases, mean, scale = fit(features[:split], targets[:split], args.model, args.seed)
    model = {
        "format": FORMAT,
        "window": args.window,
        "stride": args.stride,
        "mean": mean.tolist(),
        "scale": scale.tolist(),
        "weights": [w.tolist() for w in weights],
        "biases": [b.tolist() for b in biases],
    }
    from cocarry.planning.intention_regressor import RegressorModel

    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(model))
    loaded = RegressorModel.load(args.out)
    error = loaded.predict(features[split:]) - targets[split:]
    rmse = np.sqrt(np.mean(error**2, axis=0))
    model["metadata"] = {
        "trained_on": f"default population, train split, episodes 0-{args.episodes - 1}, "
        f"seed {args.seed}, followers {', '.join(COLLECT_FOLLOWERS)}",
        "kind": args.model,
        "samples": len(features),
        "validation_rmse": [float(v) for v in rmse],
        "command": "uv run --extra learn python -m cocarry.evaluation.train_learned "
        + " ".join(sys.argv[1:] if argv is None else argv),
    }
    # Six significant digits are plenty for a model of this size and keep the file small.
    text = _round_floats(model)
    args.out.write_text(text + "\n")
    cpu = time.process_time() - clock
    print(
        f"{len(features)} samples, validation RMSE (frontal, lateral, angular) "
        f"{rmse[0]:.3f} m/s, {rmse[1]:.3f} m/s, {rmse[2]:.3f} rad/s; "
        f"{args.out.stat().st_size / 1024:.0f} kB; {cpu:.0f} CPU s -> {args.out}"
    )
    return 0


def _round_floats(value: object) -> str:
    def rounded(v: object) -> object:
        if isinstance(v, float):
            return float(f"{v:.6g}") if math.isfinite(v) else v
        if isinstance(v, list):
            return [rounded(x) for x in v]
        if isinstance(v, dict):
            return {k: rounded(x) for k, x in v.items()}
        return v

    return json.dumps(rounded(value), separators=(",", ":"))


if __name__ == "__main__":
    sys.exit(main())
