# --- the bilevel loop (the paper's Algorithm 2) and the offline baseline, on the training set of mk/data.mk
# One epoch: score the training tasks with the last model; plan each in train mode (expansion + 3R, every branch
# to its end, the fewest evaluated states wins); label each plan's objects; one train-step on those labels.
# `make epoch` runs the next epoch, `make train` all EPOCHS; a stopped run resumes where it stopped.
EPOCHS ?= 20# a domain's experiment.mk may set its own (the paper: 20 MazeNamo, 10 SokoMindPlus, 50 LogisticsPlus)
STEP_EPOCHS ?= 15# gradient epochs per bilevel epoch: 20 x 15 = the offline baseline's 300
OFFLINE_EPOCHS ?= 300
OFFLINE_LIMIT ?= 60
OFFLINE_PLAN_ARGS ?=# plan options of the offline labels (default lama-first; e.g. --alias seq-opt-lmcut)
# BCE with the reference code's positive weight: with plain BCE (weight 1) ~9 % positives collapse recall to 0.
TRAIN_ARGS ?= --pos-weight 10 --lr 1e-3 --batch 16
INIT_ARGS ?=# score --init options of the bilevel loop's and the offline baseline's initial model (--hidden, --steps)
INIT_MODEL ?=# a model file to start both from instead (e.g. the offline scorer: bilevel training from it)
TRAIN_PLAN_ARGS ?=# plan3r options of the training planner (e.g. --method ploi: bilevel without 3R; --early-relax)
LABEL_ARGS ?=# label options of the pseudo-labels (e.g. --needed: only the objects the plan cannot do without)
RUN ?= $(RUNS)/$(DOMAIN)-bilevel$(seed_suffix)
OFFLINE ?= $(RUNS)/$(DOMAIN)-offline$(seed_suffix)
SHIPPED ?= data/models/$(DOMAIN).npz
SHIPPED_OFFLINE := data/models/$(DOMAIN)-offline.npz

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
one-epoch: $(E)/metrics.json

$(E)/scores.jsonl: $(PREV_MODEL) $(RUN)/graphs.jsonl
	@mkdir -p $(E) && touch $(E)/.started
	score -m $(PREV_MODEL) $(RUN)/graphs.jsonl -o $@

# plan3r skips the tasks whose report exists, so a stopped epoch resumes; an unsolved task gives no label.
$(E)/labels.jsonl: $(E)/scores.jsonl
	@rc=0; plan3r --mode train --budget $(TRAIN_BUDGET) $(TRAIN_PLAN_ARGS) $< --out-dir $(E)/reports --plan-dir $(E)/plans \
	  --jobs $(JOBS) $(CLUSTER_ARG) 2> $(E)/plan3r.log || rc=$$?; $(batch_ok) || { tail -n 5 $(E)/plan3r.log >&2; exit $$rc; }
	label $(LABEL_ARGS) --skip-unsolved $(E)/reports/*.json -o $@

# An epoch in which no task was solved has nothing to learn from: the model carries over unchanged.
$(E)/model.npz: $(E)/labels.jsonl
	if [ -s $< ]; then train-step -m $(PREV_MODEL) -o $@ $(TRAIN_ARGS) --epochs $(STEP_EPOCHS) --seed $(SEED) \
	  --metrics $(E)/train-metrics.json $(RUN)/graphs.jsonl $<; \
	else cp $(PREV_MODEL) $@; echo '{"examples": 0}' > $(E)/train-metrics.json; fi

$(E)/metrics.json: $(E)/model.npz
	epoch-metrics $(E) --offline $(OFFLINE) -o $@
	cat $(RUN)/epoch-*/metrics.json > $(RUN)/metrics.jsonl
endif

# --- the offline baseline: fixed labels from full-problem lama-first plans, the same initial model, trained in
# chunks of STEP_EPOCHS so that its checkpoints line up with the bilevel epochs for the curves.
offline: $(OFFLINE)/model.npz

# A task not solved within the limit keeps its report and gives no label; a missing report stops `label`.
$(OFFLINE)/labels.jsonl: | $(TRAIN_INPUTS)
	@mkdir -p $(OFFLINE)
	plan $(TRAIN_TASKS:%=$(TRAIN_DIR)/%.pddl) --budget $(OFFLINE_LIMIT) $(OFFLINE_PLAN_ARGS) --out-dir $(OFFLINE)/reports \
	  --plan-dir $(OFFLINE)/plans --jobs $(JOBS) $(CLUSTER_ARG) 2> $(OFFLINE)/plan.log || true
	label --skip-unsolved $(TRAIN_TASKS:%=$(OFFLINE)/reports/%.json) -o $@

$(OFFLINE)/model.npz: $(OFFLINE)/labels.jsonl $(RUN)/graphs.jsonl $(RUN)/init.npz
	@prev=$(RUN)/init.npz; for i in $$(seq 1 $$(( $(OFFLINE_EPOCHS) / $(STEP_EPOCHS) ))); do e=$$(printf %02d $$i); \
	  ck=$(OFFLINE)/ckpt-$$e.npz; [ -f $$ck ] || train-step -m $$prev -o $$ck $(TRAIN_ARGS) --epochs $(STEP_EPOCHS) --seed $(SEED) \
	    --metrics $(OFFLINE)/ckpt-$$e.metrics.json $(RUN)/graphs.jsonl $(OFFLINE)/labels.jsonl; prev=$$ck; done; cp $$prev $@

# --- ship: SHIP_EPOCH / SHIP_CKPT, the bilevel epoch and offline checkpoint to ship (default: the last ones);
# `make pick` (mk/levers.mk) names the ones whose scores cover the validation set's known plans most tightly.
SHIP_EPOCH ?= $(shell printf %02d $(EPOCHS))
SHIP_CKPT ?=
ship: $(RUN)/epoch-$(SHIP_EPOCH)/model.npz
	@mkdir -p $(dir $(SHIPPED))
	cp $< $(call seeded,$(SHIPPED),$(SEED))
	if [ -n "$(SHIP_CKPT)" ]; then cp $(OFFLINE)/ckpt-$(SHIP_CKPT).npz $(call seeded,$(SHIPPED_OFFLINE),$(SEED)); \
	elif [ -f $(OFFLINE)/model.npz ]; then cp $(OFFLINE)/model.npz $(call seeded,$(SHIPPED_OFFLINE),$(SEED)); fi
