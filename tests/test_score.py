"""`score`: --init, scores in (0,1) passed through records, one-pass batching, and every refusal."""

import json
import os
from pathlib import Path

import numpy as np
import pytest
import torch
from click.testing import CliRunner

from conftest import BIN, TEST_DATA, assert_refused, published_domain, published_problems, requires_shared, run_tool
from iflax_tools import model_file
from iflax_tools.exitcodes import BAD_INPUT, MODEL_ERROR
from iflax_tools.graph import dumps, task_to_graph
from iflax_tools.pddl_task import load_task
from iflax_tools.tools.score import main

TINY = TEST_DATA / "tiny" / "problem.pddl"
TINY_DOMAIN = TEST_DATA / "tiny" / "domain.pddl"


def invoke(*args, input=None):
    return CliRunner().invoke(main, [str(a) for a in args], input=input)


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    path = tmp_path_factory.mktemp("models") / "tiny.npz"
    result = invoke("--init", "--domain", TINY_DOMAIN, "-o", path, "--seed", 3)
    assert result.exit_code == 0, result.output
    return path


@pytest.fixture(scope="module")
def graph_line():
    return dumps(task_to_graph(load_task(TINY)))


def test_init_writes_a_self_describing_model(model):
    with np.load(model, allow_pickle=False) as archive:  # plain numpy reads it: no pickle, no torch
        meta = json.loads(archive["meta"].tobytes())
        arrays = {k: archive[k] for k in archive.files if k != "meta"}
    assert meta["format"] == "iflax-model" and meta["version"] == 2
    assert meta["domain_name"] == "tiny"
    assert meta["hparams"] == {"hidden": 16, "steps": 3, "seed": 3}
    assert meta["vocabulary"]["node_features"][0] == "type:agent"
    assert meta["history"] == [{"event": "init", "seed": 3}]
    assert meta["optimizer_param_groups"] is None
    assert all(k.startswith("weights/") and v.dtype == np.float32 for k, v in arrays.items())
    assert "weights/decoder.weight" in arrays


def test_init_is_seeded(tmp_path):
    for name, seed in (("a", 1), ("b", 1), ("c", 2)):
        assert invoke("--init", "--domain", TINY_DOMAIN, "-o", tmp_path / f"{name}.npz", "--seed", seed).exit_code == 0
    a, b, c = (model_file.read(tmp_path / f"{n}.npz").weights for n in "abc")
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert not all(np.array_equal(a[k], c[k]) for k in a)
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()  # byte-reproducible


def test_init_by_domain_name_and_hyper_parameters(tmp_path, monkeypatch):
    monkeypatch.setenv("IFLAX_DOMAINS", str(TEST_DATA))  # so that 'tiny' resolves to tests/data/tiny/domain.pddl
    proc = run_tool("score", "--init", "--domain", "tiny", "-o", tmp_path / "m.npz", "--hidden", 8, "--steps", 2)
    assert proc.returncode == 0, proc.stderr
    assert model_file.read(tmp_path / "m.npz").hparams == {"hidden": 8, "steps": 2, "seed": 0}


def test_scores_are_added_and_everything_else_passes_through(model, graph_line):
    result = invoke("-m", model, input=graph_line)
    assert result.exit_code == 0, result.output
    (rec,) = [json.loads(line) for line in result.stdout.splitlines()]
    original = json.loads(graph_line)
    assert {k: v for k, v in rec.items() if k not in ("scores", "model", "scoring_time")} == original
    assert rec["model"] == str(model.resolve()) and rec["scoring_time"] > 0
    assert len(rec["scores"]) == len(original["objects"])
    assert all(0 < s < 1 for s in rec["scores"])


