# --- levers on validation data, never a test split: which scorer (labels, network, training) and which recovery
# settings do better. Scorer levers: `make coverage LEVERS=...` (how tightly scores cover known plans), `make
# val-fr LEVERS=...` (FR with each lever's scores), `make pick` (the epoch and checkpoint to ship); recovery levers:
# `make levers-3r` (plan3r settings with the shipped scorers).

# --- scorer levers on validation data: labels of training sets (see TRAIN_SET), models, coverage, validation FR
# A lever is a name with LEVER_DATA_<name> (label files KIND-SET: lama, opt = seq-opt-lmcut, need = lama shrunk by
# `label --needed`), LEVER_NET_<name> (hHIDDEN-kSTEPS[-sSEED]) and LEVER_TRAIN_<name> (train-step arguments).
LEVERS_DIR ?= $(RUNS)/$(DOMAIN)-levers
LABEL_LIMIT ?= 60
OPT_LIMIT ?= 60
LEVER_DATA_DEFAULT ?= lama-ours
LEVER_NET_DEFAULT ?= h16-k3
LEVER_TRAIN_DEFAULT ?= $(TRAIN_ARGS) --epochs $(OFFLINE_EPOCHS) --seed $(SEED)
VAL_METHODS ?= iflax flax
VAL_FR ?= $(LEVERS_DIR)/val-fr# where make val-fr writes (another folder for another BUDGET_SCALE)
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
lever_model = $(or $(LEVER_MODEL_$(1)),$(LEVERS_DIR)/models/$(1).npz)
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
$(LEVERS_DIR)/lama/%.json: | $$(call set_dir,$$(call first_part,$$*,/))/$$(notdir $$*).pddl
	@mkdir -p $(@D)
	plan $| --budget $(LABEL_LIMIT) --report $@ -o $(@:.json=.plan) 2>/dev/null || [ -f $@ ]
$(LEVERS_DIR)/opt/%.json: | $$(call set_dir,$$(call first_part,$$*,/))/$$(notdir $$*).pddl
	@mkdir -p $(@D)
	plan $| --alias seq-opt-lmcut --memory-limit 4000 --budget $(OPT_LIMIT) --report $@ \
	  -o $(@:.json=.plan) 2>/dev/null || [ -f $@ ]

$(LEVERS_DIR)/graphs/val.jsonl: | $$(foreach t,$$(PUB_VAL_TASKS),$$(call set_dir,$$(call first_part,$$(t),/))/$$(notdir $$(t)).pddl)
	@mkdir -p $(@D)
	pddl2graph $| -o $@
$(LEVERS_DIR)/graphs/%.jsonl:
	@mkdir -p $(@D)
	pddl2graph $(foreach t,$(call set_tasks,$*),$(call set_dir,$*)/$(t).pddl) -o $@
$(LEVERS_DIR)/labels/val.jsonl: $$(foreach t,$$(PUB_VAL_TASKS),$$(LEVERS_DIR)/lama/$$(t).json)
	@mkdir -p $(@D)
	label --skip-unsolved $^ -o $@
# labels/KIND-SET.jsonl: the set's training tasks (validation tasks left out).
$(LEVERS_DIR)/labels/%.jsonl: $$(foreach t,$$(call train_tasks,$$(call rest_part,$$*,-)),$$(LEVERS_DIR)/$$(call label_kind_dir,$$(call first_part,$$*,-))/$$(call rest_part,$$*,-)/$$(t).json)
	@mkdir -p $(@D)
	label --skip-unsolved $(if $(filter need-%,$*),--needed) $^ -o $@

$(LEVERS_DIR)/init/%.npz:
	@mkdir -p $(@D)
	score --init --domain $(DOMAIN) --hidden $(call net_hidden,$*) --steps $(call net_steps,$*) --seed $(call net_seed,$*) -o $@
$(LEVERS_DIR)/models/%.npz: $$(LEVERS_DIR)/init/$$(call lever_net,$$*).npz $$(foreach d,$$(call lever_data,$$*),$$(LEVERS_DIR)/labels/$$(d).jsonl) \
                     $$(foreach s,$$(call lever_sets,$$*),$$(LEVERS_DIR)/graphs/$$(s).jsonl)
	@mkdir -p $(@D)
	train-step -m $< -o $@ $(call lever_train,$*) --metrics $(@:.npz=.metrics.json) $(filter %.jsonl,$^)
