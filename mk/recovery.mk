# --- 3R recovery levers on a validation set (make levers-3r): each lever is a set of plan3r options, run with
# every scorer seed of R3_SEEDS on the problems of R3_VAL, one problem at a time unless the lever says otherwise.
# Reports: R3_DIR/reports/<set>/<lever>[@sN]/<task>.json; a rerun plans only the problems without a report.
# The table (FR, WPT, OSR, SSP, stuck tasks, rescues, branch wins, the wait for the relaxed plan) goes to
# results/<domain>-levers-3r.md. Validation problems only: never a test split.
R3_VAL ?= $(DATA)/val12
R3_SET ?= $(notdir $(R3_VAL))
R3_BUDGET ?= 5
R3_SEEDS ?= 0 1 2
R3_DIR ?= $(RUNS)/$(DOMAIN)-levers-3r
R3_RESULT ?= $(RESULTS)/$(DOMAIN)-levers-3r
R3_LEVERS ?= base early t1-6 t1-4 t1-3 jobs2
R3_ARGS_base :=
R3_ARGS_early := --early-relax
R3_ARGS_t1-6 := --t1-share 0.1667
R3_ARGS_t1-4 := --t1-share 0.25
R3_ARGS_t1-3 := --t1-share 0.3333
R3_ARGS_early-t1-4 := --early-relax --t1-share 0.25
R3_ARGS_jobs2 :=
R3_JOBS_jobs2 := 2
R3_SCORER_flax3r := offline# a lever with R3_SCORER_<lever> = offline plans with the offline scorer (Flax3R)

r3_model = $(call seeded,$(if $(filter offline,$(R3_SCORER_$(1))),$(SHIPPED_OFFLINE),$(SHIPPED)),$(2))
r3_dir = $(R3_DIR)/reports/$(R3_SET)/$(1)$(if $(filter 0,$(2)),,@s$(2))

$(R3_DIR)/graphs.jsonl: $(R3_VAL)/manifest.json
	@mkdir -p $(@D)
	pddl2graph $(sort $(wildcard $(R3_VAL)/*.pddl)) -o $@

define r3_rule
$(call r3_dir,$(1),$(2))/.done: $(R3_DIR)/graphs.jsonl
	@mkdir -p $$(@D)
	score -m $(call r3_model,$(1),$(2)) $$< -o $$(@D).scores.jsonl
	rc=0; plan3r --method iflax --budget $(R3_BUDGET) $(R3_ARGS_$(1)) $$(@D).scores.jsonl --out-dir $$(@D) \
	  --jobs $(or $(R3_JOBS_$(1)),1) 2> $$(@D).log || rc=$$$$?; [ $$$$rc -eq $(EXIT_OK) ] || [ $$$$rc -eq $(EXIT_UNSOLVED) ]
	touch $$@
endef
$(foreach l,$(R3_LEVERS),$(foreach n,$(R3_SEEDS),$(eval $(call r3_rule,$(l),$(n)))))

# Seeds outermost: a stop leaves every lever with the same seeds measured.
levers-3r: $(foreach n,$(R3_SEEDS),$(foreach l,$(R3_LEVERS),$(call r3_dir,$(l),$(n))/.done))
	collect-results $(R3_DIR)/reports --methods "$(R3_LEVERS)" --keep $(R3_RESULT).jsonl -o $(R3_RESULT).jsonl
	tables $(R3_RESULT).jsonl -o $(R3_RESULT).md
	cat $(R3_RESULT).md
