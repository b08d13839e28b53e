# SokoMindPlus experiment settings, read by the top-level Makefile (DOMAIN=sokomindplus).
# The paper: train on 200 easy 10x10; test 15x15 (10 s budget), 18x18 (40 s), 20x20 (60 s); 10 bilevel epochs.
GEN := gen-soko
TRAIN_GEN := --size 10 --level easy --count 200 --seed 1
VAL_GEN := --size 10 --level any --count 16 --seed 2
VAL_BUDGET := 10
TRAIN_BUDGET := 10
EPOCHS := 10
TEST_SETS := $(foreach lv,easy medium hard expert,15x15-$(lv):15:$(lv):10 18x18-$(lv):18:$(lv):40 20x20-$(lv):20:$(lv):60)
TEST_SEED := 100
TEST_GROUPS := 15x15 18x18 20x20
TEST_GROUP_ARGS_15x15 := --size 15
TEST_GROUP_ARGS_18x18 := --size 18
TEST_GROUP_ARGS_20x20 := --size 20
TEST_GROUP_MAX_15x15 := 200
TEST_GROUP_MAX_18x18 := 100
TEST_GROUP_MAX_20x20 := 60
RULES_SET := 20x20-expert
RULES := RR1
test_gen = --size $(call field,2,$(1)) --level $(call field,3,$(1))
# The release's training split (../shared/benchmarks/flax/train/sokomindplus/train, 200 10x10); every 4th
# problem is the validation set of the scorer levers (make coverage / make val-fr).
PUB_FAMILY := sokomindplus
PUB_SETS := train
PUB_VAL_TASKS := $(foreach i,$(shell seq 0 4 199),train/sokomindplus_problem_$(i))
LEVERS_ALL := shipped base pub pub-k8 pub-k16
# The published test splits (make eval, TESTS=published): NAME:BUDGET, the paper's budgets.
PUB_TEST_SETS := test_15x15:10 test_18x18:40 test_20x20:60
PUB_RULES_SET := test_20x20
# The headline table (make eval): every problem of the dev splits (50 / 50 / 25), Flax3R and iFlax with the three
# scorer seeds, the other methods with seed 0. TEST_COUNT is also the size of each generated set TEST_SETS.
TEST_COUNT := 50
EVAL_SEEDS_flax3r := 0 1 2
EVAL_SEEDS_iflax := 0 1 2
# The shipped scorers (make train / make offline with these): the published split, K = 8; see docs/training.md.
SHIP_ARGS := TRAIN_SET=train INIT_ARGS="--steps 8"
# The scorer trained with a binding planner (docs/experiments.md, "SokoMindPlus and LogisticsPlus
# in the binding regime"): 2 s per training task (where 18 of 30 training tasks reached 3R with the shipped
# scorer), T1 = B/6, the relaxed plan from t = 0, the last epoch; seed 0. Trained with
#   make -j2 train TRAIN_SET=train INIT_ARGS="--steps 8" RUN=runs/sokomindplus-bilevel-bind TRAIN_BUDGET=2
SCORER_bind := data/models/sokomindplus-bind.npz
METHOD_iflax-bind := bind --method iflax
# Recovery levers on validation (make levers-3r): 16 generated 15x15 problems of another seed than the test sets'
# (gen-soko --size 15 --level any --count 16 --seed 300: each one planned, so solvable), at the 15x15 budget.
R3_SETS := val15
R3_FILES_val15 = $(sort $(wildcard $(DATA)/val15/*.pddl))
R3_BUDGET_val15 := 10
# A harder set (make levers-3r R3_SETS=hard15): 40 generated 15x15 draws (gen-soko --no-check --seed 500) that
# full-problem LAMA neither solved nor refuted in 3 s, as LAMA fails the published dev problems; solvability unknown.
R3_FILES_hard15 = $(sort $(wildcard $(DATA)/hard15/*.pddl))
R3_BUDGET_hard15 := 10
R3_ARGS_dr := --rule DR
R3_ARGS_flax3r-dr := --rule DR
R3_SCORER_flax3r-dr := offline
