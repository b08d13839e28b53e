# --- evaluation: every method on every test set, side by side in one run (`make eval`), and the tables
# Test sets: TESTS=published (the default) reads the release's test splits PUB_TEST_SETS (NAME:BUDGET, in
# experiment.mk) in place from BENCHMARK, in this project's layout (test/<family>/<set>/) or the release's own
# (pddl_files/problems/<family>_problems/pddl_<set>/), the first TEST_COUNT problems of each by number;
# TESTS=generated runs our generated sets TEST_SETS under $(DATA)/test, reported as "<domain>-generated".
# TESTS=folder (the default when TEST_DIR is given) plans the first TEST_COUNT problems of TEST_DIR, by number, as
# one set "test" at TEST_BUDGET seconds each: a domain of one's own (make learn), e.g. PLOI's benchmark.
TESTS ?= $(if $(TEST_DIR),folder,published)
TEST_BUDGET ?= 60
BENCHMARK ?= $(PUBLISHED)
pub_test_dir = $(firstword $(wildcard $(BENCHMARK)/test/$(PUB_FAMILY)/$(1) $(BENCHMARK)/pddl_files/problems/$(PUB_FAMILY)_problems/pddl_$(1)))
first_by_number = $(shell ls $(1) 2>/dev/null | sed -n 's/\.pddl$$//p' | awk -F_ '{print $$NF, $$0}' | sort -n | head -n $(TEST_COUNT) | cut -d' ' -f2)
ifeq ($(TESTS),folder)
EVAL_SPECS := test:$(TEST_BUDGET)
EVAL ?= $(RUNS)/$(DOMAIN)-eval
EVAL_RESULT ?= $(RESULTS)/$(DOMAIN)
EVAL_SETS ?= test
EVAL_RULES_SET ?= test
test_dir = $(TEST_DIR)
eval_tasks = $(call first_by_number,$(TEST_DIR))
else ifeq ($(TESTS),generated)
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
# PAPER_AS (OURS=THEIRS ...): our methods set beside a paper method of another name (experiment.mk).
PAPER_ARG = $(if $(filter generated folder,$(TESTS)),,--paper data/paper/results.jsonl $(PAPER_AS:%=--paper-as %))

# The methods, as data: METHOD_<label> := SCORER PLAN3R-ARGS. A scorer is none (the full problem, no model),
# offline, bilevel, or a name with SCORER_<name> (a model file; seed N reads its -sN file) in experiment.mk,
# where a domain adds methods of its own the same way.
METHOD_lama := none --method lama
METHOD_lama-fd := none --method lama --engine driver# plain Fast Downward: its own driver and translator
METHOD_ploi := offline --method ploi
METHOD_flax := offline --method flax
METHOD_flax3r := offline --method iflax
METHOD_iflax-no3r := bilevel --method ploi
METHOD_iflax := bilevel --method iflax
METHOD_iflax-warm := bilevel --method iflax --engine warm --refute none# FD's translator in place of our grounder and
# no refuter: iflax's sub-task engine before our grounder and the refuter
METHOD_flax3r-warm := offline --method iflax --engine warm --refute none
METHOD_iflax-blind := bilevel --method iflax --refute blind# the blind refuter beside each sub-task's search
# iFlax with the rules infer-rules draws from the domain and 20 training problems, in place of domains/<name>/rules.json
# (Flax3R likewise): how much of recovery the hand-written rules carry.
INFERRED_RULES ?= $(RUNS)/$(DOMAIN)-inferred-rules.json
METHOD_iflax-inferred := bilevel --method iflax --rules $(INFERRED_RULES)
METHOD_flax3r-inferred := offline --method iflax --rules $(INFERRED_RULES)
$(INFERRED_RULES): | $(TRAIN_INPUTS)
	@mkdir -p $(@D)
	infer-rules domains/$(DOMAIN)/domain.pddl $(wordlist 1,20,$(TRAIN_TASKS:%=$(TRAIN_DIR)/%.pddl)) -o $@
