"""`render`: SVG and ASCII pictures of MazeNamo and SokoMindPlus problems, plans and scores."""

import json
import xml.etree.ElementTree as ET
from collections import Counter

import pytest
from click.testing import CliRunner

from conftest import TEST_DATA, published_problems, requires_shared, run_tool
from iflax_tools.generators import mazenamo
from iflax_tools.exitcodes import BAD_INPUT
from iflax_tools.pddl_task import load_task
from iflax_tools.render import ASCII_ROBOT, board_of
from iflax_tools.tools.render import main as render_cmd

SVG = "{http://www.w3.org/2000/svg}"


def invoke(*args, input=None):
    return CliRunner().invoke(render_cmd, [str(a) for a in args], input=input)


@pytest.fixture(scope="module")
def maze(tmp_path_factory):
    """A generated 10x10 maze (seed 1), its layout and a lama-first plan for it."""
    from iflax_tools.planner import format_plan, plan

    folder = tmp_path_factory.mktemp("maze")
    text = mazenamo.make_instance(10, 1)
    (folder / "m.pddl").write_text(text)
    res = plan(mazenamo.DOMAIN_PATH, text, 60)
    assert res.solved
    (folder / "m.plan").write_text(format_plan(res.plan))
    return folder / "m.pddl", mazenamo.make_layout(10, 1), folder / "m.plan", res.plan


def classes(svg_text):
    root = ET.fromstring(svg_text)
    assert root.tag == f"{SVG}svg"
    return Counter(e.get("class") for e in root.iter() if e.get("class")), root


def test_svg_has_one_element_per_wall_and_box(maze):
    problem, (cells, robot, heading, goal), _, _ = maze
    res = invoke(problem)
    assert res.exit_code == 0, res.output
    count, _ = classes(res.stdout)
    kinds = Counter(cells)
    assert count["wall"] == kinds["wall"] and count["box heavy_box"] == kinds["heavy"]
    assert count["box light_box"] == kinds["light"] and count["cell"] == 100
    assert count["robot"] == 1 and count["goal"] == 1 and count["path"] == 0


def test_ascii_grid_matches_the_problem(maze):
    problem, (cells, robot, heading, goal), _, _ = maze
    res = invoke(problem, "--ascii")
    assert res.exit_code == 0, res.output
    rows = [line.split(" ") for line in res.stdout.splitlines()[:10]]
    expected = {"wall": "#", "heavy": "H", "light": "l", "empty": "."}
    for i, kind in enumerate(cells):
        ch = rows[i // 10][i % 10]
        if i == robot:
            assert ch == ASCII_ROBOT[heading.lower()]
        elif i == goal:
            assert ch == "G"
        else:
            assert ch == expected[kind], (i, kind, ch)


def test_plan_overlay_draws_the_path_and_numbered_stages(maze):
    """Every push/pick/place gets a badge numbered by its stage: consecutive steps on one object share one,
    and the next object's steps the next number (the paper's figures number the stages so)."""
    problem, _, plan_file, steps = maze
    events = [n for n, s in enumerate(steps, 1) if s.split()[0].strip("(").startswith(("push", "pick", "place"))]
    stages, last = [], None
    for n in events:
        obj = steps[n - 1].strip("()").split()[2]  # (action r OBJECT ...)
        stages.append((stages[-1] if stages else 0) + (obj != last))
        last = obj
    moves = sum(s.startswith(("(moveforward", "(push")) for s in steps)
    res = run_tool("render", problem, "--plan", plan_file)
    assert res.returncode == 0, res.stderr
    count, root = classes(res.stdout)
    assert sum(v for k, v in count.items() if k.startswith("step ")) == len(events)
    numbers = [int(g.find(f"{SVG}text").text) for g in root.iter(f"{SVG}g") if g.get("class", "").startswith("step")]
    assert numbers == stages
    (path,) = [e for e in root.iter(f"{SVG}polyline") if e.get("class") == "path"]
    assert len(path.get("points").split()) == moves + 1
    text = invoke(problem, "--plan", plan_file, "--ascii").stdout
    assert f"plan: {moves} moves, {len(events)} push/pick/place steps, {len(set(stages))} stages" in text


def test_scores_colour_cells_and_mark_the_plan_objects(maze, tmp_path):
    problem, _, plan_file, steps = maze
    task = load_task(problem)
    objects = sorted(task.objects)
    record = {"format": "iflax-graph", "version": 1, "problem": str(problem.resolve()), "objects": objects,
              "scores": [1.0 if o == "p11" else 0.0 for o in objects]}
    (tmp_path / "s.jsonl").write_text(json.dumps(record) + "\n")
    res = invoke(problem, "--plan", plan_file, "--scores", tmp_path / "s.jsonl")
    assert res.exit_code == 0, res.output
    count, root = classes(res.stdout)
    fills = {e.find(f"{SVG}title").text.split(":")[0]: e.get("fill") for e in root.iter(f"{SVG}rect")
             if e.get("class") == "cell"}
    assert fills["p11"] == "#b30000" and fills["p12"] == "#fff7ec"
    used_obstacles = {a for s in steps for a in s.strip("()").split()[1:] if a.startswith("o")}
    assert sum(v for k, v in count.items() if k.endswith(" used")) == len(used_obstacles)
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps({**record, "scores": [0.5]}) + "\n")
    res = invoke(problem, "--scores", bad)
    assert res.exit_code == BAD_INPUT and "scores" in res.output


