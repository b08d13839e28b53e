"""The containers domain: each constraint checked by VAL on hand-made scenes, the generator, the transfer of a
MazeNamo model through the declared mapping, scene2pddl's refusals, plan2skills, and the robot's whole pipeline
on the shipped scenes. Real planner, real VAL, real model."""

import json
import subprocess

import pytest
from click.testing import CliRunner

from conftest import BIN, ROOT, assert_refused, run_tool
from iflax_tools import transfer
from iflax_tools.exitcodes import BAD_INPUT, INVALID_PLAN, MODEL_ERROR
from iflax_tools.graph import task_to_graph
from iflax_tools.pddl_task import load_task
from iflax_tools.scene import parse_scene, to_pddl
from iflax_tools.tools import scene2pddl, score
from iflax_tools.validator import validate

DOMAIN = ROOT / "domains" / "containers" / "domain.pddl"
MAZENAMO_MODEL = ROOT / "data" / "models" / "mazenamo.npz"
SCENES = ROOT / "data" / "scenes"


def corridor(objects, posture="standing", goal=None):
    """Return a 5x5 scene: border walls and a 2x2 wall block, so row 1 is a corridor p6 p7 p8 and column 1 goes
    down from p6; the robot on p6 facing right."""
    return {"size": 5, "walls": [{"from": [2, 2], "to": [3, 3]}], "objects": objects,
            "robot": {"cell": [1, 1], "heading": "right", "posture": posture}, "goal": goal or {"robot_at": [1, 3]}}


def problem_file(tmp_path, scene, name="p", goal=None):
    """Write the scene's problem (with ``goal`` put in place of its goal atom, when given); return its path."""
    text = to_pddl(parse_scene(scene))
    if goal:
        lines = text.splitlines()
        lines[lines.index("    (:goal") + 1] = f"\t\t{goal}"
        text = "\n".join(lines) + "\n"
    path = tmp_path / f"{name}.pddl"
    path.write_text(text)
    return path


def val(problem, steps):
    return validate(str(DOMAIN), str(problem), steps)


@pytest.mark.parametrize("cls,pick,sit,ok", [
    ("short_container", "pickupshortfromground", False, False),  # a short container is not picked standing
    ("short_container", "pickupshortfromground", True, True),    # sitting, it is
    ("tall_container", "pickuptallfromground", True, False),     # a tall one is not picked sitting
    ("tall_container", "pickuptallfromground", False, True),     # standing, it is
    ("short_container", "pickuptallfromground", False, False),   # a short one is not tall
])
def test_the_posture_a_pick_needs(tmp_path, cls, pick, sit, ok):
    """Carry the container from p7 to p8: the plans differ only in the posture of the pick."""
    p = problem_file(tmp_path, corridor([{"name": "c", "class": cls, "cell": [1, 2]}],
                                        goal={"object": "c", "at": [1, 3]}))
    steps = [f"({pick}whenright r c p6 p7)", "(moveforwardwhenright r p6 p7)", "(placeongroundwhenright r c p7 p8)"]
    if sit:
        steps = ["(sitdown r)", steps[0], "(standup r)"] + steps[1:]
    verdict = val(p, steps)
    assert verdict.valid is ok, verdict.reason


@pytest.mark.parametrize("cls,pick,ok", [("bottle", "(sitdown r)\n(pickupshortfromgroundwhenright r o p6 p7)\n(standup r)", True),
                                         ("tall_container", "(pickuptallfromgroundwhenright r o p6 p7)", False)])
def test_a_bottle_goes_on_a_box_and_a_container_does_not(tmp_path, cls, pick, ok):
    """The same plan puts o on the box at p8; the goal (upon o box) is reached only if o is a bottle."""
    scene = corridor([{"name": "box", "class": "heavy_box", "cell": [1, 3]}, {"name": "o", "class": cls, "cell": [1, 2]}])
    p = problem_file(tmp_path, scene, goal="(upon o box)")
    steps = pick.split("\n") + ["(moveforwardwhenright r p6 p7)", "(placeonobstaclewhenright r o box p7 p8)"]
    verdict = val(p, steps)
    assert verdict.valid is ok, verdict.reason


