# The two set-up commands of the README. Each works on a fresh clone with nothing
# installed: the first target builds .venv and installs the project with its test extras.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

# Bytecode, kept inside the venv: Python compiles each module it imports, and where the environment says
# PYTHONDONTWRITEBYTECODE (as some CI images do) it compiled pandas, numpy and matplotlib again in every
# process the suite starts, 1.6 s each; with the prefix the checkout itself gets no __pycache__
unexport PYTHONDONTWRITEBYTECODE
export PYTHONPYCACHEPREFIX := $(CURDIR)/$(VENV)/pycache

# the suite on every core, a test file to a worker (files that share flights together, tests/conftest.py):
# a module's fixtures (its flights) are built once
PYTEST := $(BIN)/pytest -q -n auto --dist loadgroup

.PHONY: calibrate test test-fast lint browser report bench package-sweep clean

# --no-compile: pip would byte-compile every installed module, most of them never imported, and that is most
# of the time an install takes; Python compiles what a run imports, once, on first import
$(STAMP): pyproject.toml setup.py
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet --no-compile -e '.[test]'
	touch $(STAMP)

test: $(STAMP) lint browser
	$(PYTEST) --durations=15

# ruff (pycodestyle, pyflakes, import order, bugbear, simplify, RUF, complexity) and mypy (strict on analytic/
# and harness/), both on the whole tree and configured in pyproject.toml
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy

test-fast: $(STAMP)
	$(PYTEST) -m "not jsbsim and not slow"

# Debian's chromium for the tests that render the pages (apt-get update first: a fresh machine's
# package lists are empty); where it cannot be installed those tests skip, and fail under CI=true
browser: $(STAMP)
	@$(BIN)/python tests/browser.py

report: $(STAMP)
	$(BIN)/harness report --out results

# the benchmarks, each printing its ratios (medians of three rounds, each against the bare take-off flown in
# the same run) and appending its headline figures to bench/history.csv, the history the docs' benchmarks
# page renders; BENCH_FLAGS= prints them and records nothing
BENCH_FLAGS ?= --record
bench: $(STAMP)
	$(BIN)/python bench/bench_hand_methods.py $(BENCH_FLAGS)
	$(BIN)/python bench/bench_harness_run.py $(BENCH_FLAGS)
	$(BIN)/python bench/bench_whatif.py $(BENCH_FLAGS)
	$(BIN)/python bench/bench_whatif_costs.py $(BENCH_FLAGS)
	$(BIN)/python bench/bench_whatif_memory.py $(BENCH_FLAGS)
	$(BIN)/python bench/bench_sampling.py --dask $(BENCH_FLAGS)
	$(BIN)/python bench/bench_report.py $(BENCH_FLAGS)
	$(BIN)/python bench/bench_suite.py $(BENCH_FLAGS)

# every jsbsim package aircraft and take-off script through harness compare: the table
# results/package_sweep.csv, which the docs render when the site is built; about five minutes on two cores
package-sweep: $(STAMP)
	$(BIN)/python bench/package_sweep.py

# the aircraft harness calibrate writes, from neutral constants, a few minutes each: c172s on the
# package's c172r, the 172S sea-level row and the 172S climb table; c172m's recipe rerun on c172m's base
# and the 172M sea-level row into results/ (tests/studies/test_calibrate.py compares it with c172m's constants);
# c172s's climb against the 172S table into results/validate_c172s/, which the docs render
calibrate: $(STAMP)
	$(BIN)/harness calibrate --base c172r --chart reference/poh_c172s_takeoff_sea_level.csv --name c172s \
	  --speeds reference/poh_c172s_speeds_by_weight.csv --airspeed-calibration 172S --mtow-lb 2550 \
	  --temperature-correction lycoming --climb reference/poh_c172s_climb.csv --replace
	$(BIN)/harness validate --aircraft c172s --climb reference/poh_c172s_climb.csv --out results/validate_c172s
	$(BIN)/harness calibrate --base c172m --chart reference/poh_c172m_takeoff_sea_level.csv --name c172m_recipe \
	  --airspeed-calibration 172M \
	  --out results/calibrate_c172m --replace

clean:
	rm -rf $(VENV) build *.egg-info