def test_scoring_time_starts_when_the_graphs_arrive(model, graph_line, tmp_path):
    """In a pipe, the time `score` waits for its input (the graph being made upstream) is not scoring time."""
    import subprocess
    import sys

    graph = tmp_path / "g.jsonl"
    graph.write_text(graph_line)
    slow = f"{sys.executable} -c 'import time, sys; time.sleep(2); sys.stdout.write(open(sys.argv[1]).read())'"
    proc = subprocess.run(f"{slow} {graph} | {BIN / 'score'} -m {model}", shell=True, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["scoring_time"] < 1.5  # not the 2 s upstream


def test_batching_does_not_mix_graphs(model, graph_line, tmp_path):
    other = dict(json.loads(graph_line))
    other["problem"] = "/elsewhere/p.pddl"
    other["node_features"] = [[1 - x for x in row] for row in other["node_features"]]
    (tmp_path / "two.jsonl").write_text(graph_line + dumps(other))
    both = [json.loads(x)["scores"] for x in invoke("-m", model, tmp_path / "two.jsonl").stdout.splitlines()]
    alone = json.loads(invoke("-m", model, input=graph_line).stdout)["scores"]
    assert both[0] == alone  # each record is scored alone: the same bits whatever else is in the batch
    assert both[1] != pytest.approx(both[0], abs=1e-3)


def test_cuda_request_falls_back_or_runs(model, graph_line):
    result = invoke("-m", model, "--device", "cuda", input=graph_line)
    assert result.exit_code == 0, result.output
    assert len(json.loads(result.stdout)["scores"]) == 7


def test_model_of_another_domain(tmp_path, graph_line):
    other = tmp_path / "other.pddl"
    other.write_text(TINY_DOMAIN.read_text().replace("(domain tiny)", "(domain other)"))
    assert invoke("--init", "--domain", other, "-o", tmp_path / "other.npz").exit_code == 0
    assert_refused("score", invoke("-m", tmp_path / "other.npz", input=graph_line), MODEL_ERROR, "domain 'other'")


def test_model_of_another_vocabulary(tmp_path, graph_line):
    grown = tmp_path / "grown.pddl"
    grown.write_text(TINY_DOMAIN.read_text().replace("    (free))\n", "    (free) (dark ?r - room))\n"))
    assert invoke("--init", "--domain", grown, "-o", tmp_path / "grown.npz").exit_code == 0
    assert_refused("score", invoke("-m", tmp_path / "grown.npz", input=graph_line), MODEL_ERROR, "vocabulary")


class NotPlain:
    pass


def _npz(path, meta=None, **arrays):
    if meta is not None:
        arrays["meta"] = np.frombuffer(json.dumps(meta).encode() if isinstance(meta, dict) else meta, dtype=np.uint8)
    np.savez(path, **arrays)


def test_corrupt_missing_and_foreign_npz_model_files(model, tmp_path, graph_line):
    good = model_file.read(model)
    meta = {"format": "iflax-model", "version": 2, "domain_name": "tiny", "vocabulary": good.vocabulary,
            "hparams": good.hparams, "history": [], "optimizer_param_groups": None}
    weights = {f"weights/{k}": v for k, v in good.weights.items()}
    (tmp_path / "garbage.npz").write_bytes(b"\x00not a model at all")
    _npz(tmp_path / "foreign.npz", a=np.arange(3))
    _npz(tmp_path / "badjson.npz", b"{not json", **weights)
    _npz(tmp_path / "other-format.npz", {**meta, "format": "something-else"}, **weights)
    _npz(tmp_path / "future.npz", {**meta, "version": 3}, **weights)
    _npz(tmp_path / "partial.npz", {k: v for k, v in meta.items() if k != "hparams"}, **weights)
    _npz(tmp_path / "no-weights.npz", meta)
    _npz(tmp_path / "bad-shape.npz", meta, **{**weights, "weights/decoder.bias": np.zeros(2, np.float32)})
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(model.read_bytes()[:2000])
    for name, text in [("garbage.npz", "corrupt"), ("foreign.npz", "not an iflax model"),
                       ("badjson.npz", "corrupt"), ("other-format.npz", "not an iflax model"),
                       ("future.npz", "version 3 unsupported"), ("partial.npz", "corrupt"),
                       ("no-weights.npz", "corrupt"), ("bad-shape.npz", "decoder.bias"),
                       ("truncated.npz", "corrupt"), ("missing.npz", "not found")]:
        assert_refused("score", invoke("-m", tmp_path / name, input=graph_line), MODEL_ERROR, text)


def test_corrupt_and_unsafe_legacy_pt_model_files(tmp_path, graph_line):
    torch.save({"a": 1}, tmp_path / "foreign.pt")
    torch.save({"format": "iflax-model", "obj": NotPlain()}, tmp_path / "unsafe.pt")
    torch.save({"format": "iflax-model", "version": 1, "domain_name": "tiny"}, tmp_path / "partial.pt")
    torch.save({"format": "iflax-model", "version": 7}, tmp_path / "future.pt")
    for name, text in [("foreign.pt", "not an iflax model"), ("unsafe.pt", "corrupt"), ("partial.pt", "corrupt"),
                       ("future.pt", "version 7 unsupported")]:
        assert_refused("score", invoke("-m", tmp_path / name, input=graph_line), MODEL_ERROR, text)


def test_default_model_missing(graph_line):
    assert_refused("score", invoke(input=graph_line), MODEL_ERROR, "default model")


def test_unknown_or_malformed_records(model, graph_line):
    label_line = '{"format": "iflax-label", "version": 1}\n'
    assert_refused("score", invoke("-m", model, input=label_line), BAD_INPUT, "not a graph record")
    assert_refused("score", invoke("-m", model, input="not json\n"), BAD_INPUT, "not JSON")
    assert_refused("score", invoke("-m", model, input=""), BAD_INPUT, "empty")
    assert_refused("score", invoke("-m", model, input=graph_line + '{"format": "x"}\n'), BAD_INPUT, "record 2")


def test_init_needs_domain_and_output(tmp_path):
    assert_refused("score", invoke("--init", "-o", tmp_path / "m.npz"), BAD_INPUT, "--init needs")
    assert not (tmp_path / "m.npz").exists()


def test_output_file_is_written_atomically(model, graph_line, tmp_path):
    out = tmp_path / "scored.jsonl"
    assert invoke("-m", model, "-o", out, input=graph_line).exit_code == 0
    assert len(json.loads(out.read_text())["scores"]) == 7
    bad = tmp_path / "never.jsonl"
    assert invoke("-m", model, "-o", bad, input='{"format": "x"}\n').exit_code == BAD_INPUT
    assert not bad.exists() and not [p for p in os.listdir(tmp_path) if p.startswith(".")]


def test_real_pipeline(model):
    graphs = run_tool("pddl2graph", TINY)
    proc = run_tool("score", "-m", model, "-", input=graphs.stdout)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["objects"] == ["Key", "bot", "junk", "r1", "r2", "r3", "r4"]


@requires_shared
def test_published_mazenamo_batch_in_one_call(tmp_path):
    dom = published_domain("mazenamo")
    assert run_tool("score", "--init", "--domain", dom, "-o", tmp_path / "m.npz").returncode == 0
    graphs = run_tool("pddl2graph", "--domain", dom, *published_problems("mazenamo/8x8_train")[:4]).stdout
    proc = run_tool("score", "-m", tmp_path / "m.npz", input=graphs)
    assert proc.returncode == 0, proc.stderr
    recs = [json.loads(x) for x in proc.stdout.splitlines()]
    assert len(recs) == 4 and all(len(r["scores"]) == len(r["objects"]) for r in recs)


def test_each_writes_one_file_per_record(model, graph_line, tmp_path):
    other = dict(json.loads(graph_line), problem="/elsewhere/second.pddl")
    stream = graph_line.rstrip("\n") + "\n" + json.dumps(other) + "\n"
    result = invoke("-m", model, "--each", tmp_path / "each", input=stream)
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in (tmp_path / "each").iterdir())
    assert files == sorted([f"{Path(json.loads(graph_line)['problem']).stem}.json", "second.json"])
    lines = result.stdout.splitlines()
    assert json.loads((tmp_path / "each" / "second.json").read_text()) == json.loads(lines[1])
