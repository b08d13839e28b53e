# MazeNamo experiment settings, read by the top-level Makefile (DOMAIN=mazenamo).
# Generator commands print nothing on stdout; each writes DIR and DIR/manifest.json.
GEN := gen-maze
TRAIN_GEN := --size 8 --level easy --count 200 --seed 1
VAL_GEN := --size 10 --level any --count 16 --seed 2
VAL_BUDGET := 5
TRAIN_BUDGET := 10
# Test sets: NAME:SIZE:LEVEL:BUDGET_SECONDS (the paper's budgets: 5 s 10x10, 20 s 12x12, 40 s 15x15).
TEST_SETS := 10x10-easy:10:easy:5 10x10-medium:10:medium:5 10x10-hard:10:hard:5 10x10-expert:10:expert:5 \
             12x12-easy:12:easy:20 12x12-medium:12:medium:20 12x12-hard:12:hard:20 12x12-expert:12:expert:20
TEST_SEED := 100
# Groups drawn with `--level all` (one pass fills every level); TEST_SETS entries NAME-LEVEL come from them.
TEST_GROUPS := 10x10 12x12
TEST_GROUP_ARGS_10x10 := --size 10
TEST_GROUP_ARGS_12x12 := --size 12
# Draws per group: hard and expert mazes are rare (on this machine ~1 in 110 10x10 draws is hard, ~1 in 400
# expert; ~1 in 100 12x12 draws is hard, ~1 in 150 expert); a level still short after these many draws keeps
# what was found (its manifest says so). The draws logs beside the sets hold every measured draw.
TEST_GROUP_MAX_10x10 := 1275
TEST_GROUP_MAX_12x12 := 315
# The relaxation-rule ablation runs on these test sets (the hardest we have; the paper uses 15x15 expert).
RULES_SET := 10x10-hard 12x12-hard 12x12-expert 10x10-medium
RULES := RR1 RR2 RR3 RR4 RR5
# How to generate one test set from its TEST_SETS entry (NAME:SIZE:LEVEL:BUDGET).
test_gen = --size $(call field,2,$(1)) --level $(call field,3,$(1))
# The release's training splits (../shared/benchmarks/flax/train/mazenamo/<set>): 8x8 is what the paper trains
# on, 10x10 what the Flax paper trains on. Every 4th 10x10 problem is held out as the validation set.
PUB_FAMILY := mazenamo
PUB_SETS := 8x8_train 10x10_train
PUB_VAL_TASKS := $(foreach i,$(shell seq 300 4 499),10x10_train/mazenamo_problem_$(i))
# Scorer levers (make coverage / make val-fr LEVERS="..."): each changes one setting of `base`, the offline
# scorer as it was made before (our generated 8x8, lama-first labels, K = 3, hidden 16, positive weight 10, 300
# epochs); `previous` is the model shipped before (the same settings, bilevel labels; git revision PREVIOUS_REV),
# `shipped` and `shipped-offline` the committed iFlax and Flax scorers.
PREVIOUS_REV := 6444d87
LEVERS_ALL := previous shipped shipped-offline base pub8 pub10 mix opt need k8 k16 h32 k32 pw1 pw3 pw30 k16-pw3-pub8 k16-pub8 k16-pw3 k16-pub10 k16-clip k16-lr3
LEVER_DATA_pub8 := lama-8x8_train
LEVER_DATA_pub10 := lama-10x10_train
LEVER_DATA_mix := lama-8x8_train lama-10x10_train
LEVER_DATA_opt := opt-ours
LEVER_DATA_need := need-ours
LEVER_NET_k8 := h16-k8
LEVER_NET_k16 := h16-k16
LEVER_NET_h32 := h32-k3
LEVER_TRAIN_pw3 := --pos-weight 3 --lr 1e-3 --batch 16 --epochs 300 --seed 0
LEVER_TRAIN_pw30 := --pos-weight 30 --lr 1e-3 --batch 16 --epochs 300 --seed 0
LEVER_TRAIN_pw1 := --pos-weight 1 --lr 1e-3 --batch 16 --epochs 300 --seed 0
LEVER_NET_k32 := h16-k32
# Pairs of the levers that helped alone, on top of K = 16.
LEVER_DATA_k16-pw3-pub8 := lama-8x8_train
LEVER_NET_k16-pw3-pub8 := h16-k16
LEVER_TRAIN_k16-pw3-pub8 := $(LEVER_TRAIN_pw3)
LEVER_DATA_k16-pub8 := lama-8x8_train
LEVER_NET_k16-pub8 := h16-k16
LEVER_NET_k16-pw3 := h16-k16
LEVER_TRAIN_k16-pw3 := $(LEVER_TRAIN_pw3)
LEVER_DATA_k16-pub10 := lama-10x10_train
LEVER_NET_k16-pub10 := h16-k16
# K = 16 trained with loss spikes at lr 1e-3: a cap on the gradient norm, or a smaller step.
LEVER_NET_k16-clip := h16-k16
LEVER_TRAIN_k16-clip = $(TRAIN_ARGS) --clip-norm 1 --epochs 300 --seed 0
LEVER_NET_k16-lr3 := h16-k16
LEVER_TRAIN_k16-lr3 := --pos-weight 10 --lr 3e-4 --batch 16 --epochs 300 --seed 0
# Seed repeats (initial weights and epoch shuffles): how much of a lever's effect is training noise.
LEVER_NET_base-s1 := h16-k3-s1
LEVER_TRAIN_base-s1 = $(TRAIN_ARGS) --epochs 300 --seed 1
LEVER_NET_base-s2 := h16-k3-s2
LEVER_TRAIN_base-s2 = $(TRAIN_ARGS) --epochs 300 --seed 2
LEVER_NET_k16-s1 := h16-k16-s1
LEVER_TRAIN_k16-s1 = $(TRAIN_ARGS) --epochs 300 --seed 1
LEVER_NET_k16-s2 := h16-k16-s2
LEVER_TRAIN_k16-s2 = $(TRAIN_ARGS) --epochs 300 --seed 2
# The shipped scorers (make train / make offline with these): the defaults (our generated 8x8 training set,
# positive weight 10) with K = 16 message-passing rounds; see docs/experiments.md, "Scorer levers".
SHIP_ARGS := INIT_ARGS="--steps 16"
# The published test splits (make eval, TESTS=published): NAME:BUDGET, the paper's budgets, size by size (the
# tables' order); the relaxation-rule ablation on 15x15 expert, as the paper's.
PUB_TEST_SETS := $(foreach lv,easy medium hard expert,10x10_$(lv):5) $(foreach lv,easy medium hard expert,12x12_$(lv):20) \
                 $(foreach lv,easy medium hard expert,15x15_$(lv):40)
