"""Why a humanoid run drops the table or falls: the signals of the seconds before, tick by tick.

Run with::

    MUJOCO_GL=egl OMP_NUM_THREADS=1 nice -n 10 uv run python benchmarks/diagnose_mujoco.py \
        SCENARIO_OR_TOML... [--seed N] [--followers F,G] [--out DIR] [--jobs 2]

One run on the MuJoCo humanoid, with per tick (written to ``DIR/NAME-FOLLOWER-sSEED.parquet``
next to the run's own log):

* the table's tilt in its own frame (``table_pitch``: its partner end up, ``table_roll``:
  its left side up), the robot's hands' measured tilt in X's heading frame and the IK
  reference's (what the IK commands), and the level feedback's corrections;
* the weld's stretch at the robot's grasp (the table's orientation against the hands'), the
  partner's grip (its pitch and roll hinge angles and torques, saturated or not);
* the largest torque over its limit of each arm, of the torso, of the legs (and which joint);
* the reach: X ahead of the pelvis and of the CoM, in the heading frame, and X's gap to the
  IK's target hands and to the real ones;
* the CoM, its velocity, the planned ZMP and the measured centre of pressure of the feet.

At a failure it prints a summary of the last ``--window`` seconds as one JSON line.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import mujoco
import numpy as np
import pandas as pd


def _heading(yaw: float) -> tuple[np.ndarray, np.ndarray]:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([c, s]), np.array([-s, c])


def variant_parameters(name: str):
    """The simulator's parameters of an experiment ``name`` (``default``: the shipped ones)."""
    from cocarry.simulation.mujoco.mujoco_parameters import MujocoSimulatorParameters

    p = MujocoSimulatorParameters()
    for part in name.split("+"):
        if part == "default":
            continue
        key, value = part.split("=")
        section, field = key.split(".")
        inner = getattr(p, section)
        current = getattr(inner, field)
        parsed = None if value == "None" else type(current or 0.0)(float(value))
        if isinstance(current, bool):
            parsed = value == "true"
        p = dataclasses.replace(p, **{section: dataclasses.replace(inner, **{field: parsed})})
    return p


