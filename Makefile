# Set-up and the two main jobs. `make demo` and `make test` create .venv when it is missing.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test test-all check-install install assets specs bench bench-smoke lint clean

$(STAMP): pyproject.toml setup.py
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	# The CPU build of torch first: an unpinned torch would pull a multi-GB CUDA build.
	$(BIN)/python -m pip install -q torch==2.13.0
	$(BIN)/python -m pip install -q -e '.[dev]'
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/acrg-bench demo

# Two pytest-xdist workers, each test file on one of them (--dist loadfile), so that a file's module fixtures
# are built once; TEST_WORKERS=0 runs the suite in this process.
TEST_WORKERS ?= 2
test: $(STAMP)
	$(BIN)/python -m pytest -q -n $(TEST_WORKERS) --dist loadfile

test-all: $(STAMP)
	$(BIN)/python -m pytest -q -m '' -n $(TEST_WORKERS) --dist loadfile

# A plain `pip install .` into a throwaway venv under /tmp, used from another directory (CI runs it).
check-install:
	PY=$(PY) bash .ci/check-install

assets: $(STAMP)
	$(BIN)/acrg-bench build-assets

specs: $(STAMP)
	$(BIN)/acrg-bench build-scenes --specs-only

bench: $(STAMP)
	$(BIN)/python -m bench.speed.generation

# Every speed benchmark of bench/speed/ for a few seconds on tiny (CI runs it): a benchmark that rots fails.
bench-smoke: $(STAMP)
	$(BIN)/python -m bench.smoke

lint: $(STAMP)
	$(BIN)/ruff check acrg_bullet agents tests bench

clean:
	rm -rf $(VENV) .pytest_cache build *.egg-info
