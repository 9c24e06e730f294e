"""Compile the dyad run's hot modules with mypyc, in place (opt-in: ``make fast``).

Run: ``uv run --frozen python tools/build_compiled.py`` (``--clean`` removes the compiled
modules again; ``make pure`` does that).

mypyc (it ships with mypy) turns the typed modules of ``HOT_MODULES`` into C extension modules
written next to their ``.py`` files in ``src/cocarry`` (the editable install imports them from
there, in preference to the source). ``src/cocarry/_compiled.json`` records the SHA-256 of every
compiled source: ``cocarry._compiled`` checks it when the package is imported, and if any of
those sources has been edited since the build (or ``COCARRY_PURE=1`` is set), every compiled
module is bypassed and the pure-Python source runs, with a one-line notice. Without a C
compiler (or without setuptools, which mypyc's build uses) nothing is built and the pure
modules stay in use, with a one-line notice; the script then exits 0.

The floats are the interpreter's: mypyc computes with C doubles in the same order as the
source; ``-ffp-contract=off`` keeps the C compiler from fusing a multiply and an add (FMA),
and no ``-ffast-math``. The logs of the shipped scenarios are bit-identical compiled or not
(docs/results.md, issue 9, session 5).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import sys
import sysconfig
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
PACKAGE = SRC / "cocarry"
MANIFEST = PACKAGE / "_compiled.json"

#: The modules of the dyad tick with legs (the profile of `benchmarks/bench_control.py`), with
#: the base classes they derive from. Classes that other (interpreted) modules or the tests
#: subclass carry ``@mypyc_attr(allow_interpreted_subclasses=True)``. Modules defining
#: ``Parameters`` dataclasses (validated by introspection) stay interpreted.
HOT_MODULES = (
    "analysis/controller_row.py",
    "analysis/run_log.py",
    "control/admittance_law.py",
    "control/mass_estimator.py",
    "devices/input_device.py",
    "devices/joystick_text.py",
    "planning/desired_trajectory.py",
    "planning/haptic_cues.py",
    "planning/joystick_leader.py",
    "planning/planner.py",
    "planning/primitive.py",
    "planning/primitive_fsm.py",
    "planning/proactive_follower.py",
    "planning/template_planner.py",
    "planning/template_trajectory.py",
    "planning/transition_graph.py",
    "planning/velocity_filter.py",
    "safety/desired_limiter.py",
    "safety/intervention.py",
    "safety/motion_limiter.py",
    "safety/safety_supervisor.py",
    "safety/sensor_monitor.py",
    "scene/intention_script.py",
    "scheme/carry_controller.py",
    "scheme/role_manager.py",
    "simulation/dyad/dyad_simulator.py",
    "simulation/dyad/force_sensor.py",
    "simulation/dyad/hand_servo.py",
    "simulation/dyad/table_body.py",
    "simulation/fault_injector.py",
    "simulation/human/impedance_human.py",
    "simulation/human/partner_model.py",
    "simulation/noise_block.py",
    "simulation/run_monitor.py",
    "simulation/simulation_host.py",
    "walking/body_regulator.py",
    "walking/footstep_orientation_qp.py",
    "walking/qp_solver.py",
    "walking/reference_saturation.py",
    "walking/step_timing.py",
    "walking/support_phase.py",
    "walking/support_preview.py",
    "walking/swing_trajectory.py",
    "walking/walking_mpc.py",
    "walking/walking_pattern_generator.py",
    "walking/walking_state.py",
    "world/clearance_guard.py",
    "world/collision.py",
    "world/world_map.py",
)

_EXT = sysconfig.get_config_var("EXT_SUFFIX") or ".so"


def module_name(path: str) -> str:
    return "cocarry." + path.removesuffix(".py").replace("/", ".")


def source_hash(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _notice(text: str) -> None:
    print(f"cocarry: {text}", file=sys.stderr)


def clean() -> int:
    """Remove every compiled module and the manifest: the pure-Python package again."""
    removed = 0
    for path in [*PACKAGE.rglob(f"*{_EXT}"), *SRC.glob(f"*__mypyc{_EXT}")]:
        path.unlink()
        removed += 1
    if MANIFEST.exists():
        MANIFEST.unlink()
    print(f"removed {removed} compiled modules; the pure-Python modules are in use")
    return 0


def build(jobs: int) -> int:
    try:
        import setuptools  # noqa: F401  (mypyc's build runs on it)
        from mypyc.build import mypycify
    except ImportError as exc:
        _notice(f"not compiled ({exc.name} is missing); the pure-Python modules stay in use")
        return 0
    compiler = (os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc").split()[0]
    if shutil.which(compiler) is None:
        _notice("not compiled (no C compiler); the pure-Python modules stay in use")
        return 0
    from setuptools import setup

    sources = [str(PACKAGE / path) for path in HOT_MODULES]
    # No FMA contraction and no fast-math: the same IEEE operations, in the same order, as the
    # interpreter.
    os.environ["CFLAGS"] = (os.environ.get("CFLAGS", "") + " -ffp-contract=off").strip()
    with tempfile.TemporaryDirectory(prefix="cocarry-mypyc-") as tmp:
        cwd = Path.cwd()
        try:
            os.chdir(ROOT)  # mypy reads [tool.mypy] from pyproject.toml
            extensions = mypycify(sources, opt_level="3", target_dir=str(Path(tmp) / "c"))
            os.chdir(tmp)  # setuptools is not to read the project's own pyproject.toml
            setup(
                name="cocarry-compiled",
                ext_modules=extensions,
                script_args=[
                    "-q",
                    "build_ext",
                    "--build-lib",
                    str(Path(tmp) / "lib"),
                    "--build-temp",
                    str(Path(tmp) / "temp"),
                    f"--parallel={jobs}",
                ],
            )
        except (SystemExit, Exception) as exc:  # a compiler error: keep the pure modules
            _notice(f"not compiled ({exc!r}); the pure-Python modules stay in use")
            clean()
            return 0
        finally:
            os.chdir(cwd)
        built = sorted((Path(tmp) / "lib").rglob(f"*{_EXT}"))
        clean()  # the old build goes only now that the new one is there
        for library in built:
            target = SRC / library.relative_to(Path(tmp) / "lib")
            shutil.copy2(library, target)
    manifest = {
        "python": sys.version.split()[0],
        "modules": {module_name(p): source_hash(PACKAGE / p) for p in HOT_MODULES},
    }
    MANIFEST.write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    print(f"compiled {len(HOT_MODULES)} modules with mypyc ({len(built)} extension files)")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clean", action="store_true", help="remove the compiled modules")
    parser.add_argument("--jobs", type=int, default=2, help="parallel C compilations")
    args = parser.parse_args(argv)
    return clean() if args.clean else build(args.jobs)


if __name__ == "__main__":
    sys.exit(main())
