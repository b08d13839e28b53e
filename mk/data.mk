# --- data: the training, validation and test sets of DOMAIN, each with its manifest (`make data`)
# The generator and its arguments come from domains/$(DOMAIN)/experiment.mk: GEN, TRAIN_GEN, VAL_GEN, TEST_SETS
# (NAME:...:BUDGET), TEST_SEED, TEST_GROUPS.
TEST_COUNT ?= 20
SET_NAMES := $(foreach s,$(TEST_SETS),$(call field,1,$(s)))
set_spec = $(filter $(1):%,$(TEST_SETS))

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

# Training sets: `ours` ($(DATA)/train, generated) or one of the release's splits, read in place from PUBLISHED;
# the validation tasks PUB_VAL_TASKS (set/stem) are left out of every training set.
TRAIN_SET ?= ours
set_dir = $(if $(filter ours,$(1)),$(DATA)/train,$(PUBLISHED)/train/$(PUB_FAMILY)/$(1))
set_tasks = $(sort $(basename $(notdir $(wildcard $(call set_dir,$(1))/*.pddl))))
train_tasks = $(filter-out $(notdir $(filter $(1)/%,$(PUB_VAL_TASKS))),$(call set_tasks,$(1)))
TRAIN_DIR = $(call set_dir,$(TRAIN_SET))
TRAIN_TASKS = $(call train_tasks,$(TRAIN_SET))
TRAIN_INPUTS = $(if $(filter ours,$(TRAIN_SET)),$(DATA)/train/manifest.json,$(TRAIN_TASKS:%=$(TRAIN_DIR)/%.pddl))