def test_sokomindplus_walls_are_cells_nobody_stands_on():
    text = """(define (problem tiny) (:domain sokomindplus)
      (:objects r - robot b0 - obj p0 p1 p2 p3 - pos)
      (:init (rAt r p0) (posEmpty p0) (oAt b0 p1) (isBox b0) (posEmpty p2)
             (rightTo p1 p0) (leftTo p0 p1) (upTo p0 p2) (downTo p2 p0))
      (:goal (and (oAt b0 p2))))"""
    res = invoke("-", "--ascii", input=text)
    assert res.exit_code == 0, res.output
    assert res.stdout.splitlines()[:2] == ["R B", "x #"]
    count, _ = classes(invoke("-", input=text).stdout)
    assert count["wall"] == 1 and count["box"] == 1 and count["goal"] == 1


@requires_shared
@pytest.mark.parametrize("split", ["mazenamo/8x8_train", "sokomindplus/train"])
def test_published_problems_render(split):
    problem = published_problems(split)[0]
    res = invoke(problem)
    assert res.exit_code == 0, res.output
    count, _ = classes(res.stdout)
    task = load_task(problem)
    scene = board_of(task)
    assert count["wall"] == scene.kinds.count("wall") > 0 and count["robot"] == 1


def test_another_domain_is_one_line_and_exit_40():
    res = run_tool("render", "--domain", TEST_DATA / "pigeons-domain.pddl", TEST_DATA / "pigeons-3.pddl")
    assert res.returncode == BAD_INPUT and res.stdout == ""
    assert res.stderr.strip() == "render: render draws grid domains (mazenamo, containers, sokomindplus), not 'pigeons'"


def test_bad_plan_and_no_partial_file(maze, tmp_path):
    problem = maze[0]
    bad = tmp_path / "bad.plan"
    bad.write_text("(moveforwardwhenup r p71 nowhere)\n")
    out = tmp_path / "m.svg"
    res = run_tool("render", problem, "--plan", bad, "-o", out)
    assert res.returncode == BAD_INPUT and "unknown object 'nowhere'" in res.stderr
    assert not out.exists() and len(res.stderr.strip().splitlines()) == 1
    res = run_tool("render", problem, "-o", out)
    assert res.returncode == 0 and out.read_text().startswith("<svg")
