"""A miniature end-to-end run of the Makefile loop: 8 tiny mazes, 2 bilevel epochs, the offline
baseline, and `make eval` on 2 tiny test mazes with every method. Real planner, real model."""

import json
import subprocess

import pytest

from conftest import ROOT, run_make as make

METHODS = ("lama", "ploi", "flax", "flax3r", "iflax-no3r", "iflax")


@pytest.fixture(scope="module")
def loop(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("loop")
    data, runs, results = tmp / "data", tmp / "runs", tmp / "results"
    common = [f"DATA={data}", f"RUNS={runs}", f"RESULTS={results}", "TRAIN_BUDGET=4", "STEP_EPOCHS=3",
              "OFFLINE_EPOCHS=6", "TESTS=generated", "TEST_SETS=tiny:6:any:3", "TEST_COUNT=2", "EVAL_SETS=tiny",
              f"SHIPPED={runs}/mazenamo-bilevel/epoch-02/model.npz"]
    for split, seed, count in (("train", 11, 8), ("test/tiny", 12, 2)):
        subprocess.run([str(ROOT / "bin" / "gen-maze"), "--size", "6", "--level", "any", "--count", str(count),
                        "--seed", str(seed), "-o", str(data / split)], check=True, capture_output=True, timeout=300)
    make("offline", *common)  # first, so that the epochs' metrics compare their labels with its
    make("epoch", *common)
    first_model = (runs / "mazenamo-bilevel" / "epoch-01" / "model.npz").read_bytes()
    make("epoch", *common)
    make("eval", *common)
    return tmp, runs, results, first_model


def test_two_epochs_write_every_artifact(loop):
    tmp, runs, _, first_model = loop
    run = runs / "mazenamo-bilevel"
    for e in ("01", "02"):
        ep = run / f"epoch-{e}"
        scores = [json.loads(x) for x in (ep / "scores.jsonl").read_text().splitlines()]
        assert len(scores) == 8 and all(len(r["scores"]) == len(r["objects"]) for r in scores)
        reports = sorted((ep / "reports").glob("*.json"))
        assert len(reports) == 8
        labels = [json.loads(x) for x in (ep / "labels.jsonl").read_text().splitlines()]
        assert labels and all(lab["source"].startswith("plan3r:") for lab in labels)
        solved = [json.loads(p.read_text()) for p in reports]
        assert len(labels) == sum(r["status"] == "solved" for r in solved)
        assert (ep / "model.npz").stat().st_size > 0
        metrics = json.loads((ep / "metrics.json").read_text())
        assert metrics["tasks"] == 8 and "time_planning" in metrics
        assert 0 < metrics["label_jaccard"] <= 1 and metrics["offline_positives"] > 0
        assert metrics["evaluated"] > 0 and metrics["offline_evaluated"] > 0
        stuck = [r for r in solved if r["stuck"]]
        assert metrics["stuck"] == len(stuck) and metrics["planned"] == len(labels)
        assert sum(sum(c.values()) for c in metrics["branch_outcomes"].values()) == \
               sum(len(r["branches"]) for r in solved)
    assert (run / "epoch-02" / "model.npz").read_bytes() != first_model
    assert len((run / "metrics.jsonl").read_text().splitlines()) == 2


def test_eval_table_has_every_method(loop):
    _, _, results, _ = loop
    rows = [json.loads(x) for x in (results / "mazenamo-generated.jsonl").read_text().splitlines()]
    assert {r["method"] for r in rows} == set(METHODS)
    assert all(sum(1 for r in rows if r["method"] == m) == 2 for m in METHODS)
    table = (results / "mazenamo-generated.md").read_text()
    for name in ("LAMA", "PLOI", "Flax", "Flax3R", "iFlax w/o 3R", "iFlax"):
        assert f"{name} FR" in table
    assert "| tiny |" in table


def test_pick_names_the_best_epoch_and_checkpoint_and_ship_copies_them(loop):
    """`make pick` scores every epoch's and checkpoint's model on the validation tasks; `make ship` copies the
    epoch and checkpoint it names."""
    tmp, runs, results, _ = loop
    common = [f"DATA={tmp / 'data'}", f"RUNS={runs}", f"RESULTS={results}", "STEP_EPOCHS=3", "OFFLINE_EPOCHS=6",
              "EPOCHS=2", "PUB_VAL_TASKS=ours/mazenamo_problem_0 ours/mazenamo_problem_1"]
    out = make("pick", *common).stdout.strip().splitlines()[-1]
    picked = dict(item.split("=") for item in out.split())
    assert picked["SHIP_EPOCH"] in ("01", "02") and picked["SHIP_CKPT"] in ("01", "02")
    rows = [json.loads(x) for x in (runs / "mazenamo-pick" / "coverage.json").read_text().splitlines()]
    assert sorted(r["model"] for r in rows) == ["ckpt-01", "ckpt-02", "epoch-01", "epoch-02"]
    shipped, offline = tmp / "shipped.npz", tmp / "shipped-offline.npz"
    make("ship", *common, f"SHIPPED={shipped}", f"SHIPPED_OFFLINE={offline}", *out.split())
    run = runs / "mazenamo-bilevel"
    assert shipped.read_bytes() == (run / f"epoch-{picked['SHIP_EPOCH']}" / "model.npz").read_bytes()
    assert offline.read_bytes() == (runs / "mazenamo-offline" / f"ckpt-{picked['SHIP_CKPT']}.npz").read_bytes()


def test_training_options_reach_the_loops_tools(loop):
    """INIT_MODEL starts the loop from a given model, TRAIN_PLAN_ARGS reach the training planner, LABEL_ARGS `label`."""
    tmp, runs, _, _ = loop
    offline = runs / "mazenamo-offline" / "model.npz"
    run = tmp / "runs-options" / "mazenamo-bilevel"
    make("epoch", f"DATA={tmp / 'data'}", f"RUNS={tmp / 'runs-options'}", "TRAIN_BUDGET=4", "STEP_EPOCHS=1",
         f"INIT_MODEL={offline}", "TRAIN_PLAN_ARGS=--method ploi", "LABEL_ARGS=--needed --budget 2")
    assert (run / "init.npz").read_bytes() == offline.read_bytes()
    reports = [json.loads(p.read_text()) for p in sorted((run / "epoch-01" / "reports").glob("*.json"))]
    assert len(reports) == 8 and {r["method"] for r in reports} == {"ploi"} and not any(r["stuck"] for r in reports)
    labels = [json.loads(x) for x in (run / "epoch-01" / "labels.jsonl").read_text().splitlines()]
    assert labels and all(lab["source"].endswith("+needed") for lab in labels)
    assert len(labels) == sum(r["status"] == "solved" for r in reports)


def test_train_levers_start_from_the_offline_scorer_and_feed_levers_3r(loop):
    """`make train-levers` trains each lever's run from the offline scorer of its seed with the lever's setting, and
    `make levers-3r` plans with that run's last model."""
    tmp, runs, _, _ = loop
    offline = runs / "mazenamo-offline" / "model.npz"
    args = [f"DATA={tmp / 'data'}", f"RUNS={runs}", f"SHIPPED_OFFLINE={offline}", "TL_LEVERS=ft-need",
            "TL_SEEDS=0", "TL_EPOCHS=1", "STEP_EPOCHS=1"]
    make("train-levers", *args)
    run = runs / "mazenamo-train-levers" / "ft-need-s0"
    assert (run / "init.npz").read_bytes() == offline.read_bytes()
    reports = [json.loads(p.read_text()) for p in sorted((run / "epoch-01" / "reports").glob("*.json"))]
    assert len(reports) == 8 and {r["budget"] for r in reports} == {1.0}  # TL_BUDGET, MazeNamo's binding budget
    assert {r["sketch_margin"] for r in reports} == {0}  # ft's training planner as it was measured
    labels = [json.loads(x) for x in (run / "epoch-01" / "labels.jsonl").read_text().splitlines()]
    assert labels and all(lab["source"].endswith("+needed") for lab in labels)
    dry = subprocess.run(["make", "-n", "levers-3r", *args, "R3_LEVERS=ft-need", "R3_SEEDS=0", f"R3_DIR={tmp / 'r3'}"],
                         cwd=ROOT, capture_output=True, text=True, check=True).stdout
    assert f"score -m {run}/epoch-01/model.npz" in dry


@pytest.mark.parametrize("lever, setting", [("ft-b2", "TRAIN_BUDGET=2"),
                                            ("ft-pub10", "TRAIN_SET=10x10_train OFFLINE=runs/mazenamo-offline-pub10")])
def test_each_training_lever_changes_one_setting_of_ft(lever, setting):
    """A training lever's run is `ft`'s (its budget and training planner) with its one setting last, so it rules."""
    dry = subprocess.run(["make", "-n", "train-levers", f"TL_LEVERS={lever}", "TL_SEEDS=1"], cwd=ROOT,
                         capture_output=True, text=True).stdout
    (call,) = [line for line in dry.splitlines() if line.startswith("make ") and f"{lever}-s1" in line]
    assert "INIT_MODEL=data/models/mazenamo-offline-s1.npz" in call
    assert call.endswith(f"TRAIN_BUDGET=1 TRAIN_PLAN_ARGS=--sketch-margin=0 {setting} && true")
