"""Followers on episodes of the population: the issue-10 figures (force, gap, recognition,
detection latency, primitive switches), per split.

    uv run python benchmarks/follower_population.py --split test --start 0 --count 200 \
        --followers passive,proactive,adaptive,learned,oracle --out runs/followers_test.jsonl
    uv run python benchmarks/follower_population.py --report runs/followers_test.jsonl

One JSON line per episode (resumable: episodes already in the file are skipped); several
processes may each take a range (``--start``, ``--count``) into their own file, and
``--report`` accepts several files. Every run is the dyad with the episode's seed, so a
line is reproducible alone. Definitions:

- force: RMS of the robot's frontal force over the follower phase; reduction over passive
  ``1 - mean(F) / mean(F_passive)``; gap closed ``(mean F_passive - mean F) /
  (mean F_passive - mean F_oracle)``; worse than passive: episodes with ``F > F_passive``;
- recognition: the summary's accuracy at zero lag, averaged over episodes;
- detection latency: for every change of the ground-truth label, the time until the
  follower first reports the new label (misses not counted), pooled over episodes;
- switches: changes of the reported primitive per episode, against the changes of the
  ground-truth label in the same episode.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np


def _recognition(rows) -> tuple[list[float], int, int, int]:
    truth = rows["intention"].astype(str).to_numpy()
    guess = rows["primitive"].astype(str).to_numpy()
    t = rows["t"].to_numpy()
    changes = np.flatnonzero(truth[1:] != truth[:-1]) + 1
    bounds = [*changes.tolist(), len(truth)]
    latencies, missed = [], 0
    for i, start in enumerate(changes):
        if truth[start] == "none" or guess[start - 1] == "none":
            continue
        hit = np.flatnonzero(guess[start : bounds[i + 1]] == truth[start])
        if len(hit):
            latencies.append(float(t[start + hit[0]] - t[start]))
        else:
            missed += 1
    segments = 1 + int(np.count_nonzero(truth[1:] != truth[:-1]))
    switches = int(np.count_nonzero(guess[1:] != guess[:-1]))
    return latencies, missed, segments, switches


def run(split: str, start: int, count: int, followers: list[str], out: Path) -> None:
    from cocarry.analysis import summarize
    from cocarry.evaluation import draw_episodes, load_population
    from cocarry.simulation.dyad.dyad_simulator import DyadSimulator

    done = set()
    if out.exists():
        done = {json.loads(line)["index"] for line in out.read_text().splitlines() if line}
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("a") as fh:
        for episode in draw_episodes(load_population(), split, count, seed=0, start=start):
            if episode.index in done:
                continue
            record: dict = {"index": episode.index, "name": episode.name}
            record["kinds"] = [label.kind for label in episode.labels]
            for follower in followers:
                scenario = episode.scenario
                sim = DyadSimulator(scenario, seed=episode.seed, follower=follower)
                sim.run()
                frame = sim.frame()
                summary = summarize(frame, scenario.control.period_s)
                role = frame["role"].astype(str)
                rows = frame[(frame["running"] > 0) & (role == "follower")]
                latencies, missed, segments, switches = _recognition(rows)
                record[follower] = {
                    "success": summary["success"],
                    "F": summary["robot_force_frontal_rms_N"],
                    "rec": summary["recognition_accuracy"],
                    "lat": latencies,
                    "missed": missed,
                    "segments": segments,
                    "switches": switches,
                    "collisions": summary["collisions"],
                    "completion": summary["completion_time_s"],
                }
            fh.write(json.dumps(record) + "\n")
            fh.flush()


def report(paths: list[Path]) -> str:
    records = {}
    for path in paths:
        for line in path.read_text().splitlines():
            if line:
                r = json.loads(line)
                records[r["index"]] = r
    recs = [records[i] for i in sorted(records)]
    names = [f for f in ("passive", "proactive", "adaptive", "learned", "oracle") if f in recs[0]]
    passive = np.array([r["passive"]["F"] for r in recs])
    oracle = np.array([r["oracle"]["F"] for r in recs])
    oracle_ok = np.array([r["oracle"]["success"] for r in recs])
    lines = [
        f"{len(recs)} episodes (indices {recs[0]['index']}-{recs[-1]['index']})",
        "| follower | success | fails where oracle succeeds | frontal force RMS mean [N] "
        "| reduction over passive | gap closed | worse than passive | recognition "
        "| detection latency median [s] | switches median | truth changes median "
        "| switches / truth changes, median |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name in names:
        force = np.array([r[name]["F"] for r in recs])
        success = np.array([r[name]["success"] for r in recs])
        reduction = 1.0 - force.mean() / passive.mean()
        gap = (passive.mean() - force.mean()) / (passive.mean() - oracle.mean())
        worse = float(np.mean(force > passive))
        rec = [r[name]["rec"] for r in recs if r[name]["rec"] is not None]
        lat = [x for r in recs for x in r[name]["lat"]]
        switches = np.median([r[name]["switches"] for r in recs])
        truth = np.median([r[name]["segments"] - 1 for r in recs])
        ratio = np.median([r[name]["switches"] / max(1, r[name]["segments"] - 1) for r in recs])
        lines.append(
            f"| {name} | {success.mean():.3f} | {int(np.sum(oracle_ok & ~success))} "
            f"| {force.mean():.2f} | {reduction:.3f} | {gap:.3f} | {worse:.3f} "
            f"| {np.mean(rec) if rec else float('nan'):.3f} "
            f"| {np.median(lat) if lat else float('nan'):.2f} | {switches:.0f} | {truth:.0f} "
            f"| {ratio:.2f} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--split", choices=("train", "test"), default="test")
    parser.add_argument("--start", type=int, default=0)
    parser.add_argument("--count", type=int, default=200)
    parser.add_argument("--followers", default="passive,proactive,adaptive,learned,oracle")
    parser.add_argument("--out", type=Path, default=Path("runs/followers_test.jsonl"))
    parser.add_argument("--report", type=Path, nargs="+", default=None)
    args = parser.parse_args(argv)
    if args.report:
        print(report(args.report))
        return 0
    followers = args.followers.split(",")
    if "passive" not in followers or "oracle" not in followers:
        parser.error("--followers must include passive and oracle (the report's references)")
    run(args.split, args.start, args.count, followers, args.out)
    print(report([args.out]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
