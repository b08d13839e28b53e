# iflax-tools: install, test, and the experiments as recipes over tool calls.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
export PATH := $(CURDIR)/bin:$(PATH)

.PHONY: install test test-all bench clean

install: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt torch==2.13.0
	$(PY) -m pip install --quiet -c constraints.txt -e '.[test]'
	$(PY) -c "from iflax_tools.planner import fast_downward_driver; from iflax_tools.validator import validate_binary; print(fast_downward_driver()); print(validate_binary())"
	touch $@

test: install
	$(PY) -m pytest -q -x --durations=10

test-all: install
	$(PY) -m pytest -q -m ''

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache
