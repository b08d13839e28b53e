# iflax-tools: install, test, bench and demo here; the experiments, by job, in mk/ (every recipe a tool call
# that writes a file, so every intermediate artifact can be opened; see docs/training.md):
#   mk/data.mk    training, validation and test sets          make data
#   mk/learn.mk   a scorer from a folder of problems          make learn DOMAIN=<name> TRAIN_DIR=<folder>
#   mk/loop.mk    the bilevel loop and the offline baseline   make epoch, make train, make offline, make ship
#   mk/eval.mk    every method on the test sets, the tables   make eval, make eval-rules, make curves, make speed-ratio
#   mk/levers.mk  scorer and recovery levers on validation    make coverage, make pick, make val-fr, make levers-3r
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
export PATH := $(CURDIR)/bin:$(PATH)

# Exit codes the recipes accept, by name (iflax_tools/exitcodes.py; tests/test_exitcodes.py holds them equal).
EXIT_OK := 0
EXIT_UNSOLVABLE := 11
EXIT_UNSOLVED := 12
# A batch ends 0 when every problem was solved, else with the first failure's code: an outcome, not an error.
batch_ok = [ $$rc -eq $(EXIT_OK) ] || [ $$rc -eq $(EXIT_UNSOLVED) ] || [ $$rc -eq $(EXIT_UNSOLVABLE) ]

# Keep every intermediate artifact (graphs, scores, reports): they are what a user opens to inspect a run.
.SECONDARY:

.PHONY: install test test-all bench bench-warm bench-ground bench-incremental bench-cluster demo clean data epoch one-epoch train offline ship \
        learn learn-ship eval eval-reports eval-rules eval-paper-machine results readme curves speed-ratio calibrate coverage pick val-fr levers-3r train-levers FORCE

install: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt torch==2.13.0
	$(PY) -m pip install --quiet -c constraints.txt -e '.[train,cluster,up,test]'
	bin/plan --domain tests/data/pigeons-domain.pddl tests/data/pigeons-3.pddl --report /dev/null > /dev/null  # FD and VAL run
	touch $@

# Test files run on TEST_JOBS workers (pytest-xdist), each file on one worker so that its module fixtures are made once.
TEST_JOBS ?= 2
test: install
	$(PY) -m pytest -q -n $(TEST_JOBS) --dist loadfile --durations=15

test-all: install
	$(PY) -m pytest -q -n $(TEST_JOBS) --dist loadfile -m ''

# The plan3r table: 20 published 10x10 and 10 generated 12x12, lama vs iflax untrained vs trained on full plans.
BENCH_ARGS ?= --n10 20 --n12 10 --trained $(or $(wildcard runs/mazenamo-offline/model.npz),data/models/mazenamo.npz)
bench: install
	mkdir -p bench/results
	$(PY) bench/bench_upper.py | tee bench/results/upper.md
	$(PY) bench/bench_plan3r.py $(BENCH_ARGS) | tee bench/results/plan3r.md
	$(MAKE) bench-warm
	$(MAKE) bench-ground
	$(MAKE) bench-incremental
	$(MAKE) bench-cluster

# One epoch's planning (200 training tasks) through make -j2 and through a local Ray instance, side by side.
CLUSTER_BENCH_ARGS ?= --count 200 --reps 2
bench-cluster: install
	mkdir -p bench/results
	$(PY) bench/bench_cluster.py $(CLUSTER_BENCH_ARGS) > bench/results/cluster.md.tmp && mv bench/results/cluster.md.tmp bench/results/cluster.md
	cat bench/results/cluster.md

# Warm vs driver engine on 20 published 10x10 easy and 20 12x12 medium dev mazes; resumes from bench/results/warm.jsonl.
WARM_ARGS ?= --count 20 --steps 8
bench-warm: install
	mkdir -p bench/results
	$(PY) bench/bench_warm.py $(WARM_ARGS) > bench/results/warm.md.tmp && mv bench/results/warm.md.tmp bench/results/warm.md
	cat bench/results/warm.md

# Our grounder vs FD's translator on published dev sub-tasks of all three domains; resumes from bench/results/ground.jsonl.
GROUND_ARGS ?= --count 3 --steps 12 --repeat 3
bench-ground: install
	mkdir -p bench/results
	$(PY) bench/bench_ground.py $(GROUND_ARGS) > bench/results/ground.md.tmp && mv bench/results/ground.md.tmp bench/results/ground.md
	cat bench/results/ground.md

# Our grounder on the nested sub-tasks of one problem, the fixpoint continued against found from scratch.
bench-incremental: install
	mkdir -p bench/results
	$(PY) bench/bench_incremental.py $(INCREMENTAL_ARGS) > bench/results/incremental.md.tmp && mv bench/results/incremental.md.tmp bench/results/incremental.md
	cat bench/results/incremental.md

# The main job on embedded defaults: one 10x10 maze, the shipped model, a validated plan, pictures.
DEMO ?= runs/demo
demo: install
	@mkdir -p $(DEMO)
	gen-maze --size 10 --level any --seed 7 -o $(DEMO)/maze
	pddl2graph $(DEMO)/maze/*.pddl | score > $(DEMO)/scored.jsonl
	plan3r $(DEMO)/scored.jsonl --fallback-full --report $(DEMO)/report.json > $(DEMO)/plan.txt
	validate $(DEMO)/maze/*.pddl $(DEMO)/plan.txt
	render $(DEMO)/maze/*.pddl --plan $(DEMO)/plan.txt --scores $(DEMO)/scored.jsonl -o $(DEMO)/maze.svg
	render $(DEMO)/maze/*.pddl --plan $(DEMO)/plan.txt --ascii
	@echo "demo: plan in $(DEMO)/plan.txt, report in $(DEMO)/report.json, picture in $(DEMO)/maze.svg" >&2

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache

# ---------------------------------------------------------------- settings of every experiment
DOMAIN ?= mazenamo
-include domains/$(DOMAIN)/experiment.mk# a domain of one's own may have none (make learn)
JOBS ?= 2# problems planned at once (a batch's --jobs; with CLUSTER=local the instance's CPUs)
SEED ?= 0
TIME_SCALE ?= 1
BUDGET_SCALE ?= 1
scaled = $$(awk 'BEGIN{print $(1) * $(BUDGET_SCALE)}')
# CLUSTER=ADDRESS (default $IFLAX_CLUSTER): every batch goes to the stream tools' --cluster (one Ray task per
# problem; `local` = a Ray instance here with JOBS CPUs); see docs/tools.md, "On a cluster".
CLUSTER ?= $(IFLAX_CLUSTER)
CLUSTER_ARG = $(if $(CLUSTER),--cluster $(CLUSTER))
DATA ?= data/$(DOMAIN)
RUNS ?= runs
RESULTS ?= results
# The machine factor `make calibrate` measures; every table states it.
MACHINE_FACTOR ?= $(RESULTS)/machine-factor.json
# Runs and shipped models of SEED=N (N > 0) carry -sN in their names; seed 0's have none.
seeded = $(if $(filter 0,$(2)),$(1),$(patsubst %.npz,%-s$(2).npz,$(1)))
seed_suffix = $(if $(filter 0,$(SEED)),,-s$(SEED))
field = $(word $(1),$(subst :, ,$(2)))
# The release's benchmark, read in place (nothing is copied): training splits, test splits, domains.
PUBLISHED ?= ../shared/benchmarks/flax

include mk/data.mk mk/learn.mk mk/loop.mk mk/eval.mk mk/levers.mk