$(RUNS)/previous/%.npz:
	@mkdir -p $(@D)
	git show $(PREVIOUS_REV):data/models/$*.npz > $@.tmp && mv $@.tmp $@
$(LEVERS_DIR)/val/%.jsonl: $$(call lever_model,$$*) $(LEVERS_DIR)/graphs/val.jsonl
	@mkdir -p $(@D)
	score -m $< $(LEVERS_DIR)/graphs/val.jsonl -o $@

# The validation set of a domain whose PUB_VAL_TASKS are published problems needs ../shared: without it these
# targets say so and do nothing.
PUB_ABSENT := $(if $(filter-out ours/%,$(PUB_VAL_TASKS)),$(if $(wildcard $(PUBLISHED)/train),,yes))
ifeq ($(PUB_ABSENT),yes)
coverage pick val-fr:
	@echo "$@: $(PUBLISHED) is absent, and the validation set ($(PUB_FAMILY)) is read from it; skipped" >&2
else
# make coverage LEVERS="shipped base pub8": the diagnostics table, curves and per-problem rows for each lever.
coverage: $$(foreach l,$$(LEVERS),$$(LEVERS_DIR)/val/$$(l).jsonl) $(LEVERS_DIR)/labels/val.jsonl
	@mkdir -p $(RESULTS)
	coverage $(foreach l,$(LEVERS),$(l)=$(LEVERS_DIR)/val/$(l).jsonl) --labels $(LEVERS_DIR)/labels/val.jsonl \
	  --svg $(RESULTS)/$(DOMAIN)-coverage.svg --markdown $(RESULTS)/$(DOMAIN)-coverage.md -o $(RESULTS)/$(DOMAIN)-coverage.jsonl
	cat $(RESULTS)/$(DOMAIN)-coverage.md