$(foreach r,$(RULES),$(eval METHOD_iflax-$(r) := bilevel --method iflax --rule $(r)))
METHODS ?= $(if $(filter folder,$(TESTS)),lama-fd lama ploi flax iflax,lama ploi flax flax3r iflax-no3r iflax)
RULE_METHODS := $(RULES:%=iflax-%)
method_scorer = $(firstword $(METHOD_$(1)))
method_args = $(wordlist 2,99,$(METHOD_$(1)))
# The baselines' (PLOI, Flax, Flax3R) scorer: this run's offline model when there is one, else the shipped one.
OFFLINE_MODEL = $(if $(wildcard $(OFFLINE)/model.npz),$(OFFLINE)/model.npz,$(or $(wildcard $(SHIPPED_OFFLINE)),$(OFFLINE)/model.npz))
model_of = $(if $(SCORER_$(1)),$(call seeded,$(SCORER_$(1)),$(2)),$(if $(filter 0,$(2)),$(if $(filter offline,$(1)),$(OFFLINE_MODEL),$(SHIPPED)),$(call seeded,$(if $(filter offline,$(1)),$(SHIPPED_OFFLINE),$(SHIPPED)),$(2))))
# Scorer seeds: 0 is the shipped models; N the models `make ship SEED=N` writes (data/models/<domain>-sN.npz and
# <domain>-offline-sN.npz). A scored method's reports of seed N live under <method>@sN/.
# EVAL_SEEDS_<method> (experiment.mk) gives a method the seeds its headline table on the published splits claims (the
# pair the claim rests on, Flax3R and iFlax, three), those of them whose model file exists; EVAL_SEEDS on the command
# line sets every method's.
EVAL_SEEDS ?= 0
method_seeds = $(if $(filter command line,$(origin EVAL_SEEDS)),$(EVAL_SEEDS),$(if $(and $(filter published,$(TESTS)),$(EVAL_SEEDS_$(1))),$(foreach n,$(EVAL_SEEDS_$(1)),$(if $(or $(filter 0,$(n)),$(wildcard $(call model_of,$(call method_scorer,$(1)),$(n)))),$(n))),$(EVAL_SEEDS)))
method_dirs = $(if $(filter none,$(call method_scorer,$(1))),$(1),$(foreach n,$(call method_seeds,$(1)),$(1)$(if $(filter 0,$(n)),,@s$(n))))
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

# Here every problem is a make target of its own (make -jN runs N at once), so that each is timed end to end as a
# user runs it. On a cluster: one batch per set, method and seed whose reports land where the per-problem rule
# writes them (so either way resumes the other), without end_to_end_time.
# EVAL_RESUME=yes: a task whose row is in $(EVAL_RESULT).jsonl already is not planned again, so that a table whose run
# spans machines that keep no runs/ goes on from the rows committed so far.
rows_done = $(if $(filter yes,$(EVAL_RESUME)),$(patsubst %,$(EVAL)/reports/%.json,$(subst @s0/,/,$(shell sed -n \
  's/.*"method": "\([^"]*\)".*"seed": \([0-9]*\),.*"set": "\([^"]*\)".*"task": "\([^"]*\)".*/\3\/\1@s\2\/\4/p' \
  $(wildcard $(EVAL_RESULT).jsonl)))))
ifeq ($(CLUSTER),)
eval-reports: $(filter-out $(rows_done),$(call eval_targets,$(METHODS)))
else
eval-reports: $(foreach s,$(EVAL_SETS),$(foreach m,$(METHODS),$(foreach d,$(call method_dirs,$(m)),$(EVAL)/batch/$(s)/$(d))))
endif

eval-rules:
	@$(MAKE) --no-print-directory $(call eval_targets,ploi $(RULE_METHODS),$(EVAL_RULES_SET))
	collect-results $(EVAL)/reports --sets "$(EVAL_RULES_SET)" --methods "ploi $(RULE_METHODS)" \
	  --keep $(EVAL_RESULT)-rules.jsonl -o $(EVAL_RESULT)-rules.jsonl
	tables $(EVAL_RESULT)-rules.jsonl $(PAPER_ARG) --machine $(MACHINE_FACTOR) -o $(EVAL_RESULT)-rules.md
