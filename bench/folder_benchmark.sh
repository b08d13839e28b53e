#!/usr/bin/env bash
# A domain of one's own end to end, one scorer per seed: `make learn` on a folder of training problems, then
# `make eval` on a folder of test problems (plain FD lama-first, our lama, PLOI, Flax, iFlax with inferred rules),
# its rows in results/<name>.{jsonl,md}. Resumable: a rerun trains and plans only what is missing.
#   bench/folder_benchmark.sh NAME DOMAIN_FILE TRAIN_DIR TEST_DIR [SEED...]      (seeds: 0 1 2)
# The domain file is installed under runs/domains/NAME (IFLAX_DOMAINS), never into domains/; the scorers are
# written to data/models/folders/NAME[-offline][-sN].npz. Extra make settings: FOLDER_MAKE_ARGS.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 4 ] || { echo "usage: $0 NAME DOMAIN_FILE TRAIN_DIR TEST_DIR [SEED...]" >&2; exit 2; }
name=$1 domain=$2 train=$(readlink -f "$3") tests=$(readlink -f "$4"); shift 4
seeds=${*:-0 1 2}
export IFLAX_DOMAINS=$PWD/runs/domains
mkdir -p "$IFLAX_DOMAINS/$name" data/models/folders
cp "$domain" "$IFLAX_DOMAINS/$name/domain.pddl"
models=(SHIPPED=data/models/folders/$name.npz SHIPPED_OFFLINE=data/models/folders/$name-offline.npz)
for seed in $seeds; do
  make --no-print-directory learn DOMAIN="$name" TRAIN_DIR="$train" SEED="$seed" "${models[@]}" ${FOLDER_MAKE_ARGS:-}
done
make --no-print-directory eval DOMAIN="$name" TEST_DIR="$tests" EVAL_SEEDS="$seeds" "${models[@]}" ${FOLDER_MAKE_ARGS:-}
