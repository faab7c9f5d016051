# The project's commands. Each target creates .venv from requirements.txt when it is missing.
#   make run    the main job: the default landing through the ROS stack (simulator, DT
#               controller, recorder), summary and plots in bags/<run>/; ARGS=... for more
#   make test   the whole test suite (lint, types, pure tests, then the ROS tier)
#   make bench  the benchmarks; the last line printed is one JSON object of figures
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

# ROS traffic stays on this machine, on a domain of the run's own (a user may override both).
export ROS_AUTOMATIC_DISCOVERY_RANGE ?= LOCALHOST
export ROS_DOMAIN_ID ?= $(shell echo $$(( $$$$ % 90 + 5 )))
export PYTHONDONTWRITEBYTECODE ?=

.PHONY: run demo figures test test-fast lint bench venv clean

venv: $(STAMP)

$(STAMP): requirements.txt setup.py
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $(STAMP)

run: $(STAMP)
	$(VENV)/bin/run_landing $(ARGS)

# the DT engine on its own: Kepler's problem and the vehicle model against DOP853
demo: $(STAMP)
	$(VENV)/bin/dt_demo

# the paper's figure: mu = 0, mu = 90 deg, mu_AUT and the full DT synthesis (figures/)
figures: $(STAMP)
	$(VENV)/bin/paper_figure --out figures

lint: $(STAMP)
	$(PY) -m ruff check airship_dt_control airship_sim test bench
	$(PY) -m mypy

test: $(STAMP)
	$(PY) -m pytest -q test

test-fast: $(STAMP)
	$(PY) -m pytest -q test -m "not ros and not slow"

bench: $(STAMP)
	$(PY) -m bench

clean:
	rm -rf $(VENV) build *.egg-info .mypy_cache .ruff_cache .pytest_cache
