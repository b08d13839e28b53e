"""`gen-maze`: determinism, the benchmark's distribution and names, levels and the manifest, bad input."""

import json

import pytest
from click.testing import CliRunner

from conftest import published_domain, requires_shared, run_tool
from iflax_tools.generators import mazenamo
from iflax_tools.exitcodes import BAD_INPUT
from iflax_tools.pddl_task import load_task
from iflax_tools.tools.gen_maze import main as gen_cmd


def invoke(*args):
    return CliRunner().invoke(gen_cmd, [str(a) for a in args])


@pytest.fixture(scope="module")
def easy_set(tmp_path_factory):
    """The acceptance set: 8x8 easy, 5 problems, seed 1, generated with two jobs."""
    out = tmp_path_factory.mktemp("easy") / "set"
    res = invoke("--size", 8, "--level", "easy", "--count", 5, "--seed", 1, "--jobs", 2, "-o", out)
    assert res.exit_code == 0, res.output
    return out


def test_same_seed_same_files_whatever_the_jobs(easy_set, tmp_path):
    # Levels come from measured planner time, so under a loaded machine a draw near a band edge may change level
    # between runs (docs/experiments.md); `--level any` keeps every solvable draw, which depends on the seed alone.
    files = sorted(p.name for p in easy_set.glob("*.pddl"))
    assert files == [f"mazenamo_problem_{i}.pddl" for i in range(5)]
    sets = []
    for jobs in (2, 1):
        out = tmp_path / f"jobs{jobs}"
        res = run_tool("gen-maze", "--size", 8, "--level", "any", "--count", 3, "--seed", 1, "--jobs", jobs, "-o", out)
        assert res.returncode == 0, res.stderr
        assert res.stdout == ""
        sets.append({p.name: p.read_bytes() for p in out.glob("*.pddl")})
    assert sorted(sets[0]) == files[:3] and sets[0] == sets[1]


def test_manifest_records_every_instance(easy_set):
    manifest = json.loads((easy_set / "manifest.json").read_text())
    assert manifest["seed"] == 1 and manifest["options"] == {"size": 8, "level": "easy"}
    assert manifest["generation"]["bands"] == [0.1, 1, 2, 5, 10]
    assert [e["file"] for e in manifest["instances"]] == [f"mazenamo_problem_{i}.pddl" for i in range(5)]
    for e in manifest["instances"]:
        assert e["level"] == "easy" and 0.1 <= e["time"] < 1.0
        assert e["plan_length"] >= mazenamo.min_plan_length(8) == 7 and e["evaluated"] > 0
        assert (easy_set / e["file"]).read_text() == mazenamo.make_instance(8, e["seed"])


@requires_shared
def test_generated_problems_parse_with_the_published_domain(easy_set):
    for path in easy_set.glob("*.pddl"):
        task = load_task(path, published_domain("mazenamo"))
        assert task.domain.path == str(published_domain("mazenamo")) and len(task.objects) > 64


def cells_of(task, n):
    """Return per cell index: 'wall' | 'heavy' | 'light' | 'empty', read from the task's facts."""
    kinds = ["empty"] * (n * n)
    for atom in task.init:
        if atom[0] == "oAt":
            cell = int(atom[2][1:])
            assert atom[1] == f"o{cell + 1}"  # obstacles are named after their cell
            kinds[cell] = "wall"
    for atom in task.init:
        if atom[0] in ("isHeavy", "isLight"):
            kinds[int(atom[1][1:]) - 1] = atom[0][2:].lower()
    return kinds


