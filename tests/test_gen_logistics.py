"""gen-logistics and generators/logisticsplus: presets, structure, determinism, manifest, published compatibility."""

import json
from collections import Counter

from click.testing import CliRunner

from conftest import published_domain, requires_shared, run_tool
from iflax_tools.generators import common, logisticsplus as lp
from iflax_tools.exitcodes import BAD_INPUT
from iflax_tools.pddl_task import load_domain, load_task, parse_task
from iflax_tools.tools.gen_logistics import main


def _task(seed, preset="train"):
    return parse_task(lp.make_problem(seed, preset), load_domain(lp.DOMAIN_PATH))


def _reachable(roads, start, blocked=None):
    seen, todo = {start}, [start]
    while todo:
        u = todo.pop()
        for a, b in roads:
            if a == u and b not in seen and b != blocked:
                seen.add(b)
                todo.append(b)
    return seen


def test_train_preset_structure():
    for seed in range(25):
        inst = lp.layout(seed, lp.PRESETS["train"])
        assert len(inst["cities"]) == 2 and len(inst["planes"]) == 2 and 1 <= len(inst["goals"]) <= 2
        assert len(inst["keys"]) == 2
        for c, ls in inst["locs"].items():
            assert 3 <= len(ls) <= 5 and 2 <= len(inst["packages"][c]) <= 4
            roads = {(a, b) for a, b in inst["roads"] if a in ls}
            assert all((b, a) in roads for a, b in roads)  # two-way
            assert _reachable(roads, ls[0]) == set(ls)  # a spanning tree at least
        assert max(len(s) for _, s in inst["stacks"]) <= 2
        bottoms = {s[0] for _, s in inst["stacks"] if len(s) > 1}
        assert any(p in bottoms for p, _ in inst["goals"])
        where = {p: l for l, s in inst["stacks"] for p in s}
        assert all(where[p] != l for p, l in inst["goals"])
        city_of = {l: c for c, ls in inst["locs"].items() for l in ls}
        assert all(n == 1 for n in Counter(city_of[h] for h in inst["locked"]).values())  # <= 1 per city
        for panel, hub in inst["switches"]:  # the panel is reachable from the truck without crossing the hub
            c = city_of[hub]
            truck_at = inst["trucks"][c][0][1]
            assert truck_at != hub and panel in _reachable(inst["roads"], truck_at, blocked=hub)


def test_some_hubs_are_locked_and_goals_cross_cities():
    insts = [lp.layout(s, lp.PRESETS["train"]) for s in range(60)]
    assert 5 <= sum(len(i["locked"]) for i in insts) <= 60
    goals = [(i, g) for i in insts for g in i["goals"]]
    cross = sum(1 for i, (p, l) in goals if p.split("_")[0][3:] != l.split("_")[0][1:])
    assert 0.1 < cross / len(goals) < 0.5  # p = 0.3


def test_test_preset_sizes():
    inst = lp.layout(3, lp.PRESETS["test"])
    assert len(inst["cities"]) == 5 and 3 <= len(inst["goals"]) <= 5
    assert all(8 <= len(ls) <= 12 for ls in inst["locs"].values())
    assert all(6 <= len(p) <= 10 for p in inst["packages"].values())
    assert all(len(t) == 1 for t in inst["trucks"].values()) and max(len(s) for _, s in inst["stacks"]) <= 3


def test_atoms_are_consistent():
    task = _task(11)
    at = {a[1]: a[2] for a in task.init if a[0] == "at"}
    ground = {a[1] for a in task.init if a[0] == "on-ground"}
    on = {a[1]: a[2] for a in task.init if a[0] == "on"}
    clear = {a[1] for a in task.init if a[0] == "clear"}
    pkgs = {a[1] for a in task.init if a[0] == "OBJ"}
    assert pkgs == ground | set(on) and clear == pkgs - set(on.values())
    free = {a[1] for a in task.init if a[0] == "ground-free"}
    locations = {a[1] for a in task.init if a[0] == "LOCATION"}
    assert free == locations - {at[p] for p in ground}
    assert all(at[x] == at[y] for x, y in on.items())
    assert {a[1] for a in task.init if a[0] == "slot-free"} == {
        a[1] for a in task.init if a[0] in ("TRUCK", "AIRPLANE")}
    assert lp.min_plan_length_of(lp.make_problem(11, "train")) == max(5, 5 * len(task.goal))


@requires_shared
def test_generated_problems_parse_with_the_published_domain():
    theirs = load_domain(published_domain("difficultlogistics"))
    for seed in range(3):
        parse_task(lp.make_problem(seed, "train"), theirs)
        parse_task(lp.make_problem(seed, "test"), theirs)


def test_set_is_deterministic_with_a_manifest(tmp_path):
    runner = CliRunner()
    args = ["--preset", "train", "--level", "any", "--count", "3", "--seed", "4"]
    for out, jobs in (("a", "1"), ("b", "2")):
        res = runner.invoke(main, args + ["--jobs", jobs, "-o", str(tmp_path / out)])
        assert res.exit_code == 0, res.output
    files = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert files == [f"difficultlogistics_problem_{i}.pddl" for i in range(3)] + ["manifest.json"]
    for name in files[:-1]:
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text()
    manifest = json.loads((tmp_path / "a" / "manifest.json").read_text())
    assert manifest["domain"] == "difficultlogistics" and manifest["options"]["preset"] == "train"
    for entry in manifest["instances"]:
        task = load_task(tmp_path / "a" / entry["file"])  # the alias finds domains/logisticsplus
        assert task.domain.path == str(lp.DOMAIN_PATH)
        assert entry["status"] == "solved" and entry["plan_length"] >= max(5, 5 * len(task.goal))


def test_bad_options_fail_cleanly(tmp_path):
    res = CliRunner().invoke(main, ["--preset", "huge", "-o", str(tmp_path / "x")])
    assert res.exit_code == BAD_INPUT and "unknown preset 'huge'" in res.output
    assert not (tmp_path / "x").exists()


def test_no_check_to_stdout_in_a_subprocess():
    res = run_tool("gen-logistics", "--preset", "test", "--no-check", "--seed", "9")
    assert res.returncode == 0, res.stderr
    assert res.stdout == lp.make_problem(common.attempt_seed(9, 0), "test")
