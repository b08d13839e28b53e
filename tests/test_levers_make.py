"""The scorer-lever recipes of the Makefile on 6 tiny mazes: labels (lama-first, optimal, needed) of a training set
with the validation tasks held out, lever models, `make coverage` and `make val-fr`. Real planner, real model."""

import json
import subprocess

import pytest

from conftest import ROOT, run_make as make
from iflax_tools.model_file import read as read_model_file

VAL = ("mazenamo_problem_0", "mazenamo_problem_1")


@pytest.fixture(scope="module")
def levers(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("levers")
    data, runs, results = tmp / "data", tmp / "runs", tmp / "results"
    subprocess.run([str(ROOT / "bin" / "gen-maze"), "--size", "6", "--level", "any", "--count", "6", "--seed", "21",
                    "-o", str(data / "train")], check=True, capture_output=True, timeout=300)
    common = [f"DATA={data}", f"RUNS={runs}", f"RESULTS={results}", "OFFLINE_EPOCHS=4", "VAL_BUDGET=3",
              "PUB_VAL_TASKS=" + " ".join(f"ours/{t}" for t in VAL), "LEVER_NET_k1=h8-k1",
              "LEVER_DATA_mixed=opt-ours need-ours", "LEVERS=base k1 mixed"]
    cov = make("coverage", *common)
    make("val-fr", *common, "LEVERS=base", "VAL_METHODS=ploi lama")
    return runs / "mazenamo-levers", results, cov.stdout


def test_training_labels_leave_the_validation_tasks_out(levers):
    pub, _, _ = levers
    for kind in ("lama-ours", "opt-ours", "need-ours"):
        problems = [json.loads(x)["problem"] for x in (pub / "labels" / f"{kind}.jsonl").read_text().splitlines()]
        assert len(problems) == 4 and not any(p.endswith(tuple(f"/{t}.pddl" for t in VAL)) for p in problems)
    sources = {json.loads(x)["source"] for x in (pub / "labels" / "need-ours.jsonl").read_text().splitlines()}
    assert sources == {"full-lama+needed"}
    assert len((pub / "labels" / "val.jsonl").read_text().splitlines()) == 2


def test_each_lever_has_its_model_and_coverage(levers):
    pub, results, stdout = levers
    k1 = read_model_file(pub / "models" / "k1.npz").hparams
    assert (k1["hidden"], k1["steps"]) == (8, 1)
    lines = [json.loads(x) for x in (results / "mazenamo-coverage.jsonl").read_text().splitlines()]
    assert [m["model"] for m in lines] == ["base", "k1", "mixed"]
    assert all(m["summary"]["problems"] == 2 for m in lines)
    assert (results / "mazenamo-coverage.svg").read_text().startswith("<svg")
    assert "| base | 2 |" in stdout


def test_val_fr_writes_reports_and_summaries(levers):
    pub, _, _ = levers
    for method in ("ploi", "lama"):
        reports = sorted((pub / "val-fr" / "base" / method).glob("*.json"))
        assert [r.stem for r in reports] == list(VAL)
        summary = json.loads((pub / "val-fr" / "base" / f"{method}.summary.json").read_text())
        assert summary["tasks"] == 2 and 0.0 <= summary["failure_rate"] <= 1.0
