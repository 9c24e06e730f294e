"""Audit of the MuJoCo humanoid over seeds of the shipped scenarios: falls, gaps, joint speeds.

Run with::

    MUJOCO_GL=egl OMP_NUM_THREADS=1 nice -n 10 uv run python benchmarks/audit_mujoco.py \
        [--seeds 0-7] [--scenarios straight_walk,two_doors,...] [--jobs 1] [--out audit.jsonl] \
        [--frames DIR] [--backend mujoco|mujoco-low-carry|mujoco-keyframe] [--final-stop-s S]

For each run it prints one JSON line: the failure (fall, drop) if any, the largest gap between
X and the hands' middle, the largest joint speed of the simulated robot over its URDF limit
(``max_qvel_ratio``, over the actuated joints) and of the IK's reference (``max_ik_qvel_ratio``),
the partner's largest wrench components, the CPU time per simulated second, whether the robot
stands at the end (and its share of single support over the last 5 s), the hands' largest
speed and the share of ticks each of the safety supervisor's limits acted, and, before a
fall, the hands' frontal speed and force. A summary follows. The velocity limits are read from
the URDF of ``example-robot-data`` (the source of the model), so the audit does not depend on
the model carrying them. ``--backend mujoco-keyframe`` audits the humanoid carrying in the
scene's keyframe, the default before the lowered posture (docs/mujoco.md).

Standing at rest (issue 11: "when the hands rest, the robot stops stepping within two steps
and stands in double support") is judged on the run's final rest: the last stretch, to the
end of the run, where X is still (``cocarry.analysis.standing_at_rest``). The run stands at
rest when at most two steps start after the rest began and the robot is in double support
from its last step to the end. A final rest shorter than ``REST_JUDGED_STEPS`` step
durations cannot show it and is counted apart ("not judged"); ``--final-stop-s S`` goes on
S seconds after each run's end (the partner's script and the leader done, nobody moving; the
earlier ticks are the run's own) so that every final rest can be judged; the run's figures
(goal, gap, collisions) then include those seconds.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import xml.etree.ElementTree as ET
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import mujoco
import numpy as np

from cocarry.analysis.standing_at_rest import final_rest
from index_ranges import parse_indices

SCENARIOS = ("straight_walk", "two_doors", "side_step", "stop_and_go", "turn_in_place", "walk_turn")


def urdf_velocity_limits() -> dict[str, float]:
    """Joint name -> URDF velocity limit [rad/s] of TALOS (``talos_reduced.urdf``)."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "models"))
    from robot_data import find_robot_data  # models/robot_data.py

    path = find_robot_data("talos_data") / "robots" / "talos_reduced.urdf"
    out = {}
    for joint in ET.parse(path).getroot().findall("joint"):
        limit = joint.find("limit")
        if joint.get("type") == "revolute" and limit is not None:
            out[joint.get("name", "")] = float(limit.get("velocity", "inf"))
    return out