def test_the_robot_stands_to_move(tmp_path):
    p = problem_file(tmp_path, corridor([{"name": "b", "class": "bottle", "cell": [3, 1]}], posture="sitting"))
    assert not val(p, ["(moveforwardwhenright r p6 p7)", "(moveforwardwhenright r p7 p8)"]).valid
    assert val(p, ["(standup r)", "(moveforwardwhenright r p6 p7)", "(moveforwardwhenright r p7 p8)"]).valid


def test_lama_plans_a_generated_instance_and_val_accepts_it(tmp_path):
    text = run_tool("gen-containers", "--size", "8", "--level", "any", "--seed", "4").stdout
    problem = tmp_path / "g.pddl"
    problem.write_text(text)
    task = load_task(problem)
    assert task.domain.name == "containers" and any(a[0] == "standing" for a in task.init)
    res = run_tool("plan", problem, "--report", tmp_path / "r.json", timeout=120)
    assert res.returncode == 0, res.stderr
    steps = [s for s in res.stdout.splitlines() if s.startswith("(")]
    assert validate(str(DOMAIN), str(problem), steps).valid


def test_domain_and_problem_round_trip_through_our_writer(tmp_path):
    """A containers problem parsed, written back by the canonical writer and parsed again is the same task."""
    from iflax_tools.pddl_task import parse_task

    task = load_task(problem_file(tmp_path, corridor([{"name": "box", "class": "heavy_box", "cell": [1, 3]},
                                                      {"name": "b", "class": "bottle", "on": "box"}])))
    again = parse_task(task.to_pddl(), task.domain, "again")
    assert (again.objects, set(again.init), set(again.goal)) == (task.objects, set(task.init), set(task.goal))
    assert {"isBottle", "isSupport", "standing", "sitting"} <= set(task.domain.predicates)


def test_generator_is_deterministic_whatever_the_jobs(tmp_path):
    for jobs in (1, 2):
        res = run_tool("gen-containers", "--size", "8", "--level", "any", "--count", "3", "--seed", "9",
                       "--jobs", jobs, "-o", tmp_path / f"j{jobs}", timeout=300)
        assert res.returncode == 0, res.stderr
    files = sorted(p.name for p in (tmp_path / "j1").glob("*.pddl"))
    assert len(files) == 3
    for name in files:
        assert (tmp_path / "j1" / name).read_bytes() == (tmp_path / "j2" / name).read_bytes()
    manifest = json.loads((tmp_path / "j1" / "manifest.json").read_text())
    assert manifest["domain"] == "containers" and all(i["status"] == "solved" for i in manifest["instances"])


# ---------------------------------------------------------------- transfer of a MazeNamo model


def containers_graph(tmp_path):
    scene = corridor([{"name": "c", "class": "short_container", "cell": [1, 2]},
                      {"name": "box", "class": "heavy_box", "cell": [2, 1]},
                      {"name": "b", "class": "bottle", "on": "box"}])
    return task_to_graph(load_task(problem_file(tmp_path, scene)))


def test_the_mapping_puts_containers_where_mazenamo_has_light_boxes(tmp_path):
    from iflax_tools import model_file

    record = containers_graph(tmp_path)
    model = model_file.read(MAZENAMO_MODEL)
    mapping = transfer.load_mapping("containers", "mazenamo")
    out = transfer.to_model_vocabulary(record, "mazenamo", model.vocabulary, mapping)
    col = model.vocabulary["node_features"].index
    node = dict(zip(out["objects"], out["node_features"]))
    assert node["c"][col("init:isLight")] == 1 and node["b"][col("init:isLight")] == 1
    assert node["box"][col("init:isHeavy")] == 1 and node["box"][col("init:isLight")] == 0
    on = {name for name, bit in zip(model.vocabulary["node_features"], node["r"]) if bit}
    assert on == {"type:robot", "init:dirIsRight"}  # posture (standing) has no MazeNamo feature
    assert out["objects"] == record["objects"] and len(out["senders"]) == len(record["senders"])
    assert all(len(row) == len(model.vocabulary["edge_features"]) for row in out["edge_features"])


