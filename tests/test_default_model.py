"""One default scorer per domain: `score` without -m, `api.score`, the UP engine and `make eval`'s iflax all read
data/models/<domain>.npz, and for MazeNamo that file is the binding-trained scorer the results tables measure."""

import json

from iflax_tools import api, model_file

from conftest import ROOT, run_make, run_tool

SHIPPED = ROOT / "data" / "models" / "mazenamo.npz"


def test_every_front_door_reads_the_same_mazenamo_model(tmp_path):
    release = tmp_path / "release" / "test" / "mazenamo" / "10x10_easy"
    proc = run_tool("gen-maze", "--size", "6", "--level", "any", "--no-check", "--seed", "4", "-o", release)
    assert proc.returncode == 0, proc.stderr
    problem = sorted(release.glob("*.pddl"))[0]
    task = api.load(problem)
    assert model_file.default_path("mazenamo") == api.default_model(task) == SHIPPED

    graph = run_tool("pddl2graph", problem)
    scored = run_tool("score", input=graph.stdout)
    assert scored.returncode == 0, scored.stderr
    assert json.loads(scored.stdout)["model"] == str(SHIPPED)
    assert api.score(task) == api.score(task, SHIPPED)

    from iflax_tools.up_engine import IflaxEngine

    assert IflaxEngine(domain="mazenamo")._model == str(SHIPPED)

    dry = run_make("-n", "eval-reports", f"BENCHMARK={tmp_path / 'release'}", f"RUNS={tmp_path / 'runs'}",
                   "PUB_TEST_SETS=10x10_easy:5", "TEST_COUNT=1", "METHODS=iflax")
    assert f"score -m {SHIPPED.relative_to(ROOT)} " in dry.stdout


def test_the_shipped_mazenamo_scorer_is_the_binding_trained_one():
    """Epoch 20 of the rounds at 1 s per training task, where some tasks go unplanned in a round (fewer than the
    200 examples); the scorer shipped before it is epoch 17 of the rounds at 10 s."""
    steps = lambda path: [e for e in model_file.read(path).history if e.get("event") == "train-step"]  # noqa: E731
    shipped, before = steps(SHIPPED), steps(ROOT / "data" / "models" / "mazenamo-10s.npz")
    assert len(shipped) == 20 and sum(e["examples"] < 200 for e in shipped) >= 10
    assert len(before) == 17
