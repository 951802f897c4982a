# mp3_stability: every target works from a fresh clone (see README.md).
SHELL := /bin/bash
PYTHON ?= python3
VENV := $(CURDIR)/.venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.requirements.stamp
# The venv is an ament prefix too (the ROS wheels install their share/ there).
ROS_ENV := export AMENT_PREFIX_PATH="$(VENV)$${AMENT_PREFIX_PATH:+:$$AMENT_PREFIX_PATH}"; \
	export PATH="$(VENV)/bin:$$PATH"
OUT ?= results

.PHONY: venv build test study bench clean

venv: $(STAMP)

# Rebuilt only when requirements.txt or setup.py change, so a second `make venv` is near-instant.
$(STAMP): requirements.txt setup.py
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	@touch $(VENV)/COLCON_IGNORE
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	@# The package itself, editable (PEP 660), so that `.venv/bin/mp3-stability` works from any
	@# directory once the venv is active; only that script (setup.py, MP3_STABILITY_CLI_ONLY). No
	@# dependencies (requirements.txt has them), no build isolation (the pinned setuptools). The
	@# node executables stay where colcon puts them (install/.../lib/mp3_stability/), for ros2 run.
	MP3_STABILITY_CLI_ONLY=1 $(PY) -m pip install --quiet --disable-pip-version-check --no-deps \
		--no-build-isolation -e $(CURDIR)
	@touch $(STAMP)

build: venv
	@$(ROS_ENV); cd $(CURDIR) && colcon --log-base log build --symlink-install \
		--paths . mp3_stability_interfaces third_party/tf2_msgs --build-base build --install-base install --event-handlers console_cohesion- \
		> /dev/null || { echo 'colcon build failed, see log/latest_build'; exit 1; }
	@echo "built: install/{mp3_stability,mp3_stability_interfaces,tf2_msgs} (source install/setup.bash)"

test: build
	@$(ROS_ENV); source install/setup.bash && MP3_STABILITY_MADE_VENV=1 $(PY) -m pytest

study: build
	@$(PY) -c 'import mp3_analysis.study' 2> /dev/null || { echo 'make study: the study' \
		'(issue "Steady states, linearization and modal analysis") is not implemented yet'; \
		exit 1; }
	@$(ROS_ENV); source install/setup.bash && $(PY) -m mp3_analysis study --out $(OUT)

bench: build
	@$(ROS_ENV); source install/setup.bash && $(PY) -m bench

clean:
	rm -rf build install log results .pytest_cache .ruff_cache
	find . -name __pycache__ -type d -prune -not -path './.venv/*' -exec rm -rf {} +
	rm -rf $(VENV)
