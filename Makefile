# iflax-tools: install, test, and the experiments as recipes over tool calls.
# Every step writes a file, so every intermediate artifact can be opened; see README "The training loop".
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

# Keep every intermediate artifact (graphs, scores, reports): they are what a user opens to inspect a run.
.SECONDARY:

.PHONY: install test test-all bench bench-warm bench-cluster clean data epoch one-epoch train offline ship eval eval-reports FORCE \
        eval-rules results curves val-curves demo coverage val-fr pick speed-ratio levers-3r

install: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt torch==2.13.0
	$(PY) -m pip install --quiet -c constraints.txt -e '.[test]'
	$(PY) -c "from iflax_tools.planner import fast_downward_driver; from iflax_tools.validator import validate_binary; print(fast_downward_driver()); print(validate_binary())"
	touch $@

test: install
	$(PY) -m pytest -q --durations=15

test-all: install
	$(PY) -m pytest -q -m ''

# The plan3r table: 20 published 10x10 and 10 generated 12x12, lama vs iflax untrained vs trained on full plans.
BENCH_ARGS ?= --n10 20 --n12 10 --trained $(or $(wildcard runs/mazenamo-offline/model.npz),data/models/mazenamo.npz)
bench: install
	mkdir -p bench/results
	$(PY) bench/bench_upper.py | tee bench/results/upper.md
	$(PY) bench/bench_plan3r.py $(BENCH_ARGS) | tee bench/results/plan3r.md
	$(MAKE) bench-warm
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

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache

