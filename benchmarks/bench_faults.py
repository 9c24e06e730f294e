"""Injected faults with and without the safety supervisor (issue 12), on the dyad.

For each case: a shipped scenario with one fault list, run with the supervisor (the
default) and without it (the paper's scheme), printing the hands' largest speed (the
command dX and the servo's output), acceleration and reach to the CoM, the largest
horizontal force of the robot and of the partner, the collisions and the outcome.

Usage: uv run python benchmarks/bench_faults.py [--case spike|bias_y|bias_x|bias_start|all]
"""

from __future__ import annotations

import argparse
import dataclasses

import numpy as np

from cocarry.runner import simulate
from cocarry.scenario import load_scenario
from cocarry.scenario.fault import Fault

CASES = {
    "spike": ("two_doors", [Fault("force_spike", 8.0, 0.1, 500.0, "x")]),
    "bias_y": ("two_doors", [Fault("force_bias", 8.0, 100.0, 30.0, "y")]),
    "bias_x": ("two_doors", [Fault("force_bias", 8.0, 100.0, 30.0, "x")]),
    "bias_start": ("two_doors", [Fault("force_bias", 0.0, 100.0, 30.0, "y")]),
    "catalogue": ("faults", None),
}


def measure(name: str, faults: list[Fault] | None, enabled: bool) -> dict[str, float]:
    base = load_scenario(name)
    scenario = dataclasses.replace(
        base,
        faults=tuple(faults) if faults is not None else base.faults,
        safety=dataclasses.replace(base.safety, enabled=enabled),
    )
    result = simulate(scenario)
    f = result.frame
    dt = scenario.control.period_s
    return {
        "dX_max": float(np.hypot(f.dX_x, f.dX_y).max()),
        "hands_max": float((np.hypot(np.diff(f.hands_x), np.diff(f.hands_y)) / dt).max()),
        "accel_max": float((np.hypot(np.diff(f.dX_x), np.diff(f.dX_y)) / dt).max()),
        "reach_max": float(np.hypot(f.X_x - f.robot_body_x, f.X_y - f.robot_body_y).max()),
        "robot_force_max": float(np.hypot(f.Ftrue_x, f.Ftrue_y).max()),
        "partner_force_max": float(np.hypot(f.Fh_x, f.Fh_y).max()),
        "collisions": float(result.summary["collisions"]),
        "success": float(result.summary["success"]),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", default="all", choices=[*CASES, "all"])
    args = parser.parse_args(argv)
    cases = CASES if args.case == "all" else {args.case: CASES[args.case]}
    print("case        supervisor  dX   hands  accel  reach  F_robot  F_partner  coll  success")
    print("                        [m/s] [m/s] [m/s2]  [m]    [N]      [N]")
    for label, (name, faults) in cases.items():
        for enabled in (True, False):
            m = measure(name, faults, enabled)
            print(
                f"{label:<11} {'on' if enabled else 'off':<10} {m['dX_max']:5.2f} "
                f"{m['hands_max']:5.2f} {m['accel_max']:6.1f} {m['reach_max']:6.2f} "
                f"{m['robot_force_max']:7.1f} {m['partner_force_max']:9.1f} "
                f"{m['collisions']:5.0f}  {bool(m['success'])}"
            )


if __name__ == "__main__":
    main()