endif

# One report per (set, method, seed, task): one problem through the user's pipeline `pddl2graph | score | plan3r`
# (the full problem straight to plan3r for LAMA), timed by plan3r on the planner's clock and, from the shell's
# start, end to end. Unsolved is an outcome, not an error.
eval_input = $(call test_dir,$(call r_set,$(1)))/$(call r_task,$(1)).pddl
eval_score = score -m $(call model_of,$(call method_scorer,$(call r_label,$(1))),$(call r_seed,$(1)))
# EVAL_SSP= (empty) leaves out the SSP re-plan after each solved task, for a table that compares FR only (its SSP
# column is then 0); the re-plan is never charged to a run, but it doubles the wall time of a solved task's row.
EVAL_SSP ?= --ssp
eval_plan3r = plan3r $(call method_args,$(call r_label,$(1))) --budget $(call scaled,$(call set_budget,$(call r_set,$(1)))) $(EVAL_SSP)
eval_pipeline = $(if $(filter none,$(call method_scorer,$(call r_label,$(1)))),$(call eval_plan3r,$(1)) $(2) $(call eval_input,$(1)),\
  pddl2graph $(call eval_input,$(1)) | $(call eval_score,$(1)) | $(call eval_plan3r,$(1)) $(2))
$(EVAL)/reports/%.json: | $(foreach v,$(filter SCORER_%,$(.VARIABLES)),$($(v))) \
                          $(if $(filter %-inferred,$(METHODS)),$(INFERRED_RULES))
	@mkdir -p $(@D)
	@rc=0; start=$$(date +%s.%N); { $(call eval_pipeline,$*,--report $@ --clock-start $$start) > /dev/null; } \
	  2> $(@:.json=.log) || rc=$$?; $(batch_ok) || { cat $(@:.json=.log) >&2; exit $$rc; }

eval_set_inputs = $(foreach t,$(call eval_tasks,$(1)),$(call test_dir,$(1))/$(t).pddl)
$(EVAL)/batch/%: FORCE
	@mkdir -p $(EVAL)/reports/$*
	@rc=0; pddl2graph $(call eval_set_inputs,$(call r_set,$*)) \
	  $(if $(filter none,$(call method_scorer,$(call r_label,$*))),,| $(call eval_score,$*)) \
	  | $(call eval_plan3r,$*) --out-dir $(EVAL)/reports/$* --jobs $(JOBS) $(CLUSTER_ARG) || rc=$$?; $(batch_ok)
FORCE:

# The committed rows are the record: a checkout's new reports replace their own rows and leave the others (--keep).
results:
	@mkdir -p $(RESULTS) $(EVAL)/reports
	collect-results $(EVAL)/reports $(if $(filter generated,$(TESTS)),--manifests $(DATA)/test) \
	  --sets "$(foreach s,$(EVAL_SPECS),$(call field,1,$(s)))" --keep $(EVAL_RESULT).jsonl -o $(EVAL_RESULT).jsonl
	tables $(EVAL_RESULT).jsonl $(PAPER_ARG) --machine $(MACHINE_FACTOR) -o $(EVAL_RESULT).md

# The README's results summary and the headline tables of docs/results.md: their generated tables rebuilt from the
# rows files their markers name (tests/test_docs.py fails when a committed page differs from this).
readme:
	readme-tables README.md --machine $(MACHINE_FACTOR)
	readme-tables docs/results.md --machine $(MACHINE_FACTOR)