# ---------------------------------------------------------------- experiments
DOMAIN ?= mazenamo
include domains/$(DOMAIN)/experiment.mk
JOBS ?= 2
SEED ?= 0
EPOCHS ?= 20# a domain's experiment.mk may set its own (the paper: 20 MazeNamo, 10 SokoMindPlus, 50 LogisticsPlus)
STEP_EPOCHS ?= 15# gradient epochs per bilevel epoch: 20 x 15 = the offline baseline's 300
OFFLINE_EPOCHS ?= 300
OFFLINE_LIMIT ?= 60
# BCE with the reference code's positive weight: with plain BCE (weight 1) ~9 % positives collapse recall to 0.
TRAIN_ARGS ?= --pos-weight 10 --lr 1e-3 --batch 16
TEST_COUNT ?= 20
TIME_SCALE ?= 1
BUDGET_SCALE ?= 1
# CLUSTER=ADDRESS (default $IFLAX_CLUSTER): make data, epoch, train, offline and eval hand each step's whole batch
# to the stream tools' --cluster (one Ray task per problem; `local` = a Ray instance here with JOBS CPUs); without
# it every problem is a make target of its own, run JOBS at a time by make -j. See README "On a cluster".
CLUSTER ?= $(IFLAX_CLUSTER)
CLUSTER_ARG = $(if $(CLUSTER),--cluster $(CLUSTER))
DATA ?= data/$(DOMAIN)
RUNS ?= runs
# Runs and shipped models of SEED=N (N > 0) carry -sN in their names; seed 0's have none.
seeded = $(if $(filter 0,$(2)),$(1),$(patsubst %.npz,%-s$(2).npz,$(1)))
seed_suffix = $(if $(filter 0,$(SEED)),,-s$(SEED))
RUN ?= $(RUNS)/$(DOMAIN)-bilevel$(seed_suffix)
OFFLINE ?= $(RUNS)/$(DOMAIN)-offline$(seed_suffix)
EVAL ?= $(RUNS)/$(DOMAIN)-eval
RESULTS ?= results
SHIPPED ?= data/models/$(DOMAIN).npz
# The baselines' (PLOI, Flax, Flax3R) scorer: this run's offline model when there is one, else the shipped one.
SHIPPED_OFFLINE := data/models/$(DOMAIN)-offline.npz
OFFLINE_MODEL = $(if $(wildcard $(OFFLINE)/model.npz),$(OFFLINE)/model.npz,$(or $(wildcard $(SHIPPED_OFFLINE)),$(OFFLINE)/model.npz))
# Training sets: `ours` ($(DATA)/train, generated) or one of the release's splits, read in place from ../shared
# (nothing is copied); the validation tasks PUB_VAL_TASKS (set/stem) are left out of every training set.
PUBLISHED ?= ../shared/benchmarks/flax
TRAIN_SET ?= ours
INIT_ARGS ?=# score --init options of the bilevel loop's and the offline baseline's initial model (--hidden, --steps)
INIT_MODEL ?=# a model file to start both from instead (e.g. the offline scorer: bilevel training from it)
TRAIN_PLAN_ARGS ?=# plan3r options of the training planner (e.g. --method ploi: bilevel without 3R; --early-relax)
LABEL_ARGS ?=# label options of the pseudo-labels (e.g. --needed: only the objects the plan cannot do without)
set_dir = $(if $(filter ours,$(1)),$(DATA)/train,$(PUBLISHED)/train/$(PUB_FAMILY)/$(1))
set_tasks = $(sort $(basename $(notdir $(wildcard $(call set_dir,$(1))/*.pddl))))
train_tasks = $(filter-out $(notdir $(filter $(1)/%,$(PUB_VAL_TASKS))),$(call set_tasks,$(1)))
TRAIN_DIR = $(call set_dir,$(TRAIN_SET))
TRAIN_TASKS = $(call train_tasks,$(TRAIN_SET))
TRAIN_INPUTS = $(if $(filter ours,$(TRAIN_SET)),$(DATA)/train/manifest.json,$(TRAIN_TASKS:%=$(TRAIN_DIR)/%.pddl))

field = $(word $(1),$(subst :, ,$(2)))
SET_NAMES := $(foreach s,$(TEST_SETS),$(call field,1,$(s)))
set_spec = $(filter $(1):%,$(TEST_SETS))
scaled = $$(awk 'BEGIN{print $(1) * $(BUDGET_SCALE)}')

# --- data: training, validation and test sets with manifests
data: $(DATA)/train/manifest.json $(DATA)/val/manifest.json $(SET_NAMES:%=$(DATA)/test/%/manifest.json)

$(DATA)/train/manifest.json:
	$(GEN) $(TRAIN_GEN) --jobs $(JOBS) $(CLUSTER_ARG) --time-scale $(TIME_SCALE) -o $(@D)
$(DATA)/val/manifest.json:
	$(GEN) $(VAL_GEN) --jobs $(JOBS) $(CLUSTER_ARG) --time-scale $(TIME_SCALE) -o $(@D)
$(DATA)/test/%/manifest.json:
	$(GEN) $(call test_gen,$(call set_spec,$*)) --count $(TEST_COUNT) --seed $(TEST_SEED) \
	  --jobs $(JOBS) $(CLUSTER_ARG) --time-scale $(TIME_SCALE) --draws $(DATA)/test/$*.draws.jsonl -o $(@D)

# A test group (e.g. 10x10) draws all four levels from one sequence of seeds: each draw is planned once.
# Test sets keep a draws log beside them (committed): more attempts, or a stopped run, plan only new draws.
LEVELS := easy medium hard expert
define test_group_rule
$(foreach lv,$(LEVELS),$(DATA)/test/$(1)-$(lv)/manifest.json) &:
	$(GEN) $(TEST_GROUP_ARGS_$(1)) --level all --count $(or $(TEST_GROUP_COUNT_$(1)),$(TEST_COUNT)) \
	  $(if $(TEST_GROUP_MAX_$(1)),--max-attempts $(TEST_GROUP_MAX_$(1))) \
	  --seed $(TEST_SEED) --jobs $(JOBS) $(CLUSTER_ARG) --time-scale $(TIME_SCALE) --draws $(DATA)/test/$(1).draws.jsonl \
	  -o '$(DATA)/test/$(1)-{level}'
endef
$(foreach g,$(TEST_GROUPS),$(eval $(call test_group_rule,$(g))))

# --- the bilevel loop
# Problem files are read-only inputs (order-only: `|`): the release's copy in ../shared may be re-stamped, and a
# newer mtime must not re-plan labels or re-run finished epochs.
$(RUN)/graphs.jsonl: | $(TRAIN_INPUTS)
	@mkdir -p $(@D)
	pddl2graph $(TRAIN_TASKS:%=$(TRAIN_DIR)/%.pddl) -o $@
$(RUN)/init.npz:
	@mkdir -p $(@D)
	$(if $(INIT_MODEL),cp $(INIT_MODEL) $@,score --init --domain $(DOMAIN) --seed $(SEED) $(INIT_ARGS) -o $@)

next_epoch = n=1; while [ -f $(1)/epoch-$$(printf %02d $$n)/metrics.json ]; do n=$$((n+1)); done; printf %02d $$n

epoch: $(RUN)/graphs.jsonl $(RUN)/init.npz
	@$(MAKE) --no-print-directory one-epoch EPOCH=$$($(call next_epoch,$(RUN)))

train: $(RUN)/graphs.jsonl $(RUN)/init.npz
	@for i in $$(seq 1 $(EPOCHS)); do e=$$(printf %02d $$i); \
	  [ -f $(RUN)/epoch-$$e/metrics.json ] || $(MAKE) --no-print-directory one-epoch EPOCH=$$e; done

ifdef EPOCH
E := $(RUN)/epoch-$(EPOCH)
PREV_EPOCH := $(shell printf %02d $$(expr $(EPOCH) - 1))
PREV_MODEL := $(if $(filter 00,$(PREV_EPOCH)),$(RUN)/init.npz,$(RUN)/epoch-$(PREV_EPOCH)/model.npz)
TASKS := $(TRAIN_TASKS)

one-epoch: $(E)/metrics.json

$(E)/scores.jsonl: $(PREV_MODEL) $(RUN)/graphs.jsonl
	@mkdir -p $(E) && touch $(E)/.started
	score -m $(PREV_MODEL) $(RUN)/graphs.jsonl --each $(E)/scores -o $@

# A task that no branch solves (exit 12) gives no label this epoch; any other failure stops the run.
ifeq ($(CLUSTER),)
$(E)/reports/%.json: $(E)/scores.jsonl
	@mkdir -p $(E)/reports $(E)/plans
	@rc=0; plan3r --mode train --budget $(TRAIN_BUDGET) $(TRAIN_PLAN_ARGS) $(E)/scores/$*.json -o $(E)/plans/$*.plan \
	  --report $@ 2> $(E)/reports/$*.log || rc=$$?; [ $$rc -eq $(EXIT_OK) ] || [ $$rc -eq $(EXIT_UNSOLVED) ] || { cat $(E)/reports/$*.log >&2; exit $$rc; }

$(E)/labels.jsonl: $(TASKS:%=$(E)/reports/%.json)
	label $(LABEL_ARGS) --skip-unsolved $^ -o $@
else
# On a cluster the epoch's tasks are one batch; plan3r skips those whose report exists, so a stopped epoch resumes.
$(E)/labels.jsonl: $(E)/scores.jsonl
	@rc=0; plan3r --mode train --budget $(TRAIN_BUDGET) $(TRAIN_PLAN_ARGS) $< --out-dir $(E)/reports --plan-dir $(E)/plans \
	  --jobs $(JOBS) $(CLUSTER_ARG) || rc=$$?; [ $$rc -eq $(EXIT_OK) ] || [ $$rc -eq $(EXIT_UNSOLVED) ]
	label $(LABEL_ARGS) --skip-unsolved $(TASKS:%=$(E)/reports/%.json) -o $@
endif

# An epoch in which no task was solved has nothing to learn from: the model carries over unchanged.
$(E)/model.npz: $(E)/labels.jsonl
	if [ -s $< ]; then train-step -m $(PREV_MODEL) -o $@ $(TRAIN_ARGS) --epochs $(STEP_EPOCHS) --seed $(SEED) \
	  --metrics $(E)/train-metrics.json $(RUN)/graphs.jsonl $<; \
	else cp $(PREV_MODEL) $@; echo '{"examples": 0}' > $(E)/train-metrics.json; fi

$(E)/metrics.json: $(E)/model.npz
	epoch-metrics $(E) --offline $(OFFLINE) -o $@
	cat $(RUN)/epoch-*/metrics.json > $(RUN)/metrics.jsonl
endif

# SHIP_EPOCH / SHIP_CKPT: the bilevel epoch and offline checkpoint to ship (default: the last ones); `make pick`
# names the ones whose scores cover the validation set's known plans most tightly.
SHIP_EPOCH ?= $(shell printf %02d $(EPOCHS))
SHIP_CKPT ?=
ship: $(RUN)/epoch-$(SHIP_EPOCH)/model.npz
	@mkdir -p $(dir $(SHIPPED))
	cp $< $(call seeded,$(SHIPPED),$(SEED))
	if [ -n "$(SHIP_CKPT)" ]; then cp $(OFFLINE)/ckpt-$(SHIP_CKPT).npz $(call seeded,$(SHIPPED_OFFLINE),$(SEED)); \
	elif [ -f $(OFFLINE)/model.npz ]; then cp $(OFFLINE)/model.npz $(call seeded,$(SHIPPED_OFFLINE),$(SEED)); fi

# --- the offline baseline: fixed labels from full-problem plans, the same initial model
offline: $(OFFLINE)/model.npz

# A task not solved within the limit keeps its report and gives no label; a missing report stops `label`.
ifeq ($(CLUSTER),)
$(OFFLINE)/reports/%.json: | $(TRAIN_DIR)/%.pddl
	@mkdir -p $(@D) $(OFFLINE)/plans
	plan $| --time-limit $(OFFLINE_LIMIT) --report $@ -o $(OFFLINE)/plans/$*.plan || true

$(OFFLINE)/labels.jsonl: $(TRAIN_TASKS:%=$(OFFLINE)/reports/%.json)
	label --skip-unsolved $^ -o $@
else
$(OFFLINE)/labels.jsonl: | $(TRAIN_INPUTS)
	plan $(TRAIN_TASKS:%=$(TRAIN_DIR)/%.pddl) --time-limit $(OFFLINE_LIMIT) --out-dir $(OFFLINE)/reports \
	  --plan-dir $(OFFLINE)/plans --jobs $(JOBS) $(CLUSTER_ARG) || true
	label --skip-unsolved $(TRAIN_TASKS:%=$(OFFLINE)/reports/%.json) -o $@
endif

# Trained in chunks of STEP_EPOCHS so that checkpoints line up with the bilevel epochs for the curves.
$(OFFLINE)/model.npz: $(OFFLINE)/labels.jsonl $(RUN)/graphs.jsonl $(RUN)/init.npz
	@prev=$(RUN)/init.npz; for i in $$(seq 1 $$(( $(OFFLINE_EPOCHS) / $(STEP_EPOCHS) ))); do e=$$(printf %02d $$i); \
	  ck=$(OFFLINE)/ckpt-$$e.npz; [ -f $$ck ] || train-step -m $$prev -o $$ck $(TRAIN_ARGS) --epochs $(STEP_EPOCHS) --seed $(SEED) \
	    --metrics $(OFFLINE)/ckpt-$$e.metrics.json $(RUN)/graphs.jsonl $(OFFLINE)/labels.jsonl; prev=$$ck; done; cp $$prev $@

# --- evaluation: every method on every test set, side by side in one run
# Test sets: TESTS=published (the default) reads the release's test splits PUB_TEST_SETS (NAME:BUDGET, in
# experiment.mk) in place from BENCHMARK, in this project's layout (test/<family>/<set>/) or the release's own
# (pddl_files/problems/<family>_problems/pddl_<set>/), the first TEST_COUNT problems of each by number;
# TESTS=generated runs our generated sets TEST_SETS under $(DATA)/test, reported as "<domain>-generated".
TESTS ?= published
BENCHMARK ?= $(PUBLISHED)
pub_test_dir = $(firstword $(wildcard $(BENCHMARK)/test/$(PUB_FAMILY)/$(1) $(BENCHMARK)/pddl_files/problems/$(PUB_FAMILY)_problems/pddl_$(1)))
first_by_number = $(shell ls $(1) 2>/dev/null | sed -n 's/\.pddl$$//p' | awk -F_ '{print $$NF, $$0}' | sort -n | head -n $(TEST_COUNT) | cut -d' ' -f2)
ifeq ($(TESTS),generated)
EVAL_SPECS := $(TEST_SETS)
EVAL ?= $(RUNS)/$(DOMAIN)-eval-generated
EVAL_RESULT ?= $(RESULTS)/$(DOMAIN)-generated
EVAL_SETS ?= $(foreach s,$(SET_NAMES),$(if $(wildcard $(DATA)/test/$(s)/*.pddl),$(s)))# sets with problems
EVAL_RULES_SET ?= $(RULES_SET)
test_dir = $(DATA)/test/$(1)
eval_tasks = $(sort $(basename $(notdir $(wildcard $(DATA)/test/$(1)/*.pddl))))
else
EVAL_SPECS := $(PUB_TEST_SETS)
EVAL ?= $(RUNS)/$(DOMAIN)-eval
EVAL_RESULT ?= $(RESULTS)/$(DOMAIN)
EVAL_SETS ?= $(foreach s,$(PUB_TEST_SETS),$(call field,1,$(s)))
EVAL_RULES_SET ?= $(PUB_RULES_SET)
BENCHMARK_ABSENT := $(if $(wildcard $(BENCHMARK)/test/$(PUB_FAMILY) $(BENCHMARK)/pddl_files/problems/$(PUB_FAMILY)_problems),,yes)
test_dir = $(call pub_test_dir,$(1))
eval_tasks = $(call first_by_number,$(call pub_test_dir,$(1)))
endif
# The paper's numbers (data/paper/) go beside ours on the published sets.
PAPER_ARG = $(if $(filter generated,$(TESTS)),,--paper data/paper/results.jsonl)
# Methods: LABEL:SCORER:PLAN3R-ARGS (scorer none = the full problem, no model).
METHODS ?= lama:none:--method=lama ploi:offline:--method=ploi flax:offline:--method=flax \
           flax3r:offline:--method=iflax iflax-no3r:bilevel:--method=ploi iflax:bilevel:--method=iflax
RULE_METHODS := $(foreach r,$(RULES),iflax-$(r):bilevel:--method=iflax:--rule=$(r))
# Scorer seeds: 0 is the shipped models; N the models `make ship SEED=N` writes (data/models/<domain>-sN.npz and
# <domain>-offline-sN.npz). A scored method's reports of seed N live under <method>@sN/.
EVAL_SEEDS ?= 0
# A scorer is offline, bilevel, or a name with SCORER_<name> (a model file; seed N reads its -sN file) in experiment.mk.
model_of = $(if $(SCORER_$(1)),$(call seeded,$(SCORER_$(1)),$(2)),$(if $(filter 0,$(2)),$(if $(filter offline,$(1)),$(OFFLINE_MODEL),$(SHIPPED)),$(call seeded,$(if $(filter offline,$(1)),$(SHIPPED_OFFLINE),$(SHIPPED)),$(2))))
method_spec = $(filter $(1):%,$(METHODS) $(RULE_METHODS))
method_args = $(subst =, ,$(subst :, ,$(wordlist 3,9,$(subst :, ,$(call method_spec,$(1))))))
method_scorer = $(call field,2,$(call method_spec,$(1)))
method_dirs = $(if $(filter none,$(call field,2,$(1))),$(call field,1,$(1)),$(foreach n,$(EVAL_SEEDS),$(call field,1,$(1))$(if $(filter 0,$(n)),,@s$(n))))
set_budget = $(call field,$(words $(subst :, ,$(call eval_spec,$(1)))),$(call eval_spec,$(1)))
eval_spec = $(filter $(1):%,$(EVAL_SPECS))
eval_targets = $(foreach s,$(or $(2),$(EVAL_SETS)),$(foreach m,$(1),$(foreach d,$(call method_dirs,$(m)),$(foreach t,$(call eval_tasks,$(s)),$(EVAL)/reports/$(s)/$(d)/$(t).json))))
# A report's path is EVAL/reports/<set>/<method>[@sN]/<task>.json; these take its stem.
r_set = $(word 1,$(subst /, ,$(1)))
r_label = $(firstword $(subst @s, ,$(word 2,$(subst /, ,$(1)))))
r_seed = $(or $(word 2,$(subst @s, ,$(word 2,$(subst /, ,$(1))))),0)
r_task = $(word 3,$(subst /, ,$(1)))

ifeq ($(BENCHMARK_ABSENT),yes)
eval eval-reports eval-rules:
	@echo "$@: no published $(PUB_FAMILY) test splits under $(BENCHMARK); set BENCHMARK=DIR (the release's folder works too) or TESTS=generated" >&2; exit 2
else
eval:
	@$(MAKE) --no-print-directory eval-reports
	@$(MAKE) --no-print-directory results

ifeq ($(CLUSTER),)
eval-reports: $(call eval_targets,$(METHODS))
else
# On a cluster: one batch per set, method and seed, `pddl2graph SET | score | plan3r --cluster --out-dir`; its
# reports land where the per-problem rule writes them (so either way resumes the other), without end_to_end_time:
# the end-to-end clock is the user's one-problem pipeline, which only the per-problem rule runs.
eval-reports: $(foreach s,$(EVAL_SETS),$(foreach m,$(METHODS),$(foreach d,$(call method_dirs,$(m)),$(EVAL)/batch/$(s)/$(d))))
endif

eval-rules:
	@$(MAKE) --no-print-directory $(call eval_targets,$(filter ploi:%,$(METHODS)) $(RULE_METHODS),$(EVAL_RULES_SET))
	collect-results $(EVAL)/reports --sets "$(EVAL_RULES_SET)" --methods "ploi $(foreach m,$(RULE_METHODS),$(call field,1,$(m)))" \
	  --keep $(EVAL_RESULT)-rules.jsonl -o $(EVAL_RESULT)-rules.jsonl
	tables $(EVAL_RESULT)-rules.jsonl $(PAPER_ARG) -o $(EVAL_RESULT)-rules.md
endif

# One report per (set, method, seed, task): one problem through the user's pipeline `pddl2graph | score | plan3r`
# (the full problem straight to plan3r for LAMA), timed by plan3r on the planner's clock and, from the shell's
# start, end to end. Unsolved is an outcome, not an error.
eval_input = $(call test_dir,$(call r_set,$(1)))/$(call r_task,$(1)).pddl
eval_plan3r = plan3r $(call method_args,$(call r_label,$(1))) --budget $(call scaled,$(call set_budget,$(call r_set,$(1)))) \
  --ssp --report $(2) --clock-start $$start
eval_pipeline = $(if $(filter none,$(call method_scorer,$(call r_label,$(1)))),$(call eval_plan3r,$(1),$(2)) $(call eval_input,$(1)),\
  pddl2graph $(call eval_input,$(1)) | score -m $(call model_of,$(call method_scorer,$(call r_label,$(1))),$(call r_seed,$(1))) \
  | $(call eval_plan3r,$(1),$(2)))
$(EVAL)/reports/%.json: | $(foreach v,$(filter SCORER_%,$(.VARIABLES)),$($(v)))
	@mkdir -p $(@D)
	@rc=0; start=$$(date +%s.%N); { $(call eval_pipeline,$*,$@) > /dev/null; } 2> $(@:.json=.log) || rc=$$?; \
	[ $$rc -eq $(EXIT_OK) ] || [ $$rc -eq $(EXIT_UNSOLVED) ] || { cat $(@:.json=.log) >&2; exit $$rc; }

eval_set_inputs = $(foreach t,$(call eval_tasks,$(1)),$(call test_dir,$(1))/$(t).pddl)
$(EVAL)/batch/%: FORCE
	@mkdir -p $(EVAL)/reports/$*
	@rc=0; pddl2graph $(call eval_set_inputs,$(call r_set,$*)) \
	  $(if $(filter none,$(call method_scorer,$(call r_label,$*))),,| score -m $(call model_of,$(call method_scorer,$(call r_label,$*)),$(call r_seed,$*))) \
	  | plan3r $(call method_args,$(call r_label,$*)) --budget $(call scaled,$(call set_budget,$(call r_set,$*))) --ssp \
	    --out-dir $(EVAL)/reports/$* --jobs $(JOBS) $(CLUSTER_ARG) || rc=$$?; [ $$rc -eq $(EXIT_OK) ] || [ $$rc -eq $(EXIT_UNSOLVED) ] || [ $$rc -eq $(EXIT_UNSOLVABLE) ]
FORCE:

# The committed rows are the record: a checkout's new reports replace their own rows and leave the others (--keep).
results:
	@mkdir -p $(RESULTS)
	collect-results $(EVAL)/reports $(if $(filter generated,$(TESTS)),--manifests $(DATA)/test) \
	  --sets "$(foreach s,$(EVAL_SPECS),$(call field,1,$(s)))" --keep $(EVAL_RESULT).jsonl -o $(EVAL_RESULT).jsonl
	tables $(EVAL_RESULT).jsonl $(PAPER_ARG) -o $(EVAL_RESULT).md

# --- this machine's speed against the paper's: full-problem LAMA on the published easy sets with SPEED_SCALE x the
# budgets (so every problem is solved), its mean time against the paper's LAMA WPT there; prints the budget scale.
SPEED_SETS ?= $(PUB_SPEED_SETS)
SPEED_SCALE ?= 10
speed-ratio:
	@$(MAKE) --no-print-directory eval-reports EVAL=$(RUNS)/$(DOMAIN)-speed EVAL_SETS="$(SPEED_SETS)" \
	  METHODS=lama:none:--method=lama BUDGET_SCALE=$(SPEED_SCALE)
	@mkdir -p $(RESULTS)
	collect-results $(RUNS)/$(DOMAIN)-speed/reports -o $(RESULTS)/$(DOMAIN)-speed.jsonl
	$(PY) bench/speed_ratio.py $(RESULTS)/$(DOMAIN)-speed.jsonl data/paper/results.jsonl > $(RESULTS)/$(DOMAIN)-speed.md.tmp
	mv $(RESULTS)/$(DOMAIN)-speed.md.tmp $(RESULTS)/$(DOMAIN)-speed.md && cat $(RESULTS)/$(DOMAIN)-speed.md

# --- validation curves: Flax3R (offline checkpoints) vs iFlax (bilevel epochs) on the validation set
VAL := $(RUNS)/$(DOMAIN)-val
VAL_TASKS := $(sort $(basename $(notdir $(wildcard $(DATA)/val/*.pddl))))
curves: $(VAL)/graphs.jsonl
	@for i in $$(seq 1 $(EPOCHS)); do e=$$(printf %02d $$i); \
	  for kind in bilevel offline; do \
	    if [ $$kind = bilevel ]; then m=$(RUN)/epoch-$$e/model.npz; else m=$(OFFLINE)/ckpt-$$e.npz; fi; \
	    [ -f $$m ] || continue; d=$(VAL)/$$kind/epoch-$$e; [ -f $$d/summary.json ] && continue; \
	    $(MAKE) --no-print-directory val-epoch VAL_MODEL=$$m VAL_DIR=$$d; done; done
	curves "iFlax (bilevel)=$(VAL)/bilevel" "Flax3R (offline)=$(VAL)/offline" -o $(RESULTS)/$(DOMAIN)-curves.svg

$(VAL)/graphs.jsonl: $(DATA)/val/manifest.json
	@mkdir -p $(@D)
	pddl2graph $(sort $(wildcard $(DATA)/val/*.pddl)) -o $@

ifdef VAL_DIR
val-epoch: $(VAL_DIR)/summary.json
$(VAL_DIR)/scores.jsonl: $(VAL)/graphs.jsonl
	@mkdir -p $(@D)
	score -m $(VAL_MODEL) $< --each $(VAL_DIR)/scores -o $@
$(VAL_DIR)/reports/%.json: $(VAL_DIR)/scores.jsonl
	@mkdir -p $(@D)
	@rc=0; plan3r --budget $(call scaled,$(VAL_BUDGET)) --ssp $(VAL_DIR)/scores/$*.json --report $@ > /dev/null \
	  2> $(@:.json=.log) || rc=$$?; [ $$rc -eq $(EXIT_OK) ] || [ $$rc -eq $(EXIT_UNSOLVED) ] || { cat $(@:.json=.log) >&2; exit $$rc; }
$(VAL_DIR)/summary.json: $(VAL_TASKS:%=$(VAL_DIR)/reports/%.json)
	epoch-metrics --reports $(VAL_DIR)/reports --budget $(call scaled,$(VAL_BUDGET)) -o $@
endif

# --- scorer levers on validation data: labels of training sets (see TRAIN_SET), models, coverage, validation FR
# A lever is a name with LEVER_DATA_<name> (label files KIND-SET: lama, opt = seq-opt-lmcut, need = lama shrunk by
# `label --needed`), LEVER_NET_<name> (hHIDDEN-kSTEPS[-sSEED]) and LEVER_TRAIN_<name> (train-step arguments).
PUB ?= $(RUNS)/$(DOMAIN)-levers
LABEL_LIMIT ?= 60
OPT_LIMIT ?= 60
LEVER_DATA_DEFAULT ?= lama-ours
LEVER_NET_DEFAULT ?= h16-k3
LEVER_TRAIN_DEFAULT ?= $(TRAIN_ARGS) --epochs $(OFFLINE_EPOCHS) --seed $(SEED)
VAL_METHODS ?= iflax flax
VAL_FR ?= $(PUB)/val-fr# where make val-fr writes (another folder for another BUDGET_SCALE)
# Levers every domain has: its release's training split(s) (pub), and K = 8 / 16 rounds on them (pub-k8, pub-k16).
LEVER_DATA_pub ?= $(foreach s,$(PUB_SETS),lama-$(s))
LEVER_DATA_pub-k8 ?= $(LEVER_DATA_pub)
LEVER_NET_pub-k8 ?= h16-k8
LEVER_DATA_pub-k16 ?= $(LEVER_DATA_pub)
LEVER_NET_pub-k16 ?= h16-k16
first_part = $(firstword $(subst $(2), ,$(1)))
rest_part = $(patsubst $(call first_part,$(1),$(2))$(2)%,%,$(1))
label_kind_dir = $(if $(filter need,$(1)),lama,$(1))
lever_data = $(or $(LEVER_DATA_$(1)),$(LEVER_DATA_DEFAULT))
lever_net = $(or $(LEVER_NET_$(1)),$(LEVER_NET_DEFAULT))
lever_train = $(or $(LEVER_TRAIN_$(1)),$(LEVER_TRAIN_DEFAULT))
lever_model = $(or $(LEVER_MODEL_$(1)),$(PUB)/models/$(1).npz)
# Levers that are models already: the shipped ones, and the one shipped at git revision PREVIOUS_REV (if set).
LEVER_MODEL_shipped := $(SHIPPED)
LEVER_MODEL_shipped-offline := $(SHIPPED_OFFLINE)
LEVER_MODEL_previous := $(RUNS)/previous/$(DOMAIN).npz
lever_sets = $(sort $(foreach d,$(call lever_data,$(1)),$(call rest_part,$(d),-)))
# A network is hHIDDEN-kSTEPS, optionally -sSEED (the initial weights' seed; default SEED).
net_hidden = $(patsubst h%,%,$(word 1,$(subst -, ,$(1))))
net_steps = $(patsubst k%,%,$(word 2,$(subst -, ,$(1))))
net_seed = $(or $(patsubst s%,%,$(word 3,$(subst -, ,$(1)))),$(SEED))

.SECONDEXPANSION:
# One report per training task: lama = the full problem's lama-first plan, opt = seq-opt-lmcut's (the labels of
# the Flax release). A task not solved within the limit keeps its report (status timeout) and gives no label.
$(PUB)/lama/%.json: | $$(call set_dir,$$(call first_part,$$*,/))/$$(notdir $$*).pddl
	@mkdir -p $(@D)
	plan $| --time-limit $(LABEL_LIMIT) --report $@ -o $(@:.json=.plan) 2>/dev/null || [ -f $@ ]
$(PUB)/opt/%.json: | $$(call set_dir,$$(call first_part,$$*,/))/$$(notdir $$*).pddl
	@mkdir -p $(@D)
	plan $| --alias seq-opt-lmcut --memory-limit 4000 --time-limit $(OPT_LIMIT) --report $@ \
	  -o $(@:.json=.plan) 2>/dev/null || [ -f $@ ]

$(PUB)/graphs/val.jsonl: | $$(foreach t,$$(PUB_VAL_TASKS),$$(call set_dir,$$(call first_part,$$(t),/))/$$(notdir $$(t)).pddl)
	@mkdir -p $(@D)
	pddl2graph $| -o $@
$(PUB)/graphs/%.jsonl:
	@mkdir -p $(@D)
	pddl2graph $(foreach t,$(call set_tasks,$*),$(call set_dir,$*)/$(t).pddl) -o $@
$(PUB)/labels/val.jsonl: $$(foreach t,$$(PUB_VAL_TASKS),$$(PUB)/lama/$$(t).json)
	@mkdir -p $(@D)
	label --skip-unsolved $^ -o $@
# labels/KIND-SET.jsonl: the set's training tasks (validation tasks left out).
$(PUB)/labels/%.jsonl: $$(foreach t,$$(call train_tasks,$$(call rest_part,$$*,-)),$$(PUB)/$$(call label_kind_dir,$$(call first_part,$$*,-))/$$(call rest_part,$$*,-)/$$(t).json)
	@mkdir -p $(@D)
	label --skip-unsolved $(if $(filter need-%,$*),--needed) $^ -o $@

$(PUB)/init/%.npz:
	@mkdir -p $(@D)
	score --init --domain $(DOMAIN) --hidden $(call net_hidden,$*) --steps $(call net_steps,$*) --seed $(call net_seed,$*) -o $@
$(PUB)/models/%.npz: $$(PUB)/init/$$(call lever_net,$$*).npz $$(foreach d,$$(call lever_data,$$*),$$(PUB)/labels/$$(d).jsonl) \
                     $$(foreach s,$$(call lever_sets,$$*),$$(PUB)/graphs/$$(s).jsonl)
	@mkdir -p $(@D)
	train-step -m $< -o $@ $(call lever_train,$*) --metrics $(@:.npz=.metrics.json) $(filter %.jsonl,$^)
$(RUNS)/previous/%.npz:
	@mkdir -p $(@D)
	git show $(PREVIOUS_REV):data/models/$*.npz > $@.tmp && mv $@.tmp $@
$(PUB)/val/%.jsonl: $$(call lever_model,$$*) $(PUB)/graphs/val.jsonl
	@mkdir -p $(@D)
	score -m $< $(PUB)/graphs/val.jsonl -o $@

# The validation set of a domain whose PUB_VAL_TASKS are published problems needs ../shared: without it these
# targets say so and do nothing.
PUB_ABSENT := $(if $(filter-out ours/%,$(PUB_VAL_TASKS)),$(if $(wildcard $(PUBLISHED)/train),,yes))
ifeq ($(PUB_ABSENT),yes)
coverage pick val-fr:
	@echo "$@: $(PUBLISHED) is absent, and the validation set ($(PUB_FAMILY)) is read from it; skipped" >&2
else
# make coverage LEVERS="shipped base pub8": the diagnostics table, curves and per-problem rows for each lever.
coverage: $$(foreach l,$$(LEVERS),$$(PUB)/val/$$(l).jsonl) $(PUB)/labels/val.jsonl
	@mkdir -p $(RESULTS)
	coverage $(foreach l,$(LEVERS),$(l)=$(PUB)/val/$(l).jsonl) --labels $(PUB)/labels/val.jsonl \
	  --svg $(RESULTS)/$(DOMAIN)-coverage.svg --markdown $(RESULTS)/$(DOMAIN)-coverage.md -o $(RESULTS)/$(DOMAIN)-coverage.jsonl
	cat $(RESULTS)/$(DOMAIN)-coverage.md

# make pick: coverage of every bilevel epoch's and offline checkpoint's model on the validation set; prints the
# best of each (median admitted/oracle, then mean) as SHIP_EPOCH= SHIP_CKPT= for `make ship`.
PICK := $(RUNS)/$(DOMAIN)-pick$(seed_suffix)
pick: $(PUB)/graphs/val.jsonl $(PUB)/labels/val.jsonl
	@mkdir -p $(PICK) $(RESULTS)
	@for m in $(wildcard $(RUN)/epoch-*/model.npz) $(wildcard $(OFFLINE)/ckpt-*.npz); do \
	  n=$$(echo $$m | sed -E 's|.*/epoch-([0-9]+)/model.npz|epoch-\1|; s|.*/(ckpt-[0-9]+).npz|\1|'); \
	  [ -f $(PICK)/$$n.jsonl ] || score -m $$m $(PUB)/graphs/val.jsonl -o $(PICK)/$$n.jsonl; done
	coverage $$(for f in $(PICK)/*.jsonl; do echo "$$(basename $$f .jsonl)=$$f"; done) --labels $(PUB)/labels/val.jsonl \
	  --markdown $(RESULTS)/$(DOMAIN)-pick$(seed_suffix).md -o $(PICK)/coverage.json
	@python3 -c "import json, sys; rows = [json.loads(x) for x in open(sys.argv[1])]; \
	  best = lambda p: min((r for r in rows if r['model'].startswith(p)), key=lambda r: (r['summary']['ratio_median'], r['summary']['ratio_mean']), default=None); \
	  print(' '.join(f\"{k}={b['model'].split('-')[1]}\" for k, p in (('SHIP_EPOCH', 'epoch-'), ('SHIP_CKPT', 'ckpt-')) if (b := best(p))))" \
	  $(PICK)/coverage.json

# make val-fr LEVERS="...": every VAL_METHODS method with each lever's scores on the validation set (VAL_BUDGET).
val-fr: $$(foreach l,$$(LEVERS),$$(PUB)/val/$$(l).jsonl)
	@for l in $(LEVERS); do for m in $(VAL_METHODS); do d=$(VAL_FR)/$$l/$$m; mkdir -p $$d; \
	  plan3r --method $$m --budget $(call scaled,$(VAL_BUDGET)) --out-dir $$d $(PUB)/val/$$l.jsonl \
	    2> $$d.log || [ $$? -eq $(EXIT_UNSOLVED) ]; epoch-metrics --reports $$d --budget $(call scaled,$(VAL_BUDGET)) -o $$d.summary.json; \
	  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sys.argv[2], sys.argv[3], 'FR', d['failure_rate'], 'WPT', round(d['wpt'], 2))" \
	    $$d.summary.json $$l $$m; done; done
endif

# --- the main job on embedded defaults: one 10x10 maze, the shipped model, a validated plan, pictures
DEMO ?= $(RUNS)/demo
demo: install
	@mkdir -p $(DEMO)
	gen-maze --size 10 --level any --seed 7 -o $(DEMO)/maze
	pddl2graph $(DEMO)/maze/*.pddl | score > $(DEMO)/scored.jsonl
	plan3r $(DEMO)/scored.jsonl --fallback-full --report $(DEMO)/report.json > $(DEMO)/plan.txt
	validate $(DEMO)/maze/*.pddl $(DEMO)/plan.txt
	render $(DEMO)/maze/*.pddl --plan $(DEMO)/plan.txt --scores $(DEMO)/scored.jsonl -o $(DEMO)/maze.svg
	render $(DEMO)/maze/*.pddl --plan $(DEMO)/plan.txt --ascii
	@echo "demo: plan in $(DEMO)/plan.txt, report in $(DEMO)/report.json, picture in $(DEMO)/maze.svg" >&2

include mk/recovery.mk
