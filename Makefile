# Every target installs what it needs first (uv, then the locked environment), so on a
# fresh machine `make run` and `make test` are the whole set-up.
PYTHON ?= python3
UV := $(shell command -v uv 2>/dev/null)
ifeq ($(UV),)
UV := $(PYTHON) -m uv
endif

.PHONY: setup run test lint typecheck bench compare clean

setup:
	@$(PYTHON) -m uv --version >/dev/null 2>&1 || command -v uv >/dev/null 2>&1 || $(PYTHON) -m pip install --quiet "uv>=0.4"
	@$(UV) sync --frozen --quiet

run: setup
	$(UV) run --frozen cocarry run

test: setup
	$(UV) run --frozen pytest

lint: setup
	$(UV) run --frozen ruff check .
	$(UV) run --frozen ruff format --check .

typecheck: setup
	$(UV) run --frozen mypy

bench: setup
	$(UV) run --frozen python benchmarks/run_all.py

compare: setup
	$(UV) run --frozen cocarry compare

clean:
	rm -rf runs .pytest_cache .mypy_cache .ruff_cache
