# The project's commands. Each target creates .venv from requirements.txt when it is missing.
#   make run    the main job: the default landing through the ROS stack (simulator, DT
#               controller, recorder), summary and plots in bags/<run>/; ARGS=... for more
#   make test   the whole test suite (lint, types, pure tests, then the ROS tier)
#   make bench  the benchmarks; the last line printed is one JSON object of figures
#   make campaign       the README's campaign table: the committed landing campaigns
#               (fixed seeds) into campaigns/<name>/, the table into campaigns/table.md
#   make reference-bag  re-record bags/reference/short_dt and replay-check it
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

# ROS traffic stays on this machine, on a domain of the run's own (a user may override both).
export ROS_AUTOMATIC_DISCOVERY_RANGE ?= LOCALHOST
export ROS_DOMAIN_ID ?= $(shell echo $$(( $$$$ % 90 + 5 )))
export PYTHONDONTWRITEBYTECODE ?=

.PHONY: run demo figures test test-fast lint bench venv clean campaign campaign-table \
	reference-bag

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

# The README's campaign table. Each line is one committed campaign (scenario, turbulence,
# gust penetration, seeds from 0), both controllers; outputs in $(CAMPAIGN_DIR)/<name>/
# (runs.csv, statistics.csv/.md, summary.json, dispersion.png, campaign.json) and the table
# generated from their summary.json files into $(CAMPAIGN_DIR)/table.md. A run over
# CAMPAIGN_RUN_TIMEOUT seconds of wall time counts as a failure, so the campaign ends within
# (runs x CAMPAIGN_RUN_TIMEOUT / jobs). Smoke version:
#   make campaign CAMPAIGN_SEEDS=2 CAMPAIGN_DIR=/tmp/campaigns
# (CAMPAIGN_SEEDS replaces every turbulent campaign's seed count; ARGS is added to every
# landing_campaign command, e.g. ARGS="--jobs 4" or ARGS="--controllers baseline").
CAMPAIGN_DIR ?= campaigns
CAMPAIGN_SEEDS ?=
CAMPAIGN_RUN_TIMEOUT ?= 900
CAMPAIGN := $(VENV)/bin/landing_campaign --controllers dt baseline --first-seed 0 \
	--run-timeout $(CAMPAIGN_RUN_TIMEOUT)
campaign_seeds = $(if $(CAMPAIGN_SEEDS),$(CAMPAIGN_SEEDS),$(1))
CAMPAIGN_NAMES := calm light moderate light_point

campaign: $(STAMP)
	$(CAMPAIGN) --scenario default_landing --turbulence none --seeds 1 \
		--output $(CAMPAIGN_DIR)/calm $(ARGS)
	$(CAMPAIGN) --scenario turbulent_landing --turbulence light --gust-penetration hull \
		--seeds $(call campaign_seeds,100) --output $(CAMPAIGN_DIR)/light $(ARGS)
	$(CAMPAIGN) --scenario turbulent_landing --turbulence moderate --gust-penetration hull \
		--seeds $(call campaign_seeds,50) --output $(CAMPAIGN_DIR)/moderate $(ARGS)
	$(CAMPAIGN) --scenario turbulent_landing --turbulence light --gust-penetration point \
		--seeds $(call campaign_seeds,50) --output $(CAMPAIGN_DIR)/light_point $(ARGS)
	$(MAKE) --no-print-directory campaign-table CAMPAIGN_DIR=$(CAMPAIGN_DIR)

# the table alone, from the campaigns' summary.json files
campaign-table: $(STAMP)
	$(VENV)/bin/landing_campaign --table $(CAMPAIGN_NAMES:%=$(CAMPAIGN_DIR)/%/summary.json) \
		--table-output $(CAMPAIGN_DIR)/table.md

# The reference bag of the replay check: the short landing through the ROS stack with the DT
# controller (run_landing's process logs left out), then replay_check over every cycle.
REFERENCE_DIR ?= bags/reference
REFERENCE_BAG ?= short_dt
reference-bag: $(STAMP)
	rm -rf $(REFERENCE_DIR)/$(REFERENCE_BAG) $(REFERENCE_DIR)/.$(REFERENCE_BAG).logs
	$(VENV)/bin/run_landing --scenario scenarios/short_landing.yaml --controller dt \
		--output-dir $(REFERENCE_DIR) --run-name $(REFERENCE_BAG) \
		|| test -f $(REFERENCE_DIR)/$(REFERENCE_BAG)/metadata.yaml
	rm -rf $(REFERENCE_DIR)/.$(REFERENCE_BAG).logs
	$(VENV)/bin/replay_check $(REFERENCE_DIR)/$(REFERENCE_BAG)

clean:
	rm -rf $(VENV) build *.egg-info .mypy_cache .ruff_cache .pytest_cache