PUB_RULES_SET := 15x15_expert
# make calibrate: the easy set on which the paper's LAMA solves everything (its WPT is then its mean time); 12x12_easy
# is left out for its cost (plain FD took ~26 s a problem there, the paper's LAMA 4.35 s: a larger ratio still).
PUB_SPEED_SETS := 10x10_easy
# The shipped scorer data/models/mazenamo.npz (seed N: -sN) is the one trained with a binding planner
# (docs/experiments.md, "The binding regime"): 1 s per task, T1 = B/6, the relaxed plan from
# t = 0, epoch 20, trained with  make -j2 train RUN=runs/mazenamo-bilevel-b1 EPOCHS=20 TRAIN_BUDGET=1
# INIT_ARGS="--steps 16". `bind` names it for the levers (mk/levers.mk).
SCORER_bind := data/models/mazenamo.npz
R3_MODEL_b1 := data/models/mazenamo.npz
# The scorer shipped before it: 10 s per training task, epoch 17 of make train INIT_ARGS="--steps 16" EPOCHS=20.
SCORER_10s := data/models/mazenamo-10s.npz
METHOD_iflax-10s := 10s --method iflax
# Training levers (make train-levers, mk/levers.mk) at that binding budget; ft-b2 doubles it.
TL_BUDGET := 1
TL_ARGS_ft-b2 = $(TL_ARGS_ft) TRAIN_BUDGET=2
# Harder training tasks: the published 10x10 training split (150 problems; the validation ones left out), against
# the lama-first labels of the same tasks (make $(RUNS)/mazenamo-offline-pub10/labels.jsonl TRAIN_SET=10x10_train
# OFFLINE=$(RUNS)/mazenamo-offline-pub10 first).
TL_ARGS_ft-pub10 = $(TL_ARGS_ft) TRAIN_SET=10x10_train OFFLINE=$(RUNS)/mazenamo-offline-pub10
# The same regime with the Flax planner in the loop (bilevel without 3R; one seed), for the pair "Flax vs iFlax w/o
# 3R" that differs only in the scorer: make -j2 train RUN=runs/mazenamo-bilevel-b1-flax EPOCHS=20 TRAIN_BUDGET=1
#   INIT_ARGS="--steps 16" TRAIN_PLAN_ARGS="--method flax"   (from runs/mazenamo-bilevel-b1's init.npz; epoch 20)
SCORER_bind-flax := data/models/mazenamo-bind-flax.npz
METHOD_iflax-no3r-bind := bind-flax --method flax
# Beside the paper's iFlax and iFlax w/o 3R in the tables: the binding-trained scorers (iflax-no3r-bind: the
# pair "Flax vs iFlax w/o 3R", the Flax planner with a scorer trained with the Flax planner, docs/experiments.md).
PAPER_AS := iflax-no3r-bind=iflax-no3r
# iflax as it was before the recovery levers (T1 = B/2, the relaxed plan only once expansion is stuck).
METHOD_iflax-before := bilevel --method iflax --t1-share 0.5 --no-early-relax
# The headline table (make eval): Flax3R and iFlax with the three scorer seeds, the other methods with seed 0.
EVAL_SEEDS_flax3r := 0 1 2
EVAL_SEEDS_iflax := 0 1 2