def diagnose(
    scenario_ref: str,
    seed: int | None = None,
    follower: str | None = None,
    out: Path | None = None,
    window_s: float = 2.0,
    duration_s: float | None = None,
    variant: str = "default",
) -> dict[str, object]:
    """Run one scenario on the humanoid, recording the drop/fall signals; returns the summary."""
    from cocarry.scenario import load_scenario
    from cocarry.simulation.mujoco import MujocoSimulator
    from cocarry.simulation.mujoco.hands_level_feedback import tilt_in_heading_frame

    scenario = load_scenario(scenario_ref)
    if duration_s is not None:
        scenario = dataclasses.replace(scenario, duration_s=duration_s)
    sim = MujocoSimulator(
        scenario, seed=seed, follower=follower, parameters=variant_parameters(variant)
    )
    host = sim.host
    model, data = host.model, host.data
    table = host.scene.body_id("table")
    pelvis = host.scene.body_id("base_link")
    nu = host.robot.model.nu
    names = host.robot.actuated_joints
    limit = np.abs(model.actuator_forcerange[:nu, 1])
    limit[limit == 0] = np.inf
    groups = {
        "arm_left": [i for i, n in enumerate(names) if n.startswith("arm_left")],
        "arm_right": [i for i, n in enumerate(names) if n.startswith("arm_right")],
        "torso": [i for i, n in enumerate(names) if n.startswith("torso")],
        "legs": [i for i, n in enumerate(names) if n.startswith("leg")],
    }
    hand_sites = {s: host.scene.site_id(f"{s}_hand") for s in ("left", "right")}
    partner_qpos = host.partner._qpos
    rows: list[dict[str, float | str]] = []
    while not sim.done:
        sim.step()
        t = sim.time_s
        x_axis = data.xmat[table].reshape(3, 3)[:, 0]
        y_axis = data.xmat[table].reshape(3, 3)[:, 1]
        yaw = float(sim.hands_pose()[3])
        roll_h, pitch_h = host.hands_tilt()
        # the IK reference's hands' tilt (its own forward kinematics)
        z_ref = np.zeros(3)
        for side in ("left", "right"):
            rotation = host.ik.configuration.get_transform_frame_to_world(
                f"{side}_hand", "site"
            ).as_matrix()[:3, :3]
            z_ref += rotation @ host._transform_hand_x[side][:3, :3].T[:, 2]
        roll_ik, pitch_ik = tilt_in_heading_frame(z_ref / np.linalg.norm(z_ref), yaw)
        force = data.actuator_force[:nu]
        ratio = np.abs(force) / limit
        row: dict[str, float | str] = {
            "t": t,
            "table_pitch": math.asin(max(-1.0, min(1.0, float(x_axis[2])))),
            "table_roll": math.asin(max(-1.0, min(1.0, float(y_axis[2])))),
            "hands_roll": roll_h,
            "hands_pitch": pitch_h,
            "ik_hands_roll": roll_ik,
            "ik_hands_pitch": pitch_ik,
            "level_roll": host.level.roll_rad if host.level is not None else 0.0,
            "level_pitch": host.level.pitch_rad if host.level is not None else 0.0,
            "partner_pitch": float(data.qpos[partner_qpos[4]]),
            "partner_roll": float(data.qpos[partner_qpos[5]]),
            "partner_tau_pitch": float(host.partner.last_wrench_joint[4]),
            "partner_tau_roll": float(host.partner.last_wrench_joint[5]),
            "partner_fz": float(host.partner.last_wrench_joint[2]),
            "partner_saturated": float(host.partner.saturated),
            "pelvis_z": float(data.xpos[pelvis][2]),
        }
        for group, index in groups.items():
            worst = int(np.argmax(ratio[index]))
            row[f"tau_ratio_{group}"] = float(ratio[index][worst])
            row[f"tau_joint_{group}"] = names[index[worst]]
        wrist = [i for i, n in enumerate(names) if n.startswith("arm") and n[-7:-6] in "67"]
        row["tau_ratio_wrists"] = float(ratio[wrist].max()) if wrist else math.nan
        forward, left = _heading(yaw)
        x_target = host.hands_middle_target[:3]
        x_real = host.wrench_estimator.hands_middle_world(data)
        com = data.subtree_com[pelvis]
        row["reach_pelvis_m"] = float(forward @ (x_target[:2] - data.xpos[pelvis][:2]))
        row["reach_com_m"] = float(forward @ (x_target[:2] - com[:2]))
        row["reach_lateral_m"] = float(left @ (x_target[:2] - com[:2]))
        row["x_height_m"] = float(x_target[2])
        row["x_real_height_m"] = float(x_real[2])
        row["gap_real_m"] = float(np.linalg.norm(x_target - x_real))
        ik_mid = 0.5 * sum(
            host.ik.configuration.get_transform_frame_to_world(f"{s}_hand", "site").as_matrix()[
                :3, 3
            ]
            for s in ("left", "right")
        )
        row["gap_ik_m"] = float(np.linalg.norm(x_target - ik_mid))
        row["hands_real_ik_m"] = float(np.linalg.norm(x_real - ik_mid))
        hand_v = np.zeros(6)
        speed = 0.0
        for side in ("left", "right"):
            mujoco.mj_objectVelocity(
                model, data, mujoco.mjtObj.mjOBJ_SITE, hand_sites[side], hand_v, 0
            )
            speed = max(speed, float(np.linalg.norm(hand_v[3:5])))
        row["hands_speed_m_s"] = speed
        state = sim.walking_state
        row["com_x"], row["com_y"] = float(com[0]), float(com[1])
        row["com_frontal_v"] = float(forward @ data.subtree_linvel[pelvis][:2])
        row["com_lateral_v"] = float(left @ data.subtree_linvel[pelvis][:2])
        row["zmp_plan_x"], row["zmp_plan_y"] = float(state.zmp[0]), float(state.zmp[1])
        soles = host.last_sole_wrenches
        load = 0.0
        cop = np.zeros(2)
        for side in ("left", "right"):
            if side in soles and soles[side].in_contact:
                n = soles[side].normal_n
                site = host._sole_sites[side]
                r = data.site_xmat[site].reshape(3, 3)
                p_world = data.site_xpos[site][:2] + r[:2, :2] @ soles[side].cop_local
                cop += n * p_world
                load += n
        cop = cop / load if load > 0 else np.full(2, np.nan)
        row["cop_x"], row["cop_y"] = float(cop[0]), float(cop[1])
        row["cop_frontal_from_com"] = float(forward @ (cop - com[:2]))
        row["cop_lateral_from_com"] = float(left @ (cop - com[:2]))
        row["support"] = state.support_phase.value
        row["force_frontal"] = float(forward @ sim.true_wrench[:2])
        row["force_lateral"] = float(left @ sim.true_wrench[:2])
        row["force_z"] = float(sim.true_wrench[2])
        rows.append(row)
    frame = pd.DataFrame(rows)
    summary: dict[str, object] = {
        "scenario": scenario.name,
        "seed": sim.seed,
        "follower": sim.follower,
        "variant": variant,
        "failure": sim.failure,
        "goal": sim.goal_time_s is not None,
        "collisions": sim.collisions,
        "success": sim.failure is None and sim.goal_time_s is not None and sim.collisions == 0,
        "t_end": round(sim.time_s, 3),
        "mass_kg": scenario.table.mass_kg,
        "length_m": scenario.table.length_m,
        "load_share": scenario.human.load_share,
    }
    late = frame[frame["t"] > frame["t"].iloc[-1] - window_s]
    for column in frame.columns:
        if column == "t" or not pd.api.types.is_numeric_dtype(frame[column]):
            continue
        values = late[column].to_numpy()
        summary[f"{column}_last"] = round(float(values[-1]), 4)
        summary[f"{column}_absmax"] = round(float(np.nanmax(np.abs(values))), 4)
    for group in ("arm_left", "arm_right", "torso", "legs"):
        counts = late[late[f"tau_ratio_{group}"] > 0.99][f"tau_joint_{group}"].value_counts()
        summary[f"saturated_{group}"] = {k: int(v) for k, v in counts.items()}
    summary["frac_saturated_partner"] = round(float(late["partner_saturated"].mean()), 3)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        stem = f"{scenario.name}-{sim.follower}-s{sim.seed}"
        frame.to_parquet(out / f"{stem}-diag.parquet")
        sim.frame().to_parquet(out / f"{stem}-log.parquet")
    return summary


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="+", help="shipped names or TOML files")
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument("--followers", default=None, help="comma-separated; the scenario's")
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--window", type=float, default=2.0)
    parser.add_argument("--duration", type=float, default=None, help="cut the run short [s]")
    parser.add_argument("--jobs", type=int, default=1, help="parallel processes")
    parser.add_argument(
        "--variant",
        default="default",
        help="parameters changed, SECTION.FIELD=VALUE joined by + (e.g. safety.reach_max_m=0.6)",
    )
    args = parser.parse_args(argv)
    followers = args.followers.split(",") if args.followers else [None]
    runs = [(s, f) for s in args.scenarios for f in followers]
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        futures = [
            pool.submit(
                diagnose, s, args.seed, f, args.out, args.window, args.duration, args.variant
            )
            for s, f in runs
        ]
        for future in futures:
            print(json.dumps(future.result()), flush=True)


if __name__ == "__main__":
    main()
