# --- a scorer for a domain of one's own, from a folder of its problems: the paper's loop end to end,
#   make learn DOMAIN=<name> TRAIN_DIR=<folder>        (only domains/<name>/domain.pddl is needed)
# 1. split: LEARN_VAL_SHARE of the problems are held out for validation (split-problems, seed SEED);
# 2. offline labels: each training and validation problem planned whole by LABEL_ALIAS (PLOI's seq-opt-lmcut)
#    within LABEL_BUDGET s, by lama-first where that runs out (each label record's source names its planner); a
#    problem that no planner solves gives no label and is counted on stderr;
# 3. budgets from the data: TRAIN_BUDGET = BUDGET_FACTOR x the median labelling time (budget-from), at least 1 s;
#    VAL_BUDGET = 2 x TRAIN_BUDGET;
# 4. the offline scorer (PLOI's and Flax's: make offline) and LEARN_EPOCHS bilevel epochs (make train);
# 5. pick: every bilevel epoch and the offline scorer planned by iflax on the validation part (VAL_BUDGET); the
#    lowest FR, then WPT (then the later epoch), ships as data/models/<name>.npz, the offline scorer as data/models/<name>-offline.npz.
# domains/<name>/experiment.mk, where there is one, or the command line may set any of these. A stopped run resumes.
ifeq ($(origin TRAIN_DIR),command line)
LEARN ?= $(RUNS)/$(DOMAIN)-learn$(seed_suffix)
LEARN_VAL_SHARE ?= 0.2
LEARN_EPOCHS ?= 10
LABEL_ALIAS ?= seq-opt-lmcut
LABEL_BUDGET ?= 60
BUDGET_FACTOR ?= 3
DOMAIN_FILE := $(or $(IFLAX_DOMAINS),domains)/$(DOMAIN)/domain.pddl
TRAIN_TASKS = $(shell cat $(LEARN)/train.txt 2>/dev/null)
VAL_TASKS = $(shell cat $(LEARN)/val.txt 2>/dev/null)
TRAIN_INPUTS = $(TRAIN_TASKS:%=$(TRAIN_DIR)/%.pddl)
RUN ?= $(LEARN)/bilevel
OFFLINE ?= $(LEARN)/offline
EPOCHS ?= $(LEARN_EPOCHS)
OFFLINE_EPOCHS ?= $(shell echo $$(( $(EPOCHS) * $(STEP_EPOCHS) )))# as many gradient epochs as the bilevel rounds
OFFLINE_LIMIT ?= $(LABEL_BUDGET)
OFFLINE_PLAN_ARGS ?= --alias $(LABEL_ALIAS) --fallback-alias lama-first --memory-limit 4000
TRAIN_BUDGET ?= $(shell cat $(LEARN)/budget.txt 2>/dev/null)
VAL_BUDGET ?= $(shell awk 'BEGIN{print 2 * $(TRAIN_BUDGET)}')
PICKS = $(shell seq -f 'epoch-%02g' $(EPOCHS) -1 1) offline# on a tie, the later epoch
pick_model = $(if $(filter offline,$(1)),$(OFFLINE)/model.npz,$(RUN)/$(1)/model.npz)

learn: $(LEARN)/train.txt
	$(MAKE) --no-print-directory $(LEARN)/budget.txt
	$(MAKE) --no-print-directory offline
	$(MAKE) --no-print-directory train
	$(MAKE) --no-print-directory $(LEARN)/pick.txt
	$(MAKE) --no-print-directory learn-ship

$(LEARN)/train.txt:
	@test -f $(DOMAIN_FILE) || { echo "learn: no $(DOMAIN_FILE): put the domain file there" >&2; exit 41; }
	split-problems $(TRAIN_DIR) --domain $(DOMAIN_FILE) --val-share $(LEARN_VAL_SHARE) --seed $(SEED) -o $(LEARN)

$(LEARN)/budget.txt: $(OFFLINE)/labels.jsonl
	budget-from $(OFFLINE)/reports/*.json --factor $(BUDGET_FACTOR) -o $@

$(LEARN)/graphs-val.jsonl: $(LEARN)/train.txt
	pddl2graph $(VAL_TASKS:%=$(TRAIN_DIR)/%.pddl) -o $@
$(LEARN)/pick/%.json: $(LEARN)/graphs-val.jsonl
	@mkdir -p $(LEARN)/pick/$*
	score -m $(call pick_model,$*) $< -o $(LEARN)/pick/$*.scores.jsonl
	rc=0; plan3r --method iflax --budget $(VAL_BUDGET) $(LEARN)/pick/$*.scores.jsonl --out-dir $(LEARN)/pick/$* \
	  2> $(LEARN)/pick/$*.log || rc=$$?; $(batch_ok)
	epoch-metrics --reports $(LEARN)/pick/$* --budget $(VAL_BUDGET) -o $@
$(LEARN)/pick.txt: $(PICKS:%=$(LEARN)/pick/%.json)
	pick-best $(foreach p,$(PICKS),$(p)=$(LEARN)/pick/$(p).json) -o $@

learn-ship: $(LEARN)/pick.txt
	@mkdir -p $(dir $(SHIPPED))
	p=$$(cat $<); m=$(RUN)/$$p/model.npz; [ $$p != offline ] || m=$(OFFLINE)/model.npz; cp $$m $(call seeded,$(SHIPPED),$(SEED))
	cp $(OFFLINE)/model.npz $(call seeded,$(SHIPPED_OFFLINE),$(SEED))
	@echo "learn: shipped $$(cat $<) as $(call seeded,$(SHIPPED),$(SEED)), the offline scorer as $(call seeded,$(SHIPPED_OFFLINE),$(SEED))" >&2
endif
