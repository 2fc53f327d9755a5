# The two set-up commands of the README. Each works on a fresh clone with nothing
# installed: the first target builds .venv and installs the project with its test extras.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: test test-fast report bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $(STAMP)

test: $(STAMP)
	$(BIN)/pytest -q

test-fast: $(STAMP)
	$(BIN)/pytest -q -m "not jsbsim and not slow"

report: $(STAMP)
	$(BIN)/harness report --out results

bench: $(STAMP)
	$(BIN)/python bench/bench_hand_methods.py
	$(BIN)/python bench/bench_harness_run.py
	$(BIN)/python bench/bench_whatif.py
	$(BIN)/python bench/bench_whatif_memory.py
	$(BIN)/python bench/bench_sampling.py --dask
	$(BIN)/python bench/bench_report.py

clean:
	rm -rf $(VENV) build *.egg-info
