# LogisticsPlus experiment settings, read by the top-level Makefile (DOMAIN=logisticsplus).
# The paper: train on 200 small instances, test on larger ones with a 30 s budget; 50 bilevel epochs.
# Full-problem lama-first needs 30-95 CPU seconds on a test-preset instance here (almost all of it grounding),
# above the 30 s budget, so the test set is not split by level: NAME:PRESET:LEVEL:BUDGET.
GEN := gen-logistics
TRAIN_GEN := --preset train --level any --count 200 --seed 1
VAL_GEN := --preset train --level any --count 16 --seed 2
VAL_BUDGET := 30
TRAIN_BUDGET := 10
# Small training tasks use most of their objects (2391 of 4035 labelled positive): weight positives by the
# negative/positive ratio, as MazeNamo's 10 does for its ~9 % positives, i.e. about 1 here.
TRAIN_ARGS := --pos-weight 1 --lr 1e-3 --batch 16
# The paper trains 50 bilevel epochs; one epoch costs ~1.5 min of planning here (6 min for the first, whose
# untrained scorer keeps everything), so we train 10, with 30 gradient epochs each: the offline baseline's 300.
EPOCHS := 10
STEP_EPOCHS := 30
TEST_SETS := test-any:test:any:30
TEST_SEED := 100
TEST_GROUPS :=
RULES_SET := test-any
RULES := RR1 RR2
test_gen = --preset $(call field,2,$(1)) --level $(call field,3,$(1))
# The release's training split (../shared/benchmarks/flax/train/difficultlogistics/train, 200 small instances);
# every 4th problem is the validation set of the scorer levers (make coverage / make val-fr).
PUB_FAMILY := difficultlogistics
PUB_SETS := train
PUB_VAL_TASKS := $(foreach i,$(shell seq 0 4 199),train/difficultlogistics_problem_$(i))
LEVERS_ALL := shipped base pub pub-k8 pub-k16
# The published test split (make eval, TESTS=published): NAME:BUDGET, the paper's budget.
PUB_TEST_SETS := test:30
PUB_RULES_SET := test
# The headline table (make eval): every problem of the dev split (50), Flax3R and iFlax with the three scorer seeds,
# the other methods with seed 0. TEST_COUNT is also the size of the generated set TEST_SETS: the committed
# data/logisticsplus/test/test-any holds the 20 drawn before (make data TEST_COUNT=20 redraws it as it is).
TEST_COUNT := 50
EVAL_SEEDS_flax3r := 0 1 2
EVAL_SEEDS_iflax := 0 1 2
# The shipped scorers (make train / make offline with these): the published training split; see docs/training.md.
SHIP_ARGS := TRAIN_SET=train
# The scorer trained with a binding planner (docs/experiments.md, "SokoMindPlus and LogisticsPlus
# in the binding regime"): 1 s per training task (where 28 of 30 training tasks reached 3R with the shipped
# scorer), T1 = B/6, the relaxed plan from t = 0, the last epoch; seed 0. Trained with
#   make -j2 train TRAIN_SET=train RUN=runs/logisticsplus-bilevel-bind TRAIN_BUDGET=1
SCORER_bind := data/models/logisticsplus-bind.npz
METHOD_iflax-bind := bind --method iflax
# Recovery levers on validation (make levers-3r): test-preset problems of another seed than the test sets'
# (gen-logistics --preset test --level any --count 16 --seed 300 --no-check), at the test budget; the 4 of 16 that
# full-problem lama-first proved unsolvable (plan --budget 300) are removed (the manifest names them).
R3_SETS := valtest
R3_FILES_valtest = $(sort $(wildcard $(DATA)/valtest/*.pddl))
R3_BUDGET_valtest := 30
# The rows of lever `default` are RR1's, the default before DR (commit d52acdd; `rr1` now); dr-road was measured
# with road and air-link as the rules file's neighbours (commit 33256f4), so with Repair's patch widened by one road.
R3_ARGS_rr1 := --rule RR1
R3_ARGS_dr := --rule DR
R3_ARGS_rr2 := --rule RR2
R3_ARGS_flax3r-dr := --rule DR
R3_SCORER_flax3r-dr := offline
# dr-not: DR once the delete relaxation reads negative preconditions on fluents (a locked hub is passed only after
# activate-switch), the same options as dr.
R3_ARGS_dr-not := --rule DR
# inferred: DR with the rules infer-rules draws from 20 training problems instead of rules.json (make eval builds
# the file: $(INFERRED_RULES)).
R3_ARGS_inferred = --rules $(INFERRED_RULES)
# The shipped rules.json keeps the hand-written relaxations and takes the complementary rules and neighbours that
# `infer-rules` wrote from 20 training problems (chosen on valtest: FR 0 either way, WPT 4.03 s against 5.77 s);
# the fully hand-written file beside it, as a method.
METHOD_iflax-hand-written := bilevel --method iflax --rules domains/logisticsplus/rules-hand-written.json
