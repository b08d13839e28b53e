"""`train-step`: pairing graph and label records, determinism, refusals, and the learning test on 8x8 mazes."""

import json
import random
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from click.testing import CliRunner

from conftest import TEST_DATA, published_domain, published_problems, requires_shared
from iflax_tools import model_file
from iflax_tools.exitcodes import BAD_INPUT, MODEL_ERROR
from iflax_tools.graph import dumps, task_to_graph
from iflax_tools.labels import label_record
from iflax_tools.pddl_task import load_task
from iflax_tools.planner import plan
from iflax_tools.tools import score, train_step

TINY = TEST_DATA / "tiny" / "problem.pddl"
TINY_DOMAIN = TEST_DATA / "tiny" / "domain.pddl"


def train(*args):
    return CliRunner().invoke(train_step.main, [str(a) for a in args])


def init_model(path, domain=TINY_DOMAIN):
    result = CliRunner().invoke(score.main, ["--init", "--domain", str(domain), "-o", str(path)])
    assert result.exit_code == 0, result.output
    return path


def metrics_of(result):
    return json.loads(result.stderr.strip().splitlines()[-1])


@pytest.fixture
def tiny_set(tmp_path):
    """20 copies of the tiny graph under different problem paths, with seeded random masks (a JSON-lines file)."""
    graph = task_to_graph(load_task(TINY))
    rng = random.Random(7)
    lines = []
    for i in range(20):
        g = {**graph, "problem": f"/tiny/p{i}.pddl"}
        mask = [rng.randint(0, 1) for _ in g["objects"]]
        lab = {"format": "iflax-label", "version": 1, "problem": g["problem"], "objects": g["objects"],
               "mask": mask, "source": "full-lama", "plan_length": sum(mask)}
        lines += [dumps(g), json.dumps(lab) + "\n"]
    path = tmp_path / "pairs.jsonl"
    path.write_text("".join(lines))
    return path


def test_deterministic_under_a_seed(tmp_path, tiny_set):
    model = init_model(tmp_path / "m.npz")
    runs = []
    for name, seed in (("a", 1), ("b", 1), ("c", 2)):
        result = train("-m", model, "-o", tmp_path / f"{name}.npz", "--epochs", 3, "--batch", 4, "--seed", seed, tiny_set)
        assert result.exit_code == 0, result.output
        runs.append((metrics_of(result), model_file.read(tmp_path / f"{name}.npz").weights))
    (ma, wa), (mb, wb), (mc, wc) = runs
    assert ma == mb and all(np.array_equal(wa[k], wb[k]) for k in wa)
    assert ma["loss_after"] != mc["loss_after"]


def test_model_file_grows_its_history_and_keeps_adam(tmp_path, tiny_set):
    model = init_model(tmp_path / "m.npz")
    first = train("-m", model, "-o", tmp_path / "m1.npz", "--epochs", 2, "--metrics", tmp_path / "m1.json", tiny_set)
    assert first.exit_code == 0, first.output
    m1 = json.loads((tmp_path / "m1.json").read_text())
    second = train("-m", tmp_path / "m1.npz", "-o", tmp_path / "m2.npz", "--epochs", 2, tiny_set)
    m2 = metrics_of(second)
    assert m2["loss_before"] == pytest.approx(m1["loss_after"], rel=1e-6)
    data = model_file.read(tmp_path / "m2.npz")
    assert [h["event"] for h in data.history] == ["init", "train-step", "train-step"]
    assert data.history[1]["examples"] == 20 and data.history[1]["epochs"] == 2
    # Adam moments travel with the model: 2 epochs x 2 batches (20 pairs, 16 a batch), twice
    assert {float(state["step"]) for state in data.optimizer["state"].values()} == {8.0}
    assert {"loss_before", "loss_after", "accuracy_after", "recall_after", "epoch_losses"} <= set(m1)


