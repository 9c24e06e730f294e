"""The ``cocarry`` command: run scenarios, compare followers, plot saved logs."""

from __future__ import annotations

import argparse
import json
import logging
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from cocarry import __version__
from cocarry.errors import CocarryError
from cocarry.scenario.loader import DEFAULT_SCENARIO, shipped_scenarios
from cocarry.scenario.scenario import FOLLOWERS

log = logging.getLogger("cocarry")


def _progress(label: str, quiet: bool) -> Callable[[float], None] | None:
    if quiet:
        return None
    tty = sys.stderr.isatty()
    last = [-1]

    def report(fraction: float) -> None:
        percent = int(100 * fraction)
        if tty:
            bar = "#" * (percent // 4)
            sys.stderr.write(f"\r{label} [{bar:<25}] {percent:3d} %")
            if fraction >= 1.0:
                sys.stderr.write("\n")
        elif percent // 25 != last[0] // 25 or (fraction >= 1.0 and last[0] < 100):
            sys.stderr.write(f"{label}: {percent} %\n")
        last[0] = percent
        sys.stderr.flush()

    return report


def _print_summary(summary: dict, folder: Path | None) -> None:
    keys = (
        "success",
        "collisions",
        "completion_time_s",
        "robot_force_frontal_rms_N",
        "passive_force_frontal_rms_N",
        "human_force_rms_N",
        "recognition_accuracy",
    )
    for key in keys:
        value = summary.get(key)
        text = f"{value:.3f}" if isinstance(value, float) else str(value)
        print(f"  {key:<30} {text}")
    if folder is not None:
        print(f"outputs in {folder}/ (log.parquet, summary.json, figures/)")


def cmd_run(args: argparse.Namespace) -> int:
    from cocarry.runner import run_scenario

    result = run_scenario(
        args.scenario,
        seed=args.seed,
        follower=args.follower,
        backend=args.backend,
        out=args.out,
        figures=not args.no_figures,
        progress=_progress(f"{args.scenario}", args.quiet),
    )
    s = result.summary
    print(f"{result.scenario.name} (seed {s['seed']}, {s['follower']}, {args.backend})")
    _print_summary(result.summary, result.folder)
    return 0 if result.summary["success"] or result.scenario.goal is None else 1


def cmd_compare(args: argparse.Namespace) -> int:
    from cocarry.analysis.comparison import comparison_table, gap_closed
    from cocarry.runner import run_scenario

    base = (
        args.out if args.out is not None else Path("runs") / f"compare_{Path(args.scenario).stem}"
    )
    summaries = {}
    for follower in ("passive", "proactive", "adaptive", "learned", "oracle"):
        result = run_scenario(
            args.scenario,
            seed=args.seed,
            follower=follower,
            backend=args.backend,
            out=base / follower,
            figures=not args.no_figures,
            progress=_progress(f"{follower:>9}", args.quiet),
        )
        summaries[follower] = result.summary
    print(f"{args.scenario}, seed {summaries['proactive']['seed']}, backend {args.backend}")
    print("(forces over the phase where the robot follows)")
    print(comparison_table(summaries))
    gaps = {f: gap_closed(summaries, f) for f in ("proactive", "adaptive", "learned")}
    report = {"summaries": summaries, "gap_closed": gaps}
    (base / "compare.json").write_text(json.dumps(report, indent=2) + "\n")
    print(f"outputs in {base}/")
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    if args.episodes is not None or args.population is not None:
        return _evaluate_population(args)
    if args.resume or args.engine != "local" or args.workers is not None:
        print(
            "cocarry: error: --engine, --workers and --resume evaluate a population: "
            "give --episodes N (and --population FILE)",
            file=sys.stderr,
        )
        return 2
    import dataclasses

    import numpy as np

    from cocarry.runner import simulate
    from cocarry.scenario.loader import load_scenario
    from cocarry.simulation.human.partner_population import PartnerPopulation

    base = load_scenario(args.scenario)
    partners = list(PartnerPopulation().sample(base.human, args.partners, args.seed))
    followers = ("passive", "proactive", "oracle")
    rows: dict[str, list[dict]] = {f: [] for f in followers}
    report = _progress("partners", args.quiet)
    for i, human in enumerate(partners):
        scenario = dataclasses.replace(base, human=human)
        for follower in followers:
            result = simulate(scenario, seed=args.seed + i, follower=follower, backend=args.backend)
            rows[follower].append(result.summary)
        if report is not None:
            report((i + 1) / len(partners))
    key = "robot_force_frontal_rms_N"
    print(
        f"{args.scenario}: {len(partners)} partners drawn with seed {args.seed} (PartnerPopulation)"
    )
    header = ("follower", "success", "collisions", "force RMS mean [N]", "worst [N]")
    print(f"{header[0]:<10} {header[1]:>8} {header[2]:>11} {header[3]:>19} {header[4]:>10}")
    for follower in followers:
        forces = np.array([r[key] for r in rows[follower]])
        success = np.mean([r["success"] for r in rows[follower]])
        collisions = sum(r["collisions"] for r in rows[follower])
        mean, worst = forces.mean(), forces.max()
        print(f"{follower:<10} {success:8.2f} {collisions:11d} {mean:19.2f} {worst:10.2f}")
    ratio = np.array(
        [p[key] / q[key] for p, q in zip(rows["proactive"], rows["passive"], strict=True)]
    )
    print(
        f"proactive / passive force, per partner: mean {ratio.mean():.2f}, worst {ratio.max():.2f}"
    )
    return 0


def _evaluate_population(args: argparse.Namespace) -> int:
    from cocarry.evaluation.evaluation_run import EvaluationConfig, evaluate

    out = args.out if args.out is not None else Path("runs") / f"evaluate_{args.split}"
    config = EvaluationConfig(
        out=out,
        episodes=args.episodes if args.episodes is not None else 20,
        split=args.split,
        seed=args.seed,
        followers=tuple(args.followers.split(",")),
        backend=args.backend,
        engine=args.engine,
        workers=args.workers,
        address=args.address,
        population_file=args.population,
        resume=args.resume,
        quiet=args.quiet,
        log_level=logging.INFO if args.verbose else logging.ERROR,
    )
    result = evaluate(config)
    print(
        f"{config.episodes} episodes of the {config.split} split x {len(config.followers)} "
        f"followers: {result.session_runs} runs now in {result.wall_s:.1f} s"
    )
    from cocarry.evaluation.evaluation_report import summary_table

    print(summary_table(result.frame, config.followers))
    print(f"outputs in {out}/ (episodes.parquet, report.md, figures/, scenarios/)")
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    from cocarry.analysis.figures import write_figures
    from cocarry.analysis.run_log import load_log
    from cocarry.scenario.scenario import Scenario

    frame, metadata = load_log(args.log)
    params = metadata.get("scenario_parameters")
    scenario = Scenario.from_dict(params, source=str(args.log)) if params else Scenario()
    out = args.out if args.out is not None else Path(args.log).parent / "figures"
    paths = write_figures(
        frame,
        out,
        scenario.walls,
        scenario.doors,
        (scenario.table.length_m, scenario.table.width_m),
    )
    for p in paths:
        print(p)
    return 0


def cmd_scenarios(args: argparse.Namespace) -> int:
    from cocarry.scenario.loader import load_scenario

    for name in shipped_scenarios():
        print(f"{name:<16} {load_scenario(name).description}")
    return 0


def cmd_schema(args: argparse.Namespace) -> int:
    from cocarry.analysis.log_schema import schema_markdown

    print(schema_markdown())
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cocarry",
        description="A humanoid robot carrying a table with a person, proactively.",
    )
    parser.add_argument("--version", action="version", version=f"cocarry {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log events (INFO)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "scenario",
            nargs="?",
            default=DEFAULT_SCENARIO,
            help=f"shipped scenario name or TOML file (default: {DEFAULT_SCENARIO}); "
            "see `cocarry scenarios`",
        )
        p.add_argument("--seed", type=int, default=None, help="seed (default: the scenario's)")
        p.add_argument("--backend", default="dyad", choices=["dyad", "mujoco"], help="simulator")
        p.add_argument("--out", type=Path, default=None, help="output folder")
        p.add_argument("--no-figures", action="store_true", help="skip the figures")
        p.add_argument("-q", "--quiet", action="store_true", help="no progress display")

    p_run = sub.add_parser("run", help="run a scenario and write its log, summary and figures")
    common(p_run)
    p_run.add_argument("--follower", choices=FOLLOWERS, default=None, help="follower planner")
    p_run.set_defaults(func=cmd_run)

    p_cmp = sub.add_parser(
        "compare",
        help="passive, proactive (the paper's), adaptive, learned and oracle followers on one "
        "scenario and seed",
    )
    common(p_cmp)
    p_cmp.set_defaults(func=cmd_compare)

    p_eval = sub.add_parser(
        "evaluate", help="passive, proactive and oracle over a population of simulated partners"
    )
    common(p_eval)
    p_eval.add_argument("--partners", type=int, default=20, help="how many partners (default 20)")
    pop = p_eval.add_argument_group(
        "population", "evaluate over drawn episodes (given --episodes or --population)"
    )
    pop.add_argument("--population", type=Path, default=None, help="population TOML file")
    pop.add_argument("--episodes", type=int, default=None, help="how many episodes")
    pop.add_argument("--split", choices=["train", "test"], default="test", help="default test")
    pop.add_argument(
        "--followers",
        default="passive,proactive,oracle",
        help="comma-separated follower planners (default passive,proactive,oracle)",
    )
    pop.add_argument("--engine", choices=["local", "ray"], default="local", help="default local")
    pop.add_argument("--address", default=None, help="Ray cluster to join (--engine ray)")
    pop.add_argument(
        "--workers", type=int, default=None, help="processes (local) or CPUs (ray); default 1 / all"
    )
    pop.add_argument("--resume", action="store_true", help="continue an interrupted evaluation")
    p_eval.set_defaults(func=cmd_evaluate, seed=0)

    p_plot = sub.add_parser("plot", help="draw the figures of a saved log")
    p_plot.add_argument("log", type=Path, help="a log.parquet written by `cocarry run`")
    p_plot.add_argument("--out", type=Path, default=None, help="figure folder")
    p_plot.set_defaults(func=cmd_plot)

    from cocarry.web.serve import add_serve_arguments, serve_command

    p_serve = sub.add_parser("serve", help="live web app: pilot the robot or be the human partner")
    add_serve_arguments(p_serve)
    p_serve.set_defaults(func=serve_command)

    p_list = sub.add_parser("scenarios", help="list the shipped scenarios")
    p_list.set_defaults(func=cmd_scenarios)

    p_schema = sub.add_parser("schema", help="print the log schema (Markdown)")
    p_schema.set_defaults(func=cmd_schema)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return int(args.func(args))
    except CocarryError as exc:
        print(f"cocarry: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cocarry: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
