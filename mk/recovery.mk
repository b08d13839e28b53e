# --- 3R recovery levers on validation sets (make levers-3r): each lever is a set of plan3r options, run with every
# scorer seed of R3_SEEDS on every set of R3_SETS, one problem at a time unless the lever says otherwise.
# Reports: R3_DIR/reports/<set>/<lever>[@sN]/<task>.json; a rerun plans only the problems without a report.
# The table (FR, WPT, OSR, SSP, stuck tasks, rescues, branch wins, the wait for the relaxed plan) goes to
# R3_RESULT.md. Validation problems only, never a test split; a set's budget is one at which the shipped
# scorers fail 15-40 % of it (docs/results.md, "Recovery levers").
R3_SETS ?= val12 pubval10
R3_FILES_val12 = $(sort $(wildcard $(DATA)/val12/*.pddl))# 24 generated 12x12 mazes, seed 300
R3_BUDGET_val12 ?= 5
R3_FILES_pubval10 = $(PUB_VAL_TASKS:%=$(PUBLISHED)/train/$(PUB_FAMILY)/%.pddl)# the held-out 10x10 training tasks
R3_BUDGET_pubval10 ?= 0.75
R3_SEEDS ?= 0 1 2
R3_DIR ?= $(RUNS)/$(DOMAIN)-levers-3r
R3_RESULT ?= $(RESULTS)/$(DOMAIN)-levers-3r
R3_LEVERS ?= base early t1-6 t1-4 t1-3 jobs2
# Every lever spells out T1 and the relaxed plan's start, so that it means the same whatever iflax's defaults are
# (before these levers: T1 = B/2, the relaxed plan after the stuck; now `default` = T1 = B/6 and the relaxed plan
# from t = 0).
OLD := --t1-share 0.5 --no-early-relax
R3_ARGS_base := $(OLD)
R3_ARGS_early := --early-relax --t1-share 0.5
R3_ARGS_t1-6 := --no-early-relax --t1-share 0.1667
R3_ARGS_t1-4 := --no-early-relax --t1-share 0.25
R3_ARGS_t1-3 := --no-early-relax --t1-share 0.3333
R3_ARGS_early-t1-4 := --early-relax --t1-share 0.25
R3_ARGS_early-t1-6 := --early-relax --t1-share 0.1667
R3_ARGS_t1-6-cap-10 := --no-early-relax --t1-share 0.1667 --call-cap 10%
R3_ARGS_cap-10 := $(OLD) --call-cap 10%
R3_ARGS_cap-20 := $(OLD) --call-cap 20%
R3_ARGS_jobs2 := $(OLD)
R3_JOBS_jobs2 := 2
R3_ARGS_flax3r := $(OLD)
R3_SCORER_flax3r := offline# plans with the offline scorer (Flax3R) instead of the bilevel one
R3_ARGS_default :=
R3_ARGS_flax3r-default :=
R3_SCORER_flax3r-default := offline
# A lever with R3_MODEL_<lever> = FILE plans with that scorer (one model: run it with R3_SEEDS=0), e.g. the scorer
# of a training lever: b1 is runs/mazenamo-bilevel-b1/epoch-20/model.npz, committed as data/models/mazenamo-bind.npz.
R3_MODEL_b1 ?= data/models/$(DOMAIN)-bind.npz
# bind: the binding-trained scorers (SCORER_bind in experiment.mk, seed N its -sN file) with iflax's defaults.
R3_ARGS_bind :=
R3_SCORER_bind := bind

r3_model = $(or $(R3_MODEL_$(1)),$(call seeded,$(if $(filter offline,$(R3_SCORER_$(1))),$(SHIPPED_OFFLINE),$(or $(SCORER_$(R3_SCORER_$(1))),$(SHIPPED))),$(2)))
r3_dir = $(R3_DIR)/reports/$(1)/$(2)$(if $(filter 0,$(3)),,@s$(3))

define r3_set_rule
$(R3_DIR)/graphs-$(1).jsonl:
	@mkdir -p $$(@D)
	pddl2graph $(R3_FILES_$(1)) -o $$@
endef

define r3_rule
$(call r3_dir,$(1),$(2),$(3))/.done: $(R3_DIR)/graphs-$(1).jsonl
	@mkdir -p $$(@D)
	score -m $(call r3_model,$(2),$(3)) $$< -o $$(@D).scores.jsonl
	rc=0; plan3r --method iflax --budget $(R3_BUDGET_$(1)) $(R3_ARGS_$(2)) $$(@D).scores.jsonl --out-dir $$(@D) \
	  --jobs $(or $(R3_JOBS_$(2)),1) 2> $$(@D).log || rc=$$$$?; [ $$$$rc -eq $(EXIT_OK) ] || [ $$$$rc -eq $(EXIT_UNSOLVED) ]
	touch $$@
endef
$(foreach s,$(R3_SETS),$(eval $(call r3_set_rule,$(s))))
$(foreach s,$(R3_SETS),$(foreach l,$(R3_LEVERS),$(foreach n,$(R3_SEEDS),$(eval $(call r3_rule,$(s),$(l),$(n))))))

# Seeds outermost: a stop leaves every lever with the same seeds measured.
levers-3r: $(foreach n,$(R3_SEEDS),$(foreach l,$(R3_LEVERS),$(foreach s,$(R3_SETS),$(call r3_dir,$(s),$(l),$(n))/.done)))
	collect-results $(R3_DIR)/reports --sets "$(R3_SETS)" --methods "$(R3_LEVERS)" --keep $(R3_RESULT).jsonl -o $(R3_RESULT).jsonl
	tables $(R3_RESULT).jsonl -o $(R3_RESULT).md
	cat $(R3_RESULT).md
