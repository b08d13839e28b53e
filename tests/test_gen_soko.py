"""gen-soko and generators/sokomindplus: distribution, layout, determinism, manifest, published compatibility."""

import json
import math

from click.testing import CliRunner

from conftest import ROOT, published_domain, published_problems, requires_shared, run_tool
from iflax_tools.generators import common, sokomindplus as soko
from iflax_tools.exitcodes import BAD_INPUT
from iflax_tools.pddl_task import load_domain, load_task, parse_task
from iflax_tools.tools.gen_soko import main


def test_layout_follows_the_issue_distribution():
    for seed in range(30):
        grid = soko.layout(seed, {"size": 10})
        walls, boxes, goals = grid["walls"], grid["boxes"], grid["goals"]
        assert 6 <= len(boxes) <= 20 and 1 <= len(goals) <= 2
        cells = [c for _, c in goals]
        assert len(set(cells)) == len(cells) and len({b for b, _ in goals}) == len(goals)
        taken = walls | set(boxes) | {grid["robot"]}
        assert not set(cells) & taken and grid["robot"] not in walls and not set(boxes) & walls
    walls = sum(len(soko.layout(s, {"size": 20})["walls"]) for s in range(20)) / (20 * 400)
    assert 0.17 < walls < 0.23  # p = 0.2, no outer wall ring
    assert soko.box_range(15) == (13, 45) and soko.min_plan_length(10) == 10 and soko.min_plan_length(15) == 23


def test_problem_atoms_and_names():
    text = soko.make_problem(5, {"size": 10})
    task = parse_task(text, load_domain(soko.DOMAIN_PATH))
    grid = soko.layout(5, {"size": 10})
    assert [o for o, t in task.objects.items() if t == "robot"] == ["r"]
    assert sorted(o for o, t in task.objects.items() if t == "pos") == sorted(f"p{i}" for i in range(100))
    boxes = {o for o, t in task.objects.items() if t == "obj"}
    assert boxes == {f"b{i}" for i in range(len(grid["boxes"]))}
    for w in grid["walls"]:  # walls: pos objects with no adjacency and no posEmpty
        assert not any(f"p{w}" in a[1:] for a in task.init)
    assert ("posEmpty", f"p{grid['robot']}") in task.init
    assert all(a[0] == "oAt" for a in task.goal) and len(task.goal) == len(grid["goals"])
    assert soko.make_problem(5, {"size": 10}) == text  # pure in (seed, options)


@requires_shared
def test_published_problems_round_trip_byte_for_byte():
    for path in published_problems("sokomindplus/train")[:40]:
        text = path.read_text()
        assert soko.render(soko.parse_grid(text)).rstrip("\n") == text


@requires_shared
def test_generated_problems_parse_with_the_published_domain():
    theirs = load_domain(published_domain("sokomindplus"))
    for seed in range(3):
        parse_task(soko.make_problem(seed, {"size": 10}), theirs)


def test_set_is_deterministic_with_a_manifest(tmp_path):
    runner = CliRunner()
    args = ["--size", "6", "--level", "any", "--count", "3", "--seed", "4"]
    for out in ("a", "b"):
        res = runner.invoke(main, args + ["--jobs", "2" if out == "b" else "1", "-o", str(tmp_path / out)])
        assert res.exit_code == 0, res.output
    files = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert files == ["manifest.json"] + [f"sokomindplus_problem_{i}.pddl" for i in range(3)]
    for name in files[1:]:
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text()
    manifest = json.loads((tmp_path / "a" / "manifest.json").read_text())
    assert manifest["format"] == "iflax-instance-set" and manifest["domain"] == "sokomindplus"
    assert manifest["options"]["size"] == 6 and len(manifest["instances"]) == 3
    for entry in manifest["instances"]:
        assert entry["status"] == "solved" and entry["plan_length"] >= math.ceil(0.1 * 36)
        task = load_task(tmp_path / "a" / entry["file"])
        assert task.domain.name == "sokomindplus"


def test_level_needs_bands_and_bad_options_fail_cleanly(tmp_path):
    runner = CliRunner()
    res = runner.invoke(main, ["--size", "7", "--level", "easy", "-o", str(tmp_path / "x")])
    assert res.exit_code == BAD_INPUT and "no level bands for size 7" in res.output
    res = runner.invoke(main, ["--size", "10", "--level", "nope"])
    assert res.exit_code == BAD_INPUT and "unknown level" in res.output
    assert not (tmp_path / "x").exists()


def test_no_check_to_stdout_in_a_subprocess():
    res = run_tool("gen-soko", "--size", "8", "--no-check", "--seed", "2")
    assert res.returncode == 0, res.stderr
    assert res.stdout == soko.make_problem(common.attempt_seed(2, 0), {"size": 8})


def test_hard_validation_set_is_the_generators_draws():
    folder = ROOT / "data" / "sokomindplus" / "hard15"
    manifest = json.loads((folder / "manifest.json").read_text())
    files = sorted(p.name for p in folder.glob("*.pddl"))
    assert sorted(e["file"] for e in manifest["instances"]) == files and len(files) == 40
    for entry in manifest["instances"]:  # draw i of `gen-soko --size 15 --no-check --seed 500`
        assert entry["full_problem"] == "timeout"
        text = (folder / entry["file"]).read_text()
        assert text == soko.make_problem(common.attempt_seed(500, entry["draw"]), {"size": 15})