def audit_run(
    name: str,
    seed: int,
    frames: Path | None = None,
    backend: str = "mujoco",
    final_stop_s: float = 0.0,
) -> dict[str, object]:
    """One scenario run with one seed on the MuJoCo humanoid, audited tick by tick.

    Args:
        name: Shipped scenario.
        seed: Seed of the run.
        frames: Optional folder: the run's log is written there as ``NAME-sSEED.parquet``.
        backend: ``mujoco`` (the defaults: the lowered posture), ``mujoco-low-carry`` (the
            same, named) or ``mujoco-keyframe`` (the scene's carry keyframe).
        final_stop_s: Seconds the run goes on after its end (the partner and the leader
            done, everything still), for the final rest.
    """

    from cocarry.scenario import load_scenario
    from cocarry.simulation.backends import make_simulator
    from cocarry.simulation.mujoco import MujocoSimulator

    limits = urdf_velocity_limits()
    cpu0 = time.process_time()
    sim = make_simulator(backend, load_scenario(name), seed)
    assert isinstance(sim, MujocoSimulator)
    host = sim.host
    # the robot's joints (the scene's first actuators; the partner's hands come after)
    joints = host.robot.actuated_joints
    vlim = np.array([limits[j] for j in joints])
    dofs = host.scene.actuated_dof_addresses[: len(joints)]
    robot = host.robot
    ik_dofs = robot.actuated_dof_addresses
    worst = np.zeros(len(joints))
    worst_ik = np.zeros(len(joints))
    q_prev = host.ik.configuration.q.copy()
    cpu_loop = time.process_time()
    extra = 0
    ticks_after = round(final_stop_s / sim.period_s)
    after_failure: str | None = None
    safety = sim.controller.safety
    while not sim.done or (sim.failure is None and after_failure is None and extra < ticks_after):
        if sim.done:
            extra += 1
            # after the run's end the simulator no longer records a safe stop: the audit does
            if safety is not None and safety.stop_requested:
                after_failure = "safe stop after the run's end: the legs failed"
        sim.step()
        worst = np.maximum(worst, np.abs(host.data.qvel[dofs]) / vlim)
        q = host.ik.configuration.q
        # the IK's reference joint speed over the tick (actuated joints are hinges)
        qdot = np.zeros(robot.model.nv)
        mujoco.mj_differentiatePos(robot.model, qdot, sim.period_s, q_prev, q)
        worst_ik = np.maximum(worst_ik, np.abs(qdot[ik_dofs]) / vlim)
        q_prev = q.copy()
    cpu = time.process_time() - cpu_loop
    frame = sim.frame()
    if frames is not None:
        frames.mkdir(parents=True, exist_ok=True)
        frame.to_parquet(frames / f"{name}-s{seed}.parquet")
    gap = np.hypot(frame["X_x"] - frame["hands_x"], frame["X_y"] - frame["hands_y"])
    out: dict[str, object] = {
        "scenario": name,
        "seed": seed,
        "failure": sim.failure or after_failure,
        "t_end": round(float(frame["t"].iloc[-1]), 3),
        "goal": sim.goal_time_s is not None,
        "collisions": sim.collisions,
        "mpc_failures": sim.walking.failures,
        "max_gap_m": round(float(gap.max()), 4),
        "max_qvel_ratio": round(float(worst.max()), 3),
        "max_qvel_joint": joints[int(worst.argmax())],
        "max_ik_qvel_ratio": round(float(worst_ik.max()), 3),
        "max_ik_qvel_joint": joints[int(worst_ik.argmax())],
        "cpu_s_per_sim_s": round(cpu / max(sim.time_s, 1e-9), 4),
        "setup_cpu_s": round(cpu_loop - cpu0, 3),
    }
    # standing at the end: the share of single support over the run's last 5 s, and whether
    # the step timing stands at the last tick
    late = frame[frame["t"] > frame["t"].iloc[-1] - 5.0]
    out["single_support_last_5s"] = round(float((late["support_phase"] != "double").mean()), 3)
    out["standing_at_end"] = sim.walking_state.timing_phase == "standing"
    step_s = sim.carry_scenario.walking.pattern_generator.step_duration_s
    out.update(final_rest(frame, step_s))
    speed = np.hypot(frame["dX_x"], frame["dX_y"])
    out["max_hands_speed_m_s"] = round(float(speed.max()), 3)
    # the supervisor's interventions: the share of ticks each limit acted
    for column in (
        "safety_speed_limit",
        "safety_accel_limit",
        "safety_reach_limit",
        "safety_walking_limit",
        "safety_force_limit",
        "sensor_spike",
    ):
        if column in frame:
            out[f"frac_{column}"] = round(float((frame[column] != 0).mean()), 4)
    for column in ("Fh_x", "Fh_y", "Fh_z", "Fh_tau"):
        if column in frame:
            out[f"max_abs_{column}"] = round(float(frame[column].abs().max()), 2)
    for column in ("Fh_roll", "Fh_pitch"):
        if column in frame:
            out[f"max_abs_{column}"] = round(float(frame[column].abs().max()), 2)
    if out["failure"] is not None:
        # the last second before the failure: the hands' frontal speed and force
        late = frame[frame["t"] > frame["t"].iloc[-1] - 1.0]
        yaw = late["X_yaw"].to_numpy() if "X_yaw" in late else np.zeros(len(late))
        vx, vy = late["dX_x"].to_numpy(), late["dX_y"].to_numpy()
        fx, fy = late["Ftrue_x"].to_numpy(), late["Ftrue_y"].to_numpy()
        frontal_v = vx * np.cos(yaw) + vy * np.sin(yaw)
        frontal_f = fx * np.cos(yaw) + fy * np.sin(yaw)
        out["before_fail_max_frontal_speed"] = round(float(np.abs(frontal_v).max()), 3)
        out["before_fail_max_frontal_force"] = round(float(np.abs(frontal_f).max()), 2)
        out["before_fail_max_gap_m"] = round(float(gap[late.index].max()), 4)
    return out


