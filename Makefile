# Every target installs what it needs first (uv, then the locked environment), so on a fresh
# machine `make run` and `make test` are the whole set-up. uv comes from PATH if there is one,
# otherwise tools/bootstrap.sh installs it into .tools/venv (a virtual environment of
# $(PYTHON); nothing system-wide, so a stock "externally managed" Debian/Ubuntu Python works).
PYTHON ?= python3
export PYTHON
UV := tools/uv
# `make test TESTS="tests/cli -x"`: a part of the suite.
TESTS ?=
# `make run ARGS="side_step --seed 3"`: another scenario or options.
ARGS ?=

.PHONY: setup run test lint typecheck bench bench-quick figures compare clean fast pure

setup:
	@$(UV) sync --frozen

run: setup
	$(UV) run --frozen cocarry run $(ARGS)

test: setup
	$(UV) run --frozen pytest $(TESTS)

lint: setup
	$(UV) run --frozen ruff check .
	$(UV) run --frozen ruff format --check .

typecheck: setup
	$(UV) run --frozen mypy

bench: setup
	$(UV) run --frozen python benchmarks/run_all.py

bench-quick: setup
	$(UV) run --frozen python benchmarks/run_all.py --quick

# The README's images, regenerated from a fresh run (docs/images/); MUJOCO=1 also renders the
# MuJoCo poster (needs MUJOCO_GL=egl, a few minutes).
MUJOCO ?=
figures: setup
	$(UV) run --frozen python tools/make_figures.py $(if $(MUJOCO),--mujoco)

compare: setup
	$(UV) run --frozen cocarry compare

# Opt-in: the dyad run's hot modules compiled with mypyc into extension modules next to their
# sources (needs a C compiler; without one, a notice and the pure modules). An edited source
# makes the whole build unused until the next `make fast` (`cocarry --version` tells which
# runs); `make pure` removes it. tools/build_compiled.py, docs/results.md (issue 9).
fast: setup
	$(UV) run --frozen python tools/build_compiled.py

pure: setup
	$(UV) run --frozen python tools/build_compiled.py --clean

clean:
	rm -rf runs .pytest_cache .mypy_cache .ruff_cache
