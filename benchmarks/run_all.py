"""Run every benchmark and print its figures: ``make bench``."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

HERE = Path(__file__).parent
QUICK = {
    "bench_walking": ["--quick"],
    "bench_web": ["--seconds", "5"],
    "bench_control": ["--repeat", "2"],
}


def main() -> int:
    for name in ("bench_control", "bench_walking", "bench_mujoco", "bench_web"):
        path = HERE / f"{name}.py"
        spec = importlib.util.spec_from_file_location(name, path)
        if spec is None or spec.loader is None:
            raise SystemExit(f"cannot load {path}")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        print(f"== {name}")
        sys.stdout.flush()
        module.main(QUICK.get(name, []) if "--quick" in sys.argv else [])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