def test_distribution_and_names(tmp_path):
    n, count = 10, 30
    res = invoke("--size", n, "--count", count, "--seed", 4, "--no-check", "-o", tmp_path)
    assert res.exit_code == 0, res.output
    tally = {"wall": 0, "heavy": 0, "light": 0, "empty": 0}
    for path in tmp_path.glob("*.pddl"):
        task = load_task(path)
        assert set(o for o, t in task.objects.items() if t == "pos") == {f"p{i}" for i in range(n * n)}
        assert [o for o, t in task.objects.items() if t == "robot"] == ["r"]
        kinds = cells_of(task, n)
        border = [i for i in range(n * n) if i // n in (0, n - 1) or i % n in (0, n - 1)]
        assert all(kinds[i] == "wall" for i in border)
        empty = {int(a[1][1:]) for a in task.init if a[0] == "posEmpty"}
        assert empty == {i for i, k in enumerate(kinds) if k == "empty"}
        (robot,) = [int(a[2][1:]) for a in task.init if a[0] == "rAt"]
        assert task.goal[0][:2] == ("rAt", "r") and len(task.goal) == 1
        goal = int(task.goal[0][2][1:])
        assert robot in empty and goal in empty and robot != goal
        assert sum(a[0].startswith("dirIs") for a in task.init) == 1 and ("handempty",) in task.init
        assert not any(a[0] == "upon" for a in task.init)
        adjacency = sum(a[0] in ("upTo", "downTo", "leftTo", "rightTo") for a in task.init)
        assert adjacency == 4 * n * (n - 1)
        assert ("upTo", "p0", f"p{n}") in task.init and ("leftTo", "p0", "p1") in task.init
        for i in set(range(n * n)) - set(border):
            tally[kinds[i]] += 1
    total = sum(tally.values())
    for kind, p in (("wall", 0.20), ("heavy", 0.10), ("light", 0.15), ("empty", 0.55)):
        assert abs(tally[kind] / total - p) < 0.05, (kind, tally)


def test_one_problem_to_stdout_and_plan_solves_it(tmp_path):
    for size, seed in ((8, 2), (10, 1)):
        res = run_tool("gen-maze", "--size", size, "--seed", seed)
        assert res.returncode == 0, res.stderr
        assert res.stdout.startswith("(define (problem mazenamo_problem)")
        problem = tmp_path / f"m{size}.pddl"
        problem.write_text(res.stdout)
        solved = run_tool("plan", problem, "--budget", 60)
        assert solved.returncode == 0, solved.stderr
        steps = [ln for ln in solved.stdout.splitlines() if ln.startswith("(")]
        assert len(steps) >= mazenamo.min_plan_length(size)


def test_different_seeds_differ():
    a, b = invoke("--size", 8, "--seed", 1, "--no-check"), invoke("--size", 8, "--seed", 2, "--no-check")
    assert a.exit_code == b.exit_code == 0 and a.stdout != b.stdout


@pytest.mark.parametrize("args,message", [
    (("--size", 2), "--size must be between"),
    (("--size", 8, "--level", "trivial"), "unknown level 'trivial'"),
    (("--size", 9, "--level", "easy"), "no level bands for size 9"),
    (("--size", 8, "--count", 3), "need -o"),
    (("--size", 8, "--level", "easy", "--no-check"), "--no-check needs --level any"),
    (("--size", 8, "--count", 0, "-o", "x"), "--count must be >= 1"),
    (("--size", 6, "--count", 2, "--draws", "/proc/none/draws.jsonl", "-o", "x"), "cannot write the draws log"),
])
def test_bad_input_is_one_line_and_exit_40(args, message, tmp_path):
    res = run_tool("gen-maze", *args, cwd=tmp_path)
    assert res.returncode == BAD_INPUT
    assert res.stdout == "" and len(res.stderr.strip().splitlines()) == 1
    assert res.stderr.startswith("gen-maze: ") and message in res.stderr
    assert not list(tmp_path.iterdir())


def test_a_draws_log_resumes_without_planning_again(tmp_path):
    log = tmp_path / "draws.jsonl"
    args = ("gen-maze", "--size", 6, "--count", 2, "--seed", 3, "--draws", log)
    assert run_tool(*args, "-o", tmp_path / "a").returncode == 0
    planned = log.read_text()
    assert len(planned.splitlines()) >= 2
    assert run_tool(*args, "-o", tmp_path / "b").returncode == 0
    assert log.read_text() == planned
    for name in ("mazenamo_problem_0.pddl", "mazenamo_problem_1.pddl"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