# make pick: coverage of every bilevel epoch's and offline checkpoint's model on the validation set; prints the
# best of each (median admitted/oracle, then mean) as SHIP_EPOCH= SHIP_CKPT= for `make ship`.
PICK := $(RUNS)/$(DOMAIN)-pick$(seed_suffix)
pick: $(LEVERS_DIR)/graphs/val.jsonl $(LEVERS_DIR)/labels/val.jsonl
	@mkdir -p $(PICK) $(RESULTS)
	@for m in $(wildcard $(RUN)/epoch-*/model.npz) $(wildcard $(OFFLINE)/ckpt-*.npz); do \
	  n=$$(echo $$m | sed -E 's|.*/epoch-([0-9]+)/model.npz|epoch-\1|; s|.*/(ckpt-[0-9]+).npz|\1|'); \
	  [ -f $(PICK)/$$n.jsonl ] || score -m $$m $(LEVERS_DIR)/graphs/val.jsonl -o $(PICK)/$$n.jsonl; done
	coverage $$(for f in $(PICK)/*.jsonl; do echo "$$(basename $$f .jsonl)=$$f"; done) --labels $(LEVERS_DIR)/labels/val.jsonl \
	  --markdown $(RESULTS)/$(DOMAIN)-pick$(seed_suffix).md -o $(PICK)/coverage.json --best SHIP_EPOCH=epoch- --best SHIP_CKPT=ckpt-

# make val-fr LEVERS="...": every VAL_METHODS method with each lever's scores on the validation set (VAL_BUDGET).
val-fr: $$(foreach l,$$(LEVERS),$$(LEVERS_DIR)/val/$$(l).jsonl)
	@for l in $(LEVERS); do for m in $(VAL_METHODS); do d=$(VAL_FR)/$$l/$$m; mkdir -p $$d; rc=0; \
	  plan3r --method $$m --budget $(call scaled,$(VAL_BUDGET)) --out-dir $$d $(LEVERS_DIR)/val/$$l.jsonl 2> $$d.log || rc=$$?; \
	  $(batch_ok); epoch-metrics --reports $$d --budget $(call scaled,$(VAL_BUDGET)) -o $$d.summary.json; done; done
endif

# --- 3R recovery levers on validation sets (make levers-3r): each lever is a set of plan3r options, run with every
# scorer seed of R3_SEEDS on every set of R3_SETS, one problem at a time unless the lever says otherwise.
# Reports: R3_DIR/reports/<set>/<lever>[@sN]/<task>.json; a rerun plans only the problems without a report.
# The table (FR, WPT, OSR, SSP, stuck tasks, rescues, branch wins, the wait for the relaxed plan) goes to
# R3_RESULT.md. Validation problems only, never a test split; a set's budget is one at which the shipped
# scorers fail 15-40 % of it (docs/experiments.md, "Recovery levers").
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
# from t = 0). The refuter is not spelled out: iflax's default was none before commit 6e297ce and is none again
# since 0.12.1; a lever row measured between reproduces with --refute blind-0.5s added to its R3_ARGS.
OLD := --t1-share 0.5 --no-early-relax
R3_ARGS_base := $(OLD)
R3_ARGS_early := --early-relax --t1-share 0.5
R3_ARGS_t1-6 := --no-early-relax --t1-share 0.1667
R3_ARGS_t1-4 := --no-early-relax --t1-share 0.25
R3_ARGS_t1-3 := --no-early-relax --t1-share 0.3333
R3_ARGS_early-t1-4 := --early-relax --t1-share 0.25
R3_ARGS_early-t1-6 := --early-relax --t1-share 0.1667
R3_ARGS_early-t1-3 := --early-relax --t1-share 0.3333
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
# The relaxed plan's objects widened by N neighbour steps (--sketch-margin N; iflax's default is now 1, in Repair's
# patch only): repair-margin1 is that default, margin0 the setting before it. (margin1 and margin2, which widened
# Restart's base too, were measured at commits aa805d7 and e68444e, where --sketch-margin did that; repair-margin1
# at 33c564c as --margin-for repair, since folded into --sketch-margin; docs/experiments.md.)
R3_ARGS_repair-margin1 := --sketch-margin 1
R3_ARGS_flax3r-repair-margin1 := --sketch-margin 1
R3_SCORER_flax3r-repair-margin1 := offline
R3_ARGS_margin0 := --sketch-margin 0
R3_ARGS_flax3r-margin0 := --sketch-margin 0
R3_SCORER_flax3r-margin0 := offline
# Restart's base proved to hold no plan: RR3's relaxed plan (heavy obstacles removed) joins it (--restart-rules RR3).
R3_ARGS_restart-rr3 := --restart-rules RR3
R3_SCORER_restart-rr3 := bind
R3_ARGS_flax3r-restart-rr3 := --restart-rules RR3
R3_SCORER_flax3r-restart-rr3 := offline
# A lever with R3_MODEL_<lever> = FILE plans with that scorer (one model: run it with R3_SEEDS=0), e.g. the scorer
# of a training lever: b1 is runs/mazenamo-bilevel-b1/epoch-20/model.npz, committed as data/models/mazenamo.npz.
R3_MODEL_b1 ?= data/models/$(DOMAIN)-bind.npz
# bind: the binding-trained scorers (SCORER_bind in experiment.mk, seed N its -sN file) with iflax's defaults.
R3_ARGS_bind :=
R3_SCORER_bind := bind

# The planner engine, the refuter and expansion's parallel steps, each on two cores and pinned to one
# (R3_CPUS_<lever>: a taskset CPU list): warm = FD's translator, ground = our grounder (the default), blind = the
# blind refuter beside each call, x2 = two thresholds at once.
R3_ARGS_warm := --engine warm
R3_ARGS_ground := --engine ground
R3_ARGS_ground-x2 := --engine ground --expansion-jobs 2
R3_ARGS_ground-blind := --engine ground --refute blind# a blind search beside each call (the cheap refuter)
R3_ARGS_ground-blind-x2 := --engine ground --refute blind --expansion-jobs 2
R3_ARGS_ground-blind-late := --engine ground --refute blind-late# the refuter once the search has run as long as the grounding
# the refuter once the search has run half a second (never on a call shorter than that), with each scorer; iflax's
# default from commit 6e297ce to 0.12.0
R3_ARGS_blind-05 := --refute blind-0.5s
R3_SCORER_blind-05 := bind
R3_ARGS_flax3r-blind-05 := --refute blind-0.5s
R3_SCORER_flax3r-blind-05 := offline
$(foreach l,warm ground ground-x2 ground-blind ground-blind-x2,$(eval R3_ARGS_$(l)-1core := $(R3_ARGS_$(l)))$(eval R3_CPUS_$(l)-1core := 0))
# The refuter beside every call of iflax, with the shipped scorers (results/<domain>-levers-refuter*): the blind
# search from half a second on (iflax's default until 0.12.1), the same niced by 10, and none (the default since).
R3_ARGS_refuter := --refute blind-0.5s
R3_ARGS_refuter-niced := --refute blind-0.5s-niced
R3_ARGS_no-refuter := --refute none
# The stuck call, when it is not Repair's, paused for Rollback instead of stopped (--pause-stuck), beside the default.
R3_ARGS_pause-stuck := --pause-stuck

# --- training levers, each measured with `make levers-3r R3_LEVERS=<lever>`: TL_EPOCHS bilevel
# rounds from the shipped offline scorer of the same seed (the Flax3R scorer, so a lever's gain over
# `flax3r-default` is the bilevel rounds' own), at the binding budget TL_BUDGET; each TL_ARGS_<lever> changes one
# setting of `ft`. `make train-levers` trains every TL_LEVERS x TL_SEEDS run (each a resumable `make train`).
TL_DIR ?= $(RUNS)/$(DOMAIN)-train-levers
TL_EPOCHS ?= 5
TL_BUDGET ?= $(TRAIN_BUDGET)
TL_SEEDS ?= 0 1 2
TL_LEVERS ?= ft ft-pw1 ft-need
# ft's training planner is iflax as it was when ft was measured (Repair's patch not widened: --sketch-margin 0).
TL_ARGS_ft := TRAIN_BUDGET=$(TL_BUDGET) TRAIN_PLAN_ARGS=--sketch-margin=0
TL_ARGS_ft-pw1 := $(TL_ARGS_ft) TRAIN_ARGS="--pos-weight 1 --lr 1e-3 --batch 16"# the paper's plain BCE
TL_ARGS_ft-need := $(TL_ARGS_ft) LABEL_ARGS=--needed# only the objects the returned plan cannot do without
TL_ARGS_ft-g3 := $(TL_ARGS_ft) STEP_EPOCHS=3# 3 gradient epochs a round instead of 15
tl_run = $(TL_DIR)/$(1)-s$(2)
# A lever's model: its run's last epoch, else the committed copy (TL_MODELS/<domain>-<lever>[-sN].npz).
TL_MODELS ?= data/models/train-levers
tl_model = $(or $(wildcard $(call tl_run,$(1),$(2))/epoch-$(shell printf %02d $(TL_EPOCHS))/model.npz),$(call seeded,$(TL_MODELS)/$(DOMAIN)-$(1).npz,$(2)))

r3_model = $(or $(R3_MODEL_$(1)),$(if $(TL_ARGS_$(1)),$(call tl_model,$(1),$(2))),$(call seeded,$(if $(filter offline,$(R3_SCORER_$(1))),$(SHIPPED_OFFLINE),$(or $(SCORER_$(R3_SCORER_$(1))),$(SHIPPED))),$(2)))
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
	rc=0; $(if $(R3_CPUS_$(2)),taskset -c $(R3_CPUS_$(2)) )plan3r --method iflax --budget $(R3_BUDGET_$(1)) $(R3_ARGS_$(2)) $$(@D).scores.jsonl --out-dir $$(@D) \
	  --jobs $(or $(R3_JOBS_$(2)),1) 2> $$(@D).log || rc=$$$$?; $$(batch_ok)
	touch $$@
endef
$(foreach s,$(R3_SETS),$(eval $(call r3_set_rule,$(s))))
$(foreach s,$(R3_SETS),$(foreach l,$(R3_LEVERS),$(foreach n,$(R3_SEEDS),$(eval $(call r3_rule,$(s),$(l),$(n))))))

# Seeds outermost: a stop leaves every lever with the same seeds measured.
levers-3r: $(foreach n,$(R3_SEEDS),$(foreach l,$(R3_LEVERS),$(foreach s,$(R3_SETS),$(call r3_dir,$(s),$(l),$(n))/.done)))
	collect-results $(R3_DIR)/reports --sets "$(R3_SETS)" --methods "$(R3_LEVERS)" --keep $(R3_RESULT).jsonl -o $(R3_RESULT).jsonl
	tables $(R3_RESULT).jsonl --machine $(MACHINE_FACTOR) -o $(R3_RESULT).md
	cat $(R3_RESULT).md
train-levers: $(OFFLINE)/labels.jsonl
	@$(foreach l,$(TL_LEVERS),$(foreach n,$(TL_SEEDS),$(MAKE) --no-print-directory train RUN=$(call tl_run,$(l),$(n)) \
	  SEED=$(n) EPOCHS=$(TL_EPOCHS) INIT_MODEL=$(call seeded,$(SHIPPED_OFFLINE),$(n)) OFFLINE=$(OFFLINE) $(TL_ARGS_$(l)) &&)) true