def test_successive_calls_continue_one_adam_optimisation(tmp_path, tiny_set):
    """Two 1-epoch calls make the weights of one 2-epoch call (one batch per epoch, so the shuffle order
    only permutes a sum), and differ from a second call that starts Adam afresh."""
    model = init_model(tmp_path / "m.npz")
    args = ("--epochs", 1, "--batch", 64, "--lr", 0.01, tiny_set)
    assert train("-m", model, "-o", tmp_path / "once.npz", *args).exit_code == 0
    assert train("-m", tmp_path / "once.npz", "-o", tmp_path / "twice.npz", *args).exit_code == 0
    assert train("-m", model, "-o", tmp_path / "two.npz", "--epochs", 2, *args[2:]).exit_code == 0
    fresh = model_file.read(tmp_path / "once.npz")
    fresh.optimizer = None
    model_file.write(tmp_path / "fresh.npz", fresh)
    assert train("-m", tmp_path / "fresh.npz", "-o", tmp_path / "restarted.npz", *args).exit_code == 0
    twice, two, restarted = (model_file.read(tmp_path / f"{n}.npz") for n in ("twice", "two", "restarted"))
    for k in two.weights:
        np.testing.assert_allclose(twice.weights[k], two.weights[k], atol=1e-6)
    for i, state in two.optimizer["state"].items():
        for name, value in state.items():
            np.testing.assert_allclose(twice.optimizer["state"][i][name], value, rtol=1e-4, atol=1e-8)
    assert max(np.abs(restarted.weights[k] - two.weights[k]).max() for k in two.weights) > 1e-4


def test_pairs_by_problem_across_files_and_folders(tmp_path):
    graph = task_to_graph(load_task(TINY))
    lonely = {**graph, "problem": "/nowhere/lonely.pddl"}
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "graphs.jsonl").write_text(dumps(graph) + dumps(lonely))
    # the label lists the objects in another order: it is realigned by name
    order = list(reversed(range(len(graph["objects"]))))
    mask = [1, 1, 0, 1, 1, 1, 0]
    lab = label_record(graph["problem"], [graph["objects"][i] for i in order], [], "full-lama")
    lab["mask"] = [mask[i] for i in order]
    orphan = {**lab, "problem": "/nowhere/orphan.pddl"}
    (tmp_path / "labels.jsonl").write_text(json.dumps(lab) + "\n" + json.dumps(orphan) + "\n")
    model = init_model(tmp_path / "m.npz")
    result = train("-m", model, "-o", tmp_path / "n.npz", tmp_path / "in", tmp_path / "labels.jsonl")
    assert result.exit_code == 0, result.output
    assert "skipped 1 graph(s) without a label, 1 label(s) without a graph" in result.stderr
    m = metrics_of(result)
    assert m["examples"] == 1 and m["positives"] == 5 and m["objects"] == 7


def _refused(result, code, text, never=None):
    assert result.exit_code == code, result.output
    assert result.stdout == ""
    assert text in result.stderr.strip().splitlines()[-1]
    if never is not None:
        assert not never.exists()


def test_refusals(tmp_path, tiny_set):
    model = init_model(tmp_path / "m.npz")
    out = tmp_path / "never.npz"
    graph = task_to_graph(load_task(TINY))
    only_graphs = tmp_path / "g.jsonl"
    only_graphs.write_text(dumps(graph))
    _refused(train("-m", model, "-o", out, only_graphs), BAD_INPUT, "no training examples", out)
    unknown = tmp_path / "u.jsonl"
    unknown.write_text('{"format": "iflax-mystery", "version": 1}\n')
    _refused(train("-m", model, "-o", out, unknown), BAD_INPUT, "unknown record format", out)
    wrong = tmp_path / "w.jsonl"
    lab = label_record(graph["problem"], ["a", "b"], [], "full-lama")
    wrong.write_text(dumps(graph) + json.dumps(lab) + "\n")
    _refused(train("-m", model, "-o", out, wrong), BAD_INPUT, "different objects", out)
    other = tmp_path / "other.pddl"
    other.write_text(TINY_DOMAIN.read_text().replace("(domain tiny)", "(domain other)"))
    _refused(train("-m", init_model(tmp_path / "o.npz", other), "-o", out, tiny_set), MODEL_ERROR, "domain 'other'", out)
    _refused(train("-m", tmp_path / "missing.npz", "-o", out, tiny_set), MODEL_ERROR, "not found", out)
    (tmp_path / "corrupt.npz").write_bytes(b"PK\x03\x04 truncated")
    _refused(train("-m", tmp_path / "corrupt.npz", "-o", out, tiny_set), MODEL_ERROR, "corrupt", out)
    _refused(train("-m", model, "-o", out, "--lr", 0, tiny_set), BAD_INPUT, "--lr", out)