def main(argv: list[str] | None = None) -> list[dict[str, object]]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0-7", help="seeds, e.g. 0-7 or 0,3,7")
    parser.add_argument("--scenarios", default=",".join(SCENARIOS))
    parser.add_argument("--jobs", type=int, default=1, help="parallel processes")
    parser.add_argument("--out", type=Path, default=None, help="also append JSON lines here")
    parser.add_argument("--frames", type=Path, default=None, help="write each run's log here")
    parser.add_argument(
        "--backend", choices=("mujoco", "mujoco-low-carry", "mujoco-keyframe"), default="mujoco"
    )
    parser.add_argument(
        "--final-stop-s",
        type=float,
        default=0.0,
        help="seconds of final stop added to every run (default 0: the scenarios' durations)",
    )
    args = parser.parse_args(argv)
    if not 0.0 <= args.final_stop_s <= 60.0:
        parser.error(f"--final-stop-s must be within [0, 60] s, got {args.final_stop_s}")
    runs = [(n, s) for n in args.scenarios.split(",") for s in parse_indices(args.seeds)]
    results: list[dict[str, object]] = []
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        futures = [
            pool.submit(audit_run, n, s, args.frames, args.backend, args.final_stop_s)
            for n, s in runs
        ]
        for future in futures:
            result = future.result()
            results.append(result)
            line = json.dumps(result)
            print(line, flush=True)
            if args.out is not None:
                with args.out.open("a") as stream:
                    stream.write(line + "\n")
    falls = [r for r in results if r["failure"] is not None]
    gaps = [r for r in results if float(str(r["max_gap_m"])) >= 0.1]
    moving = [r for r in results if r["failure"] is None and not r["standing_at_end"]]
    hits = [r for r in results if int(str(r["collisions"])) > 0]
    judged = [r for r in results if r["failure"] is None and r["rest_judged"]]
    stand = [r for r in judged if r["stands_at_rest"]]
    print(
        f"runs {len(results)}, failures {len(falls)}, gaps >= 0.1 m {len(gaps)}, "
        f"runs with a collision {len(hits)}, "
        f"not standing at the end (no failure) {len(moving)}, "
        f"standing within two steps of the final rest {len(stand)} of {len(judged)} judged "
        f"({len(results) - len(falls) - len(judged)} without a final rest of three steps), "
        f"max gap {max(float(str(r['max_gap_m'])) for r in results):.3f} m, "
        f"max joint speed / limit {max(float(str(r['max_qvel_ratio'])) for r in results):.2f} "
        f"(IK reference {max(float(str(r['max_ik_qvel_ratio'])) for r in results):.2f}), "
        f"CPU per simulated second "
        f"{np.mean([float(str(r['cpu_s_per_sim_s'])) for r in results]):.3f} s "
        f"(real-time factor per CPU second "
        f"{1.0 / np.mean([float(str(r['cpu_s_per_sim_s'])) for r in results]):.2f}x)"
    )
    return results


if __name__ == "__main__":
    main()