def test_score_uses_the_declared_mapping_and_refuses_without_one(tmp_path, monkeypatch):
    graphs = tmp_path / "g.jsonl"
    graphs.write_text(json.dumps(containers_graph(tmp_path)) + "\n")
    res = CliRunner().invoke(score.main, [str(graphs), "-m", str(MAZENAMO_MODEL)])
    assert res.exit_code == 0, res.output
    rec = json.loads(res.stdout)
    assert rec["transfer"].endswith("domains/containers/transfer.json") and len(rec["scores"]) == len(rec["objects"])
    assert rec["domain_name"] == "containers"  # the record stays the containers problem's
    monkeypatch.setattr(transfer, "mapping_file", lambda name: tmp_path / "none.json")
    res = CliRunner().invoke(score.main, [str(graphs), "-m", str(MAZENAMO_MODEL)])
    assert_refused("score", res, MODEL_ERROR, "model is for domain 'mazenamo', record is for 'containers'")


def test_a_mapping_that_leaves_a_predicate_without_counterpart_is_refused(tmp_path, monkeypatch):
    declared = json.loads((ROOT / "domains" / "containers" / "transfer.json").read_text())
    del declared["predicates"]["isTall"]
    (tmp_path / "t.json").write_text(json.dumps(declared))
    monkeypatch.setattr(transfer, "mapping_file", lambda name: tmp_path / "t.json")
    graphs = tmp_path / "g.jsonl"
    graphs.write_text(json.dumps(containers_graph(tmp_path)) + "\n")
    res = CliRunner().invoke(score.main, [str(graphs), "-m", str(MAZENAMO_MODEL)])
    assert_refused("score", res, MODEL_ERROR, "feature 'init:isTall' has no counterpart in the model")


# ---------------------------------------------------------------- scene2pddl


BASE = {"size": 6, "objects": [{"name": "box", "class": "heavy_box", "cell": [2, 2]},
                               {"name": "bin", "class": "tall_container", "cell": [3, 3]}],
        "robot": {"cell": [1, 1]}, "goal": {"robot_at": [4, 4]}}


@pytest.mark.parametrize("change,message", [
    (lambda s: s["objects"].append({"name": "b2", "class": "heavy_box", "cell": [2, 2]}), "overlaps box"),
    (lambda s: s["objects"].append({"name": "b2", "class": "bottle", "cell": [0, 3]}), "overlaps a wall"),
    (lambda s: s.update(robot={"cell": [3, 3]}), "robot at [3, 3] overlaps bin"),
    (lambda s: s["objects"].append({"name": "far", "class": "bottle", "cell": [6, 1]}), "outside the 6x6 grid"),
    (lambda s: s["objects"].append({"name": "cat", "class": "cat", "cell": [4, 1]}), "unknown class 'cat'"),
    (lambda s: s.update(walls=[[3, 4], [4, 3]]), "goal cell [4, 4] is unreachable"),
    (lambda s: s.update(goal={"robot_at": [0, 0]}), "goal cell [0, 0] is a wall"),
    (lambda s: s["objects"].append({"name": "b", "class": "tall_container", "on": "box"}), "only a bottle"),
    (lambda s: s.update(goal={"object": "bin", "on": "box"}), "only a bottle goes on another object"),
    (lambda s: s.update(size="six"), "\"size\" must be an integer"),
])
def test_scene_errors_are_one_line_and_exit_40(tmp_path, change, message):
    scene = json.loads(json.dumps(BASE))
    change(scene)
    path, out = tmp_path / "s.json", tmp_path / "p.pddl"
    path.write_text(json.dumps(scene))
    res = CliRunner().invoke(scene2pddl.main, [str(path), "-o", str(out)])
    assert_refused("scene2pddl", res, BAD_INPUT, message)
    assert not out.exists()