# ---- the learning test -------------------------------------------------------------------------

@pytest.fixture(scope="session")
def maze_pairs(tmp_path_factory):
    """50 published 8x8 mazes with labels from full-problem lama-first plans, as one JSON-lines file."""
    domain = str(published_domain("mazenamo"))

    def one(problem):
        task = load_task(problem, domain)
        result = plan(domain, task.path, 60)
        assert result.solved, (problem, result.status, result.message)
        graph = task_to_graph(task)
        return dumps(graph) + json.dumps(label_record(task.path, graph["objects"], result.plan, "full-lama")) + "\n"

    with ThreadPoolExecutor(2) as pool:
        lines = list(pool.map(one, published_problems("mazenamo/8x8_train")[:50]))
    path = tmp_path_factory.mktemp("mazes") / "pairs.jsonl"
    path.write_text("".join(lines))
    return path


@requires_shared
def test_fifty_epochs_halve_the_loss_and_recall_positives(tmp_path, maze_pairs):
    model = init_model(tmp_path / "m.npz", published_domain("mazenamo"))
    start = time.monotonic()
    result = train("-m", model, "-o", tmp_path / "trained.npz", "--epochs", 50, "--pos-weight", 10,
                   "--seed", 0, "--metrics", tmp_path / "metrics.json", maze_pairs)
    seconds = time.monotonic() - start
    assert result.exit_code == 0, result.output
    m = json.loads((tmp_path / "metrics.json").read_text())
    assert m["examples"] == 50
    assert m["loss_after"] <= m["loss_before"] / 2, m
    assert m["recall_after"] > 0.8, m
    assert seconds < 60, f"50 epochs took {seconds:.0f} s"
    # the written model scores the same way: recall of plan objects at score >= 0.5, through `score`
    graphs = "".join(line + "\n" for line in maze_pairs.read_text().splitlines() if '"iflax-graph"' in line)
    labels = [json.loads(line) for line in maze_pairs.read_text().splitlines() if '"iflax-label"' in line]
    scored = CliRunner().invoke(score.main, ["-m", str(tmp_path / "trained.npz")], input=graphs)
    assert scored.exit_code == 0, scored.output
    hits = positives = 0
    for rec, lab in zip((json.loads(x) for x in scored.stdout.splitlines()), labels):
        assert rec["problem"] == lab["problem"]
        for s, y in zip(rec["scores"], lab["mask"]):
            positives += y
            hits += y and s >= 0.5
    assert hits / positives == pytest.approx(m["recall_after"], abs=1e-6)


def test_clip_norm_caps_the_gradient_and_is_recorded(tmp_path, tiny_set):
    """With --clip-norm the steps differ from unclipped ones (a tiny cap makes every step's gradient that short,
    which Adam's moments then see), the cap is in the metrics and the model's history, and a cap <= 0 is refused."""
    model = init_model(tmp_path / "m.npz")
    args = ("--epochs", 3, "--batch", 4, "--lr", 0.01, tiny_set)
    plain = train("-m", model, "-o", tmp_path / "plain.npz", *args)
    clipped = train("-m", model, "-o", tmp_path / "clipped.npz", "--clip-norm", 1e-3, *args)
    assert plain.exit_code == 0 and clipped.exit_code == 0, clipped.output
    assert metrics_of(clipped)["clip_norm"] == 1e-3 and metrics_of(plain)["clip_norm"] is None
    a, b = (model_file.read(tmp_path / f"{n}.npz") for n in ("plain", "clipped"))
    assert max(np.abs(a.weights[k] - b.weights[k]).max() for k in a.weights) > 1e-4
    assert b.history[-1]["clip_norm"] == 1e-3
    refused = train("-m", model, "-o", tmp_path / "x.npz", "--clip-norm", 0, tiny_set)
    assert refused.exit_code == BAD_INPUT and "--clip-norm" in refused.stderr
    assert not (tmp_path / "x.npz").exists()
