# LogisticsPlus experiment settings, read by the top-level Makefile (DOMAIN=logisticsplus).
# The paper: train on 200 small instances, test on larger ones with a 30 s budget; 50 bilevel epochs.
# Full-problem lama-first needs over 60 s on one test-preset instance here (mostly grounding), so the
# test set is not split by level: NAME:PRESET:LEVEL:BUDGET.
GEN := gen-logistics
TRAIN_GEN := --preset train --level any --count 200 --seed 1
VAL_GEN := --preset train --level any --count 16 --seed 2
VAL_BUDGET := 30
TRAIN_BUDGET := 10
EPOCHS := 50
TEST_SETS := test-any:test:any:30
TEST_SEED := 100
TEST_GROUPS :=
RULES_SET := test-any
RULES := RR1 RR2
test_gen = --preset $(call field,2,$(1)) --level $(call field,3,$(1))
