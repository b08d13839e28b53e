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