# The paper's machine: the same table with every budget times the machine factor that `make calibrate` wrote, so
# that a problem gets as many planner steps as on the paper's machine (results/<domain>-paper-machine.*).
machine_scale = $(shell sed -n 's/.*"factor": \([0-9.]*\).*/\1/p' $(MACHINE_FACTOR) 2>/dev/null)
eval-paper-machine:
	@[ -n "$(machine_scale)" ] || { echo "$@: no machine factor in $(MACHINE_FACTOR): run make calibrate first" >&2; exit 2; }
	@$(MAKE) --no-print-directory eval BUDGET_SCALE=$(machine_scale) EVAL=$(RUNS)/$(DOMAIN)-eval-paper-machine \
	  EVAL_RESULT=$(RESULTS)/$(DOMAIN)-paper-machine

# --- the machine factor (make calibrate, or speed-ratio): plain Fast Downward lama-first (lama-fd; our grounder's
# lama beside it) on the published easy sets with SPEED_SCALE x the budgets (so every problem is solved), its mean
# time against the paper's LAMA WPT there; prints the factor, the BUDGET_SCALE of a run on the paper's footing.
SPEED_SETS ?= $(PUB_SPEED_SETS)
SPEED_SCALE ?= 10
calibrate: speed-ratio
speed-ratio:
	@$(MAKE) --no-print-directory eval-reports EVAL=$(RUNS)/$(DOMAIN)-speed EVAL_SETS="$(SPEED_SETS)" METHODS="lama-fd lama" \
	  BUDGET_SCALE=$(SPEED_SCALE)
	@mkdir -p $(RESULTS)
	collect-results $(RUNS)/$(DOMAIN)-speed/reports -o $(RESULTS)/$(DOMAIN)-speed.jsonl
	$(PY) bench/speed_ratio.py $(RESULTS)/$(DOMAIN)-speed.jsonl data/paper/results.jsonl $(MACHINE_FACTOR) > $(RESULTS)/$(DOMAIN)-speed.md.tmp
	mv $(RESULTS)/$(DOMAIN)-speed.md.tmp $(RESULTS)/$(DOMAIN)-speed.md && cat $(RESULTS)/$(DOMAIN)-speed.md

# --- validation curves: Flax3R (offline checkpoints) vs iFlax (bilevel epochs) on a validation set, each
# checkpoint's scores planned as one batch (VAL_BUDGET per problem); a checkpoint with a summary is not re-run.
# VAL_FILES: the validation problems (default: the generated validation set); VAL_EPOCHS: which epochs (default
# every one). Several seeds: run it per seed (RUN, OFFLINE, VAL), then `curves LABEL=DIR1,DIR2,...` pools them.
VAL ?= $(RUNS)/$(DOMAIN)-val
VAL_FILES ?= $(sort $(wildcard $(DATA)/val/*.pddl))
VAL_EPOCHS ?= $(shell seq -f %02g 1 $(EPOCHS))
curves: $(VAL)/graphs.jsonl
	@for e in $(VAL_EPOCHS); do \
	  for kind in bilevel offline; do \
	    if [ $$kind = bilevel ]; then m=$(RUN)/epoch-$$e/model.npz; else m=$(OFFLINE)/ckpt-$$e.npz; fi; \
	    d=$(VAL)/$$kind/epoch-$$e; [ -f $$m ] && [ ! -f $$d/summary.json ] || continue; mkdir -p $$d; \
	    score -m $$m $< -o $$d/scores.jsonl; rc=0; plan3r --budget $(call scaled,$(VAL_BUDGET)) --ssp $$d/scores.jsonl \
	      --out-dir $$d/reports --jobs $(JOBS) $(CLUSTER_ARG) 2> $$d/plan3r.log || rc=$$?; $(batch_ok); \
	    epoch-metrics --reports $$d/reports --budget $(call scaled,$(VAL_BUDGET)) -o $$d/summary.json; done; done
	curves "iFlax (bilevel)=$(VAL)/bilevel" "Flax3R (offline)=$(VAL)/offline" -o $(RESULTS)/$(DOMAIN)-curves.svg

$(VAL)/graphs.jsonl: | $(VAL_FILES)
	@mkdir -p $(@D)
	pddl2graph $(VAL_FILES) -o $@
