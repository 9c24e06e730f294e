"""Run every benchmark and print its figures: ``make bench`` (``--quick``: a short smoke run).

Each benchmark runs as its own process (``python benchmarks/bench_X.py``), as a user would run
it alone: no module state shared between them, and one that fails does not hide the others.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).parent
BENCHMARKS = ("bench_control", "bench_walking", "bench_mujoco", "bench_web")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="each benchmark's short mode")
    parser.add_argument("only", nargs="*", help=f"a subset of {', '.join(BENCHMARKS)}")
    args = parser.parse_args(argv)
    unknown = sorted(set(args.only) - set(BENCHMARKS))
    if unknown:
        parser.error(f"unknown benchmark {', '.join(unknown)}: one of {', '.join(BENCHMARKS)}")
    failed = []
    for name in args.only or BENCHMARKS:
        print(f"== {name}", flush=True)
        start = time.monotonic()
        command = [sys.executable, str(HERE / f"{name}.py"), *(["--quick"] if args.quick else [])]
        code = subprocess.call(command)
        print(
            f"== {name}: {'ok' if code == 0 else f'FAILED ({code})'}, "
            f"{time.monotonic() - start:.1f} s\n",
            flush=True,
        )
        if code != 0:
            failed.append(name)
    if failed:
        print(f"failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