def test_malformed_json_and_empty_input(tmp_path):
    (tmp_path / "s.json").write_text('{"size": 5,')
    assert_refused("scene2pddl", CliRunner().invoke(scene2pddl.main, [str(tmp_path / "s.json")]), BAD_INPUT,
                   "is not JSON")
    assert_refused("scene2pddl", CliRunner().invoke(scene2pddl.main, ["-"], input=""), BAD_INPUT, "empty input")


def test_a_scene_without_containers_is_a_mazenamo_problem(tmp_path):
    scene = json.loads(json.dumps(BASE))
    scene["objects"] = scene["objects"][:1]
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scene))
    res = CliRunner().invoke(scene2pddl.main, [str(path)])
    assert res.exit_code == 0, res.output
    assert "(:domain mazenamo)" in res.stdout and "standing" not in res.stdout
    problem = tmp_path / "m.pddl"
    problem.write_text(res.stdout)
    assert run_tool("plan", problem, "-o", tmp_path / "m.plan").returncode == 0
    assert run_tool("validate", problem, tmp_path / "m.plan").returncode == 0


# ---------------------------------------------------------------- plan2skills and the whole pipeline


def test_plan2skills_merges_moves_and_numbers_stages(tmp_path):
    p = problem_file(tmp_path, corridor([{"name": "c", "class": "short_container", "cell": [1, 2]}]))
    plan = tmp_path / "p.plan"
    plan.write_text("(sitdown r)\n(pickupshortfromgroundwhenright r c p6 p7)\n(standup r)\n(turnrightwhenright r)\n"
                    "(placeongroundwhendown r c p6 p11)\n(turnleftwhendown r)\n(moveforwardwhenright r p6 p7)\n"
                    "(moveforwardwhenright r p7 p8)\n; cost = 8 (unit cost)\n")
    res = run_tool("plan2skills", plan, "--problem", p)
    assert res.returncode == 0, res.stderr
    skills = [json.loads(x) for x in res.stdout.splitlines()]
    assert [s["skill"] for s in skills] == ["sit", "pick", "stand", "navigate", "place", "navigate"]
    assert [s["stage"] for s in skills] == [1, 1, 1, 1, 1, 2]
    assert skills[-1]["steps"] == [6, 7, 8] and skills[-1]["from"] == "p6" and skills[-1]["to_rc"] == [1, 3]
    assert skills[1]["objects"] == ["c"] and skills[4]["to"] == "p11"
    plan.write_text("(moveforwardwhenright r p6 p7)\n(moveforwardwhenright r p7 p8)\n")  # the container is in the way
    res = run_tool("plan2skills", plan, "--problem", p)
    assert res.returncode == INVALID_PLAN and res.stdout == ""


@pytest.mark.parametrize("scene", ["office", "warehouse"])
def test_the_robots_pipeline_on_the_shipped_scenes(tmp_path, scene):
    """scene2pddl | pddl2graph | score -m <MazeNamo model> | plan3r | plan2skills, as the README shows it."""
    report = tmp_path / "r.json"
    cmd = (f"{BIN}/scene2pddl {SCENES / scene}.json | {BIN}/pddl2graph | {BIN}/score -m {MAZENAMO_MODEL} "
           f"| {BIN}/plan3r --budget 60 --report {report} | {BIN}/plan2skills")
    res = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    info = json.loads(report.read_text())
    assert info["status"] == "solved" and info["valid"] is True
    skills = [json.loads(x) for x in res.stdout.splitlines()]
    assert skills and {s["skill"] for s in skills} <= {"navigate", "push", "pick", "place", "sit", "stand"}
    assert sum(len(s["steps"]) for s in skills) == len(info["plan"])
    data = json.loads((SCENES / f"{scene}.json").read_text())
    assert {o["class"] for o in data["objects"]} == {"heavy_box", "tall_container", "short_container", "bottle"}
