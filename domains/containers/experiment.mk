# Containers experiment settings, read by the top-level Makefile (DOMAIN=containers): the paper's deployment study,
# MazeNamo with more logical constraints, tested at MazeNamo's sizes and budgets (5 s 10x10, 20 s 12x12).
GEN := gen-containers
TRAIN_GEN := --size 8 --level easy --count 200 --seed 1
VAL_GEN := --size 10 --level any --count 16 --seed 2
VAL_BUDGET := 5
TRAIN_BUDGET := 10
# No published containers benchmark: the test sets are ours, 20 problems per size of any level (solvable within the
# size's last band edge), as the study counts tasks per size: NAME:SIZE:LEVEL:BUDGET.
TESTS ?= generated
TEST_SETS := 10x10:10:any:5 12x12:12:any:20
TEST_SEED := 100
TEST_GROUPS :=
test_gen = --size $(call field,2,$(1)) --level $(call field,3,$(1))
RULES_SET := 10x10 12x12
RULES := RR1 RR2 RR3
# The study's scorers: a MazeNamo model through domains/containers/transfer.json (zero-shot: the one measured in
# results/containers.md, shipped for MazeNamo before the binding-trained scorer), an untrained
# containers model, and the bilevel loop's containers model (data/models/containers.npz: make train DOMAIN=containers
# EPOCHS=10 INIT_ARGS="--steps 16" -j2; make ship EPOCHS=10).
SCORER_zeroshot := data/models/mazenamo-10s.npz
SCORER_untrained = $(RUNS)/containers-untrained.npz# `=`: RUNS is set after this file is read
METHOD_iflax-zeroshot := zeroshot --method iflax
METHOD_iflax-untrained := untrained --method iflax
METHOD_iflax-trained := bilevel --method iflax
METHODS := lama iflax-zeroshot iflax-untrained iflax-trained
%/containers-untrained.npz:
	@mkdir -p $(@D)
	score --init --domain containers --steps 16 --seed $(SEED) -o $@
EVAL ?= $(RUNS)/containers-eval
EVAL_RESULT ?= $(RESULTS)/containers
