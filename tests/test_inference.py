"""The numpy scorer: the same scores as the torch network, no torch import in `score`, and the model
file's two formats (.npz, legacy torch .pt) with `convert-model` between them."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch
from click.testing import CliRunner

from conftest import ROOT, TEST_DATA, assert_refused, run_tool
from iflax_tools import inference, model_file
from iflax_tools.exitcodes import BAD_INPUT, MODEL_ERROR
from iflax_tools.graph import dumps, task_to_graph, vocabulary
from iflax_tools.model import Model, init_model, train
from iflax_tools.pddl_task import load_domain, load_task
from iflax_tools.tools import convert_model, score, train_step

DOMAINS = ("mazenamo", "sokomindplus", "logisticsplus")
TINY = TEST_DATA / "tiny" / "problem.pddl"


def shipped_problems(domain: str, count: int = 2) -> list:
    return sorted((ROOT / "data" / domain / "test").glob("*/*.pddl"))[:count]


@pytest.fixture(scope="module")
def records():
    """Two shipped test problems per domain, as graph records."""
    return {d: [task_to_graph(load_task(p)) for p in shipped_problems(d)] for d in DOMAINS}


def torch_scores(data: model_file.ModelFile, recs: list) -> list:
    return Model.from_file(data).score(recs)


def float32_tolerance(hparams: dict, scores) -> np.ndarray:
    """Return, per score, a bound on the difference between two float32 forward passes of the same network.

    A logit z carries float32 rounding of about eps32·(1 + |z|) per Linear layer it went through, times √n for
    a dot product of n terms whose errors add like a random walk (n ≤ 6H, the edge update's input). A score
    is σ(z), and σ' ≤ 1/4. Measured on the shipped models: 15-50 eps32·(1 + |z|), under a tenth of this bound."""
    p = np.clip(np.asarray(scores, dtype=np.float64), 1e-12, 1 - 1e-12)
    z = np.log(p / (1 - p))
    layers = 2 * (2 + 2 * hparams["steps"]) + 1  # encoders, each step's edge and node MLPs, the decoder
    return 0.25 * np.finfo(np.float32).eps * (1 + np.abs(z)) * layers * np.sqrt(6 * hparams["hidden"])


@pytest.mark.parametrize("domain", DOMAINS)
@pytest.mark.parametrize("which", ["untrained", "shipped"])
def test_numpy_scores_equal_torch_scores(records, domain, which):
    recs = records[domain]
    if which == "shipped":
        data = model_file.read(ROOT / "data" / "models" / f"{domain}.npz")
    else:
        dom = load_domain(recs[0]["domain"])
        data = init_model(dom.name, vocabulary(dom), seed=5).to_file()
    ours, theirs = inference.score_records(data, recs), torch_scores(data, recs)
    assert [len(s) for s in ours] == [len(r["objects"]) for r in recs]
    ours, theirs = np.concatenate(ours), np.concatenate(theirs)
    assert np.all(np.abs(ours - theirs) <= float32_tolerance(data.hparams, theirs))
    alone = inference.score_records(data, recs[1:])[0]
    assert alone == inference.score_records(data, recs)[1]  # batch-invariant: the same bits on any CPU


def test_score_never_imports_torch(records, tmp_path):
    graphs = tmp_path / "graphs.jsonl"
    graphs.write_text("".join(dumps(r) for r in records["mazenamo"]))
    out = tmp_path / "scored.jsonl"
    code = (
        "import sys\n"
        "from iflax_tools.tools.score import main\n"
        f"main([{str(graphs)!r}, '-o', {str(out)!r}], standalone_mode=False)\n"  # the shipped default model
        "print(sorted(m for m in sys.modules if m == 'torch' or m.startswith('torch.')))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"
    scored = [json.loads(line) for line in out.read_text().splitlines()]
    assert scored[0]["model"] == str(ROOT / "data" / "models" / "mazenamo.npz")
    model = model_file.read(scored[0]["model"])
    theirs = np.asarray(torch_scores(model, records["mazenamo"][:1])[0])
    assert np.all(np.abs(np.asarray(scored[0]["scores"]) - theirs) <= float32_tolerance(model.hparams, theirs))


@pytest.fixture
def legacy_pt(tmp_path):
    """A version-1 torch.save model file as `train-step` wrote them, with Adam state from one training call."""
    graph = task_to_graph(load_task(TINY))
    dom = load_domain(graph["domain"])
    model = init_model(dom.name, vocabulary(dom), seed=2)
    train(model, [(graph, [1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0])], epochs=3)
    path = tmp_path / "legacy.pt"
    torch.save({
        "format": "iflax-model", "version": 1, "domain_name": model.domain_name, "vocabulary": model.vocabulary,
        "hparams": model.hparams, "state_dict": model.net.state_dict(), "optimizer": model.optimizer_state,
        "history": model.history,
    }, path)
    return path


def test_legacy_pt_scores_as_its_converted_npz(legacy_pt, tmp_path):
    proc = run_tool("convert-model", legacy_pt, "-o", tmp_path / "m.npz")
    assert proc.returncode == 0 and proc.stdout == "" and proc.stderr == "", proc.stderr
    line = dumps(task_to_graph(load_task(TINY)))
    by_pt, by_npz = (json.loads(CliRunner().invoke(score.main, ["-m", str(m)], input=line).stdout)["scores"]
                     for m in (legacy_pt, tmp_path / "m.npz"))
    assert by_pt == by_npz


def test_convert_model_round_trip(legacy_pt, tmp_path):
    runner = CliRunner()
    assert runner.invoke(convert_model.main, [str(legacy_pt), "-o", str(tmp_path / "a.npz")]).exit_code == 0
    assert runner.invoke(convert_model.main, [str(tmp_path / "a.npz"), "-o", str(tmp_path / "b.npz")]).exit_code == 0
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()
    old, new = model_file.read(legacy_pt), model_file.read(tmp_path / "a.npz")
    assert (new.domain_name, new.vocabulary, new.hparams, new.history) == \
        (old.domain_name, old.vocabulary, old.hparams, old.history)
    assert new.weights.keys() == old.weights.keys()
    assert all(np.array_equal(new.weights[k], old.weights[k]) for k in old.weights)
    assert new.optimizer["param_groups"] == json.loads(json.dumps(old.optimizer["param_groups"]))  # tuples -> lists
    assert new.optimizer["state"].keys() == old.optimizer["state"].keys()
    for i, state in old.optimizer["state"].items():
        assert all(np.array_equal(new.optimizer["state"][i][k], v) for k, v in state.items())


def test_train_step_continues_a_legacy_model_as_its_conversion(legacy_pt, tmp_path):
    graph = task_to_graph(load_task(TINY))
    label = {"format": "iflax-label", "version": 1, "problem": graph["problem"], "objects": graph["objects"],
             "mask": [1, 1, 0, 0, 1, 0, 1], "source": "full-lama", "plan_length": 4}
    pairs = tmp_path / "pairs.jsonl"
    pairs.write_text(dumps(graph) + json.dumps(label) + "\n")
    runner = CliRunner()
    assert runner.invoke(convert_model.main, [str(legacy_pt), "-o", str(tmp_path / "m.npz")]).exit_code == 0
    for name, start in (("from-pt", legacy_pt), ("from-npz", tmp_path / "m.npz")):
        result = runner.invoke(train_step.main, ["-m", str(start), "-o", str(tmp_path / f"{name}.npz"), str(pairs)])
        assert result.exit_code == 0, result.output
    a, b = model_file.read(tmp_path / "from-pt.npz"), model_file.read(tmp_path / "from-npz.npz")
    assert all(np.array_equal(a.weights[k], b.weights[k]) for k in a.weights)
    assert {float(s["step"]) for s in a.optimizer["state"].values()} == {4.0}  # 3 steps before, 1 now


def test_convert_model_refusals(tmp_path):
    runner = CliRunner()
    (tmp_path / "junk.pt").write_bytes(b"junk")
    for args, code, text in [
        ([str(tmp_path / "missing.pt"), "-o", str(tmp_path / "x.npz")], MODEL_ERROR, "not found"),
        ([str(tmp_path / "junk.pt"), "-o", str(tmp_path / "x.npz")], MODEL_ERROR, "corrupt"),
        ([str(tmp_path / "junk.pt")], BAD_INPUT, "needs -o"),
    ]:
        assert_refused("convert-model", runner.invoke(convert_model.main, args), code, text)
    assert not (tmp_path / "x.npz").exists()


def test_score_on_cuda_request_matches_numpy(records):
    recs = records["sokomindplus"]
    line = "".join(dumps(r) for r in recs)
    cpu, cuda = (CliRunner().invoke(score.main, ["--device", d], input=line) for d in ("cpu", "cuda"))
    assert cpu.exit_code == 0 and cuda.exit_code == 0, cpu.output + cuda.output
    hparams = model_file.read(ROOT / "data" / "models" / "sokomindplus.npz").hparams
    for a, b in zip(cpu.stdout.splitlines(), cuda.stdout.splitlines()):
        ours, theirs = np.asarray(json.loads(a)["scores"]), np.asarray(json.loads(b)["scores"])
        assert np.all(np.abs(ours - theirs) <= float32_tolerance(hparams, theirs))


@pytest.mark.parametrize("coretype", ["Prescott", "Haswell"])
def test_scores_hold_under_other_blas_kernels(records, tmp_path, coretype):
    """Another CPU's kernels (OpenBLAS's, chosen by OPENBLAS_CORETYPE) stay within the float32 bound."""
    graphs = tmp_path / "graphs.jsonl"
    graphs.write_text("".join(dumps(r) for r in records["mazenamo"]))
    env = {**os.environ, "OPENBLAS_CORETYPE": coretype}
    proc = subprocess.run([str(ROOT / "bin" / "score"), str(graphs)], capture_output=True, text=True, env=env,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    model = model_file.read(ROOT / "data" / "models" / "mazenamo.npz")
    for line, ours in zip(proc.stdout.splitlines(), inference.score_records(model, records["mazenamo"])):
        theirs = np.asarray(json.loads(line)["scores"])
        assert np.all(np.abs(theirs - np.asarray(ours)) <= float32_tolerance(model.hparams, ours))
